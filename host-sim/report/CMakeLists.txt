# host-sim/report — the self-contained HTML report page of `ramo sim` (issue 10) and
# ramo::report, which embeds the report data into it (docs/report.md).
#
# With node and npm: at build time `npm ci` (package-lock.json: three, uPlot, esbuild,
# playwright-core) into the build tree, then build.mjs bundles src/ into one template HTML
# and a generated .cpp holding it as a byte array. Both steps re-run only when their inputs
# change. Without node/npm: a minimal fallback page (reportTemplateAvailable() == false).
option(RAMO_REPORT_TEMPLATE "Build the full report page template (needs node and npm at build time)" ON)
find_program(RAMO_NODE_EXECUTABLE node)
find_program(RAMO_NPM_EXECUTABLE npm)

set(_report_src ${CMAKE_CURRENT_SOURCE_DIR})
set(_report_npm ${CMAKE_CURRENT_BINARY_DIR}/npm)

if(RAMO_REPORT_TEMPLATE AND RAMO_NODE_EXECUTABLE AND RAMO_NPM_EXECUTABLE)
  set(_report_built ON)
  file(MAKE_DIRECTORY ${_report_npm})
  add_custom_command(
    OUTPUT ${_report_npm}/npm-ci.stamp
    COMMAND ${CMAKE_COMMAND} -E copy ${_report_src}/package.json ${_report_src}/package-lock.json ${_report_npm}
    COMMAND ${RAMO_NPM_EXECUTABLE} ci --prefer-offline --ignore-scripts --no-audit --no-fund --loglevel=error
    COMMAND ${CMAKE_COMMAND} -E touch ${_report_npm}/npm-ci.stamp
    WORKING_DIRECTORY ${_report_npm}
    DEPENDS ${_report_src}/package.json ${_report_src}/package-lock.json
    COMMENT "report: npm ci (three, uplot, esbuild, playwright-core)"
    VERBATIM)
  file(GLOB _report_page CONFIGURE_DEPENDS ${_report_src}/src/*.js ${_report_src}/src/*.css ${_report_src}/src/*.html)
  set(_report_html ${CMAKE_CURRENT_BINARY_DIR}/report_template.html)
  set(_report_cpp ${CMAKE_CURRENT_BINARY_DIR}/report_template.cpp)
  add_custom_command(
    OUTPUT ${_report_html} ${_report_cpp}
    COMMAND ${RAMO_NODE_EXECUTABLE} ${_report_src}/build.mjs --modules ${_report_npm}/node_modules
            --out ${_report_html} --cpp ${_report_cpp}
    DEPENDS ${_report_src}/build.mjs ${_report_page} ${_report_npm}/npm-ci.stamp
    COMMENT "report: building the page template (three.js + uPlot inlined)"
    VERBATIM)
else()
  set(_report_built OFF)
  set(_report_cpp ${_report_src}/cpp/report_template_fallback.cpp)
  message(WARNING "report: node/npm not found (or RAMO_REPORT_TEMPLATE=OFF): ramo_report writes a "
                  "minimal report.html without the 3D replay and plots. Install nodejs and npm and "
                  "re-run cmake for the full report.")
endif()

add_library(ramo_report STATIC ${_report_src}/cpp/report.cpp ${_report_cpp})
add_library(ramo::report ALIAS ramo_report)
target_include_directories(ramo_report PUBLIC ${_report_src}/include)
target_link_libraries(ramo_report PRIVATE ramo::options)
# read by tests/contract/report.cmake
set_target_properties(ramo_report PROPERTIES
  RAMO_REPORT_TEMPLATE_BUILT ${_report_built}
  RAMO_REPORT_NODE_MODULES ${_report_npm}/node_modules)
