# A recorded session replayed through the firmware cycle (firmware::SessionReplay, command
# capture off, the per-part clock on as in `ramo bench`) allocates nothing in cycle()
# (issue 11). Records its own session of scenario B with the simulator first (a few seconds).
if(TARGET ramo_sim)
  ramo_add_test(test_alloc_session_replay SOURCES ${CMAKE_CURRENT_LIST_DIR}/session_replay_alloc_test.cpp
    LIBS ramo::sim ramo_alloc_guard LABELS alloc NO_PCH)  # NO_PCH: tests/CMakeLists.txt (-O2 -g alloc build)
endif()
