# Unit tests: acceleration, bvh.
list(APPEND RAYPROOF_UNIT_TEST_SOURCES
  test_bvh.cpp
  test_bvh_wide.cpp
)
