# tex.cmake - D3DX texture files (d3dx8tex.h).
#
# Included by src/gl.cmake once the static library d3dx_compat_gl exists, and by
# tests/d3dx (for the GL-free image module) when it does not.
#   d3dx_compat_image_obj  OBJECT: image_codec/image_convert (PNG via libpng,
#                          BMP via stb_image); compiled once, its objects go
#                          into d3dx_compat_gl and into:
#   d3dx_compat_image      STATIC, build tree only: what the image unit tests link.
# PNG uses libpng rather than stb_image: libpng checks CRCs and reports truncation
# (stb zero-fills), handles every bit depth and tRNS, and rounds 16-bit channels.
#
# Installed-package note: d3dx_compat_gl links PkgConfig::<m> privately for each
# module m in D3DX_COMPAT_TEX_PKGCONFIG_DEPS, so the exported static library
# carries $<LINK_ONLY:PkgConfig::<m>>. The installed GL dependencies file must
# recreate those targets:
#   find_package(PkgConfig REQUIRED)
#   foreach(m libpng stb)
#     pkg_check_modules(${m} REQUIRED IMPORTED_TARGET ${m})
#   endforeach()
if(TARGET d3dx_compat_image_obj)
  return()
endif()

set(D3DX_COMPAT_TEX_PKGCONFIG_DEPS libpng stb)
find_package(PkgConfig REQUIRED)
foreach(_d3dx_tex_mod IN LISTS D3DX_COMPAT_TEX_PKGCONFIG_DEPS)
  if(NOT TARGET PkgConfig::${_d3dx_tex_mod})
    pkg_check_modules(${_d3dx_tex_mod} REQUIRED IMPORTED_TARGET GLOBAL ${_d3dx_tex_mod})
  endif()
endforeach()

set(_d3dx_tex_dir ${CMAKE_CURRENT_LIST_DIR})
add_library(d3dx_compat_image_obj OBJECT
  ${_d3dx_tex_dir}/image_codec.cpp
  ${_d3dx_tex_dir}/image_convert.cpp)
set_target_properties(d3dx_compat_image_obj PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_features(d3dx_compat_image_obj PRIVATE cxx_std_17)
target_link_libraries(d3dx_compat_image_obj PRIVATE PkgConfig::libpng PkgConfig::stb)
d3dx_compat_project_options(d3dx_compat_image_obj)

add_library(d3dx_compat_image STATIC $<TARGET_OBJECTS:d3dx_compat_image_obj>)
target_include_directories(d3dx_compat_image PUBLIC $<BUILD_INTERFACE:${_d3dx_tex_dir}>)
target_link_libraries(d3dx_compat_image PUBLIC PkgConfig::libpng PkgConfig::stb)

if(TARGET d3dx_compat_gl)
  target_sources(d3dx_compat_gl PRIVATE $<TARGET_OBJECTS:d3dx_compat_image_obj>)
  target_link_libraries(d3dx_compat_gl PRIVATE PkgConfig::libpng PkgConfig::stb)
endif()
