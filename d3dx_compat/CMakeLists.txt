# Library targets:
#   d3dx_compat::math        - D3DX8 math (d3dx8math.h), no GL dependency
#   d3dx_compat::d3dx_compat - the whole shim (math + D3D8 device over GL + D3DX core/tex)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(D3DX_COMPAT_INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include)

# --- math ------------------------------------------------------------------
file(GLOB D3DX_COMPAT_MATH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/math/*.cpp)
add_library(d3dx_compat_math ${D3DX_COMPAT_MATH_SOURCES})
add_library(d3dx_compat::math ALIAS d3dx_compat_math)
set_target_properties(d3dx_compat_math PROPERTIES EXPORT_NAME math OUTPUT_NAME d3dx_compat_math
                      POSITION_INDEPENDENT_CODE ON)
# Legacy code writes #include <d3dx8math.h>: put include/d3dx_compat/ itself on the path.
target_include_directories(d3dx_compat_math PUBLIC
  $<BUILD_INTERFACE:${D3DX_COMPAT_INCLUDE_DIR}/d3dx_compat>
  $<BUILD_INTERFACE:${D3DX_COMPAT_INCLUDE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/d3dx_compat>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(d3dx_compat_math PUBLIC cxx_std_11)
d3dx_compat_project_options(d3dx_compat_math)
target_link_libraries(d3dx_compat_math PUBLIC m)

set(D3DX_COMPAT_EXPORTED_TARGETS d3dx_compat_math)

# --- device / d3dx over GL --------------------------------------------------
if(D3DX_COMPAT_WITH_GL AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/gl.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/src/gl.cmake)  # defines d3dx_compat_gl and appends to the export list
endif()

# The umbrella target users link.
add_library(d3dx_compat INTERFACE)
add_library(d3dx_compat::d3dx_compat ALIAS d3dx_compat)
target_link_libraries(d3dx_compat INTERFACE d3dx_compat_math)
if(TARGET d3dx_compat_gl)
  target_link_libraries(d3dx_compat INTERFACE d3dx_compat_gl)
endif()
list(APPEND D3DX_COMPAT_EXPORTED_TARGETS d3dx_compat)

# --- install / export ------------------------------------------------------
install(TARGETS ${D3DX_COMPAT_EXPORTED_TARGETS} EXPORT d3dx_compatTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/d3dx_compat)
install(DIRECTORY ${D3DX_COMPAT_INCLUDE_DIR}/d3dx_compat DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT d3dx_compatTargets NAMESPACE d3dx_compat::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/d3dx_compat)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/d3dx_compatConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/d3dx_compatConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/d3dx_compat)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/d3dx_compatConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/d3dx_compatConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/d3dx_compatConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/d3dx_compat)
