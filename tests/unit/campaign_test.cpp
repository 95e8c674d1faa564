// Campaigns (issue 17, docs/campaign-format.md): the file's errors carry file:line, a run's
// draws are a pure function of (seed, index), the crossing solid really crosses the nominal
// path at the drawn point and time, and the summaries are byte-identical whatever --jobs is.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "../support/source_path.hpp"
#include "ramo/sim/campaign.hpp"
#include "ramo/sim/scene.hpp"

namespace ramo::sim {
namespace {

std::string src(const std::string& rel) { return ramo::test::sourcePath(rel); }
std::filesystem::path tmpDir() {
  const auto p = std::filesystem::temp_directory_path() / ("ramo_campaign_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(p);
  return p;
}
/// A campaign file next to the shipped scenarios (so `base:` resolves), removed by the caller.
std::string writeCampaign(const std::string& name, const std::string& body) {
  const std::string path = src("config/campaigns/.test_" + std::to_string(::getpid()) + "_" + name + ".yaml");
  std::ofstream(path) << body;
  return path;
}
std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::string loadError(const std::string& name, const std::string& body) {
  const std::string path = writeCampaign(name, body);
  std::string what;
  try {
    static_cast<void>(loadCampaign(path));
  } catch (const config::ConfigError& e) {
    what = e.what();
  }
  std::filesystem::remove(path);
  return what;
}

TEST(CampaignFile, BadValuesAreFileLineErrors) {
  const std::string head = "base: ../scenarios/A0_gripper_cylinder.yaml\n";
  EXPECT_NE(loadError("range", head + "vary:\n  crossing: {speed: [0.2, 0.1]}\n").find(":3: vary.crossing.speed: [lo, hi] with hi >= lo"),
            std::string::npos);
  EXPECT_NE(loadError("limit", head + "vary:\n  crossing: {speed: [0.05, 30]}\n").find("vary.crossing.speed: every value must be within"),
            std::string::npos);
  EXPECT_NE(loadError("key", head + "vary:\n  crossing: {sped: 0.1}\n").find("sped"), std::string::npos);
  EXPECT_NE(loadError("shape", head + "vary:\n  crossing: {shape: {choice: [sphere, cone]}}\n").find("'cone' is not one of sphere, box"),
            std::string::npos);
  EXPECT_NE(loadError("hand", head + "vary:\n  hand: {x: 0.01}\n").find("the base scenario has no hand"), std::string::npos);
  EXPECT_NE(loadError("match", head + "vary:\n  solids: [{match: bin_, x: 0.01}]\n").find("no solid of the base scenario"),
            std::string::npos);
  EXPECT_NE(loadError("pass", head + "pass: {expected_met: 95}\n").find("pass.expected_met: a fraction in [0, 1]"), std::string::npos);
  EXPECT_NE(loadError("base", "base: ../scenarios/nope.yaml\n").find("is not a scenario file"), std::string::npos);
  EXPECT_NE(loadError("runs", head + "runs: 0\n").find("runs: 1 .. 100000"), std::string::npos);
  EXPECT_NE(loadError("reach", head + "vary:\n  reach: {speed: 0.3}\n").find(":3: vary.reach.link: {choice: [link, ...]}"),
            std::string::npos);
  EXPECT_NE(loadError("reach_speed", head + "vary:\n  reach: {link: {choice: [forearm_link]}, speed: 5}\n")
                .find("vary.reach.speed: every value must be within"),
            std::string::npos);
}

TEST(CampaignDraws, AReachingHandStopsShortOfTheLinkWhereTheNominalRunHadIt) {
  const Campaign c = loadCampaign(src("config/campaigns/B_reach_any_link.yaml"));
  ASSERT_TRUE(c.reach);
  NominalPath n;  // an arm that stands still: a forearm capsule along x at z 0.5, r 0.05
  n.capsule_link = {"upper_arm_link", "forearm_link"};
  n.capsule_radius = {0.06, 0.05};
  for (int i = 0; i <= 100; ++i) {
    n.t.push_back(0.1 * i);
    n.arm.push_back({{Vec3(0.0, 0.0, 0.2), Vec3(0.0, 0.0, 0.5)}, {Vec3(0.0, 0.0, 0.5), Vec3(0.6, 0.0, 0.5)}});
  }
  int forearm = 0, refused = 0;
  for (int run = 0; run < 60; ++run) {
    std::vector<DrawnValue> drawn;
    Scenario s;
    try {
      s = drawRun(c, run, n, drawn);
    } catch (const config::ConfigError& e) {
      // A link without a capsule in the (test's) arm model is refused with the file's line.
      EXPECT_NE(std::string(e.what()).find("B_reach_any_link.yaml:2"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("has no capsule in the arm model"), std::string::npos) << e.what();
      ++refused;
      continue;
    }
    ASSERT_TRUE(s.hand) << run;
    std::string link;
    double time = 0, stop = 0, speed = 0, hold = 0;
    for (const DrawnValue& d : drawn) {
      if (d.name == "reach.link") link = d.text;
      if (d.name == "reach.time") time = d.number;
      if (d.name == "reach.stop") stop = d.number;
      if (d.name == "reach.speed") speed = d.number;
      if (d.name == "reach.hold") hold = d.number;
    }
    if (link == "forearm_link") {
      ++forearm;
      const Vec3 at = pathPosition(s.hand->path, time);
      const double to_axis = std::hypot(at.y(), at.z() - 0.5);
      EXPECT_NEAR(to_axis - 0.05 - s.hand->shape.size.x(), stop, 1e-9) << "run " << run;
      EXPECT_GE(at.x(), 0.0);
      EXPECT_LE(at.x(), 0.6);
      EXPECT_LT((pathPosition(s.hand->path, time + hold) - at).norm(), 1e-9);  // held
      const Vec3 before = pathPosition(s.hand->path, time - 0.1);
      EXPECT_NEAR((before - at).norm(), 0.1 * speed, 1e-9) << "arrives at the drawn speed";
      EXPECT_GE(speed, 0.2);
      EXPECT_LE(speed, 0.6);
      EXPECT_TRUE(s.hand->in_cloud && s.hand->on_skin);
      EXPECT_DOUBLE_EQ(s.hand->keep_off, stop) << "it stops short of the arm as it is, too";
    }
  }
  EXPECT_GT(forearm, 3);
  EXPECT_GT(refused, 3);
}

TEST(CampaignDraws, PureFunctionOfSeedAndIndex) {
  const Campaign c = loadCampaign(src("config/campaigns/B_bin_shifted.yaml"));
  NominalPath none;
  std::vector<DrawnValue> a, b, other;
  const Scenario s1 = drawRun(c, 7, none, a);
  const Scenario s2 = drawRun(c, 7, none, b);
  static_cast<void>(drawRun(c, 8, none, other));
  ASSERT_EQ(a.size(), b.size());
  ASSERT_FALSE(a.empty());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].name, b[i].name);
    EXPECT_EQ(a[i].number, b[i].number);
  }
  EXPECT_NE(a[0].number, other[0].number);
  EXPECT_EQ(s1.cloud.seed, s2.cloud.seed);
  // Every drawn shift is inside its range, and the bin's parts moved together.
  for (const DrawnValue& d : a) {
    if (d.name.rfind("object.", 0) == 0 || d.name.rfind("bin_*.", 0) == 0) {
      EXPECT_LE(std::abs(d.number), 0.05 + 1e-15) << d.name;
    }
  }
  const Scenario base = c.base;
  Vec3 shift = Vec3::Zero();
  bool first = true;
  for (std::size_t i = 0; i < base.solids.size(); ++i) {
    if (base.solids[i].name.rfind("bin_", 0) != 0) continue;
    const Vec3 d = s1.solids[i].pose.p - base.solids[i].pose.p;
    if (first) shift = d;
    first = false;
    EXPECT_LT((d - shift).norm(), 1e-9) << base.solids[i].name;
  }
  EXPECT_GT(shift.norm(), 0.0);
}

TEST(CampaignDraws, CrossingSolidPassesTheNominalPointAtTheDrawnTime) {
  const Campaign c = loadCampaign(src("config/campaigns/A_crossing.yaml"));
  NominalPath n;  // a straight 1 m path along x in 10 s
  for (int i = 0; i <= 100; ++i) {
    n.t.push_back(0.1 * i);
    n.p.emplace_back(0.01 * i, 0.0, 0.3);
    n.arc.push_back(0.01 * i);
  }
  for (int run = 0; run < 50; ++run) {
    std::vector<DrawnValue> drawn;
    const Scenario s = drawRun(c, run, n, drawn);
    ASSERT_EQ(s.obstacles.size(), 1u);
    double along = 0, time = 0, speed = 0;
    for (const DrawnValue& d : drawn) {
      if (d.name == "crossing.along") along = d.number;
      if (d.name == "crossing.time") time = d.number;
      if (d.name == "crossing.speed") speed = d.number;
    }
    EXPECT_GE(speed, 0.05);
    EXPECT_LE(speed, 0.15);
    const Vec3 at = pathPosition(s.obstacles[0].path, time);
    EXPECT_LT((at - Vec3(along, 0.0, 0.3)).norm(), 1e-9) << "run " << run;
    const Vec3 later = pathPosition(s.obstacles[0].path, time + 0.5);
    EXPECT_NEAR((later - at).norm(), 0.5 * speed, 1e-9);
    EXPECT_NEAR(later.z(), 0.3, 1e-12);  // horizontal travel
  }
}

TEST(CampaignDraws, CrossingSolidsAppearClearOfTheArmAndMissItsMount) {
  const Campaign c = loadCampaign(src("config/campaigns/A_crossing.yaml"));
  // A path from near the mount outwards, and an arm: the J1 column (0, 0, 0)-(0, 0, 0.4),
  // a shoulder housing along the J2 axis (y) at z 0.4, and a link out to the tool.
  NominalPath n;
  n.axis_dir = Vec3::UnitZ();
  n.axis_origin = Vec3::Zero();
  n.capsule_radius = {0.06, 0.07, 0.05};
  n.capsule_link = {"shoulder", "shoulder", "arm"};
  n.tool_radius = {0.04};
  for (int i = 0; i <= 100; ++i) {
    const Vec3 p(0.25 + 0.005 * i, 0.0, 0.3);
    n.t.push_back(0.1 * i);
    n.p.push_back(p);
    n.arc.push_back(0.005 * i);
    n.arm.push_back({{Vec3::Zero(), Vec3(0, 0, 0.4)}, {Vec3(0, -0.1, 0.4), Vec3(0, 0.1, 0.4)}, {Vec3(0, 0.1, 0.4), p}});
    n.tool.push_back({p});
  }
  const double clear = 0.1;
  int redrawn = 0;
  for (int run = 0; run < 50; ++run) {
    std::vector<DrawnValue> drawn;
    const Scenario s = drawRun(c, run, n, drawn);
    ASSERT_EQ(s.obstacles.size(), 1u);
    const MovingSolid& m = s.obstacles[0];
    const double bound = m.shape.kind == ShapeKind::kBox ? 0.5 * std::sqrt(3.0) * m.shape.size.x() : m.shape.size.x();
    double attempts = 0;
    for (const DrawnValue& d : drawn) {
      if (d.name == "crossing.attempts") attempts = d.number;
    }
    ASSERT_GE(attempts, 1.0);
    if (attempts > 1) ++redrawn;
    if (attempts >= 32) continue;  // none clear: the best kept (not reached on this arm)
    const Vec3 a = m.path.front().position, b = m.path.back().position;
    for (double f = 0.0; f <= 1.0; f += 0.01) {
      const Vec3 x = a + f * (b - a);
      EXPECT_GE(segmentDistance(x, Vec3(0, 0, -1), Vec3(0, 0, 0.4)) - 0.06 - bound, clear - 1e-6) << "run " << run << " mount";
    }
    const std::size_t k = n.sampleAt(m.visible_from);
    for (std::size_t j = 0; j < n.arm[k].size(); ++j) {
      EXPECT_GE(segmentDistance(a, n.arm[k][j].first, n.arm[k][j].second) - n.capsule_radius[j] - bound, clear - 1e-6)
          << "run " << run << " appears at the arm";
    }
  }
  EXPECT_GT(redrawn, 5);  // the path starts 0.25 m from the mount: many headings aim at it
}

TEST(CampaignRun, SummariesAreByteIdenticalForAnyJobCount) {
  const std::string path = writeCampaign("jobs",
                                         "base: ../scenarios/A0_gripper_cylinder.yaml\nruns: 3\nseed: 9\nduration: 4.0\n"
                                         "expected: {outcome: goal_reached}\n"
                                         "vary:\n  object: {x: [-0.02, 0.02]}\n  crossing: {size: [0.03, 0.04], time: [1, 3]}\n");
  const Campaign c = loadCampaign(path);
  std::filesystem::remove(path);
  CampaignOptions o1, o2;
  o1.out_dir = (tmpDir() / "j1").string();
  o2.out_dir = (tmpDir() / "j2").string();
  o1.jobs = 1;
  o2.jobs = 3;
  const CampaignResult r1 = runCampaign(c, o1);
  const CampaignResult r2 = runCampaign(c, o2);
  ASSERT_EQ(r1.runs.size(), 3u);
  for (const char* f : {"summary.json", "summary.csv", "summary.html"}) {
    const std::string a = slurp(std::filesystem::path(o1.out_dir) / f), b = slurp(std::filesystem::path(o2.out_dir) / f);
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_EQ(a, b) << f;
  }
  // 4 s cannot reach the goal: every run misses it and keeps its outputs.
  EXPECT_EQ(r1.expected_met, 0);
  for (const RunRecord& r : r1.runs) {
    EXPECT_EQ(r.outcome == RunOutcome::kTimeout || r.outcome == RunOutcome::kContact || r.outcome == RunOutcome::kBlocked, true);
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(o1.out_dir) / r.out_dir / "metrics.json")) << r.out_dir;
  }
  std::filesystem::remove_all(tmpDir());
}

}  // namespace
}  // namespace ramo::sim
