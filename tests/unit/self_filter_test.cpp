// The perception side's self-filter (issue 18, firmware/self_filter.hpp): the joint history
// it reads the arm's pose from, what it removes at that pose (the UR10e's link and tool
// spheres, the object's solid), what it does without a joint state or an object pose, and the
// hand-off through PerceptionHandoff::publishCloud. The measured fractions over whole runs
// (>= 99 % of the robot's points, <= 1 % of the rest) are in sim_test.cpp.
#include <gtest/gtest.h>

#include "../support/robots.hpp"
#include "ramo/config/arm_capsules.hpp"
#include "ramo/config/task_loader.hpp"
#include "ramo/firmware/self_filter.hpp"

namespace ramo::firmware {
namespace {

using VecJ = Eigen::Matrix<double, 6, 1>;
constexpr std::int64_t kMs = 1'000'000;

TEST(JointHistory, InterpolatesBetweenTheStatesAroundTheStamp) {
  JointHistory<6, 8> h;
  VecJ q;
  EXPECT_TRUE(h.empty());
  EXPECT_FALSE(h.at(0, kMs, q));
  for (int k = 0; k < 5; ++k) h.push(k * kMs, VecJ::Constant(static_cast<double>(k)));
  EXPECT_FALSE(h.empty());
  ASSERT_TRUE(h.at(2 * kMs + kMs / 4, 0, q));
  EXPECT_DOUBLE_EQ(q[0], 2.25);
  ASSERT_TRUE(h.at(4 * kMs, 0, q));  // exactly the newest
  EXPECT_DOUBLE_EQ(q[3], 4.0);
  // Ahead of the newest: within the lag it takes the newest, beyond it nothing.
  ASSERT_TRUE(h.at(4 * kMs + kMs / 2, kMs, q));
  EXPECT_DOUBLE_EQ(q[5], 4.0);
  EXPECT_FALSE(h.at(6 * kMs, kMs, q));
  // The ring holds 8 states: after 12 pushes the first four are gone.
  for (int k = 5; k < 12; ++k) h.push(k * kMs, VecJ::Constant(static_cast<double>(k)));
  EXPECT_FALSE(h.at(2 * kMs, 0, q));
  ASSERT_TRUE(h.at(5 * kMs + kMs / 2, 0, q));
  EXPECT_DOUBLE_EQ(q[1], 5.5);
}

class SelfFilterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    task_ = config::loadTask<SuctionDims>(test::sourcePath("config/tasks/suction_sphere.yaml"));
    ASSERT_FALSE(task_->config.link_hull.empty());
    for (const collision::LinkSphere& s : task_->config.link_hull) spheres_.push_back(SelfFilterPart::sphere(s.body, s.centre, s.radius));
    ASSERT_TRUE(config::objectSolid(task_->description, settings_.object_solid));  // the sphere of the surface
    settings_.object = true;
    q_ << 0.3, -1.9, 1.9, -1.571, -1.571, 0.0;
    object_.pose = task_->object_pose;
  }
  /// Where link sphere i is at q, and its radius.
  Vec3 sphereAt(const VecJ& q, std::size_t i) {
    ChainData<6> kin;
    forwardKinematics(task_->chain, kin, q);
    return kin.body[static_cast<std::size_t>(spheres_[i].body)] * spheres_[i].a;
  }
  std::unique_ptr<config::Task<SuctionDims>> task_;
  std::vector<SelfFilterPart> spheres_;
  SelfFilterSettings settings_;
  VecJ q_;
  ObjectSample object_;
};

TEST_F(SelfFilterTest, RemovesTheArmAtTheFramesStampAndTheObjectAndKeepsTheRest) {
  SelfFilter<6> f(task_->chain, spheres_, settings_, 64);
  // J2 turned 0.4 rad between two joint states 10 ms apart; the frame is stamped halfway.
  VecJ q_b = q_;
  q_b[1] += 0.4;
  f.recordJoints(0, q_);
  f.recordJoints(10 * kMs, q_b);
  VecJ q_mid = q_;
  q_mid[1] += 0.2;
  // A sphere whose centre at q_ lies outside every sphere (+ margin) at the halfway posture.
  std::size_t fore = spheres_.size();
  for (std::size_t i = 0; i < spheres_.size() && fore == spheres_.size(); ++i) {
    bool clear = true;
    for (std::size_t j = 0; j < spheres_.size(); ++j) {
      clear = clear && (sphereAt(q_, i) - sphereAt(q_mid, j)).norm() > spheres_[j].radius + settings_.robot_margin + 0.01;
    }
    if (clear) fore = i;
  }
  ASSERT_LT(fore, spheres_.size()) << "no sphere moves off the arm's halfway posture";
  const Vec3 at_mid = sphereAt(q_mid, fore), at_a = sphereAt(q_, fore);
  const double r = spheres_[fore].radius;
  const Vec3 up(0.0, 0.0, 1.0);
  std::vector<Vec3> in = {
      at_mid,                                                   // robot: the sphere's centre at the stamp
      at_mid + (r + settings_.robot_margin - 0.002) * up,       // robot: inside the margin
      at_a,                                                     // where it was 5 ms before: kept
      object_.pose.p + Vec3(0.0, 0.0, 0.03),                    // inside the object's sphere (r 0.04)
      object_.pose.p + Vec3(0.0, 0.0, 0.04 + settings_.object_margin + 0.003),  // beyond its margin
      Vec3(1.5, 1.5, 0.0)};                                     // far from everything
  std::vector<Vec3> out(in.size());
  const int kept = f.apply(in.data(), static_cast<int>(in.size()), 5 * kMs, &object_, out.data());
  EXPECT_EQ(f.lastLabels(), (std::vector<PointLabel>{PointLabel::kRobot, PointLabel::kRobot, PointLabel::kKept,
                                                     PointLabel::kObject, PointLabel::kKept, PointLabel::kKept}));
  ASSERT_EQ(kept, 3);
  EXPECT_EQ(out[0], in[2]);
  EXPECT_EQ(out[1], in[4]);
  EXPECT_EQ(out[2], in[5]);
  EXPECT_EQ(f.stats().frames.load(), 1u);
  EXPECT_EQ(f.stats().removed_robot.load(), 2u);
  EXPECT_EQ(f.stats().removed_object.load(), 1u);
  EXPECT_EQ(f.stats().points_in.load(), 6u);
}

