# cmake -P run_fuzzer.cmake -DFUZZER=... -DWORK=... -DSEED=... -DSECONDS=... -DCORPUS="a;b" -DARTIFACTS=...
# A seeded, time-bounded libFuzzer run from a fresh work corpus (new inputs go to WORK; the
# checked-in corpus directories are read only).
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND "${FUZZER}" -seed=${SEED} -max_total_time=${SECONDS} -print_final_stats=1
                        -artifact_prefix=${ARTIFACTS} "${WORK}" ${CORPUS}
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "fuzzer failed (${rc}); reproduce with: ${FUZZER} <artifact in ${ARTIFACTS}>")
endif()
