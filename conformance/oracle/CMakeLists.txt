# conformance/oracle/: the exact ray–sphere oracle (CGAL interval filters + Gmpq, MPFR) and the
# planar oracle (planes, polygons, triangles, boxes, meshes; Interval_nt filters + Mpzf/Gmpq).
# Independent of lib/ in its computations; the tests use lib/ only to build inputs.

# The curved shapes of issue 4 (quadrics, tori, patches, CSG) list their sources in curved.cmake.
set(RAYPROOF_ORACLE_CURVED_SOURCES "")
set(RAYPROOF_ORACLE_CURVED_TESTS "")
include("${CMAKE_CURRENT_SOURCE_DIR}/curved.cmake")
# Acceleration structures (issue 5): the exact cell-sequence oracle lists its sources in accel.cmake.
set(RAYPROOF_ORACLE_ACCEL_SOURCES "")
set(RAYPROOF_ORACLE_ACCEL_TESTS "")
include("${CMAKE_CURRENT_SOURCE_DIR}/accel.cmake")

add_library(rayproof_oracle STATIC
  ${RAYPROOF_ORACLE_CURVED_SOURCES}
  ${RAYPROOF_ORACLE_ACCEL_SOURCES}
  sphere_oracle.cpp
  exact_root.cpp
  ulp_error.cpp
  closest.cpp
  detail/exact_query.cpp
  planar_common.cpp
  planar_plane.cpp
  planar_triangle.cpp
  planar_box.cpp
  planar_mesh.cpp
)
add_library(rayproof::oracle ALIAS rayproof_oracle)
target_include_directories(rayproof_oracle PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
# CGAL::CGAL (header-only in 5.5) carries the GMP and MPFR include dirs and libraries (checked:
# libgmp, libmpfr and libgmpxx end up on the link line) and, for GCC, -frounding-math, which the
# interval filters need; PUBLIC so that every TU including the oracle's CGAL headers is compiled
# the same way. The oracle calls GMP and MPFR directly too, so both must be configured.
if(NOT CGAL_USE_GMP OR NOT CGAL_USE_MPFR)
  message(FATAL_ERROR "rayproof_oracle needs CGAL configured with GMP and MPFR")
endif()
target_link_libraries(rayproof_oracle PUBLIC CGAL::CGAL)
rayproof_target_options(rayproof_oracle)
rayproof_harness_options(rayproof_oracle)

# The oracle's own tests (closed-form cases). Built with the conformance suite, independently of
# RAYPROOF_BUILD_TESTS (which governs lib/tests); CTest label "oracle". Timing checks are hidden
# Catch2 tests: run `rayproof_oracle_tests [.timing]` by hand.
find_package(Catch2 REQUIRED)
add_executable(rayproof_oracle_tests
  ${RAYPROOF_ORACLE_CURVED_TESTS}
  ${RAYPROOF_ORACLE_ACCEL_TESTS}
  tests/main.cpp
  tests/test_solve.cpp
  tests/test_roots.cpp
  tests/test_closest.cpp
  tests/test_filter.cpp
  tests/test_timing.cpp
  tests/test_planar_plane.cpp
  tests/test_planar_triangle.cpp
  tests/test_planar_box.cpp
  tests/test_planar_mesh.cpp
  tests/test_planar_filter.cpp
  tests/test_planar_timing.cpp
)
target_link_libraries(rayproof_oracle_tests PRIVATE rayproof::oracle rayproof::cases Catch2::Catch2)
rayproof_target_options(rayproof_oracle_tests)
rayproof_harness_options(rayproof_oracle_tests)
include(Catch)
catch_discover_tests(rayproof_oracle_tests PROPERTIES LABELS oracle)
