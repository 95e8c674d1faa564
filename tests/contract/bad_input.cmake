# Bad-input contract (issue 19): `ramo` and `ramo-firmware` over the classes of bad input
# (truncated, empty, binary, huge numbers, NaN/Inf, duplicates, directories, FIFOs, symlink
# loops, devices as outputs, an output equal to an input). Every case must exit 2 (bad
# input) with a message within its time limit: no hang, no abort, no silent acceptance.
if(TARGET ramo AND TARGET ramo-firmware AND NOT CMAKE_CROSSCOMPILING)
  add_test(NAME contract_bad_input
    COMMAND ${CMAKE_COMMAND} -DRAMO=$<TARGET_FILE:ramo> -DFIRMWARE=$<TARGET_FILE:ramo-firmware>
            -DSRC=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/bad_input
            -P ${PROJECT_SOURCE_DIR}/tests/support/bad_input_check.cmake)
  set_tests_properties(contract_bad_input PROPERTIES LABELS contract TIMEOUT 600)
endif()
