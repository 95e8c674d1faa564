#pragma once
/// The one place that picks a deployment (a `Controller<D>` instantiation) at start-up:
/// from a task file (by its tool DOF count) or from a name ("suction", "gripper"), then
/// calls a visitor with the deployment's Dims as a type. Every executable that loads a
/// task at run time (ramo-firmware, `ramo sim`, `ramo session`, `ramo bench`) dispatches
/// here, so a task that fits no compiled deployment gets the same error everywhere.
///
///   return config::withDeployment(config::deploymentOf(desc), [&](auto dims) {
///     using D = typename decltype(dims)::type;
///     return runApp<D>(args, desc);
///   });
///
/// A new deployment is one row in kDeployments and one case in withDeployment().

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "ramo/core/dims.hpp"

namespace ramo::config {

struct TaskDescription;

/// The deployments a task can select.
enum class Deployment { kSuction, kGripper };

/// What tells the deployments apart, and their names in files and messages.
struct DeploymentInfo {
  Deployment deployment;
  const char* name;   ///< as written in a scenario's `deployment:` key
  const char* dims;   ///< the Dims struct, for messages
  int tool_dofs;      ///< Dims::kToolDofs, how a task file selects it
};

inline constexpr DeploymentInfo kDeployments[] = {
    {Deployment::kSuction, "suction", "SuctionDims", SuctionDims::kToolDofs},
    {Deployment::kGripper, "gripper", "GripperDims", GripperDims::kToolDofs},
};

/// The deployment's row of kDeployments.
[[nodiscard]] const DeploymentInfo& deploymentInfo(Deployment d);
[[nodiscard]] inline const char* toString(Deployment d) { return deploymentInfo(d).name; }

/// The deployment called `name`, or none.
[[nodiscard]] std::optional<Deployment> deploymentNamed(std::string_view name);
/// "suction, gripper": the names a file may use, for messages.
[[nodiscard]] std::string deploymentNames();

/// The deployment whose tool DOF count the task's `tool.dofs` has. Throws
/// ConfigError(task file, line of tool.dofs, ...) naming the counts this build takes.
[[nodiscard]] Deployment deploymentOf(const TaskDescription& task);

/// The type a visitor of withDeployment() receives: `typename decltype(dims)::type` is D.
template <class D>
struct DimsTag {
  using type = D;
};

/// Calls `visit(DimsTag<D>{})` for the Dims D of deployment `d` and returns what it returns
/// (every instantiation must return the same type).
template <class Visitor>
decltype(auto) withDeployment(Deployment d, Visitor&& visit) {
  switch (d) {
    case Deployment::kSuction:
      return std::forward<Visitor>(visit)(DimsTag<SuctionDims>{});
    case Deployment::kGripper:
      return std::forward<Visitor>(visit)(DimsTag<GripperDims>{});
  }
  throw std::invalid_argument("withDeployment: " + std::to_string(static_cast<int>(d)) + " is not a Deployment");
}

}  // namespace ramo::config
