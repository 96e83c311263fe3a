# sample/clip_mirror - a planar mirror with user clip planes, written as a
# DirectX 8.1 SDK sample (CMyD3DApplication : CD3DApplication, WinMain) and
# built like any consumer of the package: this file also builds on its own
# against an installed d3dx_compat,
#   cmake -S sample/clip_mirror -B build-clip -DCMAKE_PREFIX_PATH=<prefix>
# Media: media/letter_f.x (set D3DX_COMPAT_MEDIA_PATH to that directory).
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.25)
  project(clip_mirror LANGUAGES CXX)
  find_package(d3dx_compat CONFIG REQUIRED)
endif()

if(TARGET d3dx_compat::dx8_framework)
  add_executable(clip_mirror clip_mirror.cpp)
  target_link_libraries(clip_mirror PRIVATE d3dx_compat::dx8_framework)
  # The SDK's code is C++98-era: the sample builds as C++11, like old code.
  set_target_properties(clip_mirror PROPERTIES CXX_STANDARD 11 CXX_EXTENSIONS OFF)
  if(COMMAND d3dx_compat_project_options)
    d3dx_compat_project_options(clip_mirror)
  endif()
endif()
