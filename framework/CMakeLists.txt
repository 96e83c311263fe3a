# The DirectX 8.1 SDK sample framework, headless (docs/porting.md):
#   d3dx_compat::dx8_framework      - CD3DApplication, CD3DFont, D3DUtil_*, DXUtil_*,
#                                     the Win32 subset, and main() calling WinMain
#   d3dx_compat::dx8_framework_core - the same without main() (programs with their own)
include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
if(NOT TARGET PkgConfig::freetype2)
  pkg_check_modules(freetype2 REQUIRED IMPORTED_TARGET GLOBAL freetype2)
endif()

set(_fw_dir ${CMAKE_CURRENT_SOURCE_DIR})
add_library(d3dx_compat_dx8_framework_core STATIC
  src/d3dapp.cpp src/d3dfile.cpp src/d3dfont.cpp src/d3dutil.cpp src/dxutil.cpp src/win32.cpp)
add_library(d3dx_compat::dx8_framework_core ALIAS d3dx_compat_dx8_framework_core)
set_target_properties(d3dx_compat_dx8_framework_core PROPERTIES EXPORT_NAME dx8_framework_core
                      OUTPUT_NAME d3dx_compat_dx8_framework_core POSITION_INDEPENDENT_CODE ON)
# The SDK's spellings ("D3DApp.h", <D3DX8.h>, <windows.h>, ...) resolve from this directory.
target_include_directories(d3dx_compat_dx8_framework_core
  PUBLIC
    $<BUILD_INTERFACE:${_fw_dir}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/d3dx_compat/framework>
  PRIVATE ${_fw_dir}/src)
target_compile_features(d3dx_compat_dx8_framework_core PUBLIC cxx_std_11 PRIVATE cxx_std_17)
target_link_libraries(d3dx_compat_dx8_framework_core PUBLIC d3dx_compat PRIVATE PkgConfig::freetype2)
d3dx_compat_project_options(d3dx_compat_dx8_framework_core)

# main() alone in its library: a program without main() pulls it, which calls WinMain.
add_library(d3dx_compat_dx8_framework STATIC src/main.cpp)
add_library(d3dx_compat::dx8_framework ALIAS d3dx_compat_dx8_framework)
set_target_properties(d3dx_compat_dx8_framework PROPERTIES EXPORT_NAME dx8_framework
                      OUTPUT_NAME d3dx_compat_dx8_framework POSITION_INDEPENDENT_CODE ON)
target_include_directories(d3dx_compat_dx8_framework PRIVATE ${_fw_dir}/src)
# CLI11 (header-only) parses the flags inside main.cpp only: build-time, not
# exported, so consumers of the installed package do not need it.
find_package(CLI11 CONFIG REQUIRED)
target_link_libraries(d3dx_compat_dx8_framework PUBLIC d3dx_compat_dx8_framework_core
                      PRIVATE $<BUILD_INTERFACE:CLI11::CLI11>)
target_compile_features(d3dx_compat_dx8_framework PRIVATE cxx_std_17)
d3dx_compat_project_options(d3dx_compat_dx8_framework)

install(TARGETS d3dx_compat_dx8_framework_core d3dx_compat_dx8_framework EXPORT d3dx_compatTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${_fw_dir}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/d3dx_compat/framework)
install(FILES ${_fw_dir}/d3dx_compatFrameworkDependencies.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/d3dx_compat)
