# Unit tests: acceleration, grid.
list(APPEND RAYPROOF_UNIT_TEST_SOURCES
)
