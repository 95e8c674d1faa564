// The task YAML's object and tool sections: the shipped tasks load and match their text;
// every kind of bad input is refused with a ConfigError naming the file and the line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../support/robots.hpp"
#include "ramo/config/task_manifold_loader.hpp"

namespace ramo {
namespace {

using namespace manifold;
constexpr double kPi = 3.14159265358979323846;

std::string writeTemp(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "ramo_task_manifold_test";
  std::filesystem::create_directories(dir);
  const auto p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

const char* kGood = R"(object:
  pose:
    position: [0.5, 0.1, 0.2]
    rpy: [0.0, 0.0, pi/2]
  surface:
    type: disk
    radius: 0.05
    height: 0.1
  bounds:
    u: [-0.04, 0.04]
  preferred:
    u: 0.01
    v: 0.0
tool:
  dofs: [theta_z, phi_z, theta_x]
  translate_along: normal
  initial_orientation:
    quaternion: {w: 0.0, x: 1.0, y: 0.0, z: 0.0}
  bounds:
    theta_z: [-pi, pi]
    phi_z: [0.0, 0.02]
    theta_x: [-0.3, 0.3]
  preferred:
    phi_z: 0.01
)";

/// Replaces the first occurrence of `from` in kGood by `to`.
std::string edit(const std::string& from, const std::string& to) {
  std::string s = kGood;
  const auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  if (p != std::string::npos) s.replace(p, from.size(), to);
  return s;
}

struct Failure {
  std::string message;
  int line = -1;
  std::string file;
};

Failure failureOf(const std::string& text, int tool_dofs = 3) {
  static int counter = 0;
  const std::string path = writeTemp("case" + std::to_string(counter++) + ".yaml", text);
  try {
    if (tool_dofs == 3) {
      (void)config::loadTaskManifold<3>(path);
    } else {
      (void)config::loadTaskManifold<1>(path);
    }
  } catch (const config::ConfigError& e) {
    return {e.what(), e.line(), e.file()};
  }
  return {"", -1, path};
}

void expectError(const std::string& text, int line, const std::string& fragment, int tool_dofs = 3) {
  const Failure f = failureOf(text, tool_dofs);
  EXPECT_EQ(f.line, line) << f.message;
  EXPECT_NE(f.message.find(fragment), std::string::npos) << f.message;
  EXPECT_NE(f.message.find(f.file + ":" + std::to_string(line) + ": "), std::string::npos) << f.message;
}

TEST(TaskManifoldLoader, GoodFileLoadsAsWritten) {
  const auto path = writeTemp("good.yaml", kGood);
  const auto tm = config::loadTaskManifold<3>(path);
  const auto& m = tm.manifold;
  EXPECT_LT((tm.object_pose.p - Vec3(0.5, 0.1, 0.2)).norm(), 1e-15);
  EXPECT_LT((tm.object_pose.R - so3::rotZ(kPi / 2)).norm(), 1e-15);
  const Disk* disk = m.surface.get<Disk>();
  ASSERT_NE(disk, nullptr);
  if (disk != nullptr) {
    EXPECT_EQ(disk->radius, 0.05);
    EXPECT_EQ(disk->height, 0.1);
  }
  EXPECT_EQ(m.tool[0], (ToolDof{ToolDofKind::kRotation, 2}));
  EXPECT_EQ(m.tool[1], (ToolDof{ToolDofKind::kTranslation, 2}));
  EXPECT_EQ(m.tool[2], (ToolDof{ToolDofKind::kRotation, 0}));
  EXPECT_EQ(m.translate_along, TranslationFrame::kNormal);
  // u bounded as written, v from the disk's natural domain [-R, R].
  EXPECT_EQ(m.bounds.lower[0], -0.04);
  EXPECT_EQ(m.bounds.upper[0], 0.04);
  EXPECT_EQ(m.bounds.lower[1], -0.05);
  EXPECT_EQ(m.bounds.upper[1], 0.05);
  EXPECT_NEAR(m.bounds.lower[2], -kPi, 1e-15);
  EXPECT_TRUE(m.bounds.has_preferred[0] && m.bounds.has_preferred[1] && m.bounds.has_preferred[3]);
  EXPECT_FALSE(m.bounds.has_preferred[2] || m.bounds.has_preferred[4]);
  EXPECT_EQ(m.bounds.preferred[3], 0.01);
  // ^obj R_0 = R_obj^T R_tf0 with R_tf0 = Rx(pi).
  EXPECT_LT((m.reference_obj - so3::rotZ(kPi / 2).transpose() * so3::rotX(kPi)).norm(), 1e-12);
}

TEST(TaskManifoldLoader, ShippedTasksLoadForTheirDeployments) {
  const auto a = config::loadTaskManifold<GripperDims::kToolDofs>(test::sourcePath("config/tasks/gripper_cylinder.yaml"));
  ASSERT_NE(a.manifold.surface.get<CylinderSide>(), nullptr);
  EXPECT_EQ(a.manifold.tool.dofs, gripperToolDofs().dofs);
  EXPECT_NEAR(a.manifold.bounds.lower[0], 2 * kPi / 3, 1e-15);
  EXPECT_NEAR(a.manifold.bounds.upper[0], 4 * kPi / 3, 1e-15);
  const auto b = config::loadTaskManifold<SuctionDims::kToolDofs>(test::sourcePath("config/tasks/suction_sphere.yaml"));
  ASSERT_NE(b.manifold.surface.get<Sphere>(), nullptr);
  EXPECT_EQ(b.manifold.tool.dofs, suctionToolDofs().dofs);
  // Both evaluate regularly over their whole bound box.
  double min_weight = 1.0;
  for (std::uint64_t i = 0; i < 500; ++i) {
    GoalPose<3> gp;
    Eigen::Matrix<double, 5, 1> chi;
    if (!sampleChi(a.manifold, i, chi)) continue;
    EXPECT_EQ(goalPose(a.manifold, a.object_pose, chi, gp), ManifoldStatus::kOk);
    min_weight = std::min(min_weight, gp.normal.eq8_weight);
  }
  EXPECT_GT(min_weight, 0.99);  // only the u bounds touch the blend band's edge
  GoalPose<1> gp;
  for (std::uint64_t i = 0; i < 200; ++i) {
    Eigen::Vector3d chi;
    if (sampleChi(b.manifold, i, chi)) {
      EXPECT_EQ(goalPose(b.manifold, b.object_pose, chi, gp), ManifoldStatus::kOk);
      EXPECT_EQ(gp.normal.eq8_weight, 1.0);  // the degeneracy is far from a top-down pick
    }
  }
}

TEST(TaskManifoldLoader, PiExpressions) {
  const auto d = config::loadTaskManifoldDescription(writeTemp("pi.yaml", edit("[-0.3, 0.3]", "[-0.25*pi, 3*pi/8]")));
  EXPECT_NEAR(d.lower[4], -0.25 * kPi, 1e-15);
  EXPECT_NEAR(d.upper[4], 3 * kPi / 8, 1e-15);
  expectError(edit("[-0.3, 0.3]", "[-0.3, 2pi]"), 22, "must be a number");
}

TEST(TaskManifoldLoader, UnknownSurface) {
  expectError(edit("type: disk", "type: torus"), 6, "unknown surface type 'torus'");
}

TEST(TaskManifoldLoader, NonPositiveDimensions) {
  expectError(edit("radius: 0.05", "radius: 0.0"), 7, "radius must be > 0");
  expectError(edit("radius: 0.05", "radius: -1"), 7, "radius must be > 0");
  expectError(edit("    type: disk\n    radius: 0.05\n    height: 0.1", "    type: box_face\n    size: [0.1, 0, 0.1]\n    face: +z"),
              7, "size must be > 0");
  expectError(edit("    type: disk\n    radius: 0.05\n    height: 0.1", "    type: box_face\n    size: [0.1, 0.1, 0.1]\n    face: up"),
              8, "face must be one of");
}

TEST(TaskManifoldLoader, LowerAboveUpper) {
  expectError(edit("phi_z: [0.0, 0.02]", "phi_z: [0.03, 0.02]"), 21, "lower bound");
  expectError(edit("u: [-0.04, 0.04]", "u: [0.04, -0.04]"), 10, "lower bound");
}

TEST(TaskManifoldLoader, BoundsLeavingTheSurface) {
  expectError(edit("u: [-0.04, 0.04]", "u: [-0.04, 0.06]"), 10, "leaves the disk");
  // Sphere: v may not reach the poles.
  const std::string sphere = edit("    type: disk\n    radius: 0.05\n    height: 0.1\n  bounds:\n    u: [-0.04, 0.04]\n  preferred:\n    u: 0.01\n    v: 0.0",
                                  "    type: sphere\n    radius: 0.05\n  bounds:\n    v: [-pi/2, 0.3]");
  expectError(sphere, 9, "leaves the sphere");
  const std::string cyl = edit("    type: disk\n    radius: 0.05\n    height: 0.1\n  bounds:\n    u: [-0.04, 0.04]\n  preferred:\n    u: 0.01\n    v: 0.0",
                               "    type: cylinder_side\n    radius: 0.05\n    height: 0.1\n  bounds:\n    u: [-pi, 1.5*pi]");
  expectError(cyl, 10, "more than one turn");
}

TEST(TaskManifoldLoader, PreferredOutsideBounds) {
  expectError(edit("phi_z: 0.01", "phi_z: 0.05"), 24, "outside its bounds");
  expectError(edit("u: 0.01", "u: 0.045"), 12, "outside its bounds");
  // Inside the box, outside the circle u^2 + v^2 <= R^2 of eq. (14).
  expectError(edit("  preferred:\n    u: 0.01\n    v: 0.0", "  preferred:\n    u: 0.04\n    v: 0.04"), 12,
              "nonlinear bound");
}

TEST(TaskManifoldLoader, ToolDofNamedTwiceOrUnknown) {
  expectError(edit("[theta_z, phi_z, theta_x]", "[theta_z, phi_z, theta_z]"), 15, "named twice");
  expectError(edit("  dofs: [theta_z, phi_z, theta_x]", "  dofs:\n    - theta_z\n    - phi_z\n    - phi_z"), 18,
              "'phi_z' named twice (first at line 17)");
  expectError(edit("[theta_z, phi_z, theta_x]", "[theta_z, phi_w, theta_x]"), 15, "unknown tool DOF 'phi_w'");
  expectError(edit("[theta_z, phi_z, theta_x]", "vacuum"), 15, "unknown tool preset 'vacuum'");
}

TEST(TaskManifoldLoader, WrongDofCountForTheDeployment) {
  expectError(kGood, 15, "tool has 3 DOF [theta_z, phi_z, theta_x] but the compiled deployment expects 1", 1);
}

TEST(TaskManifoldLoader, MissingKeys) {
  // A map is marked at its first key: the error points at the first line of the block.
  expectError(edit("    radius: 0.05\n", ""), 6, "missing key 'radius' in object.surface");
  expectError(edit("    theta_x: [-0.3, 0.3]\n", ""), 20, "missing bounds for tool DOF 'theta_x'");
  expectError(edit("    position: [0.5, 0.1, 0.2]\n", ""), 3, "missing key 'position'");
  expectError(edit("tool:", "tools:"), 1, "missing key 'tool' in the task file");
  expectError("object:\n  surface: {type: disk, radius: 0.1}\n  pose: {position: [0, 0, 0]}\n", 1, "missing key 'tool'");
  expectError(edit("    quaternion: {w: 0.0, x: 1.0, y: 0.0, z: 0.0}", "    quaternion: {w: 0.0, x: 1.0, y: 0.0}"), 18,
              "missing key 'z'");
}

TEST(TaskManifoldLoader, WrongTypes) {
  expectError(edit("radius: 0.05", "radius: wide"), 7, "must be a number");
  expectError(edit("radius: 0.05", "radius: [0.05]"), 7, "must be a number");
  expectError(edit("position: [0.5, 0.1, 0.2]", "position: [0.5, 0.1]"), 3, "list of 3 numbers");
  expectError(edit("phi_z: [0.0, 0.02]", "phi_z: 0.02"), 21, "list of 2 numbers");
  expectError(edit("translate_along: normal", "translate_along: sideways"), 16, "'goal' or 'normal'");
  expectError(edit("    rpy: [0.0, 0.0, pi/2]", "    rpy: [0.0, 0.0, pi/2]\n    quaternion: {w: 1, x: 0, y: 0, z: 0}"), 3,
              "not both");
  expectError(edit("{w: 0.0, x: 1.0, y: 0.0, z: 0.0}", "{w: 0.0, x: 2.0, y: 0.0, z: 0.0}"), 18, "unit norm");
  expectError(edit("    height: 0.1", "    heigth: 0.1"), 8, "unknown key 'heigth'");
  expectError(edit("  preferred:\n    phi_z", "  preferred:\n    phi_x"), 24, "unknown key 'phi_x' in tool.preferred");
}

TEST(TaskManifoldLoader, MalformedYamlAndMissingFile) {
  expectError(edit("    radius: 0.05", "    radius: [0.05"), 8, "malformed YAML");
  const Failure f = failureOf("", 3);
  EXPECT_NE(f.message.find("must be a map"), std::string::npos) << f.message;
  try {
    (void)config::loadTaskManifoldDescription("/nonexistent/task.yaml");
    ADD_FAILURE() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/task.yaml: cannot open"), std::string::npos);
  }
}

}  // namespace
}  // namespace ramo
