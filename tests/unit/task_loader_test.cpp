#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>

#include <filesystem>
#include <fstream>

#include "../support/robots.hpp"
#include "ramo/config/task_loader.hpp"

namespace ramo {
namespace {

const std::string kSuction = test::sourcePath("config/tasks/suction_sphere.yaml");
const std::string kGripper = test::sourcePath("config/tasks/gripper_cylinder.yaml");

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) {
    s.replace(at, from.size(), to);
  }
  return s;
}

/// True when `e` contains "<name>:<digits>: ", i.e. a file:line prefix.
bool hasFileLine(const std::string& e, const std::string& name) {
  for (std::size_t at = e.find(name + ":"); at != std::string::npos; at = e.find(name + ":", at + 1)) {
    std::size_t i = at + name.size() + 1, digits = 0;
    while (i < e.size() && std::isdigit(static_cast<unsigned char>(e[i])) != 0) ++i, ++digits;
    if (digits > 0 && e.compare(i, 2, ": ") == 0) return true;
  }
  return false;
}

std::string slurp(const std::string& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Writes `text` beside the shipped tasks (so relative paths resolve) and returns the path.
std::string variant(const std::string& name, const std::string& text) {
  const std::string p = test::sourcePath("build/test-tasks/" + name);
  std::filesystem::create_directories(std::filesystem::path(p).parent_path());
  std::string t = replaceAll(text, "../robots/", test::sourcePath("config/robots/"));
  t = replaceAll(t, "../models/", test::sourcePath("config/models/"));
  std::ofstream(p) << t;
  return p;
}

template <class D>
std::string errorOf(const std::string& path) {
  try {
    (void)config::loadTask<D>(path);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(TaskLoader, ShippedSuctionTaskLoadsForSuctionDims) {
  const auto t = config::loadTask<SuctionDims>(kSuction);
  EXPECT_EQ(t->config.tool_hull.count, 4);
  EXPECT_EQ(t->config.traj_hull.count, 3);
  EXPECT_EQ(t->config.skin_count, 3);
  EXPECT_DOUBLE_EQ(t->config.dt, 0.001);
  EXPECT_DOUBLE_EQ(t->config.profile.v_max, 0.15);
  EXPECT_DOUBLE_EQ(t->config.gains.w6, 10.0);  // Table I default
  EXPECT_TRUE(t->config.model_in_object_frame);
  EXPECT_NEAR(t->chain.tool.p.z(), 0.12, 1e-15);
  EXPECT_EQ(t->config.skin[2].body, 6);  // wrist_3_link is moved by the last joint
  // A controller configures from it.
  auto c = std::make_unique<Controller<SuctionDims>>();
  EXPECT_EQ(c->configure(t->chain, t->model, t->deformation, t->manifold, t->config), ControllerStatus::kOk);
}

TEST(TaskLoader, ShippedGripperTaskLoadsForGripperDims) {
  const auto t = config::loadTask<GripperDims>(kGripper);
  EXPECT_EQ(t->config.skin_count, 0);
  EXPECT_NEAR(t->config.instance_s[2], 0.5, 1e-12);  // evenly spaced bump centres
  auto c = std::make_unique<Controller<GripperDims>>();
  EXPECT_EQ(c->configure(t->chain, t->model, t->deformation, t->manifold, t->config), ControllerStatus::kOk);
}

TEST(TaskLoader, WrongDeploymentNamesTheCountThatDiffers) {
  const std::string e = errorOf<GripperDims>(kSuction);
  EXPECT_NE(e.find("tool has 1 DOF"), std::string::npos) << e;
  EXPECT_NE(e.find("expects 3"), std::string::npos) << e;
  const std::string e7 = errorOf<Suction7Dims>(kSuction);
  EXPECT_NE(e7.find("has 6 movable joints"), std::string::npos) << e7;
}

TEST(TaskLoader, TooManyHullSpheres) {
  std::string t = slurp(kSuction);
  t = replaceAll(t, "  trajectory:\n", "  trajectory:\n    - {centre: [0.0, 0.0, -0.2], radius: 0.04}\n");
  const std::string e = errorOf<SuctionDims>(variant("hull4.yaml", t));
  EXPECT_NE(e.find("hulls.trajectory spheres: the file has 4"), std::string::npos) << e;
  EXPECT_NE(e.find("Dims::kTrajHullSpheres"), std::string::npos) << e;
  EXPECT_NE(e.find("hull4.yaml:"), std::string::npos) << e;
}

TEST(TaskLoader, LinkHullFromTheRobotsSphereFileWithItsSelfPairs) {
  std::string t = slurp(kSuction);
  t = replaceAll(t, "links: ../robots/ur10e.spheres.yaml", "");  // the shipped task may have it already
  t = replaceAll(t, "hulls:\n", "hulls:\n  links: ../robots/ur10e.spheres.yaml\n");
  const auto task = config::loadTask<SuctionDims>(variant("links.yaml", t));
  const auto& c = task->config;
  ASSERT_EQ(c.link_hull.size(), 33u);
  for (const auto& ls : c.link_hull) {
    EXPECT_GE(ls.body, 1);
    EXPECT_LE(ls.body, 5);  // wrist_3_link carries the tool: its hull is the task's
  }
  // Pairs on bodies two or more joints apart, wrist_1_link with the tool left out (its file).
  int expected = 0;
  std::vector<int> body;
  for (const auto& ls : c.link_hull) body.push_back(ls.body);
  for (int i = 0; i < c.tool_hull.count; ++i) body.push_back(6);
  for (std::size_t i = 0; i < body.size(); ++i) {
    for (std::size_t j = i + 1; j < body.size(); ++j) {
      if (std::abs(body[i] - body[j]) >= 2 && !(body[i] == 4 && body[j] == 6)) ++expected;
    }
  }
  EXPECT_EQ(expected, 270);
  // Less the 11 pairs no joint changes, e.g. the top of the wrist-1 housing (on the wrist-1
  // axis) with the wrist-2 frame's origin, which only turns about that axis (1.56 cm apart for
  // ever: a row held active through a whole run, seen in B).
  EXPECT_EQ(static_cast<int>(c.self_pairs.size()), 259);
  auto sphere = [&](int b, const Vec3& centre) {
    for (std::size_t i = 0; i < c.link_hull.size(); ++i) {
      if (c.link_hull[i].body == b && (c.link_hull[i].centre - centre).norm() < 1e-3) return static_cast<int>(i);
    }
    return -1;
  };
  auto paired = [&](int x, int y) {
    for (const auto& p : c.self_pairs) {
      if ((p.a == x && p.b == y) || (p.a == y && p.b == x)) return true;
    }
    return false;
  };
  const int housing_top = sphere(3, Vec3(-0.5716, 0.0, 0.2)), wrist2_origin = sphere(5, Vec3::Zero());
  const int tube_mid = sphere(3, Vec3(-0.2858, 0.0, 0.045)), wrist2_far = sphere(5, Vec3(0.0, 0.09, 0.0));
  ASSERT_GE(std::min({housing_top, wrist2_origin, tube_mid, wrist2_far}), 0);
  EXPECT_FALSE(paired(housing_top, wrist2_origin)) << "a pair at a fixed distance is checked";
  EXPECT_TRUE(paired(tube_mid, wrist2_far)) << "the wrist folding onto the forearm is not checked";
  auto ctl = std::make_unique<Controller<SuctionDims>>();
  EXPECT_EQ(ctl->configure(task->chain, task->model, task->deformation, task->manifold, c), ControllerStatus::kOk);
  // self_collision: false keeps the link rows and drops the pairs.
  const std::string off = replaceAll(t, "  links: ../robots/ur10e.spheres.yaml\n",
                                     "  links: ../robots/ur10e.spheres.yaml\n  self_collision: false\n");
  const auto task_off = config::loadTask<SuctionDims>(variant("links_off.yaml", off));
  EXPECT_EQ(task_off->config.link_hull.size(), 33u);
  EXPECT_TRUE(task_off->config.self_pairs.empty());
}

TEST(TaskLoader, LinkHullErrorsNameTheirFileAndLine) {
  std::string base = slurp(kSuction);
  base = replaceAll(base, "links: ../robots/ur10e.spheres.yaml", "");
  const std::string spheres_ok = "spheres:\n  - {link: forearm_link, centre: [-0.3, 0.0, 0.045], radius: 0.06}\n";
  struct Case {
    std::string sphere_file;  // empty: inline in the task
    std::string hulls_extra, expect, where;
  };
  const Case cases[] = {
      {"spheres:\n  - {link: forearm_link, centre: [0, 0, 0], radius: 0.06}\n  - {link: elbow, centre: [0, 0, 0], radius: 0.06}\n",
       "", "link sphere on 'elbow', which is not a link", "spheres.yaml"},
      {"spheres:\n  - {link: base_link, centre: [0, 0, 0], radius: 0.06}\n", "", "does not move", "spheres.yaml"},
      {"spheres:\n  - {link: forearm_link, centre: [0, 0, 0], radius: 0}\n", "", "spheres[0].radius (m) = 0",
       "spheres.yaml"},
      {"spheres:\n  - {link: forearm_link, centre: [0, 0], radius: 0.05}\n", "", "spheres[0].centre", "spheres.yaml"},
      {spheres_ok + "self_collision:\n  ignore:\n    - [forearm_link, wrist_9_link]\n", "",
       "self_collision.ignore names 'wrist_9_link'", "spheres.yaml"},
      {spheres_ok + "colour: red\n", "", "unknown key 'colour'", "spheres.yaml"},
      {"", "  links:\n    - {link: forearm_link, centre: [0, 0, 0], radius: 0.06, mass: 2}\n", "unknown key 'mass'",
       "inline.yaml"},
      {"", "  self_collision: false\n", "hulls.self_collision needs hulls.links", "inline.yaml"},
      {"", "  links: no_such_spheres.yaml\n", "does not exist", "inline.yaml"},
  };
  for (const Case& c : cases) {
    std::string extra = c.hulls_extra;
    if (!c.sphere_file.empty()) {
      const std::string sp = test::sourcePath("build/test-tasks/spheres.yaml");
      std::filesystem::create_directories(std::filesystem::path(sp).parent_path());
      std::ofstream(sp) << c.sphere_file;
      extra = "  links: spheres.yaml\n";
    }
    const std::string t = replaceAll(base, "hulls:\n", "hulls:\n" + extra);
    const std::string e = errorOf<SuctionDims>(variant("inline.yaml", t));
    EXPECT_NE(e.find(c.expect), std::string::npos) << "expected '" << c.expect << "' in: " << e;
    EXPECT_TRUE(hasFileLine(e, c.where)) << "no " << c.where << ":line in: " << e;
  }
}

TEST(TaskLoader, BadValuesGiveFileAndLine) {
  const std::string base = slurp(kSuction);
  struct Case {
    std::string from, to, expect;
  };
  const Case cases[] = {
      {"  v_max: 0.15", "  v_max: -1", "profile.v_max (1/s) must be > 0"},
      {"  threshold: 0.015", "  threshold: fast", "distances.threshold (m) must be a number"},
      {"cycle:\n  period: 0.001", "cycle:\n  period: 0.001\n  jitter: 3", "unknown key 'jitter' in cycle"},
      {"  frame: object", "  frame: base", "model.frame must be 'world' or 'object'"},
      {"{link: wrist_1_link,", "{link: no_such_link,", "skin cell on link 'no_such_link'"},
      {"stop_distance: 0.05}\n  - {link: wrist_1_link", "stop_distance: 0.5}\n  - {link: wrist_1_link",
       "stop_distance must be smaller than influence"},
      {"  joint_acceleration: 4.0", "  joint_acceleration: [1, 2, 3]", "robot.joint_acceleration entries: the file has 3"},
      {"radius: 0.025}", "radius: 0}", "radius must be > 0"},
      {"profile:", "mystery: 1\nprofile:", "unknown key 'mystery' in the task file"},
  };
  for (const Case& c : cases) {
    std::string t = base;
    const auto at = t.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    t.replace(at, c.from.size(), c.to);
    const std::string e = errorOf<SuctionDims>(variant("bad.yaml", t));
    EXPECT_NE(e.find(c.expect), std::string::npos) << "expected '" << c.expect << "' in: " << e;
    EXPECT_TRUE(hasFileLine(e, "bad.yaml")) << "no file:line in: " << e;
  }
}

TEST(TaskLoader, MissingFilesAndSyntaxErrors) {
  EXPECT_NE(errorOf<SuctionDims>("/nonexistent/task.yaml").find("cannot open"), std::string::npos);
  const std::string e = errorOf<SuctionDims>(variant("syntax.yaml", "object: [1, 2\nrobot: {"));
  EXPECT_NE(e.find("YAML syntax error"), std::string::npos) << e;
  std::string t = slurp(kSuction);
  t = replaceAll(t, "../models/bin.yaml", "../models/none.yaml");
  const std::string m = errorOf<SuctionDims>(variant("nomodel.yaml", t));
  EXPECT_NE(m.find("none.yaml"), std::string::npos) << m;
}

}  // namespace
}  // namespace ramo
