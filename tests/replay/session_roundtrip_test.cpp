// Recording completeness (issue 11): a host-simulator run recorded with SimOptions::record
// and replayed through the firmware application gives the live run's commands bit for bit
// (so everything that entered the cycle was recorded), with the code as it is now — not
// against committed files. And the comparison can fail: a changed received frame, a changed
// object pose or a changed cloud point each make the replay differ from the golden.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "../support/source_path.hpp"
#include "ramo/plant/session_replay.hpp"
#include "ramo/sim/scenario.hpp"
#include "ramo/sim/simulator.hpp"

namespace {

using namespace ramo;
namespace fs = std::filesystem;

std::string src(const std::string& rel) { return ramo::test::sourcePath(rel); }

/// Records scenario E (drive fault at 3 s; the run ends 0.1 s after the stop) once.
const std::string& recordedE() {
  static const std::string dir = [] {
    const std::string d = (fs::temp_directory_path() / ("ramo_roundtrip_" + std::to_string(::getpid()))).string();
    fs::remove_all(d);
    sim::Scenario sc = sim::loadScenario(src("config/scenarios/E_drive_fault.yaml"));
    sim::SimOptions o;
    o.out_dir = d;
    o.record = true;
    const sim::SimResult r = sim::runScenario(sc, o);
    EXPECT_TRUE(r.expected_met);
    return d;
  }();
  return dir;
}

firmware::StreamComparison replayAgainstGolden(const std::string& dir, std::uint64_t* qp_total = nullptr) {
  const firmware::SessionManifest m = firmware::loadSessionManifest(dir);
  firmware::SessionReplay<SuctionDims> r(m);
  static_cast<void>(r.run());
  if (qp_total != nullptr) *qp_total = r.qpIterationsTotal();
  const std::string golden = firmware::readFileMaybeGzip(dir + "/" + m.golden);
  return firmware::compareCommandStreams(golden, r.commands().text(), {});
}

std::string copySession(const std::string& from, const std::string& name) {
  const std::string to = from + "_" + name;
  fs::remove_all(to);
  fs::create_directories(to);
  for (const char* f : firmware::kSessionFiles) {
    if (fs::exists(fs::path(from) / f)) fs::copy_file(fs::path(from) / f, fs::path(to) / f);
  }
  // The session holds the configuration it was recorded with (kSessionFiles): a copy replays.
  return to;
}

TEST(SessionRoundTrip, ReplayOfARecordedSimulationIsBitIdentical) {
  const std::string& dir = recordedE();
  std::uint64_t qp = 0;
  const firmware::StreamComparison c = replayAgainstGolden(dir, &qp);
  EXPECT_TRUE(c.equal) << c.what;
  EXPECT_GT(c.cycles_compared, 3000u);
  EXPECT_GT(qp, 0u);
}

TEST(SessionRoundTrip, AChangedReceivedFrameChangesTheCommands) {
  const std::string dir = copySession(recordedE(), "frame");
  std::string log = firmware::readFileMaybeGzip(dir + "/bus.log.gz");
  // The first TPDO1 (0x181..) of node 3 (the elbow, can1) after ~2 s: add 2^12 counts
  // (~0.025 rad) to its position (bytes 2..5 after the statusword, little endian).
  std::size_t pos = 0;
  int seen = 0;
  for (;;) {
    pos = log.find("can1 183#", pos);
    ASSERT_NE(pos, std::string::npos);
    if (++seen == 2000) break;
    pos += 9;
  }
  const std::size_t data = pos + 9;
  // byte 3 (the second byte of the position) is hex digits data+6, data+7
  char& hi = log[data + 6];
  hi = hi == 'F' ? '0' : (hi == '9' ? 'A' : static_cast<char>(hi + 1));
  firmware::writeGzipFile(dir + "/bus.log.gz", log);
  const firmware::StreamComparison c = replayAgainstGolden(dir);
  EXPECT_FALSE(c.equal);
  EXPECT_GE(c.first_difference_cycle, 1900u);
  fs::remove_all(dir);
}

TEST(SessionRoundTrip, AChangedObjectPoseChangesTheCommands) {
  const std::string dir = copySession(recordedE(), "pose");
  std::vector<firmware::PerceptionRecord> recs = firmware::readPerceptionLog(dir + "/perception.bin.gz");
  firmware::PerceptionLogWriter w(dir + "/perception.bin.gz");
  int objects = 0;
  for (firmware::PerceptionRecord& r : recs) {
    if (r.kind == firmware::PerceptionRecord::Kind::kObject) {
      if (++objects == 40) r.pose.p.x() += 1e-3;  // 1 mm at ~1.3 s
      w.object(r.cycle, r.stamp_ns, r.pose);
    } else {
      ASSERT_TRUE(w.cloud(r.cycle, r.stamp_ns, r.points.data(), static_cast<int>(r.points.size())));
    }
  }
  w.close();
  const firmware::StreamComparison c = replayAgainstGolden(dir);
  EXPECT_FALSE(c.equal);
  fs::remove_all(dir);
}

TEST(SessionRoundTrip, AChangedCloudChangesTheCommands) {
  const std::string dir = copySession(recordedE(), "cloud");
  std::vector<firmware::PerceptionRecord> recs = firmware::readPerceptionLog(dir + "/perception.bin.gz");
  firmware::PerceptionLogWriter w(dir + "/perception.bin.gz");
  for (firmware::PerceptionRecord& r : recs) {
    if (r.kind == firmware::PerceptionRecord::Kind::kObject) {
      w.object(r.cycle, r.stamp_ns, r.pose);
      continue;
    }
    if (r.cycle >= 1000) {
      // From 1 s on the camera sees a small cluster 6 cm below where the tool passes at ~1.75 s.
      for (std::size_t i = 0; i < r.points.size(); ++i) {
        const double a = 0.01 * static_cast<double>(i % 97), b = 0.01 * static_cast<double>(i % 89);
        r.points[i] = Vec3(0.36 + 0.02 * std::cos(a), -0.08 + 0.02 * std::sin(a), 0.52 + 0.02 * std::sin(b));
      }
      firmware::roundToFloat(r.points.data(), r.points.size());
    }
    ASSERT_TRUE(w.cloud(r.cycle, r.stamp_ns, r.points.data(), static_cast<int>(r.points.size())));
  }
  w.close();
  const firmware::StreamComparison c = replayAgainstGolden(dir);
  EXPECT_FALSE(c.equal);
  EXPECT_GE(c.first_difference_cycle, 1000u);
  fs::remove_all(dir);
}

TEST(SessionRoundTrip, BusOffFaultsCannotBeRecorded) {
  sim::Scenario sc = sim::loadScenario(src("config/scenarios/E_drive_fault.yaml"));
  sc.faults.front().kind = sim::FaultKind::kBusOff;
  sc.faults.front().bus = "can1";
  sim::SimOptions o;
  o.out_dir = recordedE() + "_busoff";
  o.record = true;
  EXPECT_THROW(static_cast<void>(sim::runScenario(sc, o)), config::ConfigError);
  fs::remove_all(o.out_dir);
}

TEST(SessionRoundTrip, Cleanup) { fs::remove_all(recordedE()); }

}  // namespace
