// Recorded-session files (ramo/firmware/session_record.hpp, ramo/plant/session_replay.hpp): the perception log
// round trip, bad input of every kind giving a ConfigError that names the file and the
// line or record, the command-stream comparison (exact and with a tolerance) and the
// capture bus.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <functional>
#include <fstream>
#include <random>
#include <string>

#include "../support/source_path.hpp"
#include "ramo/plant/session_replay.hpp"
#include "ramo/hal/virtual_bus.hpp"

namespace {

using namespace ramo;
namespace fs = std::filesystem;

class SessionFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (fs::temp_directory_path() / ("ramo_session_test_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name()))
               .string();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& f) const { return dir_ + "/" + f; }
  void write(const std::string& f, const std::string& text) const {
    std::ofstream o(path(f), std::ios::binary | std::ios::trunc);
    o << text;
  }
  /// A valid manifest with the shipped task and bus, and empty logs.
  void validSession(const std::string& extra = "") const {
    firmware::PerceptionLogWriter w(path("perception.bin.gz"));
    w.close();
    firmware::writeGzipFile(path("bus.log.gz"), "");
    write("session.yaml", "format: ramo-session 1\nname: t\ntask: " + test::sourcePath("config/tasks/suction_sphere.yaml") +
                              "\nbus: " + test::sourcePath("config/buses/ur10e_3bus.yaml") +
                              "\ncycles: 10\nperiod: 0.001\n" + extra);
  }
  static std::string errorOf(const std::function<void()>& f) {
    try {
      f();
    } catch (const config::ConfigError& e) {
      return e.what();
    }
    return "(no error)";
  }
  std::string dir_;
};

TEST_F(SessionFiles, PerceptionLogRoundTripIsExact) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  std::vector<Vec3> pts(1000);
  for (Vec3& p : pts) p = Vec3(u(rng), u(rng), u(rng));
  firmware::roundToFloat(pts.data(), pts.size());
  Pose pose;
  pose.R = so3::exp(Vec3(0.1, -0.2, 0.3));
  pose.p = Vec3(0.1234567890123, -0.5, 0.25);
  {
    firmware::PerceptionLogWriter w(path("p.bin.gz"));
    w.object(0, 0, pose);
    ASSERT_TRUE(w.cloud(0, 5, pts.data(), static_cast<int>(pts.size())));
    w.object(33, 33'000'000, pose);
    EXPECT_EQ(w.records(), 3u);
  }  // the destructor writes the file
  const auto recs = firmware::readPerceptionLog(path("p.bin.gz"));
  ASSERT_EQ(recs.size(), 3u);
  EXPECT_EQ(recs[0].kind, firmware::PerceptionRecord::Kind::kObject);
  EXPECT_EQ(recs[0].pose.R, pose.R);  // bit for bit
  EXPECT_EQ(recs[0].pose.p, pose.p);
  EXPECT_EQ(recs[1].kind, firmware::PerceptionRecord::Kind::kCloud);
  EXPECT_EQ(recs[1].stamp_ns, 5);
  ASSERT_EQ(recs[1].points.size(), pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) EXPECT_EQ(recs[1].points[i], pts[i]);
  EXPECT_EQ(recs[2].cycle, 33u);
  EXPECT_EQ(recs[2].stamp_ns, 33'000'000);
}

TEST_F(SessionFiles, ANonFinitePointIsRefusedByTheWriter) {
  firmware::PerceptionLogWriter w(path("p.bin.gz"));
  const Vec3 bad(0.0, std::numeric_limits<double>::quiet_NaN(), 0.0);
  EXPECT_FALSE(w.cloud(0, 0, &bad, 1));
  EXPECT_EQ(w.records(), 0u);
}

