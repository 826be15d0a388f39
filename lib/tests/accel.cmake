# Unit tests: acceleration, accel.
list(APPEND RAYPROOF_UNIT_TEST_SOURCES
)
