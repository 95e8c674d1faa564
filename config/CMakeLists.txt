# ramo::config — file loaders (URDF, task, bus, model, PCD) with file:line errors.
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(yaml-cpp QUIET)
if(NOT TARGET yaml-cpp AND CMAKE_CROSSCOMPILING)
  # Cross build (aarch64): Debian's libyaml-cpp-dev is not Multi-Arch: same, so its :arm64
  # package cannot sit beside the host's (installing it removes the host one). The headers
  # are architecture-independent: use the host's (/usr/include, which Debian's cross g++
  # searches) with the target's runtime library from libyaml-cpp0.7:arm64 (same version).
  find_path(RAMO_YAML_CPP_INCLUDE_DIR yaml-cpp/yaml.h)
  find_library(RAMO_YAML_CPP_LIBRARY NAMES yaml-cpp libyaml-cpp.so.0.7)
  if(RAMO_YAML_CPP_INCLUDE_DIR AND RAMO_YAML_CPP_LIBRARY)
    add_library(yaml-cpp SHARED IMPORTED)
    set_target_properties(yaml-cpp PROPERTIES IMPORTED_LOCATION ${RAMO_YAML_CPP_LIBRARY}
                                              INTERFACE_INCLUDE_DIRECTORIES ${RAMO_YAML_CPP_INCLUDE_DIR})
    message(STATUS "yaml-cpp (cross): ${RAMO_YAML_CPP_LIBRARY} with the headers in ${RAMO_YAML_CPP_INCLUDE_DIR}")
  endif()
endif()
if(NOT TARGET yaml-cpp)
  message(FATAL_ERROR "yaml-cpp not found: install libyaml-cpp-dev (cross build: libyaml-cpp0.7:arm64 and the host's "
                      "libyaml-cpp-dev), or configure with the config loaders off")
endif()

set(RAMO_CONFIG_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/arm_capsules.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/bus_loader.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/deployment.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/file_check.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/model_loader.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/pcd_reader.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/task_loader.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/task_manifold_loader.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/urdf_loader.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/yaml_reader.cpp)
add_library(ramo_config ${RAMO_CONFIG_SOURCES})
add_library(ramo::config ALIAS ramo_config)
target_include_directories(ramo_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/internal)
target_include_directories(ramo_config SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(ramo_config PUBLIC ramo::core PRIVATE yaml-cpp ${urdfdom_LIBRARIES} tinyxml2::tinyxml2 ramo::options)
if(TARGET ramo_hal)
  target_link_libraries(ramo_config PUBLIC ramo::hal)
endif()
if(TARGET ramo_learn)
  target_link_libraries(ramo_config PUBLIC ramo::learn)
endif()

# ramo::config_yaml — YamlReader (internal/ramo/config/yaml_reader.hpp) for the few loaders
# outside config that read YAML themselves (firmware's session manifest, host-sim's scenarios
# and campaigns). Not part of ramo::config's public headers (issue 20): yaml-cpp is parsed only
# by the translation units that read YAML, not by every one that loads a task.
add_library(ramo_config_yaml INTERFACE)
add_library(ramo::config_yaml ALIAS ramo_config_yaml)
target_include_directories(ramo_config_yaml INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/internal)
target_link_libraries(ramo_config_yaml INTERFACE ramo::config yaml-cpp)
