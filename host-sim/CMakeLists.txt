# host-sim — the plant and the `ramo` host CLI.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_executable(ramo
  cli/main.cpp
  cli/cmd_fk.cpp
)
target_link_libraries(ramo PRIVATE ramo::core ramo::config CLI11::CLI11 nlohmann_json::nlohmann_json ramo::options)
