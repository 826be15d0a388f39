# The oracle of acceleration structures (issue 5): exact grid/octree cell sequences and the exact
# segment–box test (cell_oracle.hpp); sources and oracle tests, appended by oracle/CMakeLists.txt.
list(APPEND RAYPROOF_ORACLE_ACCEL_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/cell_oracle.cpp
)
list(APPEND RAYPROOF_ORACLE_ACCEL_TESTS
  ${CMAKE_CURRENT_LIST_DIR}/tests/test_cell_oracle.cpp
)
