# ramo-firmware links no simulator or session-replay code (issue 20): the simulated plant and
# the replay/golden comparison live in ramo::plant (host-sim/plant). The check reads the
# binary's symbols (nm -C): none of the plant's classes or functions, and the Application's
# are there (so an empty or stripped listing cannot pass). The self-test runs the same check
# on test_firmware, which links SimPlant, and expects to find it.
if(TARGET ramo-firmware AND TARGET ramo_plant)
  set(_ramo_plant_symbols "ramo::firmware::SimPlant|ramo::firmware::SessionReplay|ramo::firmware::CommandStream|ramo::firmware::CaptureBus|ramo::firmware::compareCommandStreams|ramo::firmware::txStreamFromLog|ramo::firmware::framesOnly|ramo::firmware::commandHash|ramo::hal::SimulatedCia402Drive")
  add_test(NAME firmware_links_no_plant
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DBINARY=$<TARGET_FILE:ramo-firmware>
            "-DFORBID=${_ramo_plant_symbols}" "-DREQUIRE=ramo::firmware::Application<ramo::SuctionDims>::cycle"
            -P ${PROJECT_SOURCE_DIR}/tests/support/check_symbols.cmake)
  set_tests_properties(firmware_links_no_plant PROPERTIES LABELS contract)
  if(TARGET test_firmware)
    add_test(NAME firmware_links_no_plant_selftest
      COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DBINARY=$<TARGET_FILE:test_firmware>
              "-DREQUIRE=ramo::firmware::SimPlant::afterCycle"
              -P ${PROJECT_SOURCE_DIR}/tests/support/check_symbols.cmake)
    set_tests_properties(firmware_links_no_plant_selftest PROPERTIES LABELS contract)
  endif()
endif()
