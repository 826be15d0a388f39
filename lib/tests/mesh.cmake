# Unit tests of the mesh routines.
list(APPEND RAYPROOF_UNIT_TEST_SOURCES
)
