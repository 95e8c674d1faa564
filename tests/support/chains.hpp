#pragma once
// Chains built in code (no URDF parser), usable in the cross build and in core-only tests.
#include "ramo/core/chain.hpp"

namespace ramo::test {

/// The UR10e description of config/robots/ur10e.urdf, written out by hand.
inline ChainDescription ur10eDescription() {
  const double kPi = 3.141592653589793;
  const double d1 = 0.1807, a2 = -0.6127, a3 = -0.57155, d4 = 0.17415, d5 = 0.11985, d6 = 0.11655;
  auto joint = [](const char* name, Vec3 xyz, double roll, double vel, double lim) {
    JointDescription j;
    j.name = name;
    j.origin.p = xyz;
    j.origin.R = so3::rotX(roll);
    j.limits = {-lim, lim, vel, 100.0};
    return j;
  };
  ChainDescription d;
  d.base_link = "base_link";
  d.tip_link = "flange";
  d.joints = {joint("shoulder_pan_joint", {0, 0, d1}, 0, 2.0944, 2 * kPi),
              joint("shoulder_lift_joint", {0, 0, 0}, kPi / 2, 2.0944, 2 * kPi),
              joint("elbow_joint", {a2, 0, 0}, 0, kPi, kPi),
              joint("wrist_1_joint", {a3, 0, d4}, 0, kPi, 2 * kPi),
              joint("wrist_2_joint", {0, -d5, 0}, kPi / 2, kPi, 2 * kPi),
              joint("wrist_3_joint", {0, d6, 0}, -kPi / 2, kPi, 2 * kPi)};
  d.links.push_back({"base_link", 0, Pose::identity()});
  return d;
}

/// A 7-joint chain with mixed axes, a prismatic joint and rpy origins (exercises the general path).
inline ChainDescription mixedSevenDescription() {
  ChainDescription d;
  d.base_link = "b";
  d.tip_link = "t";
  const Vec3 axes[7] = {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}, {0, 0.6, 0.8}, {0, 0, 1}, {0, 1, 0}, {1, 1, 1}};
  for (int i = 0; i < 7; ++i) {
    JointDescription j;
    j.name = "j" + std::to_string(i);
    j.type = i == 3 ? JointType::kPrismatic : JointType::kRevolute;
    j.origin.p = Vec3(0.05 * i, 0.1, 0.2 - 0.01 * i);
    j.origin.R = so3::rpy(0.1 * i, -0.2, 0.3 * i);
    j.axis = axes[i];
    j.limits = {-2.0, 2.0, 1.0, 10.0};
    if (j.type == JointType::kPrismatic) j.limits = {-0.3, 0.3, 0.5, 100.0};
    d.joints.push_back(j);
  }
  d.tip_offset.p = Vec3(0, 0, 0.1);
  return d;
}

}  // namespace ramo::test
