#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../support/chains.hpp"
#include "../support/robots.hpp"
#include "ramo/config/urdf_loader.hpp"

namespace ramo {
namespace {

std::string writeTemp(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "ramo_urdf_test";
  std::filesystem::create_directories(dir);
  const auto p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

std::string errorOf(const std::string& path, const std::string& base, const std::string& tip) {
  try {
    (void)config::loadUrdfChain(path, base, tip);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(UrdfLoader, Ur10eMatchesHandWrittenDescription) {
  const Chain<6> c = config::loadChain<6>(test::sourcePath("config/robots/ur10e.urdf"), "base_link", "flange");
  Chain<6> ref;
  ASSERT_EQ(buildChain(test::ur10eDescription(), ref), ChainStatus::kOk);
  std::mt19937_64 rng(5);
  ChainData<6> a, b;
  for (int i = 0; i < 100; ++i) {
    const auto q = test::randomConfiguration(c, rng);
    forwardKinematics(c, a, q);
    forwardKinematics(ref, b, q);
    EXPECT_TRUE(a.tip.R.isApprox(b.tip.R, 1e-12));
    EXPECT_NEAR((a.tip.p - b.tip.p).norm(), 0.0, 1e-12);
  }
  EXPECT_EQ(c.description.joints[2].name, "elbow_joint");
  EXPECT_NEAR(c.upper[2], 3.141592653589793, 1e-15);
  EXPECT_NEAR(c.velocity_limit[0], 2.0943951023931953, 1e-15);
  EXPECT_GE(findLink(c, "wrist_2_link"), 0);
  EXPECT_EQ(findLink(c, "nope"), -1);
}

TEST(UrdfLoader, PandaHasSevenJointsAndFlange) {
  const Chain<7> c = config::loadChain<7>(test::sourcePath("config/robots/panda.urdf"), "panda_link0", "panda_link8");
  ChainData<7> d;
  Chain<7>::VecJ q = Chain<7>::VecJ::Zero();
  forwardKinematics(c, d, q);
  // Panda at q = 0: flange at x = a4 + a7 = 0.088, z = 0.333 + 0.316 + 0.384 - 0.107 = 0.926.
  EXPECT_NEAR(d.tip.p.x(), 0.088, 1e-12);
  EXPECT_NEAR(d.tip.p.y(), 0.0, 1e-12);
  EXPECT_NEAR(d.tip.p.z(), 0.926, 1e-12);
  EXPECT_NEAR(c.lower[3], -3.0718, 1e-15);
}

TEST(UrdfLoader, WrongJointCountNamesBothCounts) {
  try {
    (void)config::loadChain<7>(test::sourcePath("config/robots/ur10e.urdf"), "base_link", "flange");
    FAIL() << "expected ConfigError";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("has 6 movable joints"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("expects 7"), std::string::npos) << e.what();
  }
}

TEST(UrdfLoader, MissingLinksAreNamed) {
  const auto urdf = test::sourcePath("config/robots/ur10e.urdf");
  EXPECT_NE(errorOf(urdf, "nope", "flange").find("base link 'nope'"), std::string::npos);
  EXPECT_NE(errorOf(urdf, "base_link", "tool9").find("tip link 'tool9'"), std::string::npos);
  EXPECT_NE(errorOf(urdf, "flange", "base_link").find("is not below base link"), std::string::npos);
}

TEST(UrdfLoader, MalformedXmlGivesLine) {
  const auto p = writeTemp("bad.urdf", "<robot name=\"r\">\n<link name=\"a\"/>\n<joint name=\"j\" type=\"revolute\">\n</robot>\n");
  const std::string e = errorOf(p, "a", "b");
  EXPECT_NE(e.find("bad.urdf:"), std::string::npos) << e;
  EXPECT_NE(e.find("malformed XML"), std::string::npos) << e;
}

TEST(UrdfLoader, JointWithoutLimitIsNamedWithLine) {
  const auto p = writeTemp("nolimit.urdf", R"(<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j1" type="revolute">
    <parent link="a"/>
    <child link="b"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
)");
  const std::string e = errorOf(p, "a", "b");
  EXPECT_NE(e.find("nolimit.urdf:4"), std::string::npos) << e;
  EXPECT_NE(e.find("j1"), std::string::npos) << e;
}

TEST(UrdfLoader, ContinuousJointIsRefusedWithAdvice) {
  const auto p = writeTemp("cont.urdf", R"(<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="spin" type="continuous">
    <parent link="a"/>
    <child link="b"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
)");
  const std::string e = errorOf(p, "a", "b");
  EXPECT_NE(e.find("cont.urdf:4"), std::string::npos) << e;
  EXPECT_NE(e.find("continuous"), std::string::npos) << e;
}

TEST(UrdfLoader, UnreadableAndNonUrdfFiles) {
  EXPECT_NE(errorOf("/nonexistent/robot.urdf", "a", "b").find("cannot open"), std::string::npos);
  const auto p = writeTemp("notrobot.urdf", "<model/>\n");
  EXPECT_NE(errorOf(p, "a", "b").find("<robot>"), std::string::npos);
}

}  // namespace
}  // namespace ramo
