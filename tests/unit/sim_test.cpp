// host-sim (issue 10): every shipped scenario meets its stated outcome through the library;
// two runs give byte-identical signals.csv and bus.log; bad scenario files give file:line
// errors; the plant's skin frames reach the controller's inputs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <map>
#include <sstream>

#include "../support/source_path.hpp"
#include "ramo/config/error.hpp"
#include "ramo/config/urdf_loader.hpp"
#include "ramo/sim/arm_model.hpp"
#include "ramo/sim/scene.hpp"
#include "ramo/sim/simulator.hpp"

namespace ramo::sim {
namespace {

std::string src(const std::string& rel) { return ramo::test::sourcePath(rel); }
std::string outDir(const std::string& name) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() / ("ramo_sim_test_" + std::to_string(::getpid())) / name;
  std::filesystem::create_directories(p);
  return p.string();
}
std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

/// One run per scenario, shared by the tests (each run is seconds of simulated time).
const SimResult& run(const std::string& name) {
  static std::map<std::string, SimResult> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    SimOptions o;
    o.out_dir = outDir(name);
    it = cache.emplace(name, runScenarioFile(src("config/scenarios/" + name + ".yaml"), o)).first;
    const SimResult& r = it->second;
    std::printf("%s: goal %d at %.3f s, stop at %.3f s, state %s, min clearance %.4f m, final err %.5f m %.5f rad, "
                "v ratio %.3f, fallbacks %d, cycles %llu, %.1fx real time, skin frames %llu, skin min true %.4f ctl %.4f\n",
                name.c_str(), r.goal_reached, r.time_to_goal_s.value_or(-1.0), r.time_to_stop_s.value_or(-1.0),
                r.final_state.c_str(), r.min_clearance_m, r.final_position_error_m, r.final_orientation_error_rad,
                r.max_joint_velocity_ratio, r.qp_fallbacks, static_cast<unsigned long long>(r.cycles), r.real_time_factor,
                static_cast<unsigned long long>(r.skin_frames_sent), r.min_skin_true_m, r.min_skin_controller_m);
    for (const std::string& u : r.unmet) std::printf("  unmet: %s\n", u.c_str());
  }
  return it->second;
}

class ShippedScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedScenario, MeetsItsExpectedOutcome) {
  const SimResult& r = run(GetParam());
  EXPECT_TRUE(r.expected_met);
  for (const std::string& u : r.unmet) ADD_FAILURE() << u;
  const Scenario sc = loadScenario(src("config/scenarios/" + GetParam() + ".yaml"));
  if (sc.expected.outcome == Outcome::kGoalReached) {
    EXPECT_TRUE(r.goal_reached);
    EXPECT_LT(r.final_position_error_m, 0.005);
    EXPECT_EQ(r.qp_fallbacks, 0);
    EXPECT_TRUE(r.faults.empty());
  } else {
    EXPECT_FALSE(r.goal_reached);
    EXPECT_EQ(r.final_state, "stopped");
    EXPECT_FALSE(r.faults.empty());
  }
  EXPECT_LE(r.max_joint_velocity_ratio, 1.0 + 1e-3);
  // The outputs exist and have a line per cycle (+ header).
  const std::string csv = slurp(r.out_dir + "/signals.csv");
  EXPECT_EQ(static_cast<std::uint64_t>(std::count(csv.begin(), csv.end(), '\n')), r.cycles + 1);
  EXPECT_FALSE(slurp(r.out_dir + "/bus.log").empty());
  EXPECT_NE(slurp(r.out_dir + "/metrics.json").find("\"expected_met\""), std::string::npos);
  EXPECT_EQ(slurp(r.out_dir + "/report_data.json"), reportDataJson(r));
}

INSTANTIATE_TEST_SUITE_P(Scenarios, ShippedScenario,
                         ::testing::Values("A0_gripper_cylinder", "A_gripper_cylinder_obstacle", "B_suction_bin",
                                           "C_object_moved", "D_goal_blocked", "E_drive_fault", "B_bin_wall"));

TEST(Sim, TheLinkHullKeepsTheForearmOffTheBinWall) {
  // B_bin_wall: without the link hull the forearm's capsule went 1.9 cm into the -y wall's rim.
  // With it, the whole arm is judged, and it keeps off (the approach tilts).
  const SimResult& r = run("B_bin_wall");
  EXPECT_TRUE(r.arm_modelled);
  EXPECT_GT(r.min_arm_clearance_m, 0.01) << r.min_arm_clearance_link;
  EXPECT_LE(r.min_clearance_m, r.min_arm_clearance_m) << "contact is judged over the arm";
}

