# Unit tests: CSG trees over solids that report their entry/exit intervals.
list(APPEND RAYPROOF_UNIT_TEST_SOURCES
  test_csg.cpp
)
