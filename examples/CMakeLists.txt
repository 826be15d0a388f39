# examples/: consumer projects, built and run by tests — the README's "use it from your CMake
# project" example is examples/consumer, verbatim.
foreach(mode install subdir)
  add_test(NAME consumer.${mode}
    COMMAND ${CMAKE_COMMAND} -DMODE=${mode} "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}" "-DBUILD_DIR=${PROJECT_BINARY_DIR}"
            "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-${mode}" -P "${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake")
  set_tests_properties(consumer.${mode} PROPERTIES LABELS "consumer" TIMEOUT 300)
endforeach()