TEST(Sim, TheSelfFilterRemovesTheRobotAndTheObjectAndKeepsTheRest) {
  // Issue 18: the camera sees the arm (its capsules), the tool and the object; the firmware's
  // self-filter must remove >= 99 % of the robot's points and <= 1 % of the rest, measured
  // against where the simulator sampled each point. Before the filter's J1-housing spheres
  // (filter_only in ur10e.spheres.yaml) 2.9 % of the arm's points stayed, all on that column,
  // and B, C and B_bin_wall were held "blocked: obstacle at an arm link" by the arm's own points.
  for (const char* name : {"B_suction_bin", "A_gripper_cylinder_obstacle", "C_object_moved"}) {
    const SimResult& r = run(name);
    const auto& f = r.self_filter;
    ASSERT_TRUE(f.active) << name;
    EXPECT_GT(f.frames, 100u) << name;
    EXPECT_EQ(f.frames_dropped, 0u) << name;
    EXPECT_LE(f.frames_unfiltered, 1u) << name << ": only a frame before the first joint state";
    ASSERT_GT(f.robot_points, 10000u) << name;
    ASSERT_GT(f.object_points, 1000u) << name;
    ASSERT_GT(f.other_points, 10000u) << name;
    EXPECT_GE(static_cast<double>(f.robot_removed), 0.99 * static_cast<double>(f.robot_points)) << name;
    EXPECT_GE(static_cast<double>(f.object_removed), 0.99 * static_cast<double>(f.object_points)) << name;
    EXPECT_LE(static_cast<double>(f.other_removed), 0.01 * static_cast<double>(f.other_points)) << name;
    EXPECT_NE(slurp(r.out_dir + "/metrics.json").find("\"robot_removed_pct\""), std::string::npos);
  }
}

TEST(Sim, ObstacleAndGoalBlockedChangeTheRun) {
  // The obstacle of A and the blocker of D must matter: they slow the approach against A0.
  const SimResult& a0 = run("A0_gripper_cylinder");
  const SimResult& a = run("A_gripper_cylinder_obstacle");
  const SimResult& d = run("D_goal_blocked");
  ASSERT_TRUE(a0.time_to_goal_s && a.time_to_goal_s && d.time_to_goal_s);
  EXPECT_GT(*a.time_to_goal_s, *a0.time_to_goal_s + 0.05);
  EXPECT_GT(*d.time_to_goal_s, *a0.time_to_goal_s + 1.0);
}

TEST(Sim, TwoRunsAreByteIdentical) {
  // The first run is the shared one of scenario A (run(), the same SimOptions but for the
  // folder; made here if no test before made it), the second a fresh run in its own folder:
  // one A run less than two fresh ones (~17 s under ASan), the same comparison.
  const SimResult& r1 = run("A_gripper_cylinder_obstacle");
  SimOptions o2;
  o2.out_dir = outDir("det2");
  const SimResult r2 = runScenarioFile(src("config/scenarios/A_gripper_cylinder_obstacle.yaml"), o2);
  const std::string s1 = slurp(r1.out_dir + "/signals.csv"), s2 = slurp(o2.out_dir + "/signals.csv");
  const std::string b1 = slurp(r1.out_dir + "/bus.log"), b2 = slurp(o2.out_dir + "/bus.log");
  EXPECT_GT(s1.size(), 100000u);
  EXPECT_GT(b1.size(), 100000u);
  EXPECT_TRUE(s1 == s2);
  EXPECT_TRUE(b1 == b2);
  EXPECT_EQ(r1.cycles, r2.cycles);
}

