#pragma once
// A complete SuctionDims controller set-up built in code (no files), for the controller
// tests, the allocation test and the benchmarks: the UR10e chain with a 0.12 m suction
// tool, a PPCA model learned from five synthetic vertical-approach demonstrations in the
// object frame, a sphere (R = 0.05 m) as the allowable manifold, and a kinematic plant.
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "chains.hpp"
#include "ramo/core/controller/controller.hpp"
#include "ramo/learn/ppca.hpp"

namespace ramo::test {

using SuctionController = Controller<SuctionDims>;

/// Five demonstrations that end on top of the object (object frame): they start 0.35-0.47 m
/// above it with lateral offsets, end within 2 cm of the top and come down vertically (lateral offset decays as
/// (1 - tau)^2), minimum-jerk timing, 2 s at 100 Hz.
inline std::vector<learn::Demonstration> verticalApproachDemos() {
  std::vector<learn::Demonstration> demos;
  for (int n = 0; n < 5; ++n) {
    learn::Demonstration d;
    d.file = "synthetic_" + std::to_string(n);
    const Vec3 start(0.07 * (n - 2), 0.05 * std::sin(1.3 * n), 0.35 + 0.03 * n);
    // Ends spread in 3-D around the top of the object, so the model spans goal offsets.
    const double a = 2.0 * 3.141592653589793 * n / 5.0;
    const Vec3 end(0.02 * std::cos(a), 0.02 * std::sin(a), 0.05 + 0.01 * ((n % 3) - 1));
    const int rows = 200;
    for (int i = 0; i < rows; ++i) {
      const double t = 0.01 * i;
      const double x = t / (0.01 * (rows - 1));
      const double tau = x * x * x * (10 - 15 * x + 6 * x * x);  // minimum jerk
      Vec3 p;
      p.head<2>() = end.head<2>() + (1 - tau) * (1 - tau) * (start - end).head<2>();
      p.z() = end.z() + (1 - tau) * (start.z() - end.z());
      d.t.push_back(t);
      d.p.push_back(p);
      d.lines.push_back(i + 2);
    }
    d.header_line = 1;
    demos.push_back(d);
  }
  return demos;
}

inline SuctionController::Model syntheticModel() {
  learn::LearnOptions o;
  o.samples = SuctionDims::kSamples;
  o.latent = SuctionDims::kLatent;
  const traj::LearnedModel lm = learn::learnModel(verticalApproachDemos(), o);
  SuctionController::Model m;
  if (m.load(lm) != traj::ModelStatus::kOk) std::abort();
  return m;
}

inline SuctionController::Manifold sphereManifold() {
  SuctionController::Manifold m;
  manifold::Sphere sphere;
  sphere.radius = 0.05;
  m.surface = sphere;
  m.tool = manifold::suctionToolDofs();
  m.bounds.lower << -0.6, -0.6, -3.14159;
  m.bounds.upper << 0.6, 0.6, 3.14159;
  m.bounds.preferred << 0.0, 0.0, 0.0;
  m.bounds.has_preferred = {true, true, false};
  return m;
}

inline SuctionController::Config suctionConfig() {
  SuctionController::Config c;
  c.dt = 0.004;
  c.profile = {0.3, 0.6};
  c.d_th = 0.02;
  c.influence = 0.10;
  c.joint_acceleration.setConstant(6.0);
  // Tool hull: four spheres up the tool from the cup (tool z points into the object).
  c.tool_hull.count = 4;
  const double z[4] = {-0.03, -0.07, -0.11, -0.15};
  const double r[4] = {0.025, 0.03, 0.035, 0.04};
  for (std::size_t i = 0; i < 4; ++i) c.tool_hull.spheres[i] = {Vec3(0, 0, z[i]), r[i]};
  // Trajectory hull: three spheres covering the same length of tool as the tool hull.
  c.traj_hull.count = 3;
  const double zt[3] = {-0.03, -0.09, -0.15};
  const double rt[3] = {0.03, 0.035, 0.04};
  for (std::size_t i = 0; i < 3; ++i) c.traj_hull.spheres[i] = {Vec3(0, 0, zt[i]), rt[i]};
  for (int h = 0; h < SuctionDims::kBumps; ++h) {
    c.instance_s[static_cast<std::size_t>(h)] = (h + 1.0) / (SuctionDims::kBumps + 1.0);
  }
  c.model_in_object_frame = true;
  return c;
}

inline Chain<6> suctionChain() {
  Chain<6> chain;
  if (buildChain(ur10eDescription(), chain) != ChainStatus::kOk) std::abort();
  chain.tool.p = Vec3(0, 0, 0.12);
  return chain;
}

/// A standard "looking down" configuration of the UR10e.
inline Chain<6>::VecJ nominalQ() {
  Chain<6>::VecJ q;
  q << 0.3, -1.9, 1.9, -1.571, -1.571, 0.0;
  return q;
}

inline std::unique_ptr<SuctionController> makeSuctionController(const SuctionController::Config& cfg = suctionConfig()) {
  auto c = std::make_unique<SuctionController>();
  static const SuctionController::Model model = syntheticModel();
  if (c->configure(suctionChain(), model, traj::LocalDeformation<5>::evenlySpaced(), sphereManifold(), cfg) !=
      ControllerStatus::kOk) {
    std::abort();
  }
  return c;
}

/// The object placed 0.4 m below the tool at q (upright, with a yaw).
inline Pose objectBelowTool(const Chain<6>& chain, const Chain<6>::VecJ& q, const Vec3& offset, double yaw) {
  ChainData<6> d;
  forwardKinematics(chain, d, q);
  Pose o;
  o.p = d.tool.p + Vec3(0, 0, -0.40) + offset;
  o.R = so3::rotZ(yaw);
  return o;
}

}  // namespace ramo::test
