# Device API tests (label device): error codes, refcounts, state save/restore,
# resource lifetime. They need a GL context and skip with the reason without one.
file(GLOB D3DX_COMPAT_DEVICE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
d3dx_compat_add_gtest(d3dx_compat_device_tests LABELS device
  SOURCES ${D3DX_COMPAT_DEVICE_TEST_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/gl_version_override.cpp
  LIBS d3dx_compat::d3dx_compat)
target_include_directories(d3dx_compat_device_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${D3DX_COMPAT_GL_PRIVATE_INCLUDE_DIR})

# The whole suite once more on EGL (surfaceless Mesa here, an EGL device on GPU
# machines). Device fixtures skip with the reason where EGL gives no context.
add_test(NAME device.all_on_egl COMMAND d3dx_compat_device_tests --gtest_brief=1)
set_tests_properties(device.all_on_egl PROPERTIES LABELS "device;gl" ENVIRONMENT D3DX_COMPAT_BACKEND=egl)

# Public headers: C++11, -Wall -Wextra -Wshadow -Werror (not -Wpedantic: the SDK layout of
# D3DMATRIX needs anonymous structs), every header in legacy include order.
add_executable(d3dx_compat_public_headers_cxx11 public_headers_cxx11.cpp)
target_link_libraries(d3dx_compat_public_headers_cxx11 PRIVATE d3dx_compat::d3dx_compat)
set_target_properties(d3dx_compat_public_headers_cxx11 PROPERTIES CXX_STANDARD 11 CXX_EXTENSIONS OFF)
target_compile_options(d3dx_compat_public_headers_cxx11 PRIVATE -Wall -Wextra -Wshadow -Werror)
add_test(NAME device.public_headers_cxx11 COMMAND d3dx_compat_public_headers_cxx11)
set_tests_properties(device.public_headers_cxx11 PROPERTIES LABELS device)

# A device released from a static destructor at exit (OSMesa and EGL).
add_executable(d3dx_compat_static_device_release static_device_release.cpp)
target_link_libraries(d3dx_compat_static_device_release PRIVATE d3dx_compat::d3dx_compat)
d3dx_compat_project_options(d3dx_compat_static_device_release)
add_test(NAME device.static_device_release_osmesa COMMAND d3dx_compat_static_device_release)
add_test(NAME device.static_device_release_egl COMMAND d3dx_compat_static_device_release)
set_tests_properties(device.static_device_release_osmesa PROPERTIES LABELS device ENVIRONMENT D3DX_COMPAT_BACKEND=osmesa)
set_tests_properties(device.static_device_release_egl PROPERTIES LABELS device ENVIRONMENT D3DX_COMPAT_BACKEND=egl)
