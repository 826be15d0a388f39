# Unit tests: Bicubic Bézier patches and the Utah teapot.
list(APPEND RAYPROOF_UNIT_TEST_SOURCES
)
