# sample/vcp_mirror - the article's "Virtual Camera Position" mirror.
#   vcp_mirror_core : the pure parts, no GL (steps 2-10, scene + OBJ/MTL loader,
#                     stability model); links d3dx_compat::math only.
#   stability_study : writes docs/stability.md (issue 6).
find_package(tinyobjloader CONFIG REQUIRED)

add_library(vcp_mirror_core STATIC
  mirror_camera.cpp
  scene.cpp
  stability.cpp)
target_include_directories(vcp_mirror_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vcp_mirror_core
  PUBLIC d3dx_compat::math
  PRIVATE tinyobjloader::tinyobjloader)
d3dx_compat_project_options(vcp_mirror_core)

add_executable(stability_study stability_study.cpp)
target_link_libraries(stability_study PRIVATE vcp_mirror_core)
d3dx_compat_project_options(stability_study)
