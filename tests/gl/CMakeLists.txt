# Pixel-readback tests (label gl): each D3D<->GL convention decision of the
# bridge has a test that fails if the decision flips. Run on OSMesa and on EGL
# (EGL cases skip with the reason where EGL gives no context).
file(GLOB D3DX_COMPAT_GL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
d3dx_compat_add_gtest(d3dx_compat_gl_tests LABELS gl
  SOURCES ${D3DX_COMPAT_GL_TEST_SOURCES}
  LIBS d3dx_compat::d3dx_compat)
target_include_directories(d3dx_compat_gl_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/device
                           ${D3DX_COMPAT_GL_PRIVATE_INCLUDE_DIR})
