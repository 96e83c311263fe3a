# D3DX texture-file tests. The image module needs no GL (label device); the
# d3dx8tex.h functions need a device (label gl).
if(NOT TARGET d3dx_compat_image)
  include(${PROJECT_SOURCE_DIR}/d3dx_compat/src/d3dx/tex.cmake)
endif()

d3dx_compat_add_gtest(d3dx_image_test LABELS device
  SOURCES image_convert_test.cpp image_codec_test.cpp
  LIBS d3dx_compat_image)

# Hostile files: non-regular save targets refused, symlinks written
# through, mode and owner kept, non-regular / oversized inputs refused, the
# decode budget. Device-node cases need root (mknod), else they skip.
d3dx_compat_add_gtest(d3dx_hostile_files_test LABELS device
  SOURCES hostile_files_test.cpp
  LIBS d3dx_compat_image)

if(TARGET d3dx_compat_gl AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/texture_file_gl_test.cpp
   AND EXISTS ${PROJECT_SOURCE_DIR}/d3dx_compat/src/d3dx/texture_file.cpp)
  d3dx_compat_add_gtest(d3dx_texture_file_gl_test LABELS gl
    SOURCES texture_file_gl_test.cpp
    LIBS d3dx_compat::d3dx_compat d3dx_compat_image)
endif()

# The D3DX functions against an in-memory fake device: no GL needed.
# d3d8_stubs.h is generated from d3d8.h by gen_d3d8_stubs.py (committed).
if(EXISTS ${PROJECT_SOURCE_DIR}/d3dx_compat/include/d3dx_compat/d3d8.h)
  d3dx_compat_add_gtest(d3dx_texture_file_fake_test LABELS device
    SOURCES texture_file_fake_test.cpp ${PROJECT_SOURCE_DIR}/d3dx_compat/src/d3dx/texture_file.cpp
    LIBS d3dx_compat_image)
  target_include_directories(d3dx_texture_file_fake_test PRIVATE
    ${PROJECT_SOURCE_DIR}/d3dx_compat/include/d3dx_compat ${CMAKE_CURRENT_SOURCE_DIR})
endif()

# Output safety: saves into a read-only tmpfs, a full 64 KiB tmpfs
# (both mount(2), root only, else skipped with the reason) and under
# RLIMIT_FSIZE (everywhere) fail cleanly: E_FAIL, path + errno text, no partial
# or temporary file, an existing file unchanged.
if(TARGET d3dx_compat_gl AND EXISTS ${PROJECT_SOURCE_DIR}/d3dx_compat/src/d3dx/texture_file.cpp)
  d3dx_compat_add_gtest(d3dx_output_safety_test LABELS gl
    SOURCES output_safety_test.cpp
    LIBS d3dx_compat::d3dx_compat d3dx_compat_image)
endif()

# ID3DXMesh, the d3dx8mesh.h functions and the D3DX shapes, through the public
# API on the GL device (label gl): native values from Wine's d3dx9 mesh tests,
# error codes, refcounts, clone / optimize / normals / adjacency, and a
# DrawSubset pixel test.
if(TARGET d3dx_compat_gl AND EXISTS ${PROJECT_SOURCE_DIR}/d3dx_compat/src/d3dx/mesh.cpp)
  d3dx_compat_add_gtest(d3dx_mesh_test LABELS gl
    SOURCES mesh_test.cpp mesh_shapes_test.cpp
    LIBS d3dx_compat::d3dx_compat)
  target_include_directories(d3dx_mesh_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/device)
endif()

# The .x file module (d3dx_compat/src/d3dx/xfile.h): parser, D3DXLoadMeshFromX's
# merged mesh, writer; no GL (label device, like the image module).
if(NOT TARGET d3dx_compat_xfile)
  include(${PROJECT_SOURCE_DIR}/d3dx_compat/src/d3dx/xfile.cmake)
endif()
d3dx_compat_add_gtest(d3dx_xfile_test LABELS device
  SOURCES xfile_test.cpp
  LIBS d3dx_compat_xfile)

# D3DXLoadMeshFromX(InMemory) / D3DXSaveMeshToX through a headless device.
if(TARGET d3dx_compat_gl)
  d3dx_compat_add_gtest(d3dx_xfile_gl_test LABELS gl
    SOURCES xfile_gl_test.cpp
    LIBS d3dx_compat::d3dx_compat)
endif()
