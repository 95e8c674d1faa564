# Sources are listed, not globbed (issue 20; CMake's documentation: a glob cannot tell the
# build system that a file was added). The price of a list is a file someone forgot to add:
# a .cpp that no list names is silently not built, and a test fragment that no CMakeLists
# includes silently registers no tests. This check runs at configure time and refuses both.
# It globs without CONFIGURE_DEPENDS: it reads the tree once, it does not drive the build.
function(ramo_check_listed listfile)
  file(READ ${listfile} _text)
  get_filename_component(_base ${listfile} DIRECTORY)
  foreach(_pattern IN LISTS ARGN)
    file(GLOB_RECURSE _files RELATIVE ${_base} ${_base}/${_pattern})
    foreach(_f IN LISTS _files)
      string(FIND "${_text}" "${_f}" _at)
      if(_at EQUAL -1)
        message(FATAL_ERROR "${_base}/${_f} is in no source list: add it to ${listfile} (sources are listed, not globbed)")
      endif()
    endforeach()
  endforeach()
endfunction()

set(_r ${PROJECT_SOURCE_DIR})
ramo_check_listed(${_r}/core/CMakeLists.txt src/*.cpp)
ramo_check_listed(${_r}/hal/CMakeLists.txt src/*.cpp)
ramo_check_listed(${_r}/config/CMakeLists.txt src/*.cpp)
ramo_check_listed(${_r}/firmware/CMakeLists.txt src/*.cpp)
ramo_check_listed(${_r}/host-sim/CMakeLists.txt cli/*.cpp)
ramo_check_listed(${_r}/host-sim/plant/CMakeLists.txt src/*.cpp)
ramo_check_listed(${_r}/host-sim/sim/sim.cmake src/*.cpp)
# Test fragments: every tests/<area>/*.cmake is named in its folder's `foreach(_f ...)` list.
file(GLOB _areas LIST_DIRECTORIES true ${_r}/tests/*)
foreach(_a IN LISTS _areas)
  file(GLOB _frags ${_a}/*.cmake)
  if(NOT _frags OR NOT EXISTS ${_a}/CMakeLists.txt)  # tests/support: -P scripts, no fragments
    continue()
  endif()
  file(READ ${_a}/CMakeLists.txt _text)
  string(REGEX MATCH "foreach\\(_f ([^)]*)\\)" _m "${_text}")
  string(REPLACE " " ";" _listed "${CMAKE_MATCH_1}")
  foreach(_f IN LISTS _frags)
    get_filename_component(_n ${_f} NAME_WE)
    if(NOT _n IN_LIST _listed)
      message(FATAL_ERROR "${_f} is not in the fragment list of ${_a}/CMakeLists.txt: its tests would never register")
    endif()
  endforeach()
endforeach()
