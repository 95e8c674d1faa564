// Worst-case timing of Controller<SuctionDims>::step under the adversarial inputs of
// tests/support/adversarial.hpp (issue 11), against the anchor of the same run: the normal
// 50 000-point bin-scene cycle of bench_controller (BM_ControllerCycles, same warm-up, same
// mlockall, the row log on in both). Every case: 2000 closed-loop cycles timed one by one (Outputs::timing with a
// thread CPU clock), warm-started QP as on the target, and once more with the QP cold started
// every cycle (the solver's worst case). Counters: median_us, p99_us, max_us, qp_solve_max_us,
// qp_iter_max (the cap is SuctionDims::kQpIterationCap = 200), dist_rows_max, active_rows_mean,
// and ratio_median / ratio_max to the anchor's median / max. Budget: max <= 200 us per
// cycle (issue 11), the cycle period is 1 ms.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <ctime>
#include <vector>

#include <sys/mman.h>

#include "../support/adversarial.hpp"
#include "../support/controller_scene.hpp"

namespace {

namespace adv = ramo::test::adversarial;

// CPU time of this thread (as BM_ControllerCyclesThreadCpu): immune to preemption by the
// other processes of a shared machine, so its maximum bounds the cycle's own worst case.
std::int64_t nowNs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

constexpr int kCycles = 2000;

struct Times {
  double median_us = 0.0, p99_us = 0.0, max_us = 0.0;
};

Times summarise(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  Times t;
  t.median_us = v[v.size() / 2];
  t.p99_us = v[static_cast<std::size_t>(0.99 * static_cast<double>(v.size() - 1))];
  t.max_us = v.back();
  return t;
}

// The anchor: the normal bin-scene cycle, as BM_ControllerCycles measures it (first 2000 cycles).
const Times& anchor() {
  static const Times t = [] {
    auto cfg = ramo::test::suctionConfig();
    cfg.clock_ns = &nowNs;
    cfg.record_rows = true;  // as the adversarial runs
    auto scene = ramo::test::makeBinScene(50000, cfg);
    auto in = scene.start;
    ramo::test::SuctionController::Outputs out;
    scene.controller->step(in, out);  // the firmware's discarded warm-up step
    if (scene.controller->start(in) != ramo::ControllerStatus::kOk) std::abort();
    std::vector<double> total;
    total.reserve(kCycles);
    const bool locked = mlockall(MCL_CURRENT | MCL_FUTURE) == 0;
    for (int k = 0; k < kCycles; ++k) {
      in.t = k * cfg.dt;
      scene.controller->step(in, out);
      total.push_back(1e-3 * static_cast<double>(out.timing.total));
      in.q = out.q_target;
      in.qd = out.qd_cmd;
    }
    if (locked) munlockall();
    return summarise(total);
  }();
  return t;
}

void BM_Anchor(benchmark::State& st) {
  for (auto _ : st) benchmark::DoNotOptimize(anchor().median_us);
  st.counters["median_us"] = anchor().median_us;
  st.counters["p99_us"] = anchor().p99_us;
  st.counters["max_us"] = anchor().max_us;
}

void adversarialCycles(benchmark::State& st, adv::Case c, bool cold) {
  const Times& a = anchor();
  auto cfg = ramo::test::suctionConfig();
  cfg.clock_ns = &nowNs;
  cfg.record_rows = true;  // for active_rows_mean (~1 us a cycle; the anchor logs too)
  for (auto _ : st) {
    adv::Options opt;
    opt.cold_qp = cold;
    auto sc = adv::makeScenario(c, cfg, opt);
    // The firmware's warm-up step, then start() again (as the anchor).
    {
      adv::Outputs discarded;
      adv::prepareCycle(*sc, 0);
      sc->controller->step(sc->inputs, discarded);
      if (sc->controller->start(sc->start) != ramo::ControllerStatus::kOk) std::abort();
    }
    std::vector<double> total, solve, dist;
    total.reserve(kCycles);
    solve.reserve(kCycles);
    dist.reserve(kCycles);
    const bool locked = mlockall(MCL_CURRENT | MCL_FUTURE) == 0;
    const adv::RunSummary r = adv::runScenario(*sc, kCycles, [&](int, const adv::Outputs& out, const adv::CycleFigures&) {
      total.push_back(1e-3 * static_cast<double>(out.timing.total));
      solve.push_back(1e-3 * static_cast<double>(out.timing.qp_solve));
      dist.push_back(1e-3 * static_cast<double>(out.timing.distances));
    });
    if (locked) munlockall();
    const Times t = summarise(total);
    st.counters["median_us"] = t.median_us;
    st.counters["p99_us"] = t.p99_us;
    st.counters["max_us"] = t.max_us;
    st.counters["qp_solve_median_us"] = summarise(solve).median_us;
    st.counters["qp_solve_max_us"] = summarise(solve).max_us;
    st.counters["distances_median_us"] = summarise(dist).median_us;
    st.counters["distances_max_us"] = summarise(dist).max_us;
    st.counters["qp_iter_max"] = r.max_iterations;
    st.counters["qp_iter_total"] = static_cast<double>(r.total_iterations);
    st.counters["dist_rows_max"] = r.max_distance_rows;
    st.counters["active_rows_mean"] = r.mean_active_distance_rows;
    st.counters["fallbacks"] = r.fallback_cycles;
    st.counters["ratio_median"] = t.median_us / a.median_us;
    st.counters["ratio_max"] = t.max_us / a.max_us;
    st.counters["within_200us"] = t.max_us <= 200.0 ? 1.0 : 0.0;
    st.counters["memory_locked"] = locked ? 1.0 : 0.0;
  }
}

// Where crowded's time goes: the 19 hull-sphere queries of one cycle against the tube,
// one by one (CloudIndex::query, what Controller::collectToolHull/collectTrajectoryHull
// do) and as one queryBatch (each search seeded with the previous sphere's nearest point).
struct CrowdedSpheres {
  std::unique_ptr<adv::Scenario> sc;
  std::array<ramo::collision::WorldSphere, 19> spheres{};
  int n = 0;
};
const CrowdedSpheres& crowdedSpheres() {
  static const CrowdedSpheres c = [] {
    CrowdedSpheres x;
    x.sc = adv::makeScenario(adv::Case::kCrowded);
    const auto& cfg = x.sc->controller->config();
    ramo::ChainData<6> kin;
    ramo::forwardKinematics(x.sc->controller->chain(), kin, x.sc->inputs.q);
    for (int i = 0; i < cfg.tool_hull.count; ++i) {
      const auto& sp = cfg.tool_hull.spheres[static_cast<std::size_t>(i)];
      x.spheres[static_cast<std::size_t>(x.n++)] = {kin.tool * sp.centre, sp.radius};
    }
    for (double sh : cfg.instance_s) {
      ramo::Pose f;
      x.sc->controller->trajectoryAt(sh, f);
      for (int i = 0; i < cfg.traj_hull.count; ++i) {
        const auto& sp = cfg.traj_hull.spheres[static_cast<std::size_t>(i)];
        x.spheres[static_cast<std::size_t>(x.n++)] = {f * sp.centre, sp.radius};
      }
    }
    return x;
  }();
  return c;
}
void BM_CrowdedQueriesOneByOne(benchmark::State& st) {
  const CrowdedSpheres& c = crowdedSpheres();
  const double reach = c.sc->controller->config().d_th + c.sc->controller->config().influence;
  ramo::collision::Proximity p;
  for (auto _ : st) {
    for (int i = 0; i < c.n; ++i) benchmark::DoNotOptimize(c.sc->cloud->query(c.spheres[static_cast<std::size_t>(i)], reach, p));
  }
  st.counters["spheres"] = c.n;
}
void BM_CrowdedQueriesBatch(benchmark::State& st) {
  const CrowdedSpheres& c = crowdedSpheres();
  const double reach = c.sc->controller->config().d_th + c.sc->controller->config().influence;
  std::array<ramo::collision::Proximity, 19> p;
  for (auto _ : st) benchmark::DoNotOptimize(c.sc->cloud->queryBatch(c.spheres.data(), c.n, reach, p.data()));
  st.counters["spheres"] = c.n;
}
BENCHMARK(BM_CrowdedQueriesOneByOne)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CrowdedQueriesBatch)->Unit(benchmark::kMicrosecond);

BENCHMARK(BM_Anchor)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(adversarialCycles, crowded, adv::Case::kCrowded, false)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(adversarialCycles, grazing, adv::Case::kGrazing, false)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(adversarialCycles, goal_at_bound, adv::Case::kGoalAtBound, false)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(adversarialCycles, combined, adv::Case::kCombined, false)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(adversarialCycles, crowded_cold, adv::Case::kCrowded, true)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(adversarialCycles, grazing_cold, adv::Case::kGrazing, true)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(adversarialCycles, goal_at_bound_cold, adv::Case::kGoalAtBound, true)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(adversarialCycles, combined_cold, adv::Case::kCombined, true)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
