# Tests of sample/vcp_mirror's pure parts (label `sample`; no GL needed).
# tests/ is configured before sample/, so test the option, not the target.
if(NOT D3DX_COMPAT_BUILD_SAMPLE)
  return()
endif()
d3dx_compat_add_gtest(vcp_mirror_core_test
  LABELS sample
  SOURCES test_mirror_camera.cpp test_scene.cpp test_stability.cpp
  LIBS vcp_mirror_core)
