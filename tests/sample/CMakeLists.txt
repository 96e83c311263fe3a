# Tests of sample/vcp_mirror's pure parts (label `sample`; no GL needed).
# tests/ is configured before sample/, so test the option, not the target.
if(NOT D3DX_COMPAT_BUILD_SAMPLE)
  return()
endif()
d3dx_compat_add_gtest(vcp_mirror_core_test
  LABELS sample
  SOURCES test_mirror_camera.cpp test_scene.cpp test_scene_x.cpp test_stability.cpp
  LIBS vcp_mirror_core)
target_compile_definitions(vcp_mirror_core_test PRIVATE VCP_ROOM_DATA_DIR="${PROJECT_SOURCE_DIR}/sample/vcp_mirror/data")
# room.x through assimp's importer (an independent .x reader), where Debian's
# libassimp-dev is installed (scripts/deps.sh installs it).
find_package(assimp CONFIG QUIET)
if(TARGET assimp::assimp)
  d3dx_compat_add_gtest(vcp_mirror_room_assimp_test
    LABELS sample
    SOURCES test_room_assimp.cpp
    LIBS vcp_mirror_core assimp::assimp)
  target_compile_definitions(vcp_mirror_room_assimp_test PRIVATE VCP_ROOM_DATA_DIR="${PROJECT_SOURCE_DIR}/sample/vcp_mirror/data")
endif()

# The study itself: bounds hold (--check), bad arguments -> usage + exit 2,
# --out writes atomically (no temp file left behind).
add_test(NAME stability_study_check COMMAND stability_study --check)
add_test(NAME stability_study_bad_args
         COMMAND sh -c "\"$1\" --bogus; test $? -eq 2" sh $<TARGET_FILE:stability_study>)
add_test(NAME stability_study_writes
         COMMAND sh -c "d=$(mktemp -d) && \"$1\" --out \"$d/s.md\" && grep -q '^# Numerical stability' \"$d/s.md\" && test ! -e \"$d/s.md.tmp\"; r=$?; rm -rf \"$d\"; exit $r"
                 sh $<TARGET_FILE:stability_study>)
set_tests_properties(stability_study_check stability_study_bad_args stability_study_writes PROPERTIES LABELS sample)

# The vcp_mirror renderer on the real device: VCP vs
# the reference method, the analytic marker, mutations, the floor edge, golden
# images, edge cases. Skips itself when the device cannot draw.
if(TARGET d3dx_compat_gl)
  d3dx_compat_add_gtest(vcp_mirror_render_test
    LABELS sample
    SOURCES test_render.cpp
    LIBS vcp_mirror_app)
  target_compile_definitions(vcp_mirror_render_test PRIVATE VCP_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")

  # The reflection-pass knobs: culling keeps the pixels and cuts draw
  # calls, depth formats / reversed-Z within the reference bound, MSAA changes
  # edges only, the no-mirror frame, the knobs' flags.
  d3dx_compat_add_gtest(vcp_mirror_knobs_test
    LABELS sample
    SOURCES test_knobs.cpp
    LIBS vcp_mirror_app)

  # The default (screen frustum) against the reference per pixel at three
  # resolutions, texel-for-pixel sampling, its mutations, equal culling.
  d3dx_compat_add_gtest(vcp_mirror_exactness_test
    LABELS sample
    SOURCES test_exactness.cpp
    LIBS vcp_mirror_app)

  # Several mirrors and mirrors seen in mirrors: the analytic marker through
  # two mirrors, VCP vs reference at depths 1-3, depth K vs K+1, depth 8.
  d3dx_compat_add_gtest(vcp_mirror_multi_test
    LABELS sample
    SOURCES test_multi.cpp
    LIBS vcp_mirror_app)

  # The room from room.x against the room from room.obj, per pixel at the
  # room's poses, and a dropped frame transform that must fail it.
  d3dx_compat_add_gtest(vcp_mirror_xroom_test
    LABELS sample
    SOURCES test_xroom.cpp
    LIBS vcp_mirror_app)
  target_compile_definitions(vcp_mirror_xroom_test PRIVATE VCP_ROOM_DATA_DIR="${PROJECT_SOURCE_DIR}/sample/vcp_mirror/data")

  # The command line (exit 2 + usage for bad arguments, exit 1 + no file for scene errors, outputs).
  foreach(case help bad_args missing_scene no_mirror bent_mirror one_frame reference obj_scene frames compare
               floor_mirror egl behind output_fsize output_readonly output_full spaced_path)
    add_test(NAME vcp_mirror_cli_${case}
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_cli_test.sh $<TARGET_FILE:vcp_mirror> ${case})
    set_tests_properties(vcp_mirror_cli_${case} PROPERTIES LABELS sample SKIP_RETURN_CODE 77)
  endforeach()

  # Scene input and camera options under hostile input: non-regular and
  # oversized files, strict numbers and indices, big / concave / tiny / horizontal
  # mirrors, unknown built-ins, strict x,y,z. Never hangs (timeout 60 per run).
  foreach(case not_regular too_big bad_numbers big_face concave_mirror tiny_mirror horizontal_mirror
               unknown_builtin bad_vectors tiny_up x_scene x_refused)
    add_test(NAME vcp_mirror_cli_scene_${case}
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_cli_scene_test.sh $<TARGET_FILE:vcp_mirror> ${case})
    set_tests_properties(vcp_mirror_cli_scene_${case} PROPERTIES LABELS sample SKIP_RETURN_CODE 77)
  endforeach()
endif()

# Hostile output targets: FIFOs, device nodes, symlinks, modes, and
# --frames all-or-nothing (run_cli_output_test.sh; root-only cases skip with 77).
if(TARGET d3dx_compat_gl)
  foreach(case out_fifo out_devnode out_symlink out_mode frames_partial_dir frames_partial_full frames_keep_mode)
    add_test(NAME vcp_mirror_cli_output_${case}
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_cli_output_test.sh $<TARGET_FILE:vcp_mirror> ${case})
    set_tests_properties(vcp_mirror_cli_output_${case} PROPERTIES LABELS sample SKIP_RETURN_CODE 77)
  endforeach()
endif()
add_test(NAME stability_study_output_targets
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_cli_output_test.sh $<TARGET_FILE:stability_study> study_targets)
set_tests_properties(stability_study_output_targets PROPERTIES LABELS sample SKIP_RETURN_CODE 77)

# sample/clip_mirror (the SDK-style clip-plane mirror on the framework) against
# the scene ray-cast in the test, on OSMesa and EGL; its missing media file.
if(TARGET d3dx_compat_dx8_framework)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(clip_png REQUIRED IMPORTED_TARGET libpng)
  d3dx_compat_add_gtest(clip_mirror_test
    LABELS sample
    SOURCES clip_mirror_test.cpp
    LIBS PkgConfig::clip_png)
  # framework_test_support.h runs the program SDK_STYLE_APP names: here the sample.
  target_compile_definitions(clip_mirror_test PRIVATE SDK_STYLE_APP="$<TARGET_FILE:clip_mirror>"
                             CLIP_MIRROR_MEDIA="${PROJECT_SOURCE_DIR}/sample/clip_mirror/media")
  target_include_directories(clip_mirror_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/framework)
  add_dependencies(clip_mirror_test clip_mirror)
endif()
