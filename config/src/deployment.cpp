#include "ramo/config/deployment.hpp"

#include "ramo/config/error.hpp"
#include "ramo/config/task_loader.hpp"

namespace ramo::config {

// deploymentOf() picks by the tool DOF count: two deployments with the same count would
// make the task file ambiguous.
static_assert([] {
  for (const DeploymentInfo& a : kDeployments) {
    int same = 0;
    for (const DeploymentInfo& b : kDeployments) same += a.tool_dofs == b.tool_dofs ? 1 : 0;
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

Deployment deploymentOf(const TaskDescription& task) {
  const std::size_t dofs = task.manifold.tool.size();
  std::string built;
  for (const DeploymentInfo& i : kDeployments) {
    if (dofs == static_cast<std::size_t>(i.tool_dofs)) return i.deployment;
    built += (built.empty() ? "" : " or ") + std::to_string(i.tool_dofs) + " (" + i.name + ", " + i.dims + ")";
  }
  throw ConfigError(task.file, task.manifold.tool_line,
                    "tool.dofs: " + std::to_string(dofs) + " tool DOF; this build's deployments take " + built);
}

}  // namespace ramo::config
