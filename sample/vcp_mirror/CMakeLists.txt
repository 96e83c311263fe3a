# sample/vcp_mirror - the article's "Virtual Camera Position" mirror.
#   vcp_mirror_core : the pure parts, no GL (steps 2-10, scene + OBJ/MTL loader,
#                     stability model); links d3dx_compat::math only.
#                     and the .x loader (the GL-free .x parser D3DXLoadMeshFromX
#                     runs, d3dx_compat_xfile: it keeps the frame names).
#   stability_study : writes docs/stability.md.
#   room_files      : writes the default room as data/room.{obj,mtl,x} +
#                     room_floor.bmp (checked in; a test keeps them current).
find_package(tinyobjloader CONFIG REQUIRED)
if(NOT TARGET d3dx_compat_xfile)
  include(${PROJECT_SOURCE_DIR}/d3dx_compat/src/d3dx/xfile.cmake)
endif()

add_library(vcp_mirror_core STATIC
  file_write.cpp
  mirror_camera.cpp
  multi_mirror.cpp
  room_files.cpp
  scene.cpp
  scene_x.cpp
  stability.cpp)
target_include_directories(vcp_mirror_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vcp_mirror_core
  PUBLIC d3dx_compat::math
  PRIVATE tinyobjloader::tinyobjloader d3dx_compat_xfile)
d3dx_compat_project_options(vcp_mirror_core)

add_executable(room_files room_files_main.cpp)
target_link_libraries(room_files PRIVATE vcp_mirror_core)
d3dx_compat_project_options(room_files)

add_executable(stability_study stability_study.cpp)
target_link_libraries(stability_study PRIVATE vcp_mirror_core)
d3dx_compat_project_options(stability_study)

# vcp_mirror_app : the renderer (MirrorApp, a CD3DApplication of the DX8.1 SDK
#                  framework: the article's steps 1-11, the reference method),
#                  the command line (CMyD3DApplication) and image helpers; the
#                  verification tests and benchmarks link it.
# vcp_mirror     : the executable: main.cpp's WinMain, called by the framework's main().
if(TARGET d3dx_compat_gl)
  find_package(CLI11 CONFIG REQUIRED)
  add_library(vcp_mirror_app STATIC app.cpp cli.cpp image.cpp options.cpp)
  target_include_directories(vcp_mirror_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(vcp_mirror_app PUBLIC vcp_mirror_core d3dx_compat::d3dx_compat d3dx_compat::dx8_framework_core
                                       PRIVATE CLI11::CLI11)
  d3dx_compat_project_options(vcp_mirror_app)

  add_executable(vcp_mirror main.cpp)
  target_link_libraries(vcp_mirror PRIVATE vcp_mirror_app d3dx_compat::dx8_framework)
  d3dx_compat_project_options(vcp_mirror)
endif()
