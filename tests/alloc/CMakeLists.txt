# The allocation guard replaces malloc/operator new; sanitizers own those, so skip there.
if(NOT RAMO_SANITIZED)
  add_library(ramo_alloc_guard STATIC alloc_guard.cpp)
  target_include_directories(ramo_alloc_guard PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(ramo_alloc_guard PUBLIC Eigen3::Eigen PRIVATE ramo::options)
  target_compile_options(ramo_alloc_guard PRIVATE -Wno-missing-declarations)
  ramo_add_test(test_alloc_guard SOURCES alloc_guard_test.cpp LIBS ramo_alloc_guard LABELS alloc)
  ramo_add_test(test_alloc_core SOURCES alloc_core_test.cpp LIBS ramo::core ramo_alloc_guard LABELS alloc)
endif()
