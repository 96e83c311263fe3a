# The headless DX8.1 SDK framework (label `framework`): an SDK-style program
# built unchanged (sdk_style_app) and run with the framework's flags on OSMesa
# and EGL, plus the D3DUtil / DXUtil / CD3DArcBall / CD3DFont unit tests.
add_executable(sdk_style_app sdk_style_app.cpp)
target_link_libraries(sdk_style_app PRIVATE d3dx_compat_dx8_framework)
d3dx_compat_project_options(sdk_style_app)
# Old code: the program (and so every framework header) builds as C++11.
set_target_properties(sdk_style_app PROPERTIES CXX_STANDARD 11 CXX_EXTENSIONS OFF)

find_package(PkgConfig REQUIRED)
pkg_check_modules(fw_png REQUIRED IMPORTED_TARGET libpng)
d3dx_compat_add_gtest(dx8_framework_test
  LABELS framework
  SOURCES framework_run_test.cpp framework_util_test.cpp
  LIBS d3dx_compat_dx8_framework_core PkgConfig::fw_png)
target_compile_definitions(dx8_framework_test PRIVATE SDK_STYLE_APP="$<TARGET_FILE:sdk_style_app>")
target_include_directories(dx8_framework_test PRIVATE ${PROJECT_SOURCE_DIR}/framework/src)
add_dependencies(dx8_framework_test sdk_style_app)
