d3dx_compat_add_gtest(math_tests LABELS math
  SOURCES
    test_classes.cpp
    test_matrix.cpp
    test_view_projection.cpp
    test_plane.cpp
    test_vector.cpp
    test_properties.cpp
    test_extremes.cpp
    test_native_transform.cpp
    test_native_quaternion.cpp
    test_native_vector_color.cpp
    test_matrix_stack.cpp
    test_d3dx9_names.cpp
  LIBS d3dx_compat::math)

# Allocation failures (global operator new replaced): not in math_tests, which
# scripts/valgrind.sh runs under memcheck (valgrind substitutes its own allocator).
d3dx_compat_add_gtest(math_alloc_tests LABELS math
  SOURCES test_matrix_stack_alloc.cpp
  LIBS d3dx_compat::math)

# The public header compiles as C++11 and as C11 (built as part of `all`).
add_library(math_header_cxx11 OBJECT header_cxx11.cpp)
set_target_properties(math_header_cxx11 PROPERTIES CXX_STANDARD 11 CXX_EXTENSIONS OFF)
target_link_libraries(math_header_cxx11 PRIVATE d3dx_compat::math)
d3dx_compat_project_options(math_header_cxx11)
add_library(math_header_c11 OBJECT header_c11.c)
set_target_properties(math_header_c11 PROPERTIES C_STANDARD 11 C_EXTENSIONS OFF)
target_link_libraries(math_header_c11 PRIVATE d3dx_compat::math)
