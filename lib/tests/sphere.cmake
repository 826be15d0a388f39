# Unit tests of the sphere methods and the shared core.
list(APPEND RAYPROOF_UNIT_TEST_SOURCES
  test_sphere_methods.cpp
  test_method_consistency.cpp
  test_invalid_inputs.cpp
  test_certified.cpp
  test_naive_regression.cpp
  test_exact_float.cpp
  test_sphere_exact.cpp
  test_bounding_sphere.cpp
  test_camera.cpp
  test_sphereflake.cpp
  test_regressions.cpp
)
