# tests/fuzz

# fuzz_corpus_main.cpp, the driver of the fuzz targets without libFuzzer (every preset but
# `fuzz`), compiled once into a library that each target links, not again for each of the 8
# targets (issue 20; measured in the commit that made it so).
if(NOT RAMO_FUZZ)
  add_library(ramo_fuzz_corpus_main STATIC ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_corpus_main.cpp)
  target_link_libraries(ramo_fuzz_corpus_main PRIVATE ramo::options)
endif()

# Each area adds its tests in its own fragment (e.g. qp.cmake), listed below (no glob: a new
# fragment is added to the list).
foreach(_f collision hal loaders)  # the fragments (*.cmake), listed
  include(${CMAKE_CURRENT_SOURCE_DIR}/${_f}.cmake)
endforeach()
