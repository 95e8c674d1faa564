# tests/replay

# Each area adds its tests in its own fragment (e.g. qp.cmake), listed below (no glob: a new
# fragment is added to the list).
foreach(_f firmware session)  # the fragments (*.cmake), listed
  include(${CMAKE_CURRENT_SOURCE_DIR}/${_f}.cmake)
endforeach()
