# cmake -DCMD=exe -DARGS=a;b;c -DEXPECT_RC=n -P expect_exit_code.cmake: fails unless exe exits with n.
execute_process(COMMAND ${CMD} ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL ${EXPECT_RC})
  message(FATAL_ERROR "expected exit code ${EXPECT_RC}, got ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()
message(STATUS "exit ${rc} as expected: ${err}")
