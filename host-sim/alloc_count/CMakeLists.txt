# ramo::alloc_count — the counting allocator of the allocation tests and `ramo bench` (issue 20;
# include/ramo/alloc_count/alloc_count.hpp). It lives in host-sim, not in core/hal/firmware or
# tests/: it is host-side instrumentation (DESIGN.md: host-sim is what ramo-firmware never links,
# tests/contract/firmware_symbols.cmake checks that), the `ramo` CLI cannot depend on tests/
# (RAMO_BUILD_TESTS=OFF), and the tests may depend on everything. Linking it replaces the
# executable's malloc and operator new (inert until a Scope is alive): link it only where
# counting is wanted, i.e. the alloc tests and `ramo`, never into a library.
add_library(ramo_alloc_count STATIC ${CMAKE_CURRENT_SOURCE_DIR}/src/alloc_count.cpp)
add_library(ramo::alloc_count ALIAS ramo_alloc_count)
target_include_directories(ramo_alloc_count PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ramo_alloc_count PRIVATE ramo::options)
target_compile_options(ramo_alloc_count PRIVATE -Wno-missing-declarations)
