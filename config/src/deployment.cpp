#include "ramo/config/deployment.hpp"

#include "ramo/config/error.hpp"
#include "ramo/config/task_loader.hpp"
#include "ramo/config/urdf_loader.hpp"

namespace ramo::config {

// deploymentOf() picks by (joints, tool DOF): two deployments with the same pair would
// make the task file ambiguous.
static_assert([] {
  for (const DeploymentInfo& a : kDeployments) {
    int same = 0;
    for (const DeploymentInfo& b : kDeployments) same += a.joints == b.joints && a.tool_dofs == b.tool_dofs ? 1 : 0;
    if (same != 1) return false;
  }
  return true;
}());

const DeploymentInfo& deploymentInfo(Deployment d) {
  for (const DeploymentInfo& i : kDeployments) {
    if (i.deployment == d) return i;
  }
  throw std::invalid_argument("deploymentInfo: " + std::to_string(static_cast<int>(d)) + " is not a Deployment");
}

std::optional<Deployment> deploymentNamed(std::string_view name) {
  for (const DeploymentInfo& i : kDeployments) {
    if (name == i.name) return i.deployment;
  }
  return std::nullopt;
}

std::string deploymentNames() {
  std::string s;
  for (const DeploymentInfo& i : kDeployments) s += (s.empty() ? "" : ", ") + std::string(i.name);
  return s;
}

namespace {
std::string pairs() {
  std::string built;
  for (const DeploymentInfo& i : kDeployments) {
    built += (built.empty() ? "" : ", ") + std::to_string(i.joints) + " joints + " + std::to_string(i.tool_dofs) +
             " tool DOF (" + i.name + ", " + i.dims + ")";
  }
  return built;
}
}  // namespace

Deployment deploymentFor(int joints, int tool_dofs, const std::string& task, int robot_line, int tool_line) {
  bool joints_fit = false;
  for (const DeploymentInfo& i : kDeployments) {
    if (joints == i.joints && tool_dofs == i.tool_dofs) return i.deployment;
    joints_fit = joints_fit || joints == i.joints;
  }
  const std::string take = "; this build's deployments take " + pairs();
  if (!joints_fit) {
    throw ConfigError(task, robot_line, "robot: the chain from base to tip has " + std::to_string(joints) +
                                            " movable joints (with " + std::to_string(tool_dofs) + " tool DOF)" + take);
  }
  throw ConfigError(task, tool_line, "tool.dofs: " + std::to_string(tool_dofs) + " tool DOF on a " +
                                         std::to_string(joints) + "-joint chain" + take);
}

Deployment deploymentOf(const TaskDescription& task) {
  const ChainDescription chain = loadUrdfChain(task.urdf, task.base_link, task.tip_link);
  return deploymentFor(static_cast<int>(chain.joints.size()), static_cast<int>(task.manifold.tool.size()), task.file,
                       task.robot_line, task.manifold.tool_line);
}

}  // namespace ramo::config
