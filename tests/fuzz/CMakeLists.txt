# tests/fuzz - libFuzzer targets. A separate CMake project, built only
# by scripts/fuzz.sh with clang (never by the default build):
#   cmake -S tests/fuzz -B build/fuzz -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++
# It pulls the library and the sample's GL-free core in with add_subdirectory,
# instrumented with -fsanitize=fuzzer-no-link,address,undefined.
cmake_minimum_required(VERSION 3.25)
project(d3dx_compat_fuzz LANGUAGES C CXX)

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "tests/fuzz needs clang (libFuzzer); use scripts/fuzz.sh")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Coverage instrumentation for everything compiled here; ASan+UBSan through the
# project's own option (warnings and -fno-sanitize-recover=all come with it).
string(APPEND CMAKE_C_FLAGS " -fsanitize=fuzzer-no-link")
string(APPEND CMAKE_CXX_FLAGS " -fsanitize=fuzzer-no-link")
set(D3DX_COMPAT_SANITIZE "address,undefined" CACHE STRING "" FORCE)
set(D3DX_COMPAT_BUILD_TESTS OFF CACHE BOOL "" FORCE)
set(D3DX_COMPAT_BUILD_BENCH OFF CACHE BOOL "" FORCE)
set(D3DX_COMPAT_BUILD_SAMPLE ON CACHE BOOL "" FORCE)  # for vcp_mirror_core
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../.. d3dx_compat EXCLUDE_FROM_ALL)

function(d3dx_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  d3dx_compat_project_options(${name})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

d3dx_fuzzer(fuzz_math d3dx_compat::math)
d3dx_fuzzer(fuzz_mirror_setup vcp_mirror_core)
d3dx_fuzzer(fuzz_obj_loader vcp_mirror_core)
d3dx_fuzzer(fuzz_image_file d3dx_compat_image)
d3dx_fuzzer(fuzz_xfile d3dx_compat_xfile)
d3dx_fuzzer(fuzz_x_scene vcp_mirror_core)
d3dx_fuzzer(fuzz_device_calls d3dx_compat::d3dx_compat)
d3dx_fuzzer(fuzz_surface_rects d3dx_compat::d3dx_compat)
