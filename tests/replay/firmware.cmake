# The generator of tests/data/firmware_session.log (issue 9): a firmware session on the
# simulated plant, recorded through the HAL's RecordingBus. A tool, not a test: run it
# after a change that alters the enable sequence or the bus traffic, and commit the log.
# Not part of `all` (no test runs it): `cmake --build build/release --target ramo_record_firmware_session`.
if(TARGET ramo_firmware AND NOT CMAKE_CROSSCOMPILING)
  add_executable(ramo_record_firmware_session EXCLUDE_FROM_ALL ${CMAKE_CURRENT_LIST_DIR}/record_firmware_session.cpp)
  target_link_libraries(ramo_record_firmware_session PRIVATE ramo::firmware ramo::plant ramo::options ramo_test_source_path)
  target_include_directories(ramo_record_firmware_session PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
endif()

# The generator of the committed sessions under tests/data/replay (issue 11; a tool, run on
# purpose: record_replay_sessions.cpp says when). Not part of `all` either:
# `cmake --build build/release --target ramo_record_replay_sessions`.
if(TARGET ramo_sim AND NOT CMAKE_CROSSCOMPILING)
  add_executable(ramo_record_replay_sessions EXCLUDE_FROM_ALL ${CMAKE_CURRENT_LIST_DIR}/record_replay_sessions.cpp)
  target_link_libraries(ramo_record_replay_sessions PRIVATE ramo::sim ramo::options ramo_test_source_path)
endif()