TEST_F(SessionFiles, BadPerceptionLogsNameTheRecord) {
  write("empty.bin", "");
  EXPECT_NE(errorOf([&] { static_cast<void>(firmware::readPerceptionLog(path("empty.bin"))); }).find("RAMOPERC"), std::string::npos);
  std::string head = "RAMOPERC";
  head.append("\x02\0\0\0\0\0\0\0", 8);
  write("v2.bin", head);
  EXPECT_NE(errorOf([&] { static_cast<void>(firmware::readPerceptionLog(path("v2.bin"))); }).find("version 2"), std::string::npos);
  // A good file, then cut inside the second record.
  Pose pose;
  {
    firmware::PerceptionLogWriter w(path("good.bin"));
    w.object(0, 0, pose);
    w.object(1, 1, pose);
  }
  const std::string good = firmware::readFileMaybeGzip(path("good.bin"));
  write("cut.bin", good.substr(0, good.size() - 10));
  const std::string cut = errorOf([&] { static_cast<void>(firmware::readPerceptionLog(path("cut.bin"))); });
  EXPECT_NE(cut.find("record 2"), std::string::npos) << cut;
  EXPECT_NE(cut.find("truncated"), std::string::npos) << cut;
  // Unknown kind in record 1.
  std::string kind = good;
  kind[16] = 9;
  write("kind.bin", kind);
  EXPECT_NE(errorOf([&] { static_cast<void>(firmware::readPerceptionLog(path("kind.bin"))); }).find("unknown record kind 9"),
            std::string::npos);
  // Cycles out of order: record 2 at cycle 0 after record 1 at cycle 1.
  {
    firmware::PerceptionLogWriter w(path("order.bin"));
    w.object(1, 0, pose);
    w.object(0, 0, pose);
  }
  EXPECT_NE(errorOf([&] { static_cast<void>(firmware::readPerceptionLog(path("order.bin"))); }).find("record 2"),
            std::string::npos);
  // NaN in a pose.
  std::string nan = good;
  const double q = std::numeric_limits<double>::quiet_NaN();
  std::memcpy(nan.data() + 16 + 24, &q, sizeof q);
  write("nan.bin", nan);
  EXPECT_NE(errorOf([&] { static_cast<void>(firmware::readPerceptionLog(path("nan.bin"))); }).find("not finite"), std::string::npos);
}

TEST_F(SessionFiles, TruncatedGzipIsAnError) {
  std::string big(200000, 'x');
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = static_cast<char>('a' + (i * 7919) % 26);
  firmware::writeGzipFile(path("a.gz"), big);
  EXPECT_EQ(firmware::readFileMaybeGzip(path("a.gz")), big);
  const std::string z = [&] {
    std::ifstream i(path("a.gz"), std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(i), {});
  }();
  write("cut.gz", z.substr(0, z.size() / 2));
  const std::string e = errorOf([&] { static_cast<void>(firmware::readFileMaybeGzip(path("cut.gz"))); });
  EXPECT_NE(e.find("cut.gz"), std::string::npos) << e;
  EXPECT_NE(e.find("gzip"), std::string::npos) << e;
  EXPECT_NE(errorOf([&] { static_cast<void>(firmware::readFileMaybeGzip(path("missing.gz"))); }).find("missing.gz"),
            std::string::npos);
}

