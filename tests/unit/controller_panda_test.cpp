// The 7-joint Franka Panda's controllers on a kinematic plant (q <- q_target), to their
// goals: Controller<Suction7Dims> on config/tasks/suction_panda.yaml (use case B) from the
// scenario's start and from perturbed starts, Controller<Gripper7Dims> on
// config/tasks/gripper_panda.yaml (use case A) where the build compiles it. Redundancy is
// resolved by the QP's mu |qd|^2 only (docs/panda.md): the tests also report how far the
// elbow's self-motion (joint 3) drifts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>

#include "../support/robots.hpp"
#include "ramo/config/task_loader.hpp"
#include "ramo/core/controller/controller.hpp"

namespace ramo {
namespace {

using D = Suction7Dims;
using VecJ = Eigen::Matrix<double, 7, 1>;

/// The start of B_panda_suction_bin.yaml: its IK solution of initial.tool_position from its
/// seed (the drives' first positions in that scenario's signals.csv), rad.
VecJ scenarioStart() {
  VecJ q;
  q << -0.075489, -0.772881, -0.557698, -1.948785, -0.395929, 1.280347, -0.614605;
  return q;
}

struct PandaRun {
  bool reached = false;
  double t = 0.0;
  bool fallback = false;
  bool within_limits = true;
  double max_velocity_ratio = 0.0;
  double position_error = 0.0, orientation_error = 0.0;
  VecJ q_end = VecJ::Zero();
};

template <class Dims>
PandaRun run(const config::Task<Dims>& task, const VecJ& q0, const Pose& object, double t_max) {
  static_assert(Dims::kJoints == 7);
  using Ctl = Controller<Dims>;
  auto ctl = std::make_unique<Ctl>();
  PandaRun r;
  EXPECT_EQ(ctl->configure(task.chain, task.model, task.deformation, task.manifold, task.config), ControllerStatus::kOk);
  typename Ctl::Inputs in;
  typename Ctl::Outputs out;
  in.q = q0;
  in.qd.setZero();
  in.object = object;
  EXPECT_EQ(ctl->start(in), ControllerStatus::kOk);
  const Chain<7>& chain = task.chain;
  double held = 0.0;
  for (int k = 1; k * task.config.dt <= t_max; ++k) {
    in.t = k * task.config.dt;
    ctl->step(in, out);
    r.fallback = r.fallback || out.fallback;
    for (int j = 0; j < 7; ++j) {
      r.max_velocity_ratio = std::max(r.max_velocity_ratio, std::abs(out.qd_cmd[j]) / chain.velocity_limit[j]);
      if (out.q_target[j] < chain.lower[j] - 1e-9 || out.q_target[j] > chain.upper[j] + 1e-9) r.within_limits = false;
    }
    in.q = out.q_target;
    in.qd = out.qd_cmd;
    held = out.goal_reached ? held + task.config.dt : 0.0;
    if (held >= 0.2) {
      r.reached = true;
      r.t = in.t;
      break;
    }
  }
  r.position_error = out.goal_position_error;
  r.orientation_error = out.goal_orientation_error;
  r.q_end = in.q;
  return r;
}

void expectGoal(const PandaRun& r, const std::string& what) {
  EXPECT_TRUE(r.reached) << what << ": position error " << r.position_error << " m, orientation " << r.orientation_error;
  EXPECT_LE(r.position_error, 1e-3) << what;
  EXPECT_LE(r.orientation_error, 0.01) << what;
  EXPECT_FALSE(r.fallback) << what;
  EXPECT_TRUE(r.within_limits) << what;
  EXPECT_LE(r.max_velocity_ratio, 1.0 + 1e-9) << what;
}

TEST(ControllerPanda, ShippedSuctionTaskReachesItsGoalFromTheScenarioStart) {
  const auto task = config::loadTask<D>(test::sourcePath("config/tasks/suction_panda.yaml"));
  const VecJ q0 = scenarioStart();
  const PandaRun r = run(*task, q0, task->object_pose, 12.0);
  expectGoal(r, "scenario start");
  EXPECT_LE(r.t, 11.5);
  std::printf("Panda B, kinematic plant: goal at %.3f s; joint 3 (elbow self-motion) %+.3f rad, joints moved |dq| %.3f rad\n",
              r.t, r.q_end[2] - q0[2], (r.q_end - q0).norm());
}

TEST(ControllerPanda, PerturbedStartsAndObjectPlacesReachTheGoal) {
  const auto task = config::loadTask<D>(test::sourcePath("config/tasks/suction_panda.yaml"));
  std::mt19937_64 rng(18);
  std::uniform_real_distribution<double> dq(-0.15, 0.15), dp(-0.05, 0.05);
  double worst_drift = 0.0;
  for (int trial = 0; trial < 10; ++trial) {
    VecJ q0 = scenarioStart();
    for (int j = 0; j < 7; ++j) q0[j] += dq(rng);
    Pose object = task->object_pose;
    object.p += Vec3(dp(rng), dp(rng), 0.0);
    const PandaRun r = run(*task, q0, object, 15.0);
    expectGoal(r, "trial " + std::to_string(trial));
    worst_drift = std::max(worst_drift, std::abs(r.q_end[2] - q0[2]));
  }
  std::printf("Panda B, 10 perturbed starts: largest joint-3 drift %.3f rad\n", worst_drift);
}

TEST(ControllerPanda, TheRestPostureTakesTheSelfMotion) {
  // robot.rest_posture (the task's: the scenario's start) against the regularisation alone:
  // the same goal in the same time (the row acts only along the joint direction the task
  // leaves free), with less self-motion (joint 3, the elbow's) on the way.
  const auto task = config::loadTask<D>(test::sourcePath("config/tasks/suction_panda.yaml"));
  ASSERT_TRUE(task->config.has_rest_posture);
  auto free = config::loadTask<D>(test::sourcePath("config/tasks/suction_panda.yaml"));
  free->config.has_rest_posture = false;
  const VecJ q0 = scenarioStart();
  const PandaRun with = run(*task, q0, task->object_pose, 12.0);
  const PandaRun without = run(*free, q0, free->object_pose, 12.0);
  expectGoal(with, "with the rest posture");
  expectGoal(without, "without");
  std::printf("Panda B: joint 3 %+.3f rad with the rest posture, %+.3f without; goal %.3f / %.3f s\n",
              with.q_end[2] - q0[2], without.q_end[2] - q0[2], with.t, without.t);
  EXPECT_NEAR(with.t, without.t, 0.01 * without.t);
  EXPECT_LT(std::abs(with.q_end[2] - q0[2]), std::abs(without.q_end[2] - q0[2]) - 0.02);
  // The row changes the command only along the free direction: it exists, and it acts.
  EXPECT_NE(with.q_end, without.q_end);
}

#if RAMO_HAS_GRIPPER7
TEST(ControllerPanda, ShippedGripperTaskReachesItsGoalFromTheScenarioStart) {
  const auto task = config::loadTask<Gripper7Dims>(test::sourcePath("config/tasks/gripper_panda.yaml"));
  VecJ q0;  // A0_panda_gripper_cylinder.yaml's start, as scenarioStart() for B
  q0 << 0.380313, 0.403916, 0.827331, -1.708897, -0.948845, 0.482635, 0.998100;
  const PandaRun r = run(*task, q0, task->object_pose, 12.0);
  expectGoal(r, "gripper, scenario start");
  EXPECT_LE(r.t, 11.0);
  std::printf("Panda A, kinematic plant: goal at %.3f s; joint 3 %+.3f rad, |dq| %.3f rad\n", r.t, r.q_end[2] - q0[2],
              (r.q_end - q0).norm());
}
#endif

}  // namespace
}  // namespace ramo
