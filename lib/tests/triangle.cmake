# Unit tests of the triangle routines.
list(APPEND RAYPROOF_UNIT_TEST_SOURCES
)
