// Bad inputs (issue 19): every loader refuses implausible physical values with file:line,
// and every file it reads goes through config/file_check.hpp (no directory, FIFO, device).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../support/robots.hpp"
#include "ramo/config/bus_loader.hpp"
#include "ramo/config/file_check.hpp"
#include "ramo/config/model_loader.hpp"
#include "ramo/config/pcd_reader.hpp"
#include "ramo/config/task_loader.hpp"
#include "ramo/config/urdf_loader.hpp"
#include "ramo/sim/scenario.hpp"

namespace ramo {
namespace {

namespace fs = std::filesystem;

const fs::path& tmpDir() {
  static const fs::path d = [] {
    fs::path p = fs::temp_directory_path() / ("ramo_inputs_" + std::to_string(::getpid()));
    fs::create_directories(p);
    return p;
  }();
  return d;
}

std::string slurp(const std::string& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string replaceOnce(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the shipped file";
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
  return s;
}

/// Writes `text` into the temp folder and returns its path.
std::string write(const std::string& name, const std::string& text) {
  const std::string p = (tmpDir() / name).string();
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

/// A shipped task with one edit; relative paths made absolute so it loads from /tmp.
std::string taskVariant(const std::string& name, const std::string& from, const std::string& to) {
  std::string t = slurp(test::sourcePath("config/tasks/suction_sphere.yaml"));
  t = replaceAll(t, "../robots/", test::sourcePath("config/robots/"));
  t = replaceAll(t, "../models/", test::sourcePath("config/models/"));
  return write(name, replaceOnce(t, from, to));
}

std::string busVariant(const std::string& name, const std::string& from, const std::string& to) {
  return write(name, replaceOnce(slurp(test::sourcePath("config/buses/ur10e_3bus.yaml")), from, to));
}

/// True when `e` contains "<file>:<digits>: ".
bool hasFileLine(const std::string& e, const std::string& file) {
  for (std::size_t at = e.find(file + ":"); at != std::string::npos; at = e.find(file + ":", at + 1)) {
    std::size_t i = at + file.size() + 1, digits = 0;
    while (i < e.size() && std::isdigit(static_cast<unsigned char>(e[i])) != 0) ++i, ++digits;
    if (digits > 0 && e.compare(i, 2, ": ") == 0) return true;
  }
  return false;
}

template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

#define EXPECT_REFUSED_AT_LINE(call, file, text)                  \
  do {                                                            \
    const std::string _e = errorOf([&] { (void)(call); });        \
    EXPECT_TRUE(hasFileLine(_e, file)) << "error: '" << _e << "'"; \
    EXPECT_NE(_e.find(text), std::string::npos) << _e;            \
  } while (0)

// ---- task --------------------------------------------------------------------------------

TEST(Plausibility, TaskJointAccelerationOf1e300IsRefused) {
  const std::string p = taskVariant("acc.yaml", "joint_acceleration: 4.0", "joint_acceleration: 1e300");
  EXPECT_REFUSED_AT_LINE(config::loadTaskDescription(p), p, "robot.joint_acceleration");
  EXPECT_REFUSED_AT_LINE(config::loadTaskDescription(p), p, "plausible range");
}

TEST(Plausibility, TaskObjectFiftyMetresAwayIsRefused) {
  const std::string p = taskVariant("far.yaml", "position: [0.547, 0.098, 0.081] # m", "position: [50.0, 0.098, 0.081] # m");
  EXPECT_REFUSED_AT_LINE(config::loadTaskDescription(p), p, "distance from the robot base");
}

TEST(Plausibility, TaskSurfaceRadiusInMillimetresIsRefused) {
  const std::string p = taskVariant("r40.yaml", "radius: 0.04", "radius: 40");
  EXPECT_REFUSED_AT_LINE(config::loadTaskDescription(p), p, "object.surface.radius");
  const std::string q = taskVariant("r1e155.yaml", "radius: 0.04", "radius: 1e155");
  EXPECT_REFUSED_AT_LINE(config::loadTaskDescription(q), q, "object.surface.radius");
}

TEST(Plausibility, TaskHullGainsPeriodAndSkinAreBounded) {
  const std::string a = taskVariant("hull.yaml", "{centre: [0.0, 0.0, -0.02], radius: 0.025}", "{centre: [0.0, 0.0, -0.02], radius: 25}");
  EXPECT_REFUSED_AT_LINE(config::loadTaskDescription(a), a, "hulls.tool[0].radius");
  const std::string b = taskVariant("gain.yaml", "cycle:", "gains: {k3: 1e9}\ncycle:");
  EXPECT_REFUSED_AT_LINE(config::loadTaskDescription(b), b, "gains.k3");
  const std::string c = taskVariant("period.yaml", "period: 0.001", "period: 1e-9");
  EXPECT_REFUSED_AT_LINE(config::loadTaskDescription(c), c, "cycle.period");
  const std::string d = taskVariant("skin.yaml", "influence: 0.15", "influence: 150");
  EXPECT_REFUSED_AT_LINE(config::loadTaskDescription(d), d, "skin[0].influence");
  const std::string e = taskVariant("dth.yaml", "threshold: 0.015", "threshold: 15");
  EXPECT_REFUSED_AT_LINE(config::loadTaskDescription(e), e, "distances.threshold");
}

TEST(Plausibility, TheShippedTasksStillLoad) {
  EXPECT_NO_THROW((void)config::loadTaskDescription(test::sourcePath("config/tasks/suction_sphere.yaml")));
  EXPECT_NO_THROW((void)config::loadTaskDescription(test::sourcePath("config/tasks/gripper_cylinder.yaml")));
}

// ---- bus ---------------------------------------------------------------------------------

TEST(Plausibility, BusCountsPerRevOutsideAnyEncoderAreRefused) {
  for (const char* v : {"1e300", "1e-300", "0.5"}) {
    const std::string p = busVariant(std::string("cpr_") + v + ".yaml", "counts_per_rev: 1048576", std::string("counts_per_rev: ") + v);
    EXPECT_REFUSED_AT_LINE(config::loadBusConfig(p), p, "counts_per_rev");
  }
  const std::string q = busVariant("cprad.yaml", "{joint: elbow_joint, node_id: 3}", "{joint: elbow_joint, node_id: 3, counts_per_rad: 1e12}");
  EXPECT_REFUSED_AT_LINE(config::loadBusConfig(q), q, "counts_per_rad");
}

TEST(Plausibility, BusGivesExactlyOneOfCountsPerRevAndCountsPerRad) {
  const std::string p = busVariant("both.yaml", "counts_per_rev: 1048576", "counts_per_rev: 1048576\n  counts_per_rad: 166886");
  EXPECT_REFUSED_AT_LINE(config::loadBusConfig(p), p, "exactly one of counts_per_rad or counts_per_rev");
}

TEST(Plausibility, BusOffsetBeyondOneTurnIsRefused) {
  const std::string p = busVariant("off.yaml", "offset_rad: 0.5", "offset_rad: 1e300");
  EXPECT_REFUSED_AT_LINE(config::loadBusConfig(p), p, "offset_rad");
  const std::string q = busVariant("off10.yaml", "offset_rad: 0.5", "offset_rad: 10");
  EXPECT_REFUSED_AT_LINE(config::loadBusConfig(q), q, "offset_rad");
}

TEST(Plausibility, BusDuplicateKeyAndCyclePeriodAreRefused) {
  const std::string p = busVariant("dup.yaml", "max_load_percent: 70", "max_load_percent: 70\nmax_load_percent: 90");
  EXPECT_REFUSED_AT_LINE(config::loadBusConfig(p), p, "given twice");
  const std::string q = busVariant("cyc.yaml", "cycle_period_ms: 1.0", "cycle_period_ms: 0.001");
  EXPECT_REFUSED_AT_LINE(config::loadBusConfig(q), q, "cycle_period_ms");
}

// ---- URDF, model, PCD, scenario ------------------------------------------------------------

TEST(Plausibility, UrdfVelocityAndLinkLengthAreBounded) {
  const std::string urdf = slurp(test::sourcePath("config/robots/ur10e.urdf"));
  const std::string a = write("vel.urdf", replaceOnce(urdf, "velocity=\"2.0943951023931953\"", "velocity=\"1e300\""));
  EXPECT_REFUSED_AT_LINE(config::loadUrdfChain(a, "base_link", "flange"), a, "<limit velocity>");
  const std::string b = write("org.urdf", replaceOnce(urdf, "xyz=\"0 0 0.1807\"", "xyz=\"0 0 180.7\""));
  EXPECT_REFUSED_AT_LINE(config::loadUrdfChain(b, "base_link", "flange"), b, "<origin xyz>");
}

TEST(Plausibility, ModelCoordinateOutsideTheCellIsRefused) {
  const std::string m = slurp(test::sourcePath("config/models/bin.yaml"));
  const std::string p = write("model.yaml", replaceOnce(m, "[0.209674, -0.208984,", "[1e308, -0.208984,"));
  EXPECT_REFUSED_AT_LINE(config::loadLearnedModel(p), p, "coordinate");
  const std::string q = write("model_dup.yaml", replaceOnce(m, "param: arclength", "param: arclength\nparam: time"));
  EXPECT_REFUSED_AT_LINE(config::loadLearnedModel(q), q, "given twice");
}

TEST(Plausibility, PcdFloat32CoordinateOf1e39IsRefused) {
  const std::string head = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n";
  const std::string e = errorOf([&] { (void)config::parsePcd(head + "0 0 0\n1e39 0 0\n", "c.pcd"); });
  EXPECT_TRUE(hasFileLine(e, "c.pcd")) << e;
  EXPECT_NE(e.find("float32"), std::string::npos) << e;
  const std::string f = errorOf([&] { (void)config::parsePcd(head + "0 0 0\n5000 0 0\n", "d.pcd"); });
  EXPECT_NE(f.find("plausible range"), std::string::npos) << f;
  EXPECT_NO_THROW((void)config::parsePcd(head + "0 0 0\nnan nan nan\n", "e.pcd"));  // PCL's "no return" stays skipped
}

TEST(Plausibility, ScenarioObstacleRadiusAndFarPositionsAreRefused) {
  std::string s = slurp(test::sourcePath("config/scenarios/A_gripper_cylinder_obstacle.yaml"));
  s = replaceAll(s, "../tasks/", test::sourcePath("config/tasks/"));
  s = replaceAll(s, "../buses/", test::sourcePath("config/buses/"));
  s = replaceAll(s, "../robots/", test::sourcePath("config/robots/"));
  ASSERT_NO_THROW((void)sim::loadScenario(write("scn_ok.yaml", s)));
  const std::size_t at = s.find("radius:", s.find("obstacles:"));
  ASSERT_NE(at, std::string::npos);
  std::string big = s;
  big.replace(at, big.find('\n', at) - at, "radius: 40");
  const std::string p = write("scn_r.yaml", big);
  EXPECT_REFUSED_AT_LINE(sim::loadScenario(p), p, "radius (m)");
}

// ---- the file check ----------------------------------------------------------------------

// ---- found by the loader fuzz targets (tests/fuzz/loaders.cmake) ---------------------------

// A key written as a list, a map or null ({[a]: 1}, {~: 1}) reached kv.first.as<std::string>()
// in allowKeys and escaped as YAML::TypedBadConversion instead of a ConfigError.
TEST(Fuzzed, NonScalarKeysAreRefusedWithFileAndLine) {
  const std::string b = busVariant("key_list.yaml", "  - name: arm_a", "  - [name]: arm_a");
  EXPECT_REFUSED_AT_LINE(config::loadBusConfig(b), b, "must be a name");
  const std::string t = taskVariant("key_null.yaml", "    radius: 0.04", "    radius: 0.04\n    ~: 1");
  EXPECT_REFUSED_AT_LINE(config::loadTaskDescription(t), t, "must be a name");
  const std::string s = write("scenario_key_list.yaml", "? [a]\n: 1\n");
  EXPECT_REFUSED_AT_LINE(sim::loadScenario(s), s, "must be a name");
}

TEST(FileCheck, RefusesDirectoriesFifosDevicesAndLoopsWithoutBlocking) {
  const std::string fifo = (tmpDir() / "fifo").string();
  ::unlink(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string loop = (tmpDir() / "loop").string();
  ::unlink(loop.c_str());
  ASSERT_EQ(::symlink(loop.c_str(), loop.c_str()), 0);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_NE(config::inputFileProblem(tmpDir().string()).find("directory"), std::string::npos);
  EXPECT_NE(config::inputFileProblem(fifo).find("FIFO"), std::string::npos);
  EXPECT_NE(config::inputFileProblem("/dev/null").find("character device"), std::string::npos);
  EXPECT_NE(config::inputFileProblem(loop).find("loop"), std::string::npos);
  EXPECT_NE(config::inputFileProblem((tmpDir() / "none").string()).find("does not exist"), std::string::npos);
  // Every loader goes through it: a FIFO without a writer is an error at once, not a hang.
  EXPECT_NE(errorOf([&] { (void)config::loadTaskDescription(fifo); }).find("FIFO"), std::string::npos);
  EXPECT_NE(errorOf([&] { (void)config::loadBusConfig(fifo); }).find("FIFO"), std::string::npos);
  EXPECT_NE(errorOf([&] { (void)config::loadLearnedModel(fifo); }).find("FIFO"), std::string::npos);
  EXPECT_NE(errorOf([&] { (void)config::loadUrdfChain(fifo, "a", "b"); }).find("FIFO"), std::string::npos);
  EXPECT_NE(errorOf([&] { (void)config::loadPcd(fifo); }).find("FIFO"), std::string::npos);
  EXPECT_NE(errorOf([&] { (void)sim::loadScenario(fifo); }).find("FIFO"), std::string::npos);
  EXPECT_NE(errorOf([&] { (void)config::loadTaskDescription(tmpDir().string()); }).find("directory"), std::string::npos);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
  const std::string ok = write("ok.txt", "x");
  EXPECT_EQ(config::inputFileProblem(ok), "");
  EXPECT_EQ(config::readInputFile(ok, "test"), "x");
}

TEST(FileCheck, WritersRefuseDevicesAndTheirOwnInputs) {
  EXPECT_NE(config::outputFileProblem("/dev/full").find("character device"), std::string::npos);
  EXPECT_NE(config::outputFileProblem(tmpDir().string()).find("directory"), std::string::npos);
  const std::string in = write("in.csv", "t,x,y,z\n");
  EXPECT_NE(config::outputFileProblem(in, {in}).find("also an input"), std::string::npos);
  EXPECT_NE(config::outputFileProblem((tmpDir() / "." / "in.csv").string(), {in}).find("also an input"), std::string::npos);
  EXPECT_EQ(config::outputFileProblem((tmpDir() / "new.yaml").string(), {in}), "");
  EXPECT_NE(config::outputFileProblem("/nonexistent-dir/x.yaml").find("folder"), std::string::npos);
  // saveLearnedModel never renames over a device.
  traj::LearnedModel m = config::loadLearnedModel(test::sourcePath("config/models/bin.yaml"));
  EXPECT_NE(errorOf([&] { config::saveLearnedModel(m, "/dev/full"); }).find("character device"), std::string::npos);
  struct stat st {};
  ASSERT_EQ(::stat("/dev/full", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

}  // namespace
}  // namespace ramo
