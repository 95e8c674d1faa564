# The allocation guard (alloc_guard.hpp: ramo::alloc_count plus Eigen's malloc assert in the
# alloc-check build) counts through its own malloc/operator new, or through ASan's malloc hook
# under ASan (the asan preset runs these tests with RAMO_ALLOC_CHECK: the count, Eigen's
# assert and the asserts of core live). TSan owns malloc without such a count: not built
# there. Each area adds its tests in a fragment (*.cmake, listed below).
if(NOT RAMO_SANITIZED OR CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address")
  add_library(ramo_alloc_guard INTERFACE)
  target_include_directories(ramo_alloc_guard INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(ramo_alloc_guard INTERFACE ramo::alloc_count Eigen3::Eigen)
  ramo_add_test(test_alloc_guard SOURCES alloc_guard_test.cpp LIBS ramo_alloc_guard LABELS alloc)
  ramo_add_test(test_alloc_core SOURCES alloc_core_test.cpp LIBS ramo::core ramo_alloc_guard LABELS alloc NO_PCH)  # NO_PCH: tests/CMakeLists.txt

  foreach(_f adversarial collision controller firmware hal manifold qp session_replay trajectory)  # the fragments (*.cmake), listed
    include(${CMAKE_CURRENT_SOURCE_DIR}/${_f}.cmake)
  endforeach()
endif()
