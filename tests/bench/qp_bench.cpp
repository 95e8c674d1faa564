// The QP solver on a recorded (seeded) sequence of 1000 controller-like problems
// (n = 40: 25 joint/feature velocities + 15 slacks; m = 60 general rows + bounds on the
// 25 velocities; ~16 active at the optimum; each problem a small drift of the previous),
// solved warm-started and cold. Anchor in the same run: Eigen LLT of the 40x40 H plus
// A L^-T for the 60x40 A of the same problems (the factorisation work any dual method
// with a changing H has to do). Counters: per-solve median / p99 / max in us, iterations,
// and ratio_to_anchor = median / anchor median.
#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <memory>
#include <vector>

#include "ramo/core/qp/qp.hpp"
#include "support/qp_sequence.hpp"

namespace {

using ramo::test::ControllerScene;
constexpr int kN = 40;
constexpr int kM = 64;
using Problem = ramo::qp::QpProblem<kN, kM>;
using Solver = ramo::qp::QpSolver<kN, kM>;
using Solution = ramo::qp::QpSolution<kN, kM>;
constexpr int kProblems = ramo::test::kBenchSequenceLength;

const std::vector<Problem>& sequence() {
  static const std::vector<Problem> seq = [] {
    std::vector<Problem> s;
    if (!ramo::test::controllerSequence(kProblems, ramo::test::kBenchSequenceSeed, s)) std::abort();
    return s;
  }();
  return seq;
}

double seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

// The anchor: per-problem time of LLT(H) and A L^-T, measured over the sequence.
struct AnchorWork {
  Eigen::Matrix<double, kN, kN> H;
  Eigen::Matrix<double, ControllerScene::kM, kN> A;
  Eigen::LLT<Eigen::Matrix<double, kN, kN>> llt;
};

double anchorOnce(AnchorWork& w, const Problem& p) {
  w.H = p.H;
  w.A = p.A.topRows(ControllerScene::kM);
  w.llt.compute(w.H);
  w.llt.matrixU().solveInPlace<Eigen::OnTheRight>(w.A);  // A U^-1 = A L^-T
  return w.A(0, 0);
}

double anchorMedianSeconds() {
  static const double med = [] {
    const auto& seq = sequence();
    auto w = std::make_unique<AnchorWork>();
    std::vector<double> t;
    double sink = 0.0;
    for (int pass = 0; pass < 5; ++pass) {
      for (const Problem& p : seq) {
        const auto a = std::chrono::steady_clock::now();
        sink += anchorOnce(*w, p);
        const auto b = std::chrono::steady_clock::now();
        t.push_back(seconds(a, b));
      }
    }
    benchmark::DoNotOptimize(sink);
    return quantile(t, 0.5);
  }();
  return med;
}

void report(benchmark::State& st, const std::vector<double>& t, const std::vector<double>& it,
            const std::vector<double>& active) {
  const double med = quantile(t, 0.5);
  st.counters["median_us"] = 1e6 * med;
  st.counters["p99_us"] = 1e6 * quantile(t, 0.99);
  st.counters["max_us"] = 1e6 * *std::max_element(t.begin(), t.end());
  st.counters["median_iter"] = quantile(it, 0.5);
  st.counters["max_iter"] = *std::max_element(it.begin(), it.end());
  double mean_it = 0.0;
  for (double v : it) mean_it += v;
  st.counters["mean_iter"] = mean_it / static_cast<double>(it.size());
  st.counters["median_active"] = quantile(active, 0.5);
  st.counters["anchor_median_us"] = 1e6 * anchorMedianSeconds();
  st.counters["ratio_to_anchor"] = med / anchorMedianSeconds();
}

// One benchmark iteration = the whole sequence, in order; per-solve times recorded.
void runSequence(benchmark::State& st, bool warm) {
  const auto& seq = sequence();
  auto solver = std::make_unique<Solver>();
  auto sol = std::make_unique<Solution>();
  solver->settings.warm_start = warm;
  std::vector<double> t, it, active;
  // Per problem, the fastest of all passes: every pass does the same work on problem k (the
  // warm state is reset at the start of a pass), so the minimum removes preemption and
  // cache interference from other processes, and its maximum over the sequence is a
  // robust figure for the worst solve on a shared machine.
  std::vector<double> fastest(static_cast<std::size_t>(kProblems), 1e9);
  t.reserve(20 * kProblems);
  it.reserve(20 * kProblems);
  active.reserve(20 * kProblems);
  (void)anchorMedianSeconds();
  for (auto _ : st) {
    solver->resetWarmStart();
    for (int k = 0; k < kProblems; ++k) {
      const auto a = std::chrono::steady_clock::now();
      const ramo::qp::QpStatus s = solver->solve(seq[static_cast<std::size_t>(k)], *sol);
      const auto b = std::chrono::steady_clock::now();
      if (s != ramo::qp::QpStatus::kOptimal) {
        st.SkipWithError("a problem of the sequence was not solved to optimality");
        return;
      }
      benchmark::DoNotOptimize(sol->x.data());
      if (warm && k == 0) continue;  // nothing to warm-start from: not counted as a warm solve
      double& f = fastest[static_cast<std::size_t>(k)];
      f = std::min(f, seconds(a, b));
      t.push_back(seconds(a, b));
      it.push_back(sol->iterations);
      active.push_back(sol->active);
    }
  }
  st.SetItemsProcessed(st.iterations() * kProblems);
  report(st, t, it, active);
  if (warm) fastest.erase(fastest.begin());
  st.counters["worst_of_fastest_us"] = 1e6 * *std::max_element(fastest.begin(), fastest.end());
  st.counters["median_of_fastest_us"] = 1e6 * quantile(fastest, 0.5);
}

void BM_Qp_SequenceWarm(benchmark::State& st) { runSequence(st, true); }
void BM_Qp_SequenceCold(benchmark::State& st) { runSequence(st, false); }

void BM_Anchor_LltAndALinvT(benchmark::State& st) {
  const auto& seq = sequence();
  auto w = std::make_unique<AnchorWork>();
  std::vector<double> t;
  for (auto _ : st) {
    for (const Problem& p : seq) {
      const auto a = std::chrono::steady_clock::now();
      benchmark::DoNotOptimize(anchorOnce(*w, p));
      const auto b = std::chrono::steady_clock::now();
      t.push_back(seconds(a, b));
    }
  }
  st.SetItemsProcessed(st.iterations() * kProblems);
  st.counters["median_us"] = 1e6 * quantile(t, 0.5);
  st.counters["max_us"] = 1e6 * *std::max_element(t.begin(), t.end());
}

BENCHMARK(BM_Anchor_LltAndALinvT)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_Qp_SequenceWarm)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_Qp_SequenceCold)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();
