# Unit tests of the planar routines.
list(APPEND RAYPROOF_UNIT_TEST_SOURCES
  test_plane.cpp
  test_polygon.cpp
  test_polyhedron.cpp
)
