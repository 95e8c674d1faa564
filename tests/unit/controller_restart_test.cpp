// Restarting a task is exact. start() from the same inputs gives bit-identical cycles after a
// discarded step, and Controller<D>::State (state() / setState()) carries everything a cycle
// hands to the next: a restored state replays the same commands bit for bit, on the same
// controller and on a fresh one configured alike. The firmware's two warm-up steps ("save,
// step, restore": firmware/src/application.cpp, supervisor.cpp) rely on both.
#include <gtest/gtest.h>

#include <functional>
#include <vector>

#include "../support/controller_scene.hpp"

namespace ramo {
namespace {

using Ctl = test::SuctionController;

TEST(ControllerRestart, StartAfterAWarmUpStepGivesBitIdenticalCycles) {
  auto once = test::makeBinScene(5000);
  auto warmed = test::makeBinScene(5000);
  Ctl::Outputs discarded;
  warmed.controller->step(warmed.start, discarded);
  ASSERT_GT(discarded.chi[0], 0.0) << "the warm-up step must really move the task on";
  ASSERT_EQ(warmed.controller->start(warmed.start), ControllerStatus::kOk);

  auto in_a = once.start;
  auto in_b = warmed.start;
  Ctl::Outputs a, b;
  const double dt = once.controller->config().dt;
  for (int k = 0; k < 200; ++k) {
    in_a.t = in_b.t = k * dt;
    once.controller->step(in_a, a);
    warmed.controller->step(in_b, b);
    ASSERT_EQ(a.qd_cmd, b.qd_cmd) << "cycle " << k;
    ASSERT_EQ(a.chi, b.chi) << "cycle " << k;
    ASSERT_EQ(a.qp_iterations, b.qp_iterations) << "cycle " << k;
    in_a.q = a.q_target;
    in_a.qd = a.qd_cmd;
    in_b.q = b.q_target;
    in_b.qd = b.qd_cmd;
  }
  EXPECT_GT(a.chi[0], 0.0);
}

// One closed-loop cycle k: `prepare` sets what the scene changes (time, moving obstacles).
using Prepare = std::function<void(int k, Ctl& c, Ctl::Inputs& in)>;

void closedLoopCycle(int k, Ctl& c, Ctl::Inputs& in, Ctl::Outputs& out, const Prepare& prepare) {
  prepare(k, c, in);
  c.step(in, out);
  in.q = out.q_target;
  in.qd = out.qd_cmd;
}

// 60 cycles, save the state, 30 cycles; then the state restored on `c` and on `fresh` (never
// stepped) must give the same 30 commands bit for bit. Fails if any carried member is left
// out of State (the first cycle after the restore differs: checked by removing R_0 from it).
void expectStateReplaysExactly(Ctl& c, Ctl& fresh, Ctl::Inputs in, const Prepare& prepare) {
  Ctl::Outputs out;
  for (int k = 0; k < 60; ++k) closedLoopCycle(k, c, in, out, prepare);
  const Ctl::State saved = c.state();
  const Ctl::Inputs in_saved = in;
  std::vector<Ctl::VecJ> first;
  std::vector<int> iterations;
  for (int k = 60; k < 90; ++k) {
    closedLoopCycle(k, c, in, out, prepare);
    first.push_back(out.qd_cmd);
    iterations.push_back(out.qp_iterations);
  }
  ASSERT_GT(first.back().norm(), 1e-3) << "the arm must be moving when the state is taken";
  for (Ctl* target : {&c, &fresh}) {
    target->setState(saved);
    in = in_saved;
    for (int k = 60; k < 90; ++k) {
      closedLoopCycle(k, *target, in, out, prepare);
      const auto i = static_cast<std::size_t>(k - 60);
      ASSERT_TRUE(out.qd_cmd == first[i]) << (target == &c ? "same" : "fresh") << " controller, cycle " << k;
      ASSERT_EQ(out.qp_iterations, iterations[i]) << "cycle " << k;
    }
  }
}

TEST(ControllerRestart, StateRestoredInTheBinSceneReplaysBitForBit) {
  auto scene = test::makeBinScene(5000);
  auto other = test::makeBinScene(5000);  // a second controller, started alike, never stepped
  const double dt = scene.controller->config().dt;
  expectStateReplaysExactly(*scene.controller, *other.controller, scene.start, [dt](int k, Ctl&, Ctl::Inputs& in) { in.t = k * dt; });
}

TEST(ControllerRestart, StateRestoredWithAMovingObstacleReplaysBitForBit) {
  auto c = test::makeSuctionController();
  auto fresh = test::makeSuctionController();
  const auto q = test::nominalQ();
  Ctl::Inputs in;
  in.q = q;
  in.object = test::objectBelowTool(c->chain(), q, Vec3::Zero(), 0.0);
  in.object_known = true;
  ASSERT_EQ(c->start(in), ControllerStatus::kOk);
  collision::ConvexObstacle obstacle;
  obstacle.shape = collision::ConvexShape::kSphere;
  obstacle.radius = 0.04;
  in.obstacles = &obstacle;
  in.obstacle_count = 1;
  const double dt = c->config().dt;
  // A sphere sweeping past 12 cm ahead of the tool: the distance tracks and rates matter.
  expectStateReplaysExactly(*c, *fresh, in, [dt, &obstacle](int k, Ctl& ctl, Ctl::Inputs& x) {
    x.t = k * dt;
    ChainData<6> kin;
    forwardKinematics(ctl.chain(), kin, x.q);
    obstacle.pose.p = kin.tool.p + kin.tool.R.col(2) * 0.12 + Vec3(0.1 - 0.002 * k, 0.0, 0.0);
  });
}

}  // namespace
}  // namespace ramo
