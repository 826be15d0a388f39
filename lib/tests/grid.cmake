# Unit tests: acceleration, grid.
list(APPEND RAYPROOF_UNIT_TEST_SOURCES
  test_grid.cpp
)
