find_package(GTest REQUIRED)
include(GoogleTest)

# d3dx_compat_add_gtest(<name> LABELS <l...> SOURCES <src...> [LIBS <lib...>])
# One GoogleTest executable; every TEST() becomes a ctest test via gtest_discover_tests.
function(d3dx_compat_add_gtest name)
  cmake_parse_arguments(ARG "" "" "LABELS;SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  d3dx_compat_project_options(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

# Areas that need the GL device are skipped in a math-only build (D3DX_COMPAT_WITH_GL=OFF).
set(_d3dx_test_areas math sample)
if(TARGET d3dx_compat_gl)
  list(APPEND _d3dx_test_areas device gl d3dx ffp)
endif()
foreach(area ${_d3dx_test_areas})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
if(TARGET d3dx_compat_dx8_framework)
  add_subdirectory(framework)
endif()
add_subdirectory(package)

# Only backend/ (GlRenderer) and platform/ call the GL function table.
add_test(NAME device.gl_calls_only_in_backend
         COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR}/d3dx_compat/src
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/source/gl_calls_outside_backend.cmake)
set_tests_properties(device.gl_calls_only_in_backend PROPERTIES LABELS device)

# The library's sources (d3dx_compat/, framework/) are formatted with the root
# .clang-format (scripts/format.sh applies it). clang-format 14 is what
# scripts/deps.sh installs; another major version formats differently.
find_program(D3DX_COMPAT_CLANG_FORMAT NAMES clang-format-14 clang-format)
if(D3DX_COMPAT_CLANG_FORMAT)
  add_test(NAME source.formatted
           COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DCLANG_FORMAT=${D3DX_COMPAT_CLANG_FORMAT}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/source/formatted.cmake)
  set_tests_properties(source.formatted PROPERTIES LABELS source)
else()
  message(STATUS "clang-format not found: ctest source.formatted not added (scripts/deps.sh installs clang-format-14)")
endif()

# The tests re-expressed from Wine's d3d8 suite (their names start with Wine_;
# the state-block ones too) once more as label `conformance`, on OSMesa and EGL
# (EGL fixtures skip with the reason where EGL gives no context).
if(TARGET d3dx_compat_gl)
  foreach(backend osmesa egl)
    add_test(NAME conformance.device_${backend}
             COMMAND d3dx_compat_device_tests --gtest_brief=1 --gtest_filter=*.Wine_*)
    add_test(NAME conformance.draw_${backend}
             COMMAND d3dx_compat_draw_tests --gtest_brief=1 --gtest_filter=*.Wine_*)
    set_tests_properties(conformance.device_${backend} conformance.draw_${backend}
                         PROPERTIES LABELS conformance ENVIRONMENT D3DX_COMPAT_BACKEND=${backend})
  endforeach()
  # docs/coverage.md's conformance table (scripts/conformance_table.sh) lists
  # exactly these tests and README's count matches: compares the test list
  # (--gtest_list_tests), renders nothing.
  add_test(NAME conformance.table_up_to_date
           COMMAND ${CMAKE_COMMAND} -DMODE=check
                   -DDEVICE_TESTS=$<TARGET_FILE:d3dx_compat_device_tests>
                   -DDRAW_TESTS=$<TARGET_FILE:d3dx_compat_draw_tests>
                   -DDOC=${PROJECT_SOURCE_DIR}/docs/coverage.md -DREADME=${PROJECT_SOURCE_DIR}/README.md
                   -P ${PROJECT_SOURCE_DIR}/cmake/conformance_table.cmake)
  set_tests_properties(conformance.table_up_to_date PROPERTIES LABELS conformance)
endif()
