# Bad inputs (issue 19): plausibility limits of every loader with file:line errors, and the
# one file check (config/file_check.hpp) against directories, FIFOs, devices, symlink loops.
if(TARGET ramo_config AND TARGET ramo_sim)
  ramo_add_test(test_inputs SOURCES ${CMAKE_CURRENT_LIST_DIR}/inputs_test.cpp LIBS ramo::config ramo::sim LABELS unit)
endif()
