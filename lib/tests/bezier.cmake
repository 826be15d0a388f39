# Unit tests: Bicubic Bézier patches and the Utah teapot.
list(APPEND RAYPROOF_UNIT_TEST_SOURCES
  test_bezier.cpp
  test_bezier_teapot.cpp
)
