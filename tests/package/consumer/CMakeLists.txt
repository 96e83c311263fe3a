cmake_minimum_required(VERSION 3.25)
project(d3dx_compat_consumer LANGUAGES CXX)
find_package(d3dx_compat CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE d3dx_compat::d3dx_compat)
# The DX8.1 SDK framework: an SDK-style program with WinMain, no main().
add_executable(framework_consumer framework_app.cpp)
target_link_libraries(framework_consumer PRIVATE d3dx_compat::dx8_framework)