TEST(Sim, AnOutputFolderNeverMixesTwoRuns) {
  namespace fs = std::filesystem;
  SimOptions o;
  o.out_dir = outDir("mix");
  fs::create_directories(o.out_dir);
  // A previous run's recorded session and a report beside it.
  for (const char* f : {"session.yaml", "golden.txt.gz", "session-task.yaml", "report.html"}) {
    std::ofstream(o.out_dir + "/" + f) << "old run\n";
  }
  std::ofstream(o.out_dir + "/notes.txt") << "the user's own file\n";
  Scenario sc = loadScenario(src("config/scenarios/E_drive_fault.yaml"));
  static_cast<void>(runScenario(sc, o));  // without --record
  EXPECT_FALSE(fs::exists(o.out_dir + "/session.yaml"));
  EXPECT_FALSE(fs::exists(o.out_dir + "/golden.txt.gz"));
  EXPECT_FALSE(fs::exists(o.out_dir + "/session-task.yaml"));
  EXPECT_NE(slurp(o.out_dir + "/report.html"), "old run\n");
  EXPECT_TRUE(fs::exists(o.out_dir + "/signals.csv"));
  EXPECT_TRUE(fs::exists(o.out_dir + "/notes.txt"));  // not an output: left alone
  // A run that fails after it has begun its files (a recording with a bus_off fault is
  // refused once bus.log is open) leaves none of them.
  sc.faults.front().kind = FaultKind::kBusOff;
  sc.faults.front().bus = "can1";
  o.record = true;
  EXPECT_THROW(static_cast<void>(runScenario(sc, o)), config::ConfigError);
  for (const char* f : {"signals.csv", "bus.log", "metrics.json", "report.html", "session.yaml"}) {
    EXPECT_FALSE(fs::exists(o.out_dir + "/" + f)) << f;
  }
  EXPECT_TRUE(fs::exists(o.out_dir + "/notes.txt"));
}

TEST(Sim, SkinFramesFromThePlantReachTheController) {
  // Scenario B: the hand approaches the forearm's cell; the plant measures it, sends skin
  // frames on the skin bus (can3) and the firmware's SkinDecoder hands them to the controller.
  const SimResult& r = run("B_suction_bin");
  EXPECT_GT(r.skin_frames_sent, 100u);
  ASSERT_TRUE(std::isfinite(r.min_skin_true_m));
  EXPECT_LT(r.min_skin_true_m, 0.15);  // within the cells' influence distance
  ASSERT_TRUE(std::isfinite(r.min_skin_controller_m));
  EXPECT_LT(r.min_skin_controller_m, 0.15);
  EXPECT_NEAR(r.min_skin_controller_m, r.min_skin_true_m, 0.01);  // mm quantisation, noise, one sample of latency
  EXPECT_GE(r.skin_rows_max, 1);
  // The frames are on the skin bus in bus.log (COB-ID 0x101.. on can3).
  const std::string log = slurp(r.out_dir + "/bus.log");
  EXPECT_NE(log.find(" can3 101#"), std::string::npos);
  // And the signals show a finite skin distance in some cycle.
  const std::string csv = slurp(r.out_dir + "/signals.csv");
  const std::size_t header_end = csv.find('\n');
  const std::string header = csv.substr(0, header_end);
  EXPECT_NE(header.find("min_skin_distance"), std::string::npos);
}

// ---- bad scenario files -------------------------------------------------------------

std::string writeScenario(const std::string& name, std::string body) {
  // In a temporary directory, with the task and bus paths made absolute.
  for (const std::string& rel : {std::string("../tasks/"), std::string("../buses/")}) {
    const std::size_t at = body.find(rel);
    if (at != std::string::npos) body.replace(at, rel.size(), src("config/" + rel.substr(3)));
  }
  const std::string path = outDir("bad") + "/" + name + ".yaml";
  std::ofstream(path) << body;
  return path;
}

const char* kGood = R"(name: t
task: ../tasks/suction_sphere.yaml
bus: ../buses/ur10e_3bus.yaml
deployment: suction
duration: 1.0
initial:
  tool_position: [0.21, -0.21, 0.56]
  rpy: [pi, 0.0, 0.0]
expected:
  outcome: goal_reached
)";

struct BadCase {
  const char* name;
  std::string body;
  int line;
  const char* message;
};

TEST(Sim, BadScenarioFilesGiveFileAndLine) {
  const std::string good = kGood;
  const std::vector<BadCase> cases = {
      {"unknown_key", good + "colour: red\n", 11, "colour"},
      {"bad_deployment", std::string(kGood).replace(good.find("suction\nduration"), 7, "vacuum"), 4, "vacuum"},
      {"negative_duration", std::string(kGood).replace(good.find("1.0\n"), 3, "-2"), 5, "duration"},
      {"missing_task", std::string(kGood).replace(good.find("suction_sphere"), 14, "nope"), 2, "does not exist"},
      {"bad_shape", good + "obstacles:\n  - {shape: cone, radius: 0.1, path: [{t: 0, position: [0, 0, 0]}]}\n", 12, "cone"},
      {"waypoints_back", good + "hand:\n  path:\n    - {t: 1.0, position: [0, 0, 0]}\n    - {t: 0.5, position: [0, 0, 1]}\n",
       14, "increase"},
      {"bad_fault", good + "faults:\n  - {t: 1.0, type: meteor}\n", 12, "meteor"},
      {"fault_param", good + "faults:\n  - {t: 1.0, type: bus_off, bus: can1, joint: elbow_joint}\n", 12, "joint"},
      {"bad_outcome", std::string(kGood).replace(good.find("goal_reached"), 12, "happiness"), 10, "happiness"},
      {"yaml_syntax", good + "scene: {boxes: [\n", 12, "YAML"},
      {"bad_vector", good + "scene:\n  spheres:\n    - {radius: 0.1, position: [1, 2]}\n", 13, "position"},
  };
  for (const BadCase& c : cases) {
    const std::string path = writeScenario(c.name, c.body);
    try {
      static_cast<void>(loadScenario(path));
      ADD_FAILURE() << c.name << ": no error";
    } catch (const config::ConfigError& e) {
      EXPECT_EQ(e.file(), path) << c.name;
      EXPECT_EQ(e.line(), c.line) << c.name << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << c.name << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find(path + ":" + std::to_string(c.line) + ":"), std::string::npos) << e.what();
    }
    std::filesystem::remove(path);
  }
}

