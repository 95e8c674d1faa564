# cmake -DCMD=exe -DARGS=a;b;c -DEXPECT_RC=n [-DEMULATOR=qemu|-L|dir] -P expect_exit_code.cmake:
# fails unless exe exits with n. EMULATOR ('|'-separated: a ';' list would not survive
# add_test) runs a cross-built exe, as CMAKE_CROSSCOMPILING_EMULATOR does for plain tests.
set(_emu "")
if(EMULATOR)
  string(REPLACE "|" ";" _emu "${EMULATOR}")
endif()
execute_process(COMMAND ${_emu} ${CMD} ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL ${EXPECT_RC})
  message(FATAL_ERROR "expected exit code ${EXPECT_RC}, got ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()
message(STATUS "exit ${rc} as expected: ${err}")
