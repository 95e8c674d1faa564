# examples/ — code quoted in README.md, built and run as tests so that it keeps compiling
# and keeps working (issue 20).
add_executable(embed_controller ${CMAKE_CURRENT_SOURCE_DIR}/embed_controller.cpp)
target_link_libraries(embed_controller PRIVATE ramo::config ramo::options)
if(RAMO_BUILD_TESTS)
  # The task's default path is relative to the repository root. Fails on exit != 0: a bad
  # task, a fallback command, or no goal within 20 000 cycles (20 s).
  add_test(NAME example_embed_controller COMMAND embed_controller WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(example_embed_controller PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "^goal reached in [0-9]+ cycles")
endif()
if(RAMO_BUILD_TESTS)
  add_test(NAME readme_quotes_examples
    COMMAND ${CMAKE_COMMAND} -DDOC=${PROJECT_SOURCE_DIR}/README.md -DFILES=${CMAKE_CURRENT_SOURCE_DIR}/embed_controller.cpp
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_quoted.cmake)
  set_tests_properties(readme_quotes_examples PROPERTIES LABELS unit)
endif()
