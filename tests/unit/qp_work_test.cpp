// Deterministic work counter of the QP solver, for CI to gate on instead of wall time:
// bench_qp's recorded controller-like sequence (1000 problems, seeded) solved warm-started
// and cold; the total and maximum iteration counts (active-set changes) are compared with
// the committed baseline tests/data/qp_iterations_baseline.json. More work than the baseline
// (beyond a small tolerance, for FMA contraction on other targets) fails.
//
// Updating the baseline on purpose (after a change that is meant to alter the iteration
// counts, e.g. a new pivoting rule): run the test once with RAMO_UPDATE_QP_BASELINE=1,
//     RAMO_UPDATE_QP_BASELINE=1 build/release/tests/unit/test_qp_work
// which rewrites the file in the source tree, and commit it with the reason.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "ramo/core/qp/qp.hpp"
#include "support/qp_sequence.hpp"
#include "support/source_path.hpp"

namespace ramo {
namespace {

constexpr int kN = 40;
constexpr int kM = 64;
using Problem = qp::QpProblem<kN, kM>;

const std::string kBaselinePath = test::sourcePath("tests/data/qp_iterations_baseline.json");
// Allowed excess over the baseline: 2 % of a total, 2 iterations on a maximum.
constexpr double kTotalTolerance = 0.02;
constexpr long kMaxTolerance = 2;

struct Work {
  long warm_total = 0;  // problems 1..999 (problem 0 has nothing to warm-start from)
  long warm_max = 0;
  long cold_total = 0;
  long cold_max = 0;
  long warm_nonzero = 0;  // warm solves that changed the active set at all
};

const std::vector<Problem>& sequence() {
  static const std::vector<Problem> seq = [] {
    std::vector<Problem> s;
    EXPECT_TRUE(test::controllerSequence(test::kBenchSequenceLength, test::kBenchSequenceSeed, s));
    return s;
  }();
  return seq;
}

Work measure() {
  Work w;
  auto warm = std::make_unique<qp::QpSolver<kN, kM>>();
  auto cold = std::make_unique<qp::QpSolver<kN, kM>>();
  cold->settings.warm_start = false;
  auto sol = std::make_unique<qp::QpSolution<kN, kM>>();
  const auto& seq = sequence();
  for (std::size_t k = 0; k < seq.size(); ++k) {
    EXPECT_EQ(warm->solve(seq[k], *sol), qp::QpStatus::kOptimal) << "warm, problem " << k;
    if (k > 0) {
      w.warm_total += sol->iterations;
      w.warm_max = std::max<long>(w.warm_max, sol->iterations);
      if (sol->iterations > 0) ++w.warm_nonzero;
    }
    EXPECT_EQ(cold->solve(seq[k], *sol), qp::QpStatus::kOptimal) << "cold, problem " << k;
    w.cold_total += sol->iterations;
    w.cold_max = std::max<long>(w.cold_max, sol->iterations);
  }
  return w;
}

// The baseline file is flat JSON written by writeBaseline: "key": integer.
bool readValue(const std::string& text, const char* key, long& value) {
  const std::string pattern = std::string("\"") + key + "\"";
  const std::size_t at = text.find(pattern);
  if (at == std::string::npos) return false;
  const std::size_t colon = text.find(':', at + pattern.size());
  if (colon == std::string::npos) return false;
  char* end = nullptr;
  value = std::strtol(text.c_str() + colon + 1, &end, 10);
  return end != text.c_str() + colon + 1;
}

void writeBaseline(const Work& w) {
  std::ofstream f(kBaselinePath);
  f << "{\n"
    << "  \"comment\": \"QP work counter (tests/unit/qp_work_test.cpp): bench_qp's sequence, 1000 problems, "
       "iterations = active-set changes. Update: RAMO_UPDATE_QP_BASELINE=1 test_qp_work\",\n"
    << "  \"warm_total\": " << w.warm_total << ",\n"
    << "  \"warm_max\": " << w.warm_max << ",\n"
    << "  \"warm_nonzero\": " << w.warm_nonzero << ",\n"
    << "  \"cold_total\": " << w.cold_total << ",\n"
    << "  \"cold_max\": " << w.cold_max << "\n"
    << "}\n";
  ASSERT_TRUE(f.good()) << "cannot write " << kBaselinePath;
}

TEST(QpWork, IterationCountsWithinTheBaseline) {
  const Work w = measure();
  std::printf("warm: total %ld, max %ld, %ld of 999 solves changed the active set; cold: total %ld, max %ld\n",
              w.warm_total, w.warm_max, w.warm_nonzero, w.cold_total, w.cold_max);
  const char* update = std::getenv("RAMO_UPDATE_QP_BASELINE");
  if (update != nullptr && std::strcmp(update, "1") == 0) {
    writeBaseline(w);
    std::printf("baseline written to %s\n", kBaselinePath.c_str());
    return;
  }
  std::ifstream f(kBaselinePath);
  ASSERT_TRUE(f.good()) << "missing " << kBaselinePath << " (create it with RAMO_UPDATE_QP_BASELINE=1)";
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string text = ss.str();
  Work b;
  ASSERT_TRUE(readValue(text, "warm_total", b.warm_total));
  ASSERT_TRUE(readValue(text, "warm_max", b.warm_max));
  ASSERT_TRUE(readValue(text, "cold_total", b.cold_total));
  ASSERT_TRUE(readValue(text, "cold_max", b.cold_max));
  const auto limit = [](long base) {
    return base + static_cast<long>(kTotalTolerance * static_cast<double>(base)) + 1;
  };
  EXPECT_LE(w.warm_total, limit(b.warm_total)) << "warm-start work regressed against the baseline";
  EXPECT_LE(w.cold_total, limit(b.cold_total)) << "cold work regressed against the baseline";
  EXPECT_LE(w.warm_max, b.warm_max + kMaxTolerance) << "worst warm solve regressed";
  EXPECT_LE(w.cold_max, b.cold_max + kMaxTolerance) << "worst cold solve regressed";
  // A large improvement is welcome but means the baseline is stale: say so (not a failure).
  if (w.cold_total < b.cold_total - static_cast<long>(kTotalTolerance * static_cast<double>(b.cold_total)) - 1 ||
      w.warm_total < b.warm_total - static_cast<long>(kTotalTolerance * static_cast<double>(b.warm_total)) - 1)
    std::printf("note: less work than the baseline; consider RAMO_UPDATE_QP_BASELINE=1\n");
}

TEST(QpWork, SameInputsSameOutputsBitForBit) {
  // Two fresh solvers over the same warm-started sequence: identical x, multipliers and counts.
  auto a = std::make_unique<qp::QpSolver<kN, kM>>();
  auto b = std::make_unique<qp::QpSolver<kN, kM>>();
  auto xa = std::make_unique<qp::QpSolution<kN, kM>>();
  auto xb = std::make_unique<qp::QpSolution<kN, kM>>();
  const auto& seq = sequence();
  for (std::size_t k = 0; k < 200; ++k) {
    ASSERT_EQ(a->solve(seq[k], *xa), qp::QpStatus::kOptimal);
    ASSERT_EQ(b->solve(seq[k], *xb), qp::QpStatus::kOptimal);
    const auto n = static_cast<std::size_t>(seq[k].n);
    const auto m = static_cast<std::size_t>(seq[k].m);
    ASSERT_EQ(std::memcmp(xa->x.data(), xb->x.data(), n * sizeof(double)), 0) << "problem " << k;
    ASSERT_EQ(std::memcmp(xa->z.data(), xb->z.data(), n * sizeof(double)), 0) << "problem " << k;
    ASSERT_EQ(std::memcmp(xa->y.data(), xb->y.data(), m * sizeof(double)), 0) << "problem " << k;
    ASSERT_EQ(xa->iterations, xb->iterations);
    ASSERT_EQ(xa->active, xb->active);
  }
  // And a third solver fed the same history up to problem 100 reproduces problem 100.
  auto c = std::make_unique<qp::QpSolver<kN, kM>>();
  auto xc = std::make_unique<qp::QpSolution<kN, kM>>();
  for (std::size_t k = 0; k <= 100; ++k) ASSERT_EQ(c->solve(seq[k], *xc), qp::QpStatus::kOptimal);
  auto d = std::make_unique<qp::QpSolver<kN, kM>>();
  for (std::size_t k = 0; k <= 100; ++k) ASSERT_EQ(d->solve(seq[k], *xb), qp::QpStatus::kOptimal);
  EXPECT_EQ(std::memcmp(xc->x.data(), xb->x.data(), static_cast<std::size_t>(seq[100].n) * sizeof(double)), 0);
}

}  // namespace
}  // namespace ramo
