# bench/: math accuracy tool (a ctest check) and Google Benchmark comparisons with GLM.
find_package(glm CONFIG QUIET)

add_executable(math_accuracy math_accuracy.cpp)
target_link_libraries(math_accuracy PRIVATE d3dx_compat::math)
d3dx_compat_project_options(math_accuracy)
if(TARGET glm::glm)
  target_link_libraries(math_accuracy PRIVATE glm::glm)
  target_compile_definitions(math_accuracy PRIVATE D3DX_COMPAT_HAVE_GLM=1)
endif()

if(D3DX_COMPAT_BUILD_TESTS)
  add_test(NAME math.accuracy_within_budget
           COMMAND math_accuracy --check --inputs 20000 --out ${CMAKE_CURRENT_BINARY_DIR}/math-accuracy-check.md)
  set_tests_properties(math.accuracy_within_budget PROPERTIES LABELS math)
endif()

# Google Benchmark (Debian: libbenchmark-dev) and GLM (libglm-dev, ships glmConfig.cmake).
find_package(benchmark REQUIRED)
if(TARGET glm::glm)
  add_executable(math_bench math_bench.cpp)
  target_link_libraries(math_bench PRIVATE d3dx_compat::math glm::glm benchmark::benchmark)
  d3dx_compat_project_options(math_bench)
  target_compile_definitions(math_bench PRIVATE D3DX_COMPAT_BUILD_TYPE="$<IF:$<CONFIG:>,none,$<CONFIG>>")
else()
  message(WARNING "d3dx_compat: GLM not found (libglm-dev); math_bench, which compares against it, is skipped")
endif()

# draw_bench: D3D8 DrawIndexedPrimitive overhead vs the same work as raw GL on an
# OSMesa context of its own; counts GL calls by interposing
# OSMesaGetProcAddress. Results: docs/bench-draw.md.
if(TARGET d3dx_compat_gl)
  add_executable(draw_bench draw_bench.cpp)
  target_link_libraries(draw_bench PRIVATE d3dx_compat::d3dx_compat benchmark::benchmark PkgConfig::osmesa
                        ${CMAKE_DL_LIBS})
  target_include_directories(draw_bench PRIVATE ${D3DX_COMPAT_GL_PRIVATE_INCLUDE_DIR})
  d3dx_compat_project_options(draw_bench)
endif()

# mirror_tradeoff: the VCP mirror's speed/accuracy trade through
# vcp_mirror_app's public API; writes docs/tradeoff.{csv,md,png}.
if(TARGET vcp_mirror_app)
  add_executable(mirror_tradeoff mirror_tradeoff.cpp)
  target_link_libraries(mirror_tradeoff PRIVATE vcp_mirror_app)
  d3dx_compat_project_options(mirror_tradeoff)
  if(D3DX_COMPAT_BUILD_TESTS)
    set(_tradeoff_dir ${CMAKE_CURRENT_BINARY_DIR}/tradeoff_quick)
    add_test(NAME sample.mirror_tradeoff_quick
             COMMAND sh -c "rm -rf \"$1\" && \"$0\" --quick --out-dir \"$1\" >/dev/null && test -s \"$1/tradeoff.csv\" && test -s \"$1/tradeoff.md\""
                     $<TARGET_FILE:mirror_tradeoff> ${_tradeoff_dir})
    add_test(NAME sample.mirror_tradeoff_bad_args
             COMMAND sh -c "\"$0\" --no-such-option 2>/dev/null; test $? -eq 2" $<TARGET_FILE:mirror_tradeoff>)
    set_tests_properties(sample.mirror_tradeoff_quick sample.mirror_tradeoff_bad_args PROPERTIES LABELS sample)
  endif()
endif()

# mesh_load: the .x loader (GL-free part of D3DXLoadMeshFromX) against assimp's
# importer on a generated 1M-triangle file, text and binary, time and peak RSS
# (docs/bench-mesh.md). Without assimp (Debian libassimp-dev) it measures ours only.
if(TARGET d3dx_compat_xfile)
  add_executable(mesh_load mesh_load.cpp)
  target_link_libraries(mesh_load PRIVATE d3dx_compat_xfile)
  d3dx_compat_project_options(mesh_load)
  find_package(assimp CONFIG QUIET)
  if(TARGET assimp::assimp)
    target_link_libraries(mesh_load PRIVATE assimp::assimp)
    target_compile_definitions(mesh_load PRIVATE D3DX_COMPAT_HAVE_ASSIMP=1)
  else()
    message(STATUS "d3dx_compat: assimp not found (libassimp-dev); mesh_load measures the .x loader alone")
  endif()
endif()
