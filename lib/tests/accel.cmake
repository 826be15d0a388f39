# Unit tests: acceleration, accel.
list(APPEND RAYPROOF_UNIT_TEST_SOURCES
  test_accel_query.cpp
  test_sphere_tree.cpp
)
