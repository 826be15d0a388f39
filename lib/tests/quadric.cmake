# Unit tests: Quadrics: the general quadric, cylinders, cones (NFF's truncated cone), ellipsoids.
list(APPEND RAYPROOF_UNIT_TEST_SOURCES
  test_quadric.cpp
  test_quadric_dop.cpp
)
