# ramo-firmware links no simulator or session-replay code (issue 20): the simulated plant and
# the replay/golden comparison live in ramo::plant (host-sim/plant). The check reads the
# binary's symbols (nm -C): none of the plant's classes or functions, and the Application's
# are there (so an empty or stripped listing cannot pass). Nor the counting allocator of the
# alloc tests and `ramo bench` (ramo::alloc_count, host-sim/alloc_count), nor any malloc of its
# own. The self-tests run
# the same check on binaries that link them, test_firmware (SimPlant) and ramo (the counting
# allocator), and expect to find them.
if(TARGET ramo-firmware AND TARGET ramo_plant)
  set(_ramo_plant_symbols "ramo::firmware::SimPlant|ramo::firmware::SessionReplay|ramo::firmware::CommandStream|ramo::firmware::CaptureBus|ramo::firmware::compareCommandStreams|ramo::firmware::txStreamFromLog|ramo::firmware::framesOnly|ramo::firmware::commandHash|ramo::hal::SimulatedCia402Drive|ramo::alloc_count::| T malloc$")
  add_test(NAME firmware_links_no_plant
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DBINARY=$<TARGET_FILE:ramo-firmware>
            "-DFORBID=${_ramo_plant_symbols}" "-DREQUIRE=ramo::firmware::Application<ramo::SuctionDims>::cycle"
            -P ${PROJECT_SOURCE_DIR}/tests/support/check_symbols.cmake)
  set_tests_properties(firmware_links_no_plant PROPERTIES LABELS contract)
  # The self-tests: test name, a binary that links what is forbidden, a symbol to find there.
  set(_ramo_selftests firmware_links_no_plant_selftest test_firmware ramo::firmware::SimPlant::afterCycle
                      firmware_links_no_alloc_count_selftest ramo ramo::alloc_count::Scope::Scope)
  while(_ramo_selftests)
    list(POP_FRONT _ramo_selftests _name _binary _symbol)
    if(TARGET ${_binary})
      add_test(NAME ${_name}
        COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DBINARY=$<TARGET_FILE:${_binary}> "-DREQUIRE=${_symbol}"
                -P ${PROJECT_SOURCE_DIR}/tests/support/check_symbols.cmake)
      set_tests_properties(${_name} PROPERTIES LABELS contract)
    endif()
  endwhile()
endif()
