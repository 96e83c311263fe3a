cmake_minimum_required(VERSION 3.25)
project(d3dx_compat VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Direct3D 8.1 / D3DX8 mirror-renderer subset over headless OpenGL 4.5")

set(D3DX_COMPAT_IS_TOP_LEVEL ${PROJECT_IS_TOP_LEVEL})
option(D3DX_COMPAT_BUILD_TESTS "Build the test suite" ${D3DX_COMPAT_IS_TOP_LEVEL})
option(D3DX_COMPAT_BUILD_SAMPLE "Build the vcp_mirror sample" ${D3DX_COMPAT_IS_TOP_LEVEL})
option(D3DX_COMPAT_BUILD_BENCH "Build the benchmarks (Google Benchmark)" ${D3DX_COMPAT_IS_TOP_LEVEL})
option(D3DX_COMPAT_WITH_GL "Build the GL device (OSMesa/EGL); OFF builds the math only" ON)
set(D3DX_COMPAT_SANITIZE "" CACHE STRING "Sanitizers for our targets, e.g. address,undefined")

if(NOT CMAKE_CXX_STANDARD)
  set(CMAKE_CXX_STANDARD 17)
endif()
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(D3dxCompatWarnings)

add_subdirectory(d3dx_compat)
# The DX8.1 SDK sample framework, headless (needs the GL device).
if(TARGET d3dx_compat_gl AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/framework/CMakeLists.txt)
  add_subdirectory(framework)
endif()

if(D3DX_COMPAT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(D3DX_COMPAT_BUILD_SAMPLE AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sample/CMakeLists.txt)
  add_subdirectory(sample)
endif()
if(D3DX_COMPAT_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
