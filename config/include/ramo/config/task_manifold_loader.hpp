#pragma once
/// Loader of the `object:` and `tool:` sections of a task YAML (docs/task-format.md):
/// the surface, the object pose, the tool DOF set, bounds (constraint 1) and preferred
/// values (constraint 2) of the allowable manifold (paper sec. IV). Start-up code: it
/// allocates and throws ConfigError(file, line, what) on any bad input. Other top-level
/// sections of the task file are left to their own loaders. No YAML parser header here
/// (issue 20: this header reaches the firmware's translation units through task_loader.hpp);
/// the parsing of an already read YAML tree is config's own (src/task_manifold_parse.hpp).

#include <optional>
#include <string>
#include <vector>

#include "ramo/config/error.hpp"
#include "ramo/core/manifold/manifold.hpp"

namespace ramo::config {

/// The object and tool sections, validated, with the tool DOF count still dynamic.
struct TaskManifoldDescription {
  std::string file;
  manifold::AnySurface surface;
  Pose object_pose;  ///< nominal object pose in the world (perception may replace it at run time)
  std::vector<manifold::ToolDof> tool;  ///< ordered chi_tool
  std::string tool_preset;              ///< "gripper", "suction", or "" for an explicit list
  manifold::TranslationFrame translate_along = manifold::TranslationFrame::kGoal;
  /// World orientation of the task frame at t = 0 (R_0 of eq. 8) until the controller
  /// captures the real one with manifold::setInitialTaskFrame().
  Mat3 initial_tool_orientation = Mat3::Identity();
  std::vector<std::string> dof_names;            ///< "u", "v", then the tool DOF names
  std::vector<double> lower, upper;              ///< per chi_am DOF (2 + tool.size()), units of the DOF
  std::vector<std::optional<double>> preferred;  ///< per chi_am DOF
  int tool_line = 0;                             ///< line of `tool.dofs`, for count errors
  int object_line = 0;                           ///< line of `object:`, for the reach check
};

/// Reads and validates `path`. Throws ConfigError with file:line.
[[nodiscard]] TaskManifoldDescription loadTaskManifoldDescription(const std::string& path);

/// A manifold sized for a deployment plus the nominal object pose.
template <int T>
struct TaskManifold {
  manifold::AllowableManifold<T> manifold;
  Pose object_pose;
};

/// Converts to the compiled tool DOF count T (= Dims::kToolDofs); a different count is
/// refused with both counts and the DOF names, at the line of `tool.dofs`.
template <int T>
[[nodiscard]] TaskManifold<T> toTaskManifold(const TaskManifoldDescription& d) {
  if (static_cast<int>(d.tool.size()) != T) {
    std::string names;
    for (const auto& t : d.tool) names += (names.empty() ? "" : ", ") + std::string(manifold::toolDofName(t));
    throw ConfigError(d.file, d.tool_line,
                      "tool has " + std::to_string(d.tool.size()) + " DOF [" + names +
                          "] but the compiled deployment expects " + std::to_string(T) + " (Dims::kToolDofs)");
  }
  TaskManifold<T> out;
  out.object_pose = d.object_pose;
  auto& m = out.manifold;
  m.surface = d.surface;
  for (int i = 0; i < T; ++i) m.tool[i] = d.tool[static_cast<std::size_t>(i)];
  m.translate_along = d.translate_along;
  manifold::setInitialTaskFrame(m, d.object_pose.R, d.initial_tool_orientation);
  for (int i = 0; i < 2 + T; ++i) {
    const auto k = static_cast<std::size_t>(i);
    m.bounds.lower[i] = d.lower[k];
    m.bounds.upper[i] = d.upper[k];
    m.bounds.has_preferred[k] = d.preferred[k].has_value();
    m.bounds.preferred[i] = d.preferred[k].value_or(0.0);
  }
  return out;
}

/// loadTaskManifoldDescription() then toTaskManifold<T>().
template <int T>
[[nodiscard]] TaskManifold<T> loadTaskManifold(const std::string& path) {
  return toTaskManifold<T>(loadTaskManifoldDescription(path));
}

}  // namespace ramo::config
