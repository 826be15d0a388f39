# cmake -P consumer_test.cmake -DMODE=install|subdir -DSOURCE_DIR=... -DBUILD_DIR=... -DWORK_DIR=...
#   install: install rayproof from BUILD_DIR into a fresh prefix, then build examples/consumer
#            against it with find_package(rayproof).
#   subdir:  build examples/consumer-subdir, which add_subdirectory()s SOURCE_DIR.
# Then run the consumer. Any failure fails the test.
cmake_minimum_required(VERSION 3.25)
foreach(v MODE SOURCE_DIR BUILD_DIR WORK_DIR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "consumer_test.cmake: -D${v}= is required")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
endfunction()

set(gen -G Ninja)
if(MODE STREQUAL "install")
  run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix" --component Unspecified)
  run(${CMAKE_COMMAND} -S "${SOURCE_DIR}/examples/consumer" -B "${WORK_DIR}/build" ${gen}
      "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
elseif(MODE STREQUAL "subdir")
  run(${CMAKE_COMMAND} -S "${SOURCE_DIR}/examples/consumer-subdir" -B "${WORK_DIR}/build" ${gen}
      "-DRAYPROOF_SOURCE_DIR=${SOURCE_DIR}")
else()
  message(FATAL_ERROR "MODE must be install or subdir")
endif()
run(${CMAKE_COMMAND} --build "${WORK_DIR}/build")
run("${WORK_DIR}/build/consumer")
message(STATUS "consumer (${MODE}) built and ran")
