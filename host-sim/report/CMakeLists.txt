# host-sim/report — the self-contained HTML report page of `ramo sim` (issue 10) and
# ramo::report, which embeds the report data into it (docs/report.md).
#
# With node and npm: `npm ci` (package-lock.json: three, uPlot, esbuild, playwright-core)
# into the build tree at configure time — again only when the lock file changes — then, at
# build time, build.mjs bundles src/ into one template HTML and a generated .cpp holding it
# as a byte array. Without node/npm, or when `npm ci` fails (registry unreachable), a loud
# warning and a minimal fallback page (reportTemplateAvailable() == false); the page test
# then skips with that reason instead of the whole build failing on a network error.
option(RAMO_REPORT_TEMPLATE "Build the full report page template (needs node and npm at build time)" ON)
find_program(RAMO_NODE_EXECUTABLE node)
find_program(RAMO_NPM_EXECUTABLE npm)

set(_report_src ${CMAKE_CURRENT_SOURCE_DIR})
set(_report_npm ${CMAKE_CURRENT_BINARY_DIR}/npm)
set(_report_skip_reason "")

if(NOT RAMO_REPORT_TEMPLATE)
  set(_report_skip_reason "RAMO_REPORT_TEMPLATE=OFF")
elseif(NOT RAMO_NODE_EXECUTABLE OR NOT RAMO_NPM_EXECUTABLE)
  set(_report_skip_reason "node/npm were not found at configure time")
else()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_report_src}/package.json
                                                                 ${_report_src}/package-lock.json)
  file(SHA256 ${_report_src}/package-lock.json _report_lock_hash)
  set(_report_stamp ${_report_npm}/npm-ci.stamp)
  set(_report_have "")
  if(EXISTS ${_report_stamp} AND EXISTS ${_report_npm}/node_modules)
    file(READ ${_report_stamp} _report_have)
  endif()
  if(NOT _report_have STREQUAL _report_lock_hash)
    message(STATUS "report: npm ci (three, uplot, esbuild, playwright-core) into ${_report_npm}")
    file(MAKE_DIRECTORY ${_report_npm})
    file(COPY ${_report_src}/package.json ${_report_src}/package-lock.json DESTINATION ${_report_npm})
    execute_process(
      COMMAND ${RAMO_NPM_EXECUTABLE} ci --prefer-offline --ignore-scripts --no-audit --no-fund --loglevel=error
      WORKING_DIRECTORY ${_report_npm}
      RESULT_VARIABLE _report_npm_rc
      OUTPUT_VARIABLE _report_npm_out
      ERROR_VARIABLE _report_npm_err)
    if(_report_npm_rc EQUAL 0)
      file(WRITE ${_report_stamp} ${_report_lock_hash})
    else()
      file(REMOVE ${_report_stamp})
      string(REGEX REPLACE "\n.*" "" _report_npm_first "${_report_npm_err}")
      string(REGEX REPLACE "[^A-Za-z0-9 .,:/_()=+-]" " " _report_npm_first "${_report_npm_first}")
      set(_report_skip_reason "npm ci failed at configure time (${_report_npm_rc}): ${_report_npm_first}")
      message(WARNING "report: ${_report_skip_reason}\n${_report_npm_err}\nramo_report writes a minimal "
                      "report.html without the 3D replay and plots; fix the npm registry access and re-run cmake.")
    endif()
  endif()
endif()

if(_report_skip_reason STREQUAL "")
  set(_report_built ON)
  file(GLOB _report_page CONFIGURE_DEPENDS ${_report_src}/src/*.js ${_report_src}/src/*.css ${_report_src}/src/*.html)
  set(_report_html ${CMAKE_CURRENT_BINARY_DIR}/report_template.html)
  set(_report_cpp ${CMAKE_CURRENT_BINARY_DIR}/report_template.cpp)
  add_custom_command(
    OUTPUT ${_report_html} ${_report_cpp}
    COMMAND ${RAMO_NODE_EXECUTABLE} ${_report_src}/build.mjs --modules ${_report_npm}/node_modules
            --out ${_report_html} --cpp ${_report_cpp}
    DEPENDS ${_report_src}/build.mjs ${_report_page} ${_report_stamp}
    COMMENT "report: building the page template (three.js + uPlot inlined)"
    VERBATIM)
else()
  set(_report_built OFF)
  set(_report_cpp ${_report_src}/cpp/report_template_fallback.cpp)
  if(NOT _report_skip_reason MATCHES "^npm ci failed")
    message(WARNING "report: ${_report_skip_reason}: ramo_report writes a minimal report.html without the "
                    "3D replay and plots. Install nodejs and npm and re-run cmake for the full report.")
  endif()
endif()

add_library(ramo_report STATIC ${_report_src}/cpp/report.cpp ${_report_cpp})
add_library(ramo::report ALIAS ramo_report)
target_include_directories(ramo_report PUBLIC ${_report_src}/include)
target_link_libraries(ramo_report PRIVATE ramo::options)
# read by tests/contract/report.cmake
set_target_properties(ramo_report PROPERTIES
  RAMO_REPORT_TEMPLATE_BUILT ${_report_built}
  RAMO_REPORT_SKIP_REASON "${_report_skip_reason}"
  RAMO_REPORT_NODE_MODULES ${_report_npm}/node_modules)
