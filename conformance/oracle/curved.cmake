# The oracle of the curved shapes (issue 4): sources and oracle tests, appended here.
list(APPEND RAYPROOF_ORACLE_CURVED_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/quadric_oracle.cpp
  ${CMAKE_CURRENT_LIST_DIR}/torus_oracle.cpp
  ${CMAKE_CURRENT_LIST_DIR}/detail/curved_poly.cpp
)
list(APPEND RAYPROOF_ORACLE_CURVED_TESTS
  ${CMAKE_CURRENT_LIST_DIR}/tests/test_quadric_oracle.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tests/test_torus_oracle.cpp
)
# CSG trees of spheres and boxes: exact span lists (csg_oracle.hpp).
list(APPEND RAYPROOF_ORACLE_CURVED_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/csg_oracle.cpp
)
list(APPEND RAYPROOF_ORACLE_CURVED_TESTS
  ${CMAKE_CURRENT_LIST_DIR}/tests/test_csg_oracle.cpp
)
# Bicubic Bézier patches (the teapot): certified subdivision + Krawczyk reference (bezier_oracle.hpp).
list(APPEND RAYPROOF_ORACLE_CURVED_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/bezier_oracle.cpp
)
list(APPEND RAYPROOF_ORACLE_CURVED_TESTS
  ${CMAKE_CURRENT_LIST_DIR}/tests/test_bezier_oracle.cpp
)
