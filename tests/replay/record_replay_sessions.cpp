// Records the committed replay sessions of tests/data/replay (issue 11): scenarios A, B and
// the drive-fault scenario E of config/scenarios, run by the host simulator with
// SimOptions::record, each with its golden command stream (the live run's own commands).
// A tool, not a test: run it after a change that alters the controller's output or the bus
// traffic on purpose, look at what changed (`ramo session replay` says where), and commit:
//   build/release/tests/replay/ramo_record_replay_sessions [OUT_ROOT, default tests/data/replay]
// To keep the files small the depth camera of the recorded runs delivers 2 frames per second
// instead of the scenarios' 30 (everything else is the scenario as it is; the cloud frames
// dominate the size: 30 Hz makes B's perception log 12.5 MB). Deterministic: the same build
// gives the same files.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

#include "../support/source_path.hpp"
#include "ramo/config/error.hpp"
#include "ramo/sim/scenario.hpp"
#include "ramo/sim/simulator.hpp"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  if (argc > 2) {
    std::fprintf(stderr, "usage: ramo_record_replay_sessions [OUT_ROOT]\n");
    return 2;
  }
  const std::string root = argc == 2 ? argv[1] : ramo::test::sourcePath("tests/data/replay");
  // 2 Hz keeps the perception files small; the sessions are replay fixtures (bit-exact
  // commands), not safety runs. At 2 Hz scenario A's obstacle (12-15 cm/s) moves 6-7 cm
  // between frames, more than the margin, and the tool touches it (-4.9 cm since session 8;
  // 5 Hz -1.3 mm, 10 Hz -12 mm, 15 Hz +8.7 mm, the shipped 30 Hz +22 mm): the recorder
  // prints the unmet expectation and exits 1. The firmware holds on a cloud older than
  // perception_max_age (session 9), so the recordings raise it to cover the 2 Hz frames;
  // a scenario file asking for that combination is refused by the loader.
  constexpr double kCloudRateHz = 2.0;
  const char* scenarios[] = {"A_gripper_cylinder_obstacle", "B_suction_bin", "E_drive_fault"};
  int rc = 0;
  for (const char* name : scenarios) {
    try {
      ramo::sim::Scenario sc = ramo::sim::loadScenario(ramo::test::sourcePath(std::string("config/scenarios/") + name + ".yaml"));
      sc.cloud.rate_hz = kCloudRateHz;
      sc.perception_max_age_s = std::max(sc.perception_max_age_s, 1.2 / kCloudRateHz);
      const std::string dir = root + "/" + name;
      fs::remove_all(dir);
      ramo::sim::SimOptions o;
      o.out_dir = dir;
      o.record = true;
      const ramo::sim::SimResult r = ramo::sim::runScenario(sc, o);
      // Keep the session, drop the simulator's other outputs.
      for (const char* f : {"bus.log", "signals.csv", "metrics.json", "report_data.json", "report.html"}) fs::remove(fs::path(dir) / f);
      std::uintmax_t bytes = 0;
      for (const auto& e : fs::directory_iterator(dir)) bytes += e.file_size();
      std::printf("%s: %llu cycles, %s, expected outcome %s, %.0f kB\n", dir.c_str(), static_cast<unsigned long long>(r.cycles),
                  r.final_state.c_str(), r.expected_met ? "met" : "NOT met", static_cast<double>(bytes) / 1024.0);
      for (const std::string& u : r.unmet) std::printf("  not met: %s\n", u.c_str());
      if (!r.expected_met) rc = 1;
    } catch (const ramo::config::ConfigError& e) {
      std::fprintf(stderr, "ramo_record_replay_sessions: %s\n", e.what());
      return 2;
    }
  }
  return rc;
}
