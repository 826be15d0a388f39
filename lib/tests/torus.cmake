# Unit tests: Tori (quartic roots) and the polynomial root finder.
list(APPEND RAYPROOF_UNIT_TEST_SOURCES
  test_polynomial.cpp
  test_torus.cpp
)
