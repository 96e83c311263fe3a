# Device API tests (label device): error codes, refcounts, state save/restore,
# resource lifetime. They need a GL context and skip with the reason without one.
file(GLOB D3DX_COMPAT_DEVICE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
d3dx_compat_add_gtest(d3dx_compat_device_tests LABELS device
  SOURCES ${D3DX_COMPAT_DEVICE_TEST_SOURCES}
  LIBS d3dx_compat::d3dx_compat)
target_include_directories(d3dx_compat_device_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${D3DX_COMPAT_GL_PRIVATE_INCLUDE_DIR})
