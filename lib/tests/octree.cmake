# Unit tests: acceleration, octree.
list(APPEND RAYPROOF_UNIT_TEST_SOURCES
  test_octree.cpp
)