TEST_F(SelfFilterTest, WithoutAJointStateOrAnObjectPoseItNeverGuesses) {
  SelfFilter<6> f(task_->chain, spheres_, settings_, 64);
  const std::vector<Vec3> in = {sphereAt(q_, 18), object_.pose.p};
  std::vector<Vec3> out(in.size());
  // Before the first joint state: passed on whole (nothing moves yet) and counted.
  EXPECT_EQ(f.apply(in.data(), 2, 0, &object_, out.data()), 2);
  EXPECT_EQ(f.stats().before_joints.load(), 1u);
  f.recordJoints(0, q_);
  // A stamp beyond the lag after the newest state: dropped, not filtered at a stale pose.
  EXPECT_EQ(f.apply(in.data(), 2, settings_.max_joint_lag_ns + kMs, &object_, out.data()), -1);
  EXPECT_EQ(f.stats().dropped_no_joints.load(), 1u);
  EXPECT_TRUE(f.lastLabels().empty());
  // No object pose yet: the robot goes, the object's points stay (counted).
  EXPECT_EQ(f.apply(in.data(), 2, 0, nullptr, out.data()), 1);
  EXPECT_EQ(out[0], in[1]);
  EXPECT_EQ(f.stats().no_object.load(), 1u);
}

TEST_F(SelfFilterTest, ThePerceptionHandoffBuildsTheIndexFromTheKeptPoints) {
  SelfFilter<6> f(task_->chain, spheres_, settings_, 256);
  PerceptionHandoff<256> h;
  h.setFilter(&f);
  f.recordJoints(0, q_);
  h.publishObject(object_.pose, 0);
  const std::vector<Vec3> in = {sphereAt(q_, 5), object_.pose.p, Vec3(1.5, 0.0, 0.2), Vec3(1.5, 0.3, 0.2)};
  ASSERT_EQ(h.publishCloud(in.data(), 4, 0), collision::CloudBuildStatus::kOk);
  EXPECT_EQ(h.cloud().size(), 2);
  // A dropped frame leaves the last index (and its stamp: the cloud then ages and goes stale).
  EXPECT_EQ(h.publishCloud(in.data(), 4, 50 * kMs), collision::CloudBuildStatus::kDropped);
  EXPECT_EQ(h.cloud().size(), 2);
  EXPECT_EQ(h.cloud().stamp(), 0u);
}

// With the arm's surface model (capsules) the filter removes what lies within the margin of
// the arm and keeps an obstacle point inside the link hull's room to spare: the controller's
// link rows then see it at a negative distance, where the hull-sphere filter erased it.
TEST_F(SelfFilterTest, TheSurfaceModelKeepsAnObstacleInsideTheLinkHull) {
  const std::vector<config::ArmCapsule> caps =
      config::loadArmCapsules(test::sourcePath("config/robots/ur10e.capsules.yaml"), task_->chain.description);
  std::vector<SelfFilterPart> parts;
  for (const config::ArmCapsule& c : caps) parts.push_back({c.body, c.a, c.b, c.radius});
  SelfFilter<6> by_model(task_->chain, parts, settings_, 64);
  SelfFilter<6> by_hull(task_->chain, spheres_, settings_, 64);
  by_model.recordJoints(0, q_);
  by_hull.recordJoints(0, q_);
  ChainData<6> kin;
  forwardKinematics(task_->chain, kin, q_);
  // The upper-arm tube: a point on its surface, and one 9 mm off it (outside capsule +
  // 5 mm margin, inside the 70 mm hull sphere at the tube's middle: 58 + 9 = 67 mm).
  const config::ArmCapsule* tube = nullptr;
  for (const config::ArmCapsule& c : caps) {
    if (c.link == "upper_arm_link" && tube == nullptr) tube = &c;
  }
  ASSERT_NE(tube, nullptr);
  const Pose& frame = kin.body[static_cast<std::size_t>(tube->body)];
  const Vec3 a = frame * tube->a, b = frame * tube->b;
  const Vec3 side = (b - a).cross(Vec3::UnitZ()).normalized();
  const Vec3 on_surface = 0.5 * (a + b) + tube->radius * side;
  const Vec3 in_room = 0.5 * (a + b) + (tube->radius + 0.009) * side;
  const std::vector<Vec3> in = {on_surface, in_room};
  std::vector<Vec3> out(in.size());
  ASSERT_EQ(by_model.apply(in.data(), 2, 0, nullptr, out.data()), 1);
  EXPECT_EQ(out[0], in_room);
  EXPECT_EQ(by_hull.apply(in.data(), 2, 0, nullptr, out.data()), 0) << "the hull spheres erase both";
}

}  // namespace
}  // namespace ramo::firmware