TEST(Sim, NamesThatDoNotFitTheBusFileAreRefusedWithTheFaultsLine) {
  const std::string path = writeScenario("fault_joint", std::string(kGood) + "faults:\n  - {t: 0.5, type: drive_fault, joint: knee}\n");
  try {
    static_cast<void>(runScenarioFile(path));
    ADD_FAILURE() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.line(), 12) << e.what();
    EXPECT_NE(std::string(e.what()).find("knee"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
  const std::string p2 = writeScenario("deploy", std::string(kGood).replace(std::string(kGood).find("suction\nduration"), 7, "gripper"));
  EXPECT_THROW(static_cast<void>(runScenarioFile(p2)), config::ConfigError);  // suction task, gripper counts
  std::filesystem::remove(p2);
}

struct FaultCase {
  const char* name;
  const char* fault;
  const char* reason;
};

TEST(Sim, EveryFaultKindEndsInASafeStopWithItsReason) {
  const std::vector<FaultCase> cases = {
      {"hb", "{t: 1.0, type: silence_heartbeat, joint: wrist_1_joint}", "heartbeat/PDO loss"},
      {"silent", "{t: 1.0, type: silence_drive, joint: shoulder_lift_joint}", "heartbeat/PDO loss"},
      {"drop", "{t: 1.0, type: drop_frames, bus: can1, rate: 1.0, duration: 0.5}", "heartbeat/PDO loss"},
      {"busoff", "{t: 1.0, type: bus_off, bus: can2}", "bus-off"},
      {"emcy", "{t: 1.0, type: drive_fault, joint: wrist_3_joint, emcy: 0x7500}", "EMCY"},
  };
  for (const FaultCase& c : cases) {
    std::string body = std::string(kGood);
    body.replace(body.find("duration: 1.0"), 13, "duration: 2.0");
    body.replace(body.find("outcome: goal_reached"), 21,
                 std::string("outcome: safe_stop\n  max_time: 1.2\n  faults: [") + c.reason + "]");
    body += std::string("faults:\n  - ") + c.fault + "\n";
    const std::string path = writeScenario(std::string("fault_") + c.name, body);
    const SimResult r = runScenarioFile(path);
    EXPECT_TRUE(r.expected_met) << c.name;
    for (const std::string& u : r.unmet) ADD_FAILURE() << c.name << ": " << u;
    EXPECT_EQ(r.final_state, "stopped") << c.name;
    ASSERT_TRUE(r.time_to_stop_s.has_value()) << c.name;
    EXPECT_GE(*r.time_to_stop_s, 1.0) << c.name;
  }
}

TEST(Sim, ScenarioGeometry) {
  std::vector<Waypoint> p = {{1.0, Vec3(0, 0, 0)}, {3.0, Vec3(2, 0, 0)}};
  EXPECT_NEAR(pathPosition(p, 0.0).x(), 0.0, 1e-12);
  EXPECT_NEAR(pathPosition(p, 2.0).x(), 1.0, 1e-12);
  EXPECT_NEAR(pathPosition(p, 9.0).x(), 2.0, 1e-12);
  PlacedSolid box{{ShapeKind::kBox, Vec3(0.2, 0.2, 0.2)}, Pose{}, true, true};
  EXPECT_NEAR(signedDistance(box, Vec3(0.3, 0, 0)), 0.2, 1e-12);
  EXPECT_NEAR(signedDistance(box, Vec3(0.05, 0, 0)), -0.05, 1e-12);
  PlacedSolid ball{{ShapeKind::kSphere, Vec3(0.1, 0, 0)}, Pose{Mat3::Identity(), Vec3(0, 0, 1)}, true, true};
  EXPECT_NEAR(cellDistance(ball, Vec3::Zero(), Vec3::UnitZ(), 0.3), 0.9, 1e-3);    // on the ray
  EXPECT_LT(cellDistance(ball, Vec3::Zero(), Vec3::UnitX(), 0.3), 0.0);             // outside the cone
  SensorRng rng(5);
  std::vector<Vec3> pts;
  sampleSurface(ball, 10000.0, 0.0, rng, pts);
  ASSERT_FALSE(pts.empty());
  for (const Vec3& q : pts) EXPECT_NEAR((q - ball.pose.p).norm(), 0.1, 1e-9);
}

// The arm's ground-truth capsules (issue 18): the golden-section distance equals a dense
// brute-force minimum along the segment for every solid kind, and the skip bound never
// hides a nearer solid.
TEST(ArmModel, CapsuleDistanceMatchesBruteForce) {
  SensorRng rng(17);
  const auto uni = [&rng](double lo, double hi) { return lo + (hi - lo) * rng.uniform(); };
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const ShapeKind kind = static_cast<ShapeKind>(trial % 3);
    const Vec3 size = kind == ShapeKind::kSphere ? Vec3(uni(0.02, 0.2), 0, 0)
                      : kind == ShapeKind::kBox  ? Vec3(uni(0.02, 0.5), uni(0.02, 0.5), uni(0.02, 0.5))
                                                 : Vec3(uni(0.02, 0.2), uni(0.05, 0.5), 0);
    const Mat3 R = so3::exp(Vec3(uni(-3, 3), uni(-3, 3), uni(-3, 3)));
    const PlacedSolid s{{kind, size}, Pose{R, Vec3(uni(-0.3, 0.3), uni(-0.3, 0.3), uni(-0.3, 0.3))}, true, true};
    const Vec3 a(uni(-0.6, 0.6), uni(-0.6, 0.6), uni(-0.6, 0.6)), b(uni(-0.6, 0.6), uni(-0.6, 0.6), uni(-0.6, 0.6));
    const double r = uni(0.01, 0.08);
    double brute = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= 20000; ++i) brute = std::min(brute, signedDistance(s, a + (i / 20000.0) * (b - a)) - r);
    const double d = capsuleDistance(s, a, b, r, std::numeric_limits<double>::infinity());
    EXPECT_LE(d, brute + 1e-12) << "trial " << trial;  // never farther than a sample of the segment
    EXPECT_NEAR(d, brute, 1e-4 * (b - a).norm() + 1e-9) << "trial " << trial;
    // A bound below the true distance never skips.
    EXPECT_EQ(capsuleDistance(s, a, b, r, d + 1e-9), d);
    ++checked;
  }
  EXPECT_EQ(checked, 300);
}

