# Runs a command that must fail: non-zero exit and stderr (or, with
# -DSTREAM=stdout, stdout) matching EXPECT. With -DRC=n the exit must be
# exactly n instead (0 included: a command that must succeed with that output).
# cmake -DCMD="a;b;c" -DEXPECT=regex [-DSTREAM=stdout] [-DRC=n] -P expect_failure.cmake
execute_process(COMMAND ${CMD} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(DEFINED RC)
  if(NOT rc EQUAL RC)
    message(FATAL_ERROR "expected exit ${RC}, got ${rc}\nstdout: ${out}\nstderr: ${err}")
  endif()
elseif(rc EQUAL 0)
  message(FATAL_ERROR "expected a non-zero exit, got 0\nstdout: ${out}\nstderr: ${err}")
endif()
if(STREAM STREQUAL "stdout")
  set(err "${out}")
endif()
if(NOT err MATCHES "${EXPECT}")
  message(FATAL_ERROR "the output does not match '${EXPECT}':\n${err}")
endif()
message(STATUS "exit ${rc} as expected: ${err}")
