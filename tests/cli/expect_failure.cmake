# Runs a command that must fail: non-zero exit and stderr (or, with
# -DSTREAM=stdout, stdout) matching EXPECT.
# cmake -DCMD="a;b;c" -DEXPECT=regex [-DSTREAM=stdout] -P expect_failure.cmake
execute_process(COMMAND ${CMD} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "expected a non-zero exit, got 0\nstdout: ${out}\nstderr: ${err}")
endif()
if(STREAM STREQUAL "stdout")
  set(err "${out}")
endif()
if(NOT err MATCHES "${EXPECT}")
  message(FATAL_ERROR "the output does not match '${EXPECT}':\n${err}")
endif()
message(STATUS "exit ${rc} as expected: ${err}")
