// The RAMo controller on a kinematic plant (q_{k+1} = q_k + qd_cmd dt): reaching the
// manifold, avoiding obstacles, reacting to a moving obstacle, the skin, the safe
// fallback, and every constraint row's Jacobian against finite differences.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include "../support/controller_fixture.hpp"
#include "../support/reduced_work.hpp"

namespace ramo {
namespace {

using test::SuctionController;
using Inputs = SuctionController::Inputs;
using Outputs = SuctionController::Outputs;
using VecJ = SuctionController::VecJ;

struct RunResult {
  bool reached = false;
  double t = 0.0;
  double min_clearance = 1e9;  // over the tool hull against the given obstacles
  double max_joint_velocity_ratio = 0.0;
  bool within_joint_limits = true;
  bool any_fallback = false;
  double max_deformation = 0.0;  // largest |[chi_N, chi_B]| seen
  Outputs last;
};

/// Runs the controller on the kinematic plant until the goal has been held for 0.2 s.
template <class Hook>
RunResult run(SuctionController& c, Inputs in, double t_max, Hook&& hook) {
  RunResult r;
  const auto& cfg = c.config();
  const auto& chain = c.chain();
  Outputs out;
  double held = 0.0;
  ChainData<6> kin;
  for (double t = 0.0; t < t_max; t += cfg.dt) {
    in.t = t;
    hook(t, in);
    c.step(in, out);
    r.any_fallback = r.any_fallback || out.fallback;
    r.max_deformation = std::max(r.max_deformation, out.chi.segment<10>(SuctionController::kIdxN).norm());
    for (int j = 0; j < 6; ++j) {
      r.max_joint_velocity_ratio = std::max(r.max_joint_velocity_ratio, std::abs(out.qd_cmd[j]) / chain.velocity_limit[j]);
    }
    in.qd = out.qd_cmd;
    in.q = out.q_target;
    for (int j = 0; j < 6; ++j) {
      if (in.q[j] < chain.lower[j] - 1e-9 || in.q[j] > chain.upper[j] + 1e-9) r.within_joint_limits = false;
    }
    // Clearance of the tool hull at the new configuration against the obstacles.
    forwardKinematics(chain, kin, in.q);
    for (int i = 0; i < cfg.tool_hull.count; ++i) {
      collision::WorldSphere ws{kin.tool * cfg.tool_hull.spheres[static_cast<std::size_t>(i)].centre,
                                cfg.tool_hull.spheres[static_cast<std::size_t>(i)].radius};
      for (int o = 0; o < in.obstacle_count; ++o) {
        collision::Proximity p;
        if (collision::distance(ws, in.obstacles[o], 1.0, p)) r.min_clearance = std::min(r.min_clearance, p.distance);
      }
    }
    r.last = out;
    if (std::getenv("RAMO_TRACE") != nullptr && static_cast<int>(t / cfg.dt) % 100 == 0) {
      std::printf("t %.2f s %.3f sd %.3f vs %.3f tool %.3f traj %.3f rows %d/%d N %.3f B %.3f am %.3f %.3f track %.4f st %d it %d\n", t,
                  out.chi[0], out.chi_dot[0], out.v_s, out.min_tool_distance, out.min_traj_distance, out.distance_rows,
                  out.distance_candidates, out.chi.segment<5>(5).norm(), out.chi.segment<5>(10).norm(), out.chi[15],
                  out.chi[16], out.tracking_error, static_cast<int>(out.qp_status), out.qp_iterations);
    }
    held = out.goal_reached ? held + cfg.dt : 0.0;
    if (held >= 0.2) {
      r.reached = true;
      r.t = t;
      break;
    }
  }
  return r;
}

/// A sphere of radius r at `centre` as 400 points (a Fibonacci sphere, ~5 mm apart for r = 3 cm).
void fibonacciSphere(const Vec3& centre, double r, std::vector<Vec3>& pts) {
  pts.resize(400);
  for (int i = 0; i < 400; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / 400.0, phi = 2.399963229728653 * i, rho = std::sqrt(1.0 - z * z);
    pts[static_cast<std::size_t>(i)] = centre + r * Vec3(rho * std::cos(phi), rho * std::sin(phi), z);
  }
}

RunResult run(SuctionController& c, const Inputs& in, double t_max) {
  return run(c, in, t_max, [](double, Inputs&) {});
}

Inputs startInputs(const SuctionController& c, const VecJ& q, const Pose& object) {
  (void)c;
  Inputs in;
  in.q = q;
  in.qd.setZero();
  in.object = object;
  return in;
}

TEST(Controller, ReachesTheManifoldFromRandomStarts) {
  auto c = test::makeSuctionController();
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> dq(-0.25, 0.25), dp(-0.08, 0.08), yaw(-3.0, 3.0);
  int reached = 0;
  // Under asan / qemu (test::kReducedWork) the first 25 starts of the same seeded sequence,
  // each a full 12 s approach with every check below; the release build still runs all 100.
  constexpr int kTrials = test::fullOrReduced(100, 25);
  for (int trial = 0; trial < kTrials; ++trial) {
    VecJ q = test::nominalQ();
    for (int j = 0; j < 6; ++j) q[j] += dq(rng);
    const Pose object = test::objectBelowTool(c->chain(), q, Vec3(dp(rng), dp(rng), 0.5 * dp(rng)), yaw(rng));
    Inputs in = startInputs(*c, q, object);
    ASSERT_EQ(c->start(in), ControllerStatus::kOk);
    const RunResult r = run(*c, in, 12.0);
    EXPECT_TRUE(r.reached) << "trial " << trial << " position error " << r.last.goal_position_error
                           << " orientation error " << r.last.goal_orientation_error << " s " << r.last.chi[0];
    EXPECT_LE(r.last.goal_position_error, 1e-3) << "trial " << trial;
    EXPECT_LE(r.last.goal_orientation_error, 0.01) << "trial " << trial;
    EXPECT_TRUE(r.within_joint_limits) << "trial " << trial;
    EXPECT_LE(r.max_joint_velocity_ratio, 1.0 + 1e-9) << "trial " << trial;
    EXPECT_FALSE(r.any_fallback) << "trial " << trial;
    // The final chi_am is inside the manifold bounds.
    const auto am = r.last.chi.segment<3>(SuctionController::kIdxAm);
    EXPECT_TRUE(manifold::insideBounds(c->manifold(), SuctionController::ChiAm(am), 1e-6)) << "trial " << trial;
    reached += r.reached ? 1 : 0;
  }
  EXPECT_EQ(reached, kTrials);
}

TEST(Controller, AvoidsAStaticSphereOnThePathAndStillReachesTheGoal) {
  auto c = test::makeSuctionController();
  const VecJ q = test::nominalQ();
  const Pose object = test::objectBelowTool(c->chain(), q, Vec3::Zero(), 0.0);
  Inputs in = startInputs(*c, q, object);
  ASSERT_EQ(c->start(in), ControllerStatus::kOk);
  // Nominal path without obstacle, to place the obstacle on it.
  Pose mid;
  c->trajectoryAt(0.2, mid);
  collision::ConvexObstacle obstacle;
  obstacle.shape = collision::ConvexShape::kSphere;
  obstacle.radius = 0.03;
  obstacle.pose.p = mid.p + Vec3(0.03, 0.0, 0.0);  // 3 cm beside the nominal path: it blocks it
  in.obstacles = &obstacle;
  in.obstacle_count = 1;
  const RunResult r = run(*c, in, 20.0);
  EXPECT_TRUE(r.reached) << "position error " << r.last.goal_position_error << " s " << r.last.chi[0];
  EXPECT_GE(r.min_clearance, c->config().d_th - 0.002);
  // The path had to bend (deformation amplitudes were used) and straightens again.
  EXPECT_GT(r.max_deformation, 0.01);
  EXPECT_LT(r.last.chi.segment<10>(SuctionController::kIdxN).norm(), 0.5 * r.max_deformation);
}

TEST(Controller, MovingObstacleOnTheToolHoldsTheApproachThenItResumes) {
  auto c = test::makeSuctionController();
  const VecJ q = test::nominalQ();
  const Pose object = test::objectBelowTool(c->chain(), q, Vec3::Zero(), 0.0);
  Inputs in = startInputs(*c, q, object);
  ASSERT_EQ(c->start(in), ControllerStatus::kOk);
  collision::ConvexObstacle obstacle;
  obstacle.shape = collision::ConvexShape::kSphere;
  obstacle.radius = 0.04;
  obstacle.pose.p = Vec3(5, 5, 5);  // far away
  in.obstacles = &obstacle;
  in.obstacle_count = 1;
  double sdot_blocked = 1e9, s_at_block = -1, s_before = -1;
  ChainData<6> kin;
  Outputs out;
  auto hook = [&](double t, Inputs& x) {
    if (t >= 1.0 && t < 3.0) {
      // Moves onto the tool: it stays just below the cup, on the approach direction.
      forwardKinematics(c->chain(), kin, x.q);
      obstacle.pose.p = kin.tool.p + kin.tool.R.col(2) * 0.075;  // 1 cm inside d_th of the cup
    } else if (t >= 3.0) {
      obstacle.pose.p = Vec3(5, 5, 5);
    }
  };
  // Drive the run by hand to watch sdot.
  const auto& cfg = c->config();
  bool reached = false;
  for (double t = 0.0; t < 20.0 && !reached; t += cfg.dt) {
    in.t = t;
    hook(t, in);
    c->step(in, out);
    if (std::abs(t - 0.99) < 0.5 * cfg.dt) s_before = out.chi[0];
    if (t > 1.5 && t < 2.9) sdot_blocked = std::min(sdot_blocked, std::abs(out.chi_dot[0]));
    if (std::abs(t - 2.9) < 0.5 * cfg.dt) s_at_block = out.chi[0];
    in.q = out.q_target;
    in.qd = out.qd_cmd;
    reached = out.goal_reached && t > 3.0;
  }
  // While blocked, s advanced far less than the profile wanted (v_max 0.3/s over 1.9 s = 0.57):
  // the hull rows slow sdot (or drive it back) instead of letting the cup run into it.
  EXPECT_LT(s_at_block - s_before, 0.5 * 0.3 * 1.9) << "s went from " << s_before << " to " << s_at_block;
  EXPECT_LT(sdot_blocked, 0.05);
  EXPECT_TRUE(reached) << "approach did not resume; s " << out.chi[0] << " err " << out.goal_position_error;
}

TEST(Controller, ObstacleClosingOnTheToolMakesThePathRunBackAndStaticOnesDoNot) {
  // A 3 cm sphere seen as a point cloud (30 Hz frames, stamped) beside the tool: at rest for
  // 0.5 s, then coming at the tool at 0.15 m/s across the approach. At rest it must not make
  // the approach retreat (its apparent rate is 0); closing, s must run back (docs/controller.md
  // "Retreat") and the hull must stay out of contact.
  auto c = test::makeSuctionController();
  const auto& cfg = c->config();
  const VecJ q = test::nominalQ();
  Inputs in = startInputs(*c, q, test::objectBelowTool(c->chain(), q, Vec3::Zero(), 0.0));
  ASSERT_EQ(c->start(in), ControllerStatus::kOk);
  Outputs out;
  ChainData<6> kin;
  for (int k = 0; k < 250; ++k) {  // 1 s: the approach runs
    in.t = k * cfg.dt;
    c->step(in, out);
    in.q = out.q_target;
    in.qd = out.qd_cmd;
  }
  ASSERT_GT(out.chi_dot[0], 0.1);
  forwardKinematics(c->chain(), kin, in.q);
  const Vec3 side = kin.tool.R.col(0), aim = kin.tool * Vec3(0, 0, -0.07);  // the second hull sphere
  const double r_obs = 0.03;
  auto cloud = std::make_unique<collision::CloudIndex<SuctionDims::kCloudCapacity>>();
  std::vector<Vec3> pts(400);
  double min_clearance = 1e9, min_sdot_static = 1e9, min_sdot_closing = 1e9;
  Vec3 centre = aim + side * 0.16;
  const double t0 = in.t;
  for (int k = 0; k < 500; ++k) {  // 2 s at 4 ms
    in.t = t0 + k * cfg.dt;
    const double t = in.t - t0;
    if (t > 0.5) centre = aim + side * std::max(0.16 - 0.15 * (t - 0.5), 0.0);
    if (k % 8 == 0) {  // a frame every 32 ms, a Fibonacci sphere of 400 samples (5 mm apart)
      fibonacciSphere(centre, r_obs, pts);
      ASSERT_EQ(cloud->build(pts.data(), 400), collision::CloudBuildStatus::kOk);
      cloud->setStamp(static_cast<std::uint64_t>(std::llround(in.t * 1e9)));
    }
    in.cloud = cloud.get();
    c->step(in, out);
    (t < 0.5 ? min_sdot_static : min_sdot_closing) = std::min(t < 0.5 ? min_sdot_static : min_sdot_closing, out.chi_dot[0]);
    in.q = out.q_target;
    in.qd = out.qd_cmd;
    forwardKinematics(c->chain(), kin, in.q);
    for (int h = 0; h < cfg.tool_hull.count; ++h) {
      const auto& sp = cfg.tool_hull.spheres[static_cast<std::size_t>(h)];
      min_clearance = std::min(min_clearance, (kin.tool * sp.centre - centre).norm() - sp.radius - r_obs);
    }
  }
  EXPECT_GE(min_sdot_static, 0.0) << "a static obstacle made the path run back";
  EXPECT_LT(min_sdot_closing, -0.05) << "the path did not run back from the closing obstacle";
  EXPECT_GT(min_clearance, 0.0) << "the hull touched the obstacle";
  std::printf("closing at 0.15 m/s: sdot down to %.3f /s, clearance down to %.4f m\n", min_sdot_closing, min_clearance);
}

/// Spheres along the UR10e's forearm tube (body 3), as config/robots/ur10e.spheres.yaml has them.
void addForearmHull(SuctionController::Config& cfg) {
  for (int i = 0; i < 9; ++i) ASSERT_TRUE(cfg.link_hull.push_back({3, Vec3(-0.0714 * i, 0.0, 0.045), 0.06}));
}

TEST(Controller, LinkHullKeepsTheForearmOffAnObstacleClosingOnIt) {
  // A 3 cm sphere seen as a 30 Hz point cloud comes at the middle of the forearm from the side
  // at 0.15 m/s and stops where the forearm was, far from the tool. Without the link hull
  // nothing sees it and it goes into the forearm; with it the forearm gives way (issue 18).
  for (const bool with_hull : {false, true}) {
    SCOPED_TRACE(with_hull ? "with the link hull" : "without the link hull");
    auto cfg = test::suctionConfig();
    if (with_hull) addForearmHull(cfg);
    auto c = test::makeSuctionController(cfg);
    const VecJ q = test::nominalQ();
    Inputs in = startInputs(*c, q, test::objectBelowTool(c->chain(), q, Vec3::Zero(), 0.0));
    ASSERT_EQ(c->start(in), ControllerStatus::kOk);
    Outputs out;
    ChainData<6> kin;
    for (int k = 0; k < 50; ++k) {  // 0.2 s: the approach starts
      in.t = k * cfg.dt;
      c->step(in, out);
      in.q = out.q_target;
      in.qd = out.qd_cmd;
    }
    forwardKinematics(c->chain(), kin, in.q);
    const Vec3 aim = kin.body[3] * Vec3(-0.2858, 0.0, 0.045), side = kin.body[3].R.col(1);
    const double r_obs = 0.03;
    auto cloud = std::make_unique<collision::CloudIndex<SuctionDims::kCloudCapacity>>();
    std::vector<Vec3> pts;
    double min_clearance = 1e9;
    int closest_body = -1;
    Vec3 centre;
    const double t0 = in.t;
    for (int k = 0; k < 500; ++k) {  // 2 s
      in.t = t0 + k * cfg.dt;
      centre = aim + side * std::max(0.22 - 0.15 * (in.t - t0), 0.0);
      if (k % 8 == 0) {
        fibonacciSphere(centre, r_obs, pts);
        ASSERT_EQ(cloud->build(pts.data(), 400), collision::CloudBuildStatus::kOk);
        cloud->setStamp(static_cast<std::uint64_t>(std::llround(in.t * 1e9)));
      }
      in.cloud = cloud.get();
      c->step(in, out);
      ASSERT_FALSE(out.fallback);
      if (out.closest_link_body >= 0) closest_body = out.closest_link_body;
      in.q = out.q_target;
      in.qd = out.qd_cmd;
      forwardKinematics(c->chain(), kin, in.q);
      for (int i = 0; i < 9; ++i) {  // the forearm tube, whether the controller sees it or not
        min_clearance = std::min(min_clearance, (kin.body[3] * Vec3(-0.0714 * i, 0.0, 0.045) - centre).norm() - 0.06 - r_obs);
      }
    }
    std::printf("%s: forearm clearance down to %.4f m\n", with_hull ? "link hull" : "no link hull", min_clearance);
    if (with_hull) {
      EXPECT_GT(min_clearance, 0.0) << "the forearm touched the obstacle";
      EXPECT_EQ(closest_body, 3) << "the nearest link sphere is the forearm's";
    } else {
      EXPECT_LT(min_clearance, 0.0) << "the obstacle should reach the forearm when nothing sees it (the test's premise)";
      EXPECT_EQ(closest_body, -1);
    }
  }
}

TEST(Controller, SelfCollisionPairKeepsTheToolOffABulgeOfTheShoulder) {
  // A 4 cm sphere fixed to the shoulder (body 1: it turns with the base joint only), placed
  // at start on the tool's path (f at s = 0.2, 1 cm aside; nearer the goal the tool's 15 cm
  // shaft would reach it at the goal): with the pair (bulge, tool hull) the tool goes round
  // it, without it the tool passes through. Both sides move with the joints, so the row is
  // n' (J_bulge - J_tool).
  for (const bool with_pair : {false, true}) {
    SCOPED_TRACE(with_pair ? "with the pair" : "without the pair");
    auto probe = test::makeSuctionController();
    const VecJ q = test::nominalQ();
    Inputs in = startInputs(*probe, q, test::objectBelowTool(probe->chain(), q, Vec3::Zero(), 0.0));
    ASSERT_EQ(probe->start(in), ControllerStatus::kOk);
    Pose on_path;
    probe->trajectoryAt(0.2, on_path);
    ChainData<6> kin;
    forwardKinematics(probe->chain(), kin, q);
    auto cfg = test::suctionConfig();
    const Vec3 bulge_world = on_path.p + Vec3(0.01, 0.0, 0.0);
    ASSERT_TRUE(cfg.link_hull.push_back({1, kin.body[1].inverse() * bulge_world, 0.04}));
    if (with_pair) {
      for (int t = 0; t < cfg.tool_hull.count; ++t) ASSERT_TRUE(cfg.self_pairs.push_back({0, 1 + t}));
    }
    auto c = test::makeSuctionController(cfg);
    ASSERT_EQ(c->start(in), ControllerStatus::kOk);
    double min_self = 1e9, min_reported = 1e9;
    const RunResult r = run(*c, in, 15.0, [&](double, Inputs& x) {
      forwardKinematics(c->chain(), kin, x.q);
      const Vec3 b = kin.body[1] * cfg.link_hull[0].centre;
      for (int t = 0; t < cfg.tool_hull.count; ++t) {
        const auto& sp = cfg.tool_hull.spheres[static_cast<std::size_t>(t)];
        min_self = std::min(min_self, (kin.tool * sp.centre - b).norm() - sp.radius - 0.04);
      }
    });
    min_reported = r.last.min_self_distance;
    std::printf("%s: tool to the bulge down to %.4f m, reached %d, at the end %.4f m, goal error %.4f m\n",
                with_pair ? "pair" : "no pair", min_self, r.reached, r.last.min_self_distance, r.last.goal_position_error);
    if (with_pair) {
      EXPECT_GT(min_self, 0.0) << "the tool went into the bulge";
      EXPECT_TRUE(std::isfinite(min_reported)) << "the pair's distance is reported while within reach";
      EXPECT_TRUE(r.reached) << "s " << r.last.chi[0];
    } else {
      EXPECT_LT(min_self, 0.0) << "the tool's path should pass through the bulge (the test's premise)";
    }
  }
}

TEST(Controller, StartRefusesArmSpheresThatOverlapAndConfigureChecksThem) {
  const VecJ q = test::nominalQ();
  auto probe = test::makeSuctionController();
  ChainData<6> kin;
  forwardKinematics(probe->chain(), kin, q);
  auto cfg = test::suctionConfig();
  // A sphere on the upper arm where the tool hull's first sphere is now.
  ASSERT_TRUE(cfg.link_hull.push_back({2, kin.body[2].inverse() * (kin.tool * cfg.tool_hull.spheres[0].centre), 0.03}));
  ASSERT_TRUE(cfg.self_pairs.push_back({0, 1}));
  auto c = test::makeSuctionController(cfg);
  Inputs in = startInputs(*c, q, test::objectBelowTool(c->chain(), q, Vec3::Zero(), 0.0));
  EXPECT_EQ(c->start(in), ControllerStatus::kSelfCollision);
  // configure(): a pair past the spheres, a pair of one sphere, a sphere on the base or with no radius.
  SuctionController bad;
  static const SuctionController::Model model = test::syntheticModel();
  auto check = [&](const SuctionController::Config& x) {
    return bad.configure(test::suctionChain(), model, traj::LocalDeformation<5>::evenlySpaced(), test::sphereManifold(), x);
  };
  EXPECT_EQ(check(cfg), ControllerStatus::kOk);
  auto x = cfg;
  x.self_pairs[0] = {0, 5};  // 1 link + 4 tool spheres: index 5 is past them
  EXPECT_EQ(check(x), ControllerStatus::kBadConfig);
  x = cfg;
  x.self_pairs[0] = {1, 1};
  EXPECT_EQ(check(x), ControllerStatus::kBadConfig);
  x = cfg;
  x.link_hull[0].body = 0;
  EXPECT_EQ(check(x), ControllerStatus::kBadConfig);
  x = cfg;
  x.link_hull[0].radius = 0.0;
  EXPECT_EQ(check(x), ControllerStatus::kBadConfig);
}

/// The suction controller with one skin cell on the last link (sensing along the tool's -x),
/// started and stepped until the approach runs at full path speed.
struct SkinRig {
  SuctionController::Config cfg = test::suctionConfig();
  std::unique_ptr<SuctionController> c;
  Inputs in;
  Outputs out;
  ChainData<6> kin;
  SkinRig() {
    cfg.skin_count = 1;
    cfg.skin[0].body = 6;
    cfg.skin[0].offset.R = so3::rotY(-1.5707963267948966);
    cfg.skin[0].influence = 0.15;
    cfg.skin[0].stop_distance = 0.05;
    c = test::makeSuctionController(cfg);
    const VecJ q = test::nominalQ();
    in = startInputs(*c, q, test::objectBelowTool(c->chain(), q, Vec3::Zero(), 0.0));
    EXPECT_EQ(c->start(in), ControllerStatus::kOk);
    // Until the path speed has ramped up (the profile's acceleration phase).
    for (int k = 0; k < 3000 && !(out.chi_dot[0] > 0.5 * cfg.profile.v_max); ++k) step();
  }
  void step() {
    c->step(in, out);
    in.q = out.q_target;
    in.qd = out.qd_cmd;
    in.t += cfg.dt;
  }
  /// The cell's speed along its sensing axis (towards the person) under the last command, m/s.
  double cellSpeed() {
    forwardKinematics(c->chain(), kin, in.q);
    const Pose cell = kin.body[6] * cfg.skin[0].offset;
    Eigen::Matrix<double, 3, 6> Jv;
    pointJacobianLinear(kin, c->chain(), 6, cell.p, Jv);
    return cell.R.col(2).dot(Jv * out.qd_cmd);
  }
};

TEST(Controller, HandHeldInsideTheStopDistanceStopsTheApproachAndTheLinkRetreats) {
  SkinRig r;
  ASSERT_GT(r.out.chi_dot[0], 0.5 * r.cfg.profile.v_max) << "the approach should be running";
  // A hand held 3 cm from the cell (stop distance 5 cm), sampled at 100 Hz.
  double t_stopped = -1.0;
  const double t0 = r.in.t;
  for (int k = 0; k < 300; ++k) {
    r.in.skin[0] = {0.03, true, static_cast<double>(k % 10) * r.cfg.dt};
    r.step();
    if (t_stopped < 0.0 && r.out.chi_dot[0] <= 1e-12) t_stopped = r.in.t - t0;
    if (t_stopped >= 0.0) {
      EXPECT_LE(r.out.chi_dot[0], 1e-12) << "the approach resumed at cycle " << k;
    }
    if (k >= 50) {
      EXPECT_LT(r.cellSpeed(), -0.01) << "the link does not move away at cycle " << k;
    }
  }
  ASSERT_GE(t_stopped, 0.0) << "sdot never reached 0";
  EXPECT_LE(t_stopped, 0.05);
  EXPECT_EQ(r.out.skin_rows, 1);
  EXPECT_EQ(r.out.skin_sdot_max, 0.0);
  // A stale cell is flagged and not used, and the approach is no longer capped by it.
  r.in.skin[0] = {0.03, false};
  r.step();
  EXPECT_TRUE(r.out.faults.has(Fault::kSkinStale));
  EXPECT_EQ(r.out.skin_rows, 0);
  EXPECT_EQ(r.out.skin_sdot_max, std::numeric_limits<double>::infinity());
}

TEST(Controller, ApproachingHandIsMeasuredAndOutrunWithinTheAccelerationLimits) {
  // A hand coming along the cell's axis from 14 cm at 0.2-0.6 m/s (issue 18's range), then
  // stopping: the skin reports the distance every 10 ms, which closes by the hand's speed
  // and by the cell's own motion towards it.
  for (const double v_hand : {0.2, 0.4, 0.6}) {
    SkinRig r;
    double d = 0.14, min_d = d, max_speed = 0.0;
    const int moving = static_cast<int>(0.12 / v_hand / r.cfg.dt);  // the hand would reach 2 cm
    for (int k = 0; k < moving + 600; ++k) {
      d -= ((k < moving ? v_hand : 0.0) + r.cellSpeed()) * r.cfg.dt;
      const double sampled = k % 10 == 0 ? d : r.in.skin[0].distance;
      r.in.skin[0] = {sampled, true, static_cast<double>(k % 10) * r.cfg.dt};
      const VecJ qd_before = r.in.qd;
      r.step();
      min_d = std::min(min_d, d);
      max_speed = std::max(max_speed, r.out.person_speed);
      for (int j = 0; j < 6; ++j) {
        ASSERT_LE(std::abs(r.out.qd_cmd[j] - qd_before[j]), r.cfg.joint_acceleration[j] * r.cfg.dt * (1 + 1e-9));
      }
      if (sampled < r.cfg.skin[0].stop_distance) {  // what the cell reported
        EXPECT_LE(r.out.chi_dot[0], 1e-12) << "cycle " << k;
      }
    }
    std::printf("hand at %.1f m/s: measured up to %.3f m/s, nearest %.4f m, at rest %.4f m\n", v_hand, max_speed, min_d, d);
    EXPECT_NEAR(max_speed, v_hand, 0.1) << "the person's speed as the cell measured it";
    // The speed fed forward keeps the hand out of the stop distance but for the latency of
    // one sample; the person stopped, the link rests at the stop distance.
    EXPECT_GT(min_d, r.cfg.skin[0].stop_distance - 2e-3) << v_hand;
    EXPECT_NEAR(d, r.cfg.skin[0].stop_distance, 2e-3) << v_hand;
  }
}

TEST(Controller, NonFiniteInputIsRejectedWithASafeStop) {
  auto c = test::makeSuctionController();
  const VecJ q = test::nominalQ();
  Inputs in = startInputs(*c, q, test::objectBelowTool(c->chain(), q, Vec3::Zero(), 0.0));
  ASSERT_EQ(c->start(in), ControllerStatus::kOk);
  Outputs out;
  for (int k = 0; k < 200; ++k) {
    in.t = k * c->config().dt;
    c->step(in, out);
    in.q = out.q_target;
    in.qd = out.qd_cmd;
  }
  const VecJ moving = out.qd_cmd;
  ASSERT_GT(moving.norm(), 1e-3);
  Inputs bad = in;
  bad.object.p.x() = std::nan("");
  c->step(bad, out);
  EXPECT_TRUE(out.faults.has(Fault::kNonFiniteInput));
  EXPECT_TRUE(out.fallback);
  EXPECT_TRUE(out.qd_cmd.allFinite());
  EXPECT_TRUE(out.q_target.allFinite());
  for (int j = 0; j < 6; ++j) {
    EXPECT_LE(std::abs(out.qd_cmd[j] - moving[j]), c->config().joint_acceleration[j] * c->config().dt * (1 + 1e-9));
    EXPECT_LE(std::abs(out.qd_cmd[j]), std::abs(moving[j]) + 1e-15);
  }
  bad = in;
  bad.q[2] = std::numeric_limits<double>::infinity();
  c->step(bad, out);
  EXPECT_TRUE(out.faults.has(Fault::kNonFiniteInput));
  bad = in;
  bad.skin[0] = {std::nan(""), true};
  c->step(bad, out);
  EXPECT_FALSE(out.faults.has(Fault::kNonFiniteInput)) << "no skin cell configured: reading ignored";
}

TEST(Controller, IterationCapAndUnknownObjectGiveTheSafeFallback) {
  auto c = test::makeSuctionController();
  const VecJ q = test::nominalQ();
  Inputs in = startInputs(*c, q, test::objectBelowTool(c->chain(), q, Vec3::Zero(), 0.0));
  ASSERT_EQ(c->start(in), ControllerStatus::kOk);
  Outputs out;
  for (int k = 0; k < 100; ++k) {
    in.t = k * c->config().dt;
    c->step(in, out);
    in.q = out.q_target;
    in.qd = out.qd_cmd;
  }
  // A joint pinned at its position limit makes the optimum need at least one active-set
  // change; with a cap of 0 the solver must stop at the iteration limit.
  Inputs pinned = in;
  pinned.q[0] = c->chain().upper[0] - 1e-9;  // no room: qd_0 <= 0 becomes active
  c->solver().settings.max_iterations = 0;
  c->solver().resetWarmStart();
  c->step(pinned, out);
  EXPECT_EQ(out.qp_status, qp::QpStatus::kIterationLimit);
  if (out.fallback) {
    EXPECT_TRUE(out.faults.has(Fault::kQpIterationLimit));
    EXPECT_TRUE(out.qd_cmd.allFinite());
  }
  c->solver().settings.max_iterations = SuctionDims::kQpIterationCap;
  in.object_known = false;
  c->step(in, out);
  EXPECT_TRUE(out.faults.has(Fault::kObjectUnknown));
  EXPECT_TRUE(out.fallback);
}

TEST(Controller, StepBeforeStartIsASafeStop) {
  auto c = test::makeSuctionController();
  Inputs in;
  in.q = test::nominalQ();
  Outputs out;
  c->step(in, out);
  EXPECT_TRUE(out.faults.has(Fault::kNotStarted));
  EXPECT_TRUE(out.fallback);
  EXPECT_EQ(out.qd_cmd.norm(), 0.0);
}

TEST(Controller, ConfigureRejectsBadConfiguration) {
  SuctionController c;
  auto cfg = test::suctionConfig();
  cfg.dt = 0.0;
  EXPECT_EQ(c.configure(test::suctionChain(), test::syntheticModel(), traj::LocalDeformation<5>::evenlySpaced(),
                        test::sphereManifold(), cfg),
            ControllerStatus::kBadConfig);
  cfg = test::suctionConfig();
  cfg.skin_count = 1;
  cfg.skin[0].body = 9;
  EXPECT_EQ(c.configure(test::suctionChain(), test::syntheticModel(), traj::LocalDeformation<5>::evenlySpaced(),
                        test::sphereManifold(), cfg),
            ControllerStatus::kBadSkinCell);
}

// Every logged row satisfies de/dt = coeffs [qdot; chidot]: perturb (q, chi) along a
// random direction and difference the logged values.
TEST(Controller, EveryConstraintJacobianMatchesFiniteDifferences) {
  auto cfg = test::suctionConfig();
  cfg.record_rows = true;
  // Link spheres: the forearm tube (its rows against the box below) and one on the upper arm
  // 8 cm beside the tool at the start posture, paired with the tool hull (self rows).
  addForearmHull(cfg);
  {
    ChainData<6> kin;
    forwardKinematics(test::suctionChain(), kin, test::nominalQ());
    ASSERT_TRUE(cfg.link_hull.push_back({2, kin.body[2].inverse() * (kin.tool * Vec3(0.09, 0.0, -0.07)), 0.02}));
    for (int t = 0; t < cfg.tool_hull.count; ++t) ASSERT_TRUE(cfg.self_pairs.push_back({9, 10 + t}));
  }
  auto c = test::makeSuctionController(cfg);
  std::mt19937_64 rng(77);
  std::normal_distribution<double> n01(0.0, 1.0);
  VecJ q = test::nominalQ();
  const Pose object = test::objectBelowTool(c->chain(), q, Vec3(0.02, -0.01, 0.0), 0.4);
  Inputs in = startInputs(*c, q, object);
  ASSERT_EQ(c->start(in), ControllerStatus::kOk);
  // An obstacle near the tool and the trajectory so that distance rows exist.
  Pose mid;
  c->trajectoryAt(0.5, mid);
  collision::ConvexObstacle obs[3];
  obs[0].shape = collision::ConvexShape::kBox;
  obs[0].half_extents = Vec3(0.03, 0.04, 0.02);
  obs[0].pose.p = mid.p + Vec3(0.08, 0.02, 0.0);
  obs[0].pose.R = so3::rpy(0.2, 0.1, 0.3);
  obs[1].shape = collision::ConvexShape::kSphere;
  obs[1].radius = 0.03;
  obs[1].pose.p = Vec3(5, 5, 5);
  obs[2].shape = collision::ConvexShape::kSphere;  // beside the forearm's middle
  obs[2].radius = 0.03;
  {
    ChainData<6> kin;
    forwardKinematics(c->chain(), kin, q);
    obs[2].pose.p = kin.body[3] * Vec3(-0.2858, 0.12, 0.045);
  }
  in.obstacles = obs;
  in.obstacle_count = 3;
  Outputs out;
  // Move into a generic state first.
  for (int k = 0; k < 150; ++k) {
    in.t = k * cfg.dt;
    c->step(in, out);
    in.q = out.q_target;
    in.qd = out.qd_cmd;
  }
  // Then a sphere right beside the tool hull.
  ChainData<6> kin;
  forwardKinematics(c->chain(), kin, in.q);
  obs[1].pose.p = kin.tool * Vec3(0.075, 0.0, -0.07);
  auto chi = c->chi();
  chi.segment<10>(SuctionController::kIdxN) << 0.01, -0.02, 0.015, 0.0, 0.005, -0.01, 0.02, 0.0, -0.004, 0.01;
  chi.segment<3>(SuctionController::kIdxAm) << 0.1, -0.15, 0.3;

  const int families_wanted = 7;  // 2, 3, 4, 6 (x2), 7 (x2); 1 has no nonlinear row on a sphere
  std::array<bool, kRowFamilyCount> seen{};
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Matrix<double, SuctionController::kV, 1> dir;
    for (int i = 0; i < SuctionController::kV; ++i) dir[i] = n01(rng);
    dir[SuctionController::kJ] *= 0.1;  // keep s well inside [0, 1]
    const double h = 1e-6;
    auto evaluate = [&](double sign, SuctionController::Log& log) {
      auto copy = std::make_unique<SuctionController>(*c);
      auto x = in;
      x.q = in.q + sign * h * dir.head<6>();
      auto st = copy->state();
      st.chi = chi + sign * h * dir.tail<SuctionController::kF>();
      copy->setState(st);
      Outputs o;
      copy->step(x, o);
      log = copy->rows();
    };
    auto base = std::make_unique<SuctionController>(*c);
    {
      auto st = base->state();
      st.chi = chi;
      base->setState(st);
    }
    Outputs o0;
    base->step(in, o0);
    const auto& log0 = base->rows();
    auto plus = std::make_unique<SuctionController::Log>();
    auto minus = std::make_unique<SuctionController::Log>();
    evaluate(+1.0, *plus);
    evaluate(-1.0, *minus);
    ASSERT_EQ(plus->count, log0.count);
    ASSERT_EQ(minus->count, log0.count);
    for (int r = 0; r < log0.count; ++r) {
      const auto& row = log0.rows[static_cast<std::size_t>(r)];
      // Rows whose value is not a task expression e: the desired sdot, the sensed distance
      // and the damping's lambda^2.
      if (row.family == RowFamily::kProgress || row.family == RowFamily::kSkin || row.family == RowFamily::kDamping ||
          row.family == RowFamily::kJointLimit)
        continue;
      ASSERT_EQ(plus->rows[static_cast<std::size_t>(r)].family, row.family);
      const double fd = (plus->rows[static_cast<std::size_t>(r)].value - minus->rows[static_cast<std::size_t>(r)].value) /
                        (2 * h);
      const double an = row.coeffs.dot(dir.transpose());
      EXPECT_NEAR(fd, an, 1e-5 * (1.0 + std::abs(an))) << "row " << r << " family " << static_cast<int>(row.family);
      ASSERT_LT(static_cast<std::size_t>(row.family), seen.size());
      seen[static_cast<std::size_t>(row.family)] = true;
    }
  }
  int families = 0;
  for (bool b : seen) families += b ? 1 : 0;
  EXPECT_GE(families, families_wanted) << "not every constraint family was exercised";
  EXPECT_TRUE(seen[static_cast<std::size_t>(RowFamily::kToolDistance)]);
  EXPECT_TRUE(seen[static_cast<std::size_t>(RowFamily::kTrajDistance)]);
  EXPECT_TRUE(seen[static_cast<std::size_t>(RowFamily::kLinkDistance)]);
  EXPECT_TRUE(seen[static_cast<std::size_t>(RowFamily::kSelfDistance)]);
}

}  // namespace
}  // namespace ramo
