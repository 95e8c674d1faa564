# Oracle tests: ramo against an independent reference. Fragments per area (*.cmake).
find_package(orocos_kdl REQUIRED)
find_package(urdfdom REQUIRED)
file(GLOB _ramo_fragments CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(_f IN LISTS _ramo_fragments)
  include(${_f})
endforeach()
