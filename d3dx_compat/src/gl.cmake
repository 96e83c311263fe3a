# d3dx_compat_gl: the D3D8 device over headless OpenGL 4.5 core (OSMesa and
# EGL), the bridge, and D3DX's ID3DXRenderToSurface. Included from
# d3dx_compat/CMakeLists.txt (same scope). OpenGL::GL / libGL are never linked:
# every GL function is loaded per context through the backend (link-order trap,
# see docs/conventions.md).
find_package(PkgConfig REQUIRED)
foreach(_d3dx_gl_mod osmesa egl)
  if(NOT TARGET PkgConfig::${_d3dx_gl_mod})
    pkg_check_modules(${_d3dx_gl_mod} REQUIRED IMPORTED_TARGET GLOBAL ${_d3dx_gl_mod})
  endif()
endforeach()

# Every source file of these folders is compiled (d3dx/ is added after
# tex.cmake, below, without the files its GL-free object libraries compile).
file(GLOB D3DX_COMPAT_GL_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_LIST_DIR}/platform/*.cpp
  ${CMAKE_CURRENT_LIST_DIR}/backend/*.cpp
  ${CMAKE_CURRENT_LIST_DIR}/device/*.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bridge/*.cpp)
add_library(d3dx_compat_gl STATIC ${D3DX_COMPAT_GL_SOURCES})
add_library(d3dx_compat::gl ALIAS d3dx_compat_gl)
set_target_properties(d3dx_compat_gl PROPERTIES EXPORT_NAME gl OUTPUT_NAME d3dx_compat_gl
                      POSITION_INDEPENDENT_CODE ON)
target_include_directories(d3dx_compat_gl
  PUBLIC
    $<BUILD_INTERFACE:${D3DX_COMPAT_INCLUDE_DIR}/d3dx_compat>
    $<BUILD_INTERFACE:${D3DX_COMPAT_INCLUDE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/d3dx_compat>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_LIST_DIR})
target_compile_features(d3dx_compat_gl PUBLIC cxx_std_11)
target_compile_features(d3dx_compat_gl PRIVATE cxx_std_17)
d3dx_compat_project_options(d3dx_compat_gl)
# PRIVATE on a static library exports $<LINK_ONLY:PkgConfig::osmesa> etc.; the
# installed d3dx_compatGLDependencies.cmake recreates those imported targets.
target_link_libraries(d3dx_compat_gl PUBLIC d3dx_compat_math PRIVATE PkgConfig::osmesa PkgConfig::egl)
# A sanitized static library needs the sanitizer runtime in whatever links it
# (the installed package of a -DD3DX_COMPAT_SANITIZE build included).
if(D3DX_COMPAT_SANITIZE)
  target_link_options(d3dx_compat_gl INTERFACE -fsanitize=${D3DX_COMPAT_SANITIZE})
endif()
list(APPEND D3DX_COMPAT_EXPORTED_TARGETS d3dx_compat_gl)

# Internal headers for white-box tests (tests/device, tests/gl).
set(D3DX_COMPAT_GL_PRIVATE_INCLUDE_DIR ${CMAKE_CURRENT_LIST_DIR} CACHE INTERNAL "")

include(${CMAKE_CURRENT_LIST_DIR}/d3dx/tex.cmake OPTIONAL)
include(${CMAKE_CURRENT_LIST_DIR}/d3dx/xfile.cmake OPTIONAL)

# d3dx/: every source file, except those an OBJECT library of this directory
# compiles (tex.cmake's GL-free image module, whose objects it adds itself).
file(GLOB _d3dx_gl_d3dx_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/d3dx/*.cpp)
get_property(_d3dx_gl_targets DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
foreach(_d3dx_gl_t IN LISTS _d3dx_gl_targets)
  get_target_property(_d3dx_gl_type ${_d3dx_gl_t} TYPE)
  if(NOT _d3dx_gl_type STREQUAL "OBJECT_LIBRARY")
    continue()
  endif()
  get_target_property(_d3dx_gl_srcs ${_d3dx_gl_t} SOURCES)
  get_target_property(_d3dx_gl_dir ${_d3dx_gl_t} SOURCE_DIR)
  foreach(_d3dx_gl_src IN LISTS _d3dx_gl_srcs)
    get_filename_component(_d3dx_gl_abs ${_d3dx_gl_src} ABSOLUTE BASE_DIR ${_d3dx_gl_dir})
    list(REMOVE_ITEM _d3dx_gl_d3dx_sources ${_d3dx_gl_abs})
  endforeach()
endforeach()
target_sources(d3dx_compat_gl PRIVATE ${_d3dx_gl_d3dx_sources})

# pkg-config modules the installed static library needs (ours + tex.cmake's).
set(D3DX_COMPAT_GL_PKGCONFIG_DEPS osmesa egl ${D3DX_COMPAT_TEX_PKGCONFIG_DEPS} ${D3DX_COMPAT_XFILE_PKGCONFIG_DEPS})
configure_file(${CMAKE_CURRENT_LIST_DIR}/d3dx_compatGLDependencies.cmake.in
               ${CMAKE_CURRENT_BINARY_DIR}/d3dx_compatGLDependencies.cmake @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/d3dx_compatGLDependencies.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/d3dx_compat)
