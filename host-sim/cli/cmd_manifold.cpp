// ramo manifold TASK.yaml --samples N [--tool-dofs T]
// Prints a JSON list of N goal poses (eq. 9-10) spread over the manifold's bounds by a
// deterministic Halton sequence: [{"chi":[u, v, tool...], "position":[x,y,z],
// "rotation":[[r00,r01,r02],[...],[...]]}, ...], world frame, at the task's nominal object pose.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "ramo/config/task_manifold_loader.hpp"

namespace ramo::cli {
namespace {

struct ManifoldOptions {
  std::string task;
  int samples = 20;
  int tool_dofs = -1;
};

template <int T>
int printSamples(const config::TaskManifoldDescription& d, int samples) {
  const config::TaskManifold<T> tm = config::toTaskManifold<T>(d);
  const auto& m = tm.manifold;
  nlohmann::json out = nlohmann::json::array();
  typename manifold::AllowableManifold<T>::Chi chi;
  manifold::GoalPose<T> gp;
  const std::uint64_t cap = std::uint64_t{1000} * static_cast<std::uint64_t>(samples);
  for (std::uint64_t i = 0; i < cap && static_cast<int>(out.size()) < samples; ++i) {
    if (!manifold::sampleChi(m, i, chi)) continue;
    const manifold::ManifoldStatus st = manifold::goalPose(m, tm.object_pose, chi, gp);
    if (st != manifold::ManifoldStatus::kOk) {
      std::cerr << "ramo manifold: warning: sample " << i << ": " << manifold::toString(st) << "\n";
    }
    nlohmann::json e;
    e["chi"] = nlohmann::json::array();
    for (int k = 0; k < 2 + T; ++k) e["chi"].push_back(chi[k]);
    e["position"] = {gp.p.x(), gp.p.y(), gp.p.z()};
    e["rotation"] = nlohmann::json::array();
    for (int r = 0; r < 3; ++r) e["rotation"].push_back({gp.R(r, 0), gp.R(r, 1), gp.R(r, 2)});
    out.push_back(e);
  }
  if (static_cast<int>(out.size()) < samples) {
    std::cerr << "ramo manifold: only " << out.size() << " of " << samples
              << " samples satisfy the nonlinear bounds; the bounds are (nearly) empty\n";
    return kExitBadInput;
  }
  std::cout << out.dump() << "\n";
  return kExitOk;
}

int runManifold(const ManifoldOptions& o) {
  const config::TaskManifoldDescription d = config::loadTaskManifoldDescription(o.task);
  const int t = o.tool_dofs >= 0 ? o.tool_dofs : static_cast<int>(d.tool.size());
  switch (t) {
    case 0: return printSamples<0>(d, o.samples);
    case 1: return printSamples<1>(d, o.samples);
    case 2: return printSamples<2>(d, o.samples);
    case 3: return printSamples<3>(d, o.samples);
    case 4: return printSamples<4>(d, o.samples);
    case 5: return printSamples<5>(d, o.samples);
    case 6: return printSamples<6>(d, o.samples);
    default: std::cerr << "ramo manifold: tool DOF counts 0..6 are compiled in, not " << t << "\n"; return kExitBadInput;
  }
}

void addManifoldCommand(CLI::App& app, Runner& run) {
  auto opts = std::make_shared<ManifoldOptions>();
  CLI::App* cmd = app.add_subcommand("manifold", "goal poses sampled over a task's allowable manifold, as JSON");
  cmd->add_option("task", opts->task, "task YAML (object and tool sections)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--samples", opts->samples, "number of goal poses (Halton sequence over the bounds)")
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--tool-dofs", opts->tool_dofs,
                  "refuse a task whose tool DOF count differs (as the firmware of a deployment does: 3 gripper, "
                  "1 suction)")
      ->check(CLI::Range(0, 6));
  cmd->callback([&run, opts] { run = [opts] { return runManifold(*opts); }; });
}

const CommandRegistrar kRegisterManifold(addManifoldCommand);

}  // namespace
}  // namespace ramo::cli
