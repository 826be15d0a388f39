# Unit tests of the planar routines.
list(APPEND RAYPROOF_UNIT_TEST_SOURCES
)
