# conformance/: the exact oracle (CGAL), the case generators, the declared contracts and the
# runner. CGAL, GMP and MPFR are needed here and nowhere in lib/.
find_package(CGAL REQUIRED)

add_subdirectory(oracle)
if(RAYPROOF_BUILD_CONFORMANCE)
  add_subdirectory(runner)
endif()
