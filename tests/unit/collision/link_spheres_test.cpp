// The link-hull spheres (config/robots/<robot>.spheres.yaml) cover the ground-truth link
// capsules (<robot>.capsules.yaml): in each link's own frame, every sampled point of every
// capsule's surface lies inside the union of that link's spheres, and only the chain's last
// link (left to the task's tool hull) may have capsules without spheres, besides the capsules
// a sphere file leaves out by name (with its reason). Both files are read here with yaml-cpp,
// independently of their loaders.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "../../support/robots.hpp"

namespace ramo {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Capsule {
  Eigen::Vector3d a, b;
  double r;
};
struct Sphere {
  Eigen::Vector3d c;
  double r;
};

Eigen::Vector3d vec3(const YAML::Node& n) { return {n[0].as<double>(), n[1].as<double>(), n[2].as<double>()}; }

std::map<std::string, std::vector<Capsule>> capsules(const std::string& path) {
  std::map<std::string, std::vector<Capsule>> m;
  for (const YAML::Node& n : YAML::LoadFile(path)["capsules"]) {
    m[n["link"].as<std::string>()].push_back({vec3(n["from"]), vec3(n["to"]), n["radius"].as<double>()});
  }
  return m;
}

/// The link hull's spheres; with `filter_only` also the self-filter's extra ones (what the
/// perception side removes from the cloud: the link hull plus parts no joint moves).
std::map<std::string, std::vector<Sphere>> spheres(const std::string& path, bool filter_only = false) {
  std::map<std::string, std::vector<Sphere>> m;
  const YAML::Node root = YAML::LoadFile(path);
  for (const char* key : {"spheres", "filter_only"}) {
    if (std::string(key) == "filter_only" && (!filter_only || !root[key])) continue;
    for (const YAML::Node& n : root[key]) {
      m[n["link"].as<std::string>()].push_back({vec3(n["centre"]), n["radius"].as<double>()});
    }
  }
  return m;
}

/// Points on the capsule's surface: rings along the cylinder and on both hemispherical caps.
std::vector<Eigen::Vector3d> surface(const Capsule& c) {
  const Eigen::Vector3d axis = c.b - c.a;
  const Eigen::Vector3d z = axis.norm() > 1e-12 ? Eigen::Vector3d(axis.normalized()) : Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d x = z.unitOrthogonal(), y = z.cross(x);
  std::vector<Eigen::Vector3d> p;
  constexpr int kAround = 72, kAlong = 60, kCap = 18;
  for (int j = 0; j < kAround; ++j) {
    const double phi = 2.0 * kPi * j / kAround;
    const Eigen::Vector3d radial = std::cos(phi) * x + std::sin(phi) * y;
    for (int i = 0; i <= kAlong; ++i) p.push_back(c.a + axis * (static_cast<double>(i) / kAlong) + c.r * radial);
    for (int k = 1; k <= kCap; ++k) {  // polar angle from the rim (0) to the pole (pi/2)
      const double th = 0.5 * kPi * k / kCap;
      p.push_back(c.b + c.r * (std::cos(th) * radial + std::sin(th) * z));
      p.push_back(c.a + c.r * (std::cos(th) * radial - std::sin(th) * z));
    }
  }
  return p;
}

/// How far the worst surface point of `c` lies outside the union of `s` (<= 0: covered), m.
double worstOutside(const Capsule& c, const std::vector<Sphere>& s) {
  double worst = -1e9;
  for (const Eigen::Vector3d& p : surface(c)) {
    double in = 1e9;
    for (const Sphere& q : s) in = std::min(in, (p - q.c).norm() - q.r);
    worst = std::max(worst, in);
  }
  return worst;
}

/// A capsule the sphere file leaves uncovered on purpose: (link, index among its capsules).
using LeftOut = std::vector<std::pair<std::string, std::size_t>>;

void expectCovered(const std::string& robot, const std::string& last_link, const LeftOut& left_out = {},
                   bool filter_only = false) {
  const auto cap = capsules(test::sourcePath("config/robots/" + robot + ".capsules.yaml"));
  const auto sph = spheres(test::sourcePath("config/robots/" + robot + ".spheres.yaml"), filter_only);
  ASSERT_FALSE(cap.empty());
  ASSERT_FALSE(sph.empty());
  for (const auto& [link, s] : sph) EXPECT_TRUE(cap.count(link)) << robot << ": spheres on " << link << ", no capsule";
  for (const auto& [link, cs] : cap) {
    const auto it = sph.find(link);
    if (it == sph.end()) {
      EXPECT_EQ(link, last_link) << robot << ": " << link << " has capsules and no spheres";
      continue;
    }
    for (std::size_t i = 0; i < cs.size(); ++i) {
      const double out = worstOutside(cs[i], it->second);
      if (std::find(left_out.begin(), left_out.end(), std::make_pair(link, i)) != left_out.end()) {
        EXPECT_GT(out, 0.0) << robot << ": capsule " << i << " of " << link << " is covered: take it off the list";
        continue;
      }
      EXPECT_LE(out, 0.0) << robot << ": capsule " << i << " of " << link;
    }
  }
}

TEST(LinkSpheres, PandaSpheresCoverEveryCapsuleOfTheirLink) {
  expectCovered("panda", "");  // panda_link7's J7 housing too (J1..J6 swing it)
  std::size_t n = 0;
  for (const auto& [link, s] : spheres(test::sourcePath("config/robots/panda.spheres.yaml"))) n += s.size();
  EXPECT_GE(n, 15u);
  EXPECT_LE(n, 28u);
}

TEST(LinkSpheres, UrSpheresCoverEveryCapsuleOfTheirLink) {
  if (!std::filesystem::exists(test::sourcePath("config/robots/ur10e.spheres.yaml"))) {
    GTEST_SKIP() << "no config/robots/ur10e.spheres.yaml in this tree";
  }
  // ur10e.spheres.yaml leaves the J1 column out ("it stands on the mount and turns in place").
  expectCovered("ur10e", "wrist_3_link", {{"shoulder_link", 0}});
}

// The self-filter removes what lies in the link hull or the sphere file's filter_only
// spheres (firmware/self_filter.hpp): together they cover every capsule the simulator's camera
// sees, the J1 column the link hull leaves out among them (issue 18: >= 99 % of the robot's
// points removed, measured in metrics.json's self_filter).
TEST(LinkSpheres, UrSelfFilterSpheresCoverEveryCapsule) {
  expectCovered("ur10e", "wrist_3_link", {}, true);
}

TEST(LinkSpheres, TheCheckFindsAnUncoveredCapsule) {  // the check itself can fail
  const Capsule c{{0.0, 0.0, 0.0}, {0.0, 0.0, 0.2}, 0.06};
  const std::vector<Sphere> sparse{{{0.0, 0.0, 0.0}, 0.07}, {{0.0, 0.0, 0.2}, 0.07}};
  EXPECT_GT(worstOutside(c, sparse), 0.0);
  // Spacing h = 0.1: R >= sqrt(r^2 + (h/2)^2) = 0.0781 covers it, 0.075 does not.
  const auto row = [](double r) {
    return std::vector<Sphere>{{{0.0, 0.0, 0.0}, r}, {{0.0, 0.0, 0.1}, r}, {{0.0, 0.0, 0.2}, r}};
  };
  EXPECT_LE(worstOutside(c, row(0.0782)), 0.0);
  EXPECT_GT(worstOutside(c, row(0.075)), 0.0);
}

}  // namespace
}  // namespace ramo
