# Recorded-session files (issue 11): perception log, manifest, gzip, command streams.
if(TARGET ramo_firmware)
  ramo_add_test(test_session SOURCES ${CMAKE_CURRENT_LIST_DIR}/session_test.cpp LIBS ramo::plant LABELS unit replay)
endif()
