# The CanBus contract (issue 8): one typed suite against every transport.
ramo_add_test(test_hal_contract SOURCES ${CMAKE_CURRENT_LIST_DIR}/hal_contract_test.cpp LIBS ramo::hal LABELS contract)
