# Unit tests of the mesh routines.
list(APPEND RAYPROOF_UNIT_TEST_SOURCES
  test_icosphere.cpp
  test_mesh.cpp
)
