// Full Controller<SuctionDims>::step in the bin scene: 50 000-point cloud, 3 convex
// obstacles, a 4-sphere tool hull and 5 trajectory instances of 3 spheres (issue 7).
// BM_ControllerStep: Google Benchmark's own timing of one step along the approach.
// BM_ControllerCycles: 10 000 consecutive cycles timed one by one: median, p99, max,
// and the median of every component (Outputs::timing). The first cycle after construction
// is reported on its own (first_us): it touches the controller's static storage for the
// first time and starts the QP cold. Like the firmware (rt_setup.cpp), the run locks and
// so prefaults all memory (mlockall) after building the scene when that is permitted
// (counter memory_locked), and, like the firmware at Ready -> Approach, makes one discarded
// warm-up step and start()s again. Without the lock the first cycle paid the page faults of
// the controller's storage (~0.45 ms here); with it but without the warm-up
// (BM_ControllerCyclesNoWarmUp run alone, first in its process) the first use of that
// storage and code still cost 0.23-0.6 ms;
// with both, the first cycle is ~0.05 ms, a cold QP start.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>

#include <sys/mman.h>

#include "../support/controller_scene.hpp"

namespace {

std::int64_t nowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// CPU time of this thread: immune to preemption by other processes on a shared machine
// (not to cache pollution), so its maximum bounds the cycle's own worst case.
std::int64_t threadCpuNs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

void BM_ControllerStep(benchmark::State& st) {
  auto scene = ramo::test::makeBinScene();
  auto in = scene.start;
  ramo::test::SuctionController::Outputs out;
  int k = 0;
  for (auto _ : st) {
    in.t = k++ * scene.controller->config().dt;
    scene.controller->step(in, out);
    in.q = out.q_target;
    in.qd = out.qd_cmd;
    if (out.goal_reached || k > 4000) {  // restart the approach
      st.PauseTiming();
      scene = ramo::test::makeBinScene();
      in = scene.start;
      k = 0;
      st.ResumeTiming();
    }
    benchmark::DoNotOptimize(out.qd_cmd.data());
  }
}
BENCHMARK(BM_ControllerStep)->Unit(benchmark::kMicrosecond);

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
}

void controllerCycles(benchmark::State& st, std::int64_t (*clock)(), bool warm_up = true) {
  auto cfg = ramo::test::suctionConfig();
  cfg.clock_ns = clock;
  for (auto _ : st) {
    auto scene = ramo::test::makeBinScene(50000, cfg);
    auto in = scene.start;
    ramo::test::SuctionController::Outputs out;
    std::vector<double> total, kin, man, traj, dist, build, solve, iters, rows;
    for (auto* v : {&total, &kin, &man, &traj, &dist, &build, &solve, &iters, &rows}) v->reserve(10000);
    // The firmware's warm-up at Ready -> Approach (application.cpp): one discarded step,
    // then start() again. first_us is then the first cycle of a started approach.
    if (warm_up) {
      ramo::test::SuctionController::Outputs discarded;
      scene.controller->step(in, discarded);
      if (scene.controller->start(in) != ramo::ControllerStatus::kOk) std::abort();
    }
    const bool locked = mlockall(MCL_CURRENT | MCL_FUTURE) == 0;
    for (int k = 0; k < 10000; ++k) {
      in.t = k * cfg.dt;
      scene.controller->step(in, out);
      total.push_back(1e-3 * static_cast<double>(out.timing.total));
      kin.push_back(1e-3 * static_cast<double>(out.timing.kinematics));
      man.push_back(1e-3 * static_cast<double>(out.timing.manifold));
      traj.push_back(1e-3 * static_cast<double>(out.timing.trajectory));
      dist.push_back(1e-3 * static_cast<double>(out.timing.distances));
      build.push_back(1e-3 * static_cast<double>(out.timing.qp_build));
      solve.push_back(1e-3 * static_cast<double>(out.timing.qp_solve));
      iters.push_back(out.qp_iterations);
      rows.push_back(out.distance_rows);
      in.q = out.q_target;
      in.qd = out.qd_cmd;
    }
    st.counters["median_us"] = percentile(total, 0.5);
    st.counters["p99_us"] = percentile(total, 0.99);
    st.counters["max_us"] = percentile(total, 1.0);
    if (locked) munlockall();
    st.counters["memory_locked"] = locked ? 1.0 : 0.0;
    st.counters["first_us"] = total.front();
    st.counters["max_after_first_us"] = percentile(std::vector<double>(total.begin() + 1, total.end()), 1.0);
    st.counters["kinematics_us"] = percentile(kin, 0.5);
    st.counters["manifold_us"] = percentile(man, 0.5);
    st.counters["trajectory_us"] = percentile(traj, 0.5);
    st.counters["distances_us"] = percentile(dist, 0.5);
    st.counters["qp_build_us"] = percentile(build, 0.5);
    st.counters["qp_solve_us"] = percentile(solve, 0.5);
    st.counters["qp_iter_max"] = percentile(iters, 1.0);
    st.counters["dist_rows_max"] = percentile(rows, 1.0);
  }
}
void BM_ControllerCycles(benchmark::State& st) { controllerCycles(st, &nowNs); }
void BM_ControllerCyclesThreadCpu(benchmark::State& st) { controllerCycles(st, &threadCpuNs); }
void BM_ControllerCyclesNoWarmUp(benchmark::State& st) { controllerCycles(st, &nowNs, false); }
BENCHMARK(BM_ControllerCycles)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ControllerCyclesThreadCpu)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ControllerCyclesNoWarmUp)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
