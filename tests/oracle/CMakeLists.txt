# Oracle tests: ramo against an independent reference. Fragments per area (*.cmake, listed below).
find_package(orocos_kdl REQUIRED)
find_package(urdfdom REQUIRED)
foreach(_f collision foundation qp)  # the fragments (*.cmake), listed
  include(${CMAKE_CURRENT_SOURCE_DIR}/${_f}.cmake)
endforeach()
