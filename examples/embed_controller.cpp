// Embedding Controller<D> in your own control loop (quoted in README.md): load a task,
// configure and start the controller, then step it every cycle. The "robot" here is a
// kinematic plant whose joints reach each target exactly (q <- q_target). Exit 0 when the
// goal is reached without a single fallback command, 1 otherwise, 2 on a bad task file.
#include <cstdio>
#include <memory>

#include "ramo/config/task_loader.hpp"
#include "ramo/core/controller/controller.hpp"

int main(int argc, char** argv) try {
  using D = ramo::SuctionDims;  // the deployment: 6 joints, a suction cup (ramo/core/dims.hpp)
  auto task = ramo::config::loadTask<D>(argc > 1 ? argv[1] : "config/tasks/suction_sphere.yaml");
  auto ctl = std::make_unique<ramo::Controller<D>>();  // a few hundred KB: keep it off the stack
  if (ctl->configure(task->chain, task->model, task->deformation, task->manifold, task->config) !=
      ramo::ControllerStatus::kOk) return 2;
  ramo::ControllerInputs<D> in;
  ramo::ControllerOutputs<D> out;
  in.q << 0.3, -1.9, 1.9, -1.571, -1.571, 0.0;  // measured joint positions, rad
  in.object = task->object_pose;                // from perception, base frame
  if (ctl->start(in) != ramo::ControllerStatus::kOk) return 2;
  for (int k = 1; k <= 20000; ++k) {  // your loop, one pass every task->config.dt seconds
    in.t = k * task->config.dt;
    ctl->step(in, out);  // allocation-free, bounded
    if (out.fallback) {
      std::printf("cycle %d: fallback (safe stop)\n", k);
      return 1;
    }
    in.q = out.q_target;  // to the drives; read the measured q and qd back here
    in.qd = out.qd_cmd;
    if (out.goal_reached) {
      std::printf("goal reached in %d cycles (%.3f s)\n", k, in.t);
      return 0;
    }
  }
  std::printf("goal not reached in 20000 cycles\n");
  return 1;
} catch (const std::exception& e) {  // the loaders throw config::ConfigError ("file:line: what")
  std::fprintf(stderr, "%s\n", e.what());
  return 2;
}
