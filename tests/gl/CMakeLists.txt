# Pixel-readback tests (label gl): each D3D<->GL convention decision of the
# bridge has a test that fails if the decision flips. Run on OSMesa and on EGL
# (EGL cases skip with the reason where EGL gives no context).
file(GLOB D3DX_COMPAT_GL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(FILTER D3DX_COMPAT_GL_TEST_SOURCES EXCLUDE REGEX "/draw_[^/]*_test\\.cpp$")  # d3dx_compat_draw_tests below
list(FILTER D3DX_COMPAT_GL_TEST_SOURCES EXCLUDE REGEX "/conformance_[^/]*_test\\.cpp$")  # draw tests too (draw_fixture)
d3dx_compat_add_gtest(d3dx_compat_gl_tests LABELS gl
  SOURCES ${D3DX_COMPAT_GL_TEST_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/internal_draw.cpp
  LIBS d3dx_compat::d3dx_compat)
target_include_directories(d3dx_compat_gl_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/device
                           ${D3DX_COMPAT_GL_PRIVATE_INCLUDE_DIR})

# Fixed-function drawing through the public D3D8 API: FVFs, primitives,
# buffers, raster state, lighting, texture stages, golden composite scenes.
file(GLOB D3DX_COMPAT_DRAW_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/draw_*_test.cpp)
# Native D3D8 rendering rules from Wine's d3d8 visual tests, on the draw fixture.
file(GLOB D3DX_COMPAT_CONFORMANCE_DRAW_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/conformance_*_test.cpp)
list(APPEND D3DX_COMPAT_DRAW_TEST_SOURCES ${D3DX_COMPAT_CONFORMANCE_DRAW_SOURCES})
d3dx_compat_add_gtest(d3dx_compat_draw_tests LABELS gl
  SOURCES ${D3DX_COMPAT_DRAW_TEST_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/draw_fixture.cpp
  LIBS d3dx_compat::d3dx_compat)
target_include_directories(d3dx_compat_draw_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/device)
target_compile_definitions(d3dx_compat_draw_tests PRIVATE
  D3DX_COMPAT_DRAW_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
# The whole draw suite again on EGL (skips with the reason where EGL gives no context).
add_test(NAME gl.draw_all_on_egl COMMAND d3dx_compat_draw_tests --gtest_brief=1)
set_tests_properties(gl.draw_all_on_egl PROPERTIES LABELS gl ENVIRONMENT D3DX_COMPAT_BACKEND=egl)
