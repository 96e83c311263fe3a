# Fixed-function generator tests. The ffp sources are compiled into the test
# executables directly (no device library needed); ffp_reference.cpp, the CPU
# reference of the lighting/texgen equations, is test support and lives here.
# Like d3dx_compat_add_gtest, plus the test-name prefix "ffp." so that
# `ctest -R ffp` selects exactly these.
function(ffp_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${FFP_SRC_DIR})
  d3dx_compat_project_options(${name})
  gtest_discover_tests(${name} TEST_PREFIX "ffp." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gl)
endfunction()

set(FFP_SRC_DIR ${PROJECT_SOURCE_DIR}/d3dx_compat/src/backend)
set(FFP_SOURCES ${FFP_SRC_DIR}/ffp_key.cpp ${FFP_SRC_DIR}/ffp_uniforms.cpp
                ${FFP_SRC_DIR}/ffp_shader_gen.cpp ${FFP_SRC_DIR}/ffp_state.cpp
                ${CMAKE_CURRENT_SOURCE_DIR}/ffp_reference.cpp)

# No GL needed: key hashing/equality, canonicalization, FVF layouts, validation.
ffp_add_gtest(ffp_unit_tests
  SOURCES ffp_key_test.cpp ffp_state_test.cpp ${FFP_SOURCES}
  LIBS d3dx_compat_math)

find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(FFP_OSMESA QUIET IMPORTED_TARGET osmesa)
endif()
if(TARGET PkgConfig::FFP_OSMESA)
  # Only libOSMesa: linking libGL/libOpenGL too would send gl* calls to GLVND.
  ffp_add_gtest(ffp_gl_tests
    SOURCES ffp_gl_context.cpp ffp_gl.cpp ffp_compile_test.cpp ffp_uniform_test.cpp ffp_render_test.cpp
            ${FFP_SOURCES}
    LIBS d3dx_compat_math PkgConfig::FFP_OSMESA)
else()
  message(STATUS "tests/ffp: osmesa not found, ffp_gl_tests not built")
endif()
