// firmware::SessionReplay<SuctionDims>::cycle() with command capture off allocates nothing:
// the proof behind `ramo bench`'s "0 allocations in the timed cycles" (its own counting
// malloc says the same; this test does not depend on it). The session is scenario B recorded
// here by the simulator (SimOptions::record) with the camera at 5 Hz to keep it quick; the
// replay runs the whole session: enable, Ready -> Approach (warm-up step), the approach with
// the hand at the skin, Done. prepare() (the perception hand-off: the k-d tree build, the
// perception thread's work) runs outside the guard, like the bench leaves it out of the timing.
#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>

#include "../support/source_path.hpp"
#include "alloc_guard.hpp"
#include "ramo/plant/session_replay.hpp"
#include "ramo/sim/scenario.hpp"
#include "ramo/sim/simulator.hpp"

namespace ramo {
namespace {

namespace fs = std::filesystem;

std::int64_t steadyNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

std::string recordScenarioB() {
  const fs::path dir = fs::temp_directory_path() / ("ramo_alloc_session_replay_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  sim::Scenario sc = sim::loadScenario(test::sourcePath("config/scenarios/B_suction_bin.yaml"));
  sc.cloud.rate_hz = 5.0;
  sc.duration_s = 16.0;  // at 5 Hz the link hull's last centimetres over the bin's rim take longer
  sim::SimOptions o;
  o.out_dir = dir.string();
  o.record = true;
  const sim::SimResult r = sim::runScenario(sc, o);
  EXPECT_TRUE(r.goal_reached);
  return dir.string();
}

struct Counts {
  long allocations = 0;
  std::uint64_t cycles = 0, approach = 0, steps = 0;
  std::int64_t timed_total_ns = 0;
};

Counts replay(const firmware::SessionManifest& m, std::int64_t (*clock)()) {
  firmware::SessionReplayOptions o;
  o.capture = false;
  o.clock_ns = clock;
  firmware::SessionReplay<SuctionDims> r(m, o);
  Counts c;
  while (r.more()) {
    r.prepare();
    test::AllocGuard g;
    r.cycle();
    c.allocations += g.allocations();
    c.timed_total_ns += r.app().lastCycleTiming().total;
  }
  c.cycles = r.cyclesRun();
  c.approach = r.app().cyclesIn(firmware::SupervisorState::kApproach);
  c.steps = r.controllerSteps();
  return c;
}

TEST(AllocSessionReplay, CycleAllocatesNothingWithCaptureOff) {
  const std::string dir = recordScenarioB();
  const firmware::SessionManifest m = firmware::loadSessionManifest(dir);
  ASSERT_GT(m.cycles, 5000u);
  for (std::int64_t (*clock)() : {static_cast<std::int64_t (*)()>(nullptr), &steadyNs}) {
    const Counts c = replay(m, clock);
    EXPECT_EQ(c.allocations, 0) << (clock != nullptr ? "with" : "without") << " the per-part clock";
    EXPECT_EQ(c.cycles, m.cycles);
    EXPECT_GT(c.approach, 5000u);
    EXPECT_GT(c.steps, 5000u);
    if (clock != nullptr) {
      EXPECT_GT(c.timed_total_ns, 0);  // the timing path was exercised under the guard
    } else {
      EXPECT_EQ(c.timed_total_ns, 0);  // no clock: no timing
    }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ramo
