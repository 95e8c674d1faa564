# tests/property

# Each area adds its tests in its own fragment here (e.g. qp.cmake), so areas never edit
# the same file.
file(GLOB _ramo_fragments CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(_f IN LISTS _ramo_fragments)
  include(${_f})
endforeach()
