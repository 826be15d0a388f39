# Unit tests of the box routines.
list(APPEND RAYPROOF_UNIT_TEST_SOURCES
  test_box.cpp
)
