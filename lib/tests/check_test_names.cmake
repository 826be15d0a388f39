# cmake -DTEST_EXECUTABLE=... -P check_test_names.cmake
# catch_discover_tests passes test names through CMake lists, where an unbalanced '[' or ']'
# merges every later name into one bogus entry that runs nothing and passes (this hid most unit
# tests from CTest until it was noticed). Fails when a Catch test name contains a bracket.
execute_process(COMMAND "${TEST_EXECUTABLE}" --list-test-names-only OUTPUT_VARIABLE names RESULT_VARIABLE rc)
string(REGEX MATCHALL "[^\n]*[][][^\n]*" bad "${names}")
if(bad)
  message(FATAL_ERROR "test names with '[' or ']' (CTest cannot run them): ${bad}")
endif()
message(STATUS "no test name contains a bracket")
