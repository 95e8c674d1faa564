#pragma once
/// The one place that picks a deployment (a `Controller<D>` instantiation) at start-up:
/// from a task file (by the joints between its URDF's base and tip and its tool DOF count)
/// or from a name ("suction", "gripper", "suction7", "gripper7"), then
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
/// The 7-joint deployments are compiled only with the CMake options RAMO_CONTROLLER_SUCTION7
/// and RAMO_CONTROLLER_GRIPPER7 (ramo::core defines RAMO_HAS_SUCTION7 / RAMO_HAS_GRIPPER7 to 1
/// or 0): without one, its row and case are absent, and its tasks are refused by
/// deploymentOf() like any other count.

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "ramo/core/dims.hpp"

namespace ramo::config {

struct TaskDescription;

#if !defined(RAMO_HAS_SUCTION7) || !defined(RAMO_HAS_GRIPPER7)
#error "RAMO_HAS_SUCTION7 and RAMO_HAS_GRIPPER7 are defined by ramo::core (core/CMakeLists.txt): link to ramo::core"
#endif

/// The deployments a task can select (kSuction7 and kGripper7 exist in every build; each is
/// selectable only where RAMO_HAS_SUCTION7 / RAMO_HAS_GRIPPER7).
enum class Deployment { kSuction, kGripper, kSuction7, kGripper7 };

/// What tells the deployments apart, and their names in files and messages.
struct DeploymentInfo {
  Deployment deployment;
  const char* name;   ///< as written in a scenario's `deployment:` key
  const char* dims;   ///< the Dims struct, for messages
  int joints;         ///< Dims::kJoints, the movable joints from the task's base to its tip
  int tool_dofs;      ///< Dims::kToolDofs; (joints, tool_dofs) is how a task file selects it
};

inline constexpr DeploymentInfo kDeployments[] = {
    {Deployment::kSuction, "suction", "SuctionDims", SuctionDims::kJoints, SuctionDims::kToolDofs},
    {Deployment::kGripper, "gripper", "GripperDims", GripperDims::kJoints, GripperDims::kToolDofs},
#if RAMO_HAS_SUCTION7
    {Deployment::kSuction7, "suction7", "Suction7Dims", Suction7Dims::kJoints, Suction7Dims::kToolDofs},
#endif
#if RAMO_HAS_GRIPPER7
    {Deployment::kGripper7, "gripper7", "Gripper7Dims", Gripper7Dims::kJoints, Gripper7Dims::kToolDofs},
#endif
};

/// The deployment's row of kDeployments.
[[nodiscard]] const DeploymentInfo& deploymentInfo(Deployment d);
[[nodiscard]] inline const char* toString(Deployment d) { return deploymentInfo(d).name; }

/// The deployment called `name` when this build compiled it, or none.
[[nodiscard]] std::optional<Deployment> deploymentNamed(std::string_view name);
/// "suction, gripper, suction7, gripper7": the names a file may use in this build, for messages.
[[nodiscard]] std::string deploymentNames();

/// The deployment with as many joints as the task's URDF chain (robot.base -> robot.tip,
/// read here with loadUrdfChain) and as many tool DOF as its `tool.dofs`. Throws
/// ConfigError naming the (joints, tool DOF) pairs this build takes: at the line of
/// `robot` when no deployment has the chain's joint count, else at the line of tool.dofs
/// (and the URDF's own errors, from loadUrdfChain).
[[nodiscard]] Deployment deploymentOf(const TaskDescription& task);
/// The same from the counts, for a caller that has them; `task` and the lines only name
/// where the error points.
[[nodiscard]] Deployment deploymentFor(int joints, int tool_dofs, const std::string& task, int robot_line,
                                       int tool_line);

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
    case Deployment::kSuction7:
#if RAMO_HAS_SUCTION7
      return std::forward<Visitor>(visit)(DimsTag<Suction7Dims>{});
#else
      break;  // not compiled (RAMO_CONTROLLER_SUCTION7 OFF): deploymentNamed/deploymentOf never return it
#endif
    case Deployment::kGripper7:
#if RAMO_HAS_GRIPPER7
      return std::forward<Visitor>(visit)(DimsTag<Gripper7Dims>{});
#else
      break;  // not compiled (RAMO_CONTROLLER_GRIPPER7 OFF)
#endif
  }
  throw std::invalid_argument("withDeployment: " + std::to_string(static_cast<int>(d)) + " is not a Deployment");
}

}  // namespace ramo::config
