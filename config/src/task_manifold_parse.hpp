#pragma once
// The YAML half of task_manifold_loader.hpp, private to config (issue 20: yaml-cpp stays out of
// the public headers, which the firmware's translation units include).

#include <string>
#include <yaml-cpp/yaml.h>

#include "ramo/config/task_manifold_loader.hpp"

namespace ramo::config {

/// loadTaskManifoldDescription() from an already parsed task file (for task_loader.cpp, the
/// loader of the whole task). Throws ConfigError with file:line.
[[nodiscard]] TaskManifoldDescription parseTaskManifold(const YAML::Node& root, const std::string& file);

}  // namespace ramo::config