TEST_F(SessionFiles, ManifestErrorsNameTheLine) {
  validSession();
  const firmware::SessionManifest m = firmware::loadSessionManifest(dir_);
  EXPECT_EQ(m.cycles, 10u);
  EXPECT_EQ(m.name, "t");
  EXPECT_TRUE(m.golden.empty());

  validSession("colour: blue\n");
  std::string e = errorOf([&] { static_cast<void>(firmware::loadSessionManifest(dir_)); });
  EXPECT_NE(e.find("colour"), std::string::npos) << e;
  EXPECT_NE(e.find("session.yaml"), std::string::npos) << e;

  validSession();
  write("session.yaml", "format: ramo-session 2\nname: t\n");
  e = errorOf([&] { static_cast<void>(firmware::loadSessionManifest(dir_)); });
  EXPECT_NE(e.find("ramo-session 1"), std::string::npos) << e;
  EXPECT_NE(e.find(":1"), std::string::npos) << e;

  write("session.yaml", "format: ramo-session 1\nname: t\ntask: nowhere.yaml\nbus: x\ncycles: 1\nperiod: 0.001\n");
  e = errorOf([&] { static_cast<void>(firmware::loadSessionManifest(dir_)); });
  EXPECT_NE(e.find("nowhere.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find(":3"), std::string::npos) << e;

  validSession();
  fs::remove(path("bus.log.gz"));
  e = errorOf([&] { static_cast<void>(firmware::loadSessionManifest(dir_)); });
  EXPECT_NE(e.find("bus.log.gz"), std::string::npos) << e;

  validSession("cycles: -3\n");  // a duplicate key is a YAML error too; either way an error
  EXPECT_NE(errorOf([&] { static_cast<void>(firmware::loadSessionManifest(dir_)); }), "(no error)");

  EXPECT_NE(errorOf([&] { static_cast<void>(firmware::loadSessionManifest(dir_ + "/nope")); }).find("not a session"),
            std::string::npos);
}

TEST_F(SessionFiles, LogsAndGoldenAreFilesOfTheSessionFolder) {
  // bus_log: /etc/passwd was taken, and a path out of the folder breaks when it moves.
  for (const char* bad : {"bus_log: /etc/passwd\n", "perception: ../perception.bin.gz\n", "golden: sub/golden.txt.gz\n",
                          "bus_log: ..\n"}) {
    validSession(bad);
    const std::string e = errorOf([&] { static_cast<void>(firmware::loadSessionManifest(dir_)); });
    EXPECT_NE(e.find("expected a file name inside the session folder"), std::string::npos) << bad << ": " << e;
    EXPECT_NE(e.find("session.yaml:7"), std::string::npos) << e;
  }
}

TEST_F(SessionFiles, AFailedGzipWriteLeavesTheOldFile) {
  firmware::writeGzipFile(path("s.gz"), "old");
  // A directory named like the temporary file makes the write fail before the rename.
  fs::create_directory(path("s.gz.tmp"));
  EXPECT_NE(errorOf([&] { firmware::writeGzipFile(path("s.gz"), "new"); }), "(no error)");
  EXPECT_EQ(firmware::readFileMaybeGzip(path("s.gz")), "old");
  fs::remove(path("s.gz.tmp"));
  firmware::writeGzipFile(path("s.gz"), "new");
  EXPECT_EQ(firmware::readFileMaybeGzip(path("s.gz")), "new");
  EXPECT_FALSE(fs::exists(path("s.gz.tmp")));
}

TEST_F(SessionFiles, ASnapshotMakesTheSessionRelocatable) {
  validSession();
  firmware::SessionManifest m = firmware::loadSessionManifest(dir_);
  firmware::snapshotSessionConfig(dir_, m);
  firmware::writeSessionManifest(dir_, m);
  for (const char* f : {"session-task.yaml", "session-bus.yaml", "session-robot.urdf", "session-model.yaml",
                        "session-spheres.yaml"}) {
    EXPECT_TRUE(fs::is_regular_file(path(f))) << f;
  }
  // Moved two levels deeper: every file the manifest names is inside the folder.
  const std::string moved = dir_ + "_moved/a/b";
  fs::create_directories(moved);
  fs::rename(dir_, moved + "/s");
  const firmware::SessionManifest n = firmware::loadSessionManifest(moved + "/s");
  EXPECT_EQ(fs::path(n.task_file).parent_path(), fs::path(moved + "/s"));
  EXPECT_EQ(firmware::sessionDeployment(n), config::Deployment::kSuction);
  firmware::SessionReplay<SuctionDims> r(n);  // loads the copied task, URDF, model and bus
  EXPECT_EQ(r.run(), 10u);
  fs::rename(moved + "/s", dir_);
  fs::remove_all(dir_ + "_moved");
}

TEST_F(SessionFiles, AMalformedBusLogLineIsAnErrorWithItsLine) {
  validSession();
  firmware::writeGzipFile(path("bus.log.gz"), "(1700000000.000000) can0 080# T\n(1700000000.001000) can0 18Z#00 R\n");
  const firmware::SessionManifest m = firmware::loadSessionManifest(dir_);
  const std::string e = errorOf([&] { firmware::SessionReplay<SuctionDims> r(m); });
  EXPECT_NE(e.find("bus.log.gz:2"), std::string::npos) << e;
}

TEST_F(SessionFiles, AnEmptyBusLogReplaysWithoutDrives) {
  validSession();
  const firmware::SessionManifest m = firmware::loadSessionManifest(dir_);
  firmware::SessionReplay<SuctionDims> r(m);
  EXPECT_EQ(r.run(), 10u);
  EXPECT_EQ(r.commands().cycles(), 10u);
  EXPECT_EQ(r.app().state(), firmware::SupervisorState::kConfigure);  // the drives never answer
  EXPECT_EQ(r.controllerSteps(), 0u);
}

TEST(CommandStreams, ExactAndTolerantComparison) {
  // cycle 5, RPDO1 of node 3: controlword 0x000F, target 0x00012345 (LE: 45 23 01 00).
  const std::string golden = "5 approach 00000000000000aa can1:203#0F0045230100 can1:080#\n";
  const std::string one = "5 approach 00000000000000bb can1:203#0F0046230100 can1:080#\n";    // +1 count, other hash
  const std::string cw = "5 approach 00000000000000aa can1:203#070045230100 can1:080#\n";     // controlword
  const std::string state = "5 hold 00000000000000aa can1:203#0F0045230100 can1:080#\n";
  const std::string big = "5 approach 00000000000000aa can1:203#0F0045240100 can1:080#\n";    // +256 counts
  firmware::StreamTolerance exact;
  firmware::StreamTolerance tol;
  tol.exact = false;
  tol.rpdo_counts = 2;
  EXPECT_TRUE(firmware::compareCommandStreams(golden, golden, exact).equal);
  EXPECT_FALSE(firmware::compareCommandStreams(golden, one, exact).equal);
  const firmware::StreamComparison c = firmware::compareCommandStreams(golden, one, tol);
  EXPECT_TRUE(c.equal);
  EXPECT_EQ(c.max_rpdo_difference, 1);
  EXPECT_FALSE(firmware::compareCommandStreams(golden, cw, tol).equal);
  EXPECT_FALSE(firmware::compareCommandStreams(golden, state, tol).equal);
  const firmware::StreamComparison b = firmware::compareCommandStreams(golden, big, tol);
  EXPECT_FALSE(b.equal);
  EXPECT_EQ(b.max_rpdo_difference, 256);
  EXPECT_EQ(b.first_difference_cycle, 0u);
  // A stream that stops early differs.
  const firmware::StreamComparison s = firmware::compareCommandStreams(golden + golden, golden, exact);
  EXPECT_FALSE(s.equal);
  EXPECT_NE(s.what.find("2 cycles"), std::string::npos);
}

TEST(CommandStreams, CaptureBusKeepsTheSentFramesOfOneCycle) {
  hal::VirtualMedium medium;
  firmware::CaptureBus cap(medium.attach("can0"));
  hal::CanFrame f;
  f.id = 0x203;
  f.len = 6;
  for (std::size_t i = 0; i < firmware::CaptureBus::kCapacity + 3; ++i) static_cast<void>(cap.send(f));
  EXPECT_EQ(cap.size(), firmware::CaptureBus::kCapacity);
  EXPECT_EQ(cap.overflow(), 3u);
  firmware::CommandStream s;
  std::vector<firmware::CaptureBus*> buses{&cap};
  s.addCycle(7, "ready", 0x1234, buses, {"can0"});
  EXPECT_EQ(cap.size(), 0u);
  EXPECT_EQ(cap.dropped(), 0u);
  EXPECT_EQ(s.text().substr(0, 40), "7 ready 0000000000001234 can0:203#000000");
  // The frames beyond the capacity are not lost silently: the line says how many.
  EXPECT_NE(s.text().find(" can0:dropped=3\n"), std::string::npos);
}

/// Records the times it is advanced to.
class TimeProbe final : public hal::CanBus {
 public:
  hal::SendResult send(const hal::CanFrame&) override { return hal::SendResult::kOk; }
  hal::ReceiveResult receive(hal::CanFrame&) override { return hal::ReceiveResult::kEmpty; }
  [[nodiscard]] hal::BusState state() const override { return hal::BusState::kErrorActive; }
  [[nodiscard]] const hal::BusCounters& counters() const override { return c_; }
  [[nodiscard]] std::string_view name() const override { return "probe"; }
  void advanceTo(std::int64_t t) override { last = t; }
  std::int64_t last = -1;

 private:
  hal::BusCounters c_;
};

TEST(CycleTimeBus, HandsOnTheCyclesNominalTime) {
  TimeProbe probe;
  firmware::CycleTimeBus b(probe, 1000);
  b.advanceTo(5'000'017);  // the first cycle: the origin
  EXPECT_EQ(probe.last, 5'000'017);
  b.advanceTo(5'001'017 + 420);  // 420 µs late
  EXPECT_EQ(probe.last, 5'001'017);
  b.advanceTo(5'004'017 + 999);  // an overrun: deadlines skipped, still whole periods
  EXPECT_EQ(probe.last, 5'004'017);
  b.advanceTo(5'000'000);  // a clock step backwards stays on the grid
  EXPECT_EQ(probe.last, 4'999'017);
}

TEST_F(SessionFiles, AStopCycleOutsideTheSessionIsRefused) {
  validSession("stop_cycle: 10\n");
  const std::string e = errorOf([&] { static_cast<void>(firmware::loadSessionManifest(dir_)); });
  EXPECT_NE(e.find("stop_cycle"), std::string::npos) << e;
  validSession("stop_cycle: 4\n");
  EXPECT_EQ(*firmware::loadSessionManifest(dir_).stop_cycle, 4u);
}

}  // namespace
