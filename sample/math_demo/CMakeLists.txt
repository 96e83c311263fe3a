# math_demo: the VCP article's steps 2-4 in numbers (the interim main job).
add_executable(math_demo main.cpp)
target_link_libraries(math_demo PRIVATE d3dx_compat::math)
d3dx_compat_project_options(math_demo)

if(D3DX_COMPAT_BUILD_TESTS)
  # Camera (1, 1.5, 2) in front of the mirror plane z = 10: the VCP is (1, 1.5, 18), distance 8.
  add_test(NAME sample.math_demo_runs COMMAND math_demo)
  set_tests_properties(sample.math_demo_runs PROPERTIES LABELS sample
                       PASS_REGULAR_EXPRESSION "step 3: VCP = \\(1, 1\\.5, 18\\).*distance to mirror = 8")
  add_test(NAME sample.math_demo_behind COMMAND math_demo --camera 0 1 12)
  set_tests_properties(sample.math_demo_behind PROPERTIES LABELS sample
                       PASS_REGULAR_EXPRESSION "distance to mirror = -2.*behind the mirror")
  add_test(NAME sample.math_demo_bad_argument COMMAND math_demo --frobnicate)
  set_tests_properties(sample.math_demo_bad_argument PROPERTIES LABELS sample WILL_FAIL TRUE)
endif()
