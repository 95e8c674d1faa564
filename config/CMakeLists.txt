# ramo::config — file loaders (URDF, task, bus, model) with file:line errors.
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(yaml-cpp REQUIRED)

add_library(ramo_config
  src/urdf_loader.cpp
)
add_library(ramo::config ALIAS ramo_config)
target_include_directories(ramo_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(ramo_config SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(ramo_config PUBLIC ramo::core yaml-cpp PRIVATE ${urdfdom_LIBRARIES} tinyxml2::tinyxml2 ramo::options)
