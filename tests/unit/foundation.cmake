ramo_add_test(test_so3 SOURCES ${CMAKE_CURRENT_LIST_DIR}/so3_test.cpp LIBS ramo::core LABELS unit)
ramo_add_test(test_chain SOURCES ${CMAKE_CURRENT_LIST_DIR}/chain_test.cpp LIBS ramo::core LABELS unit NO_PCH)  # NO_PCH: tests/CMakeLists.txt
if(RAMO_BUILD_TOOLS)
  ramo_add_test(test_urdf_loader SOURCES ${CMAKE_CURRENT_LIST_DIR}/urdf_loader_test.cpp LIBS ramo::config LABELS unit)
endif()
ramo_add_test(test_fixed_vector SOURCES ${CMAKE_CURRENT_LIST_DIR}/fixed_vector_test.cpp LIBS ramo::core LABELS unit)
