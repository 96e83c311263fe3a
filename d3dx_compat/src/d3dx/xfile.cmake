# xfile.cmake - DirectX .x files (text, binary, MSZIP compressed) for the
# d3dx8mesh.h loaders and writer.
#
# Included by src/gl.cmake once d3dx_compat_gl exists, and by tests/d3dx and
# tests/fuzz (for the GL-free module) when it does not.
#   d3dx_compat_xfile_obj  OBJECT: xfile_parse/xfile_mesh/xfile_write (zlib for
#                          tzip/bzip); compiled once, its objects go into
#                          d3dx_compat_gl and into:
#   d3dx_compat_xfile      STATIC, build tree only: what the unit tests and the
#                          fuzzer link (no GL).
#   xfile_d3dx.cpp         the d3dx8mesh.h .x functions, compiled into d3dx_compat_gl
#                          by gl.cmake's d3dx/ folder listing.
# Written here rather than through assimp: assimp converts a .x file into its own
# scene model (one mesh per material, vertices duplicated per face corner), which
# loses the vertex and face counts and order that D3DXLoadMeshFromX returns
# (docs/xfile.md).
if(TARGET d3dx_compat_xfile_obj)
  return()
endif()

set(D3DX_COMPAT_XFILE_PKGCONFIG_DEPS zlib)
find_package(PkgConfig REQUIRED)
if(NOT TARGET PkgConfig::zlib)
  pkg_check_modules(zlib REQUIRED IMPORTED_TARGET GLOBAL zlib)
endif()

set(_d3dx_xfile_dir ${CMAKE_CURRENT_LIST_DIR})
add_library(d3dx_compat_xfile_obj OBJECT
  ${_d3dx_xfile_dir}/xfile_parse.cpp
  ${_d3dx_xfile_dir}/xfile_mesh.cpp
  ${_d3dx_xfile_dir}/xfile_write.cpp)
set_target_properties(d3dx_compat_xfile_obj PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_features(d3dx_compat_xfile_obj PRIVATE cxx_std_17)
target_link_libraries(d3dx_compat_xfile_obj PRIVATE PkgConfig::zlib d3dx_compat_math)
d3dx_compat_project_options(d3dx_compat_xfile_obj)

add_library(d3dx_compat_xfile STATIC $<TARGET_OBJECTS:d3dx_compat_xfile_obj>)
target_include_directories(d3dx_compat_xfile PUBLIC $<BUILD_INTERFACE:${_d3dx_xfile_dir}>)
target_link_libraries(d3dx_compat_xfile PUBLIC PkgConfig::zlib d3dx_compat_math)

if(TARGET d3dx_compat_gl)
  # xfile_d3dx.cpp (D3DXLoadMeshFromX(InMemory) / D3DXSaveMeshToX over ID3DXMesh)
  # is not in the OBJECT library: gl.cmake compiles it with the rest of d3dx/.
  target_sources(d3dx_compat_gl PRIVATE $<TARGET_OBJECTS:d3dx_compat_xfile_obj>)
  target_link_libraries(d3dx_compat_gl PRIVATE PkgConfig::zlib)
endif()
