# Collision queries allocate nothing (issue 6).
ramo_add_test(test_alloc_collision SOURCES ${CMAKE_CURRENT_LIST_DIR}/alloc_collision_test.cpp
  LIBS ramo::core ramo_alloc_guard LABELS alloc NO_PCH)  # NO_PCH: tests/CMakeLists.txt
