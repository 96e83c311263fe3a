d3dx_compat_add_gtest(math_tests LABELS math
  SOURCES
    test_classes.cpp
    test_matrix.cpp
    test_view_projection.cpp
    test_plane.cpp
    test_vector.cpp
    test_properties.cpp
  LIBS d3dx_compat::math)
