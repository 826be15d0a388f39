# Unit tests of the triangle routines.
list(APPEND RAYPROOF_UNIT_TEST_SOURCES
  test_triangle_methods.cpp
  test_triangle_certified.cpp
  test_triangle_watertight.cpp
)