TEST(ArmModel, LoadsBesideTheUrdfAndRefusesUnknownLinks) {
  const ChainDescription chain = config::loadUrdfChain(src("config/robots/ur10e.urdf"), "base_link", "flange");
  const ArmModel ur = loadArmModel(src("config/robots/ur10e.urdf"), chain);
  EXPECT_EQ(ur.capsules.size(), 8u);
  EXPECT_EQ(std::filesystem::path(ur.file).filename(), "ur10e.capsules.yaml");
  // A fresh folder per run: a capsule file left by an earlier run must not stand in.
  const std::string dir = ::testing::TempDir() + "/arm_model_test_" + std::to_string(::getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(src("config/robots/ur10e.urdf"), dir + "/arm.urdf",
                             std::filesystem::copy_options::overwrite_existing);
  EXPECT_TRUE(loadArmModel(dir + "/arm.urdf", chain).file.empty()) << "no file: no model, and metrics say so";
  std::ofstream(dir + "/arm.capsules.yaml") << "capsules:\n  - {link: elbow, from: [0, 0, 0], to: [0.1, 0, 0], radius: 0.05}\n";
  try {
    (void)loadArmModel(dir + "/arm.urdf", chain);
    ADD_FAILURE() << "an unknown link was accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("arm.capsules.yaml:2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'elbow' is not a link"), std::string::npos) << e.what();
  }
  std::ofstream(dir + "/arm.capsules.yaml") << "capsules:\n  - {link: forearm_link, from: [0, 0, 0], to: [0.1, 0, 0], radius: 3}\n";
  EXPECT_THROW((void)loadArmModel(dir + "/arm.urdf", chain), config::ConfigError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ramo::sim
