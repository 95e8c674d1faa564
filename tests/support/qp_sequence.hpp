#pragma once
// A deterministic, seeded "controller scene": the rows the controller would give the QP
// builder each cycle (nq = 7 joints, nchi = 18 features, 12 soft equality rows, 15 soft
// inequality rows with slacks, 45 hard rows, velocity bounds), drifting a little from one
// cycle to the next. n = 40 variables, m = 60 general rows, about 15 active at the optimum.
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "ramo/core/qp/qp_builder.hpp"

namespace ramo::test {

struct ControllerScene {
  static constexpr int kNq = 7;
  static constexpr int kNchi = 18;
  static constexpr int kNv = kNq + kNchi;
  static constexpr int kSoftEq = 12;
  static constexpr int kSoftIneq = 15;
  static constexpr int kHard = 45;
  static constexpr int kN = kNv + kSoftIneq;
  static constexpr int kM = kSoftIneq + kHard;

  Eigen::Matrix<double, kSoftEq, kNv> Je;
  Eigen::Matrix<double, kSoftIneq, kNv> Js;
  Eigen::Matrix<double, kHard, kNv> Jh;
  Eigen::Matrix<double, kSoftEq, 1> re, we;
  Eigen::Matrix<double, kSoftIneq, 1> slo, shi, ws;
  Eigen::Matrix<double, kHard, 1> hlo, hhi;
  Eigen::Matrix<double, kNv, 1> vmax;
  double mu = 1e-3;

  explicit ControllerScene(std::mt19937_64& rng) {
    std::normal_distribution<double> nd(0.0, 1.0);
    std::uniform_real_distribution<double> ud(0.0, 1.0);
    for (int i = 0; i < kSoftEq; ++i) {
      for (int j = 0; j < kNv; ++j) Je(i, j) = (j < kNq || ud(rng) < 0.5) ? nd(rng) : 0.0;
      re[i] = 1.8 * nd(rng);
      we[i] = i < 6 ? 10.0 : 1.0;  // task frame follows the trajectory (c. 6) vs. the rest
    }
    for (int i = 0; i < kSoftIneq; ++i) {
      for (int j = 0; j < kNv; ++j) Js(i, j) = (j < kNq || ud(rng) < 0.3) ? nd(rng) : 0.0;
      slo[i] = -0.3 - 0.5 * ud(rng);
      shi[i] = ud(rng) < 0.5 ? kInfinity() : 0.3 + 0.5 * ud(rng);
      ws[i] = i % 3 == 0 ? 100.0 : 1.0;
    }
    for (int i = 0; i < kHard; ++i) {
      for (int j = 0; j < kNv; ++j) Jh(i, j) = (j < kNq || ud(rng) < 0.4) ? nd(rng) : 0.0;
      hlo[i] = -0.3 - 1.2 * ud(rng);  // distance-like rows: Jh v >= -k (d - d_th)
      hhi[i] = ud(rng) < 0.8 ? kInfinity() : 1.0 + 2.0 * ud(rng);
    }
    for (int j = 0; j < kNv; ++j) vmax[j] = j < kNq ? 0.8 + 0.6 * ud(rng) : 0.3 + 1.0 * ud(rng);
  }

  static double kInfinity() { return qp::kInf; }

  /// The next cycle: every coefficient, target and bound drifts by a small amount.
  void step(std::mt19937_64& rng, double size = 2e-3) {
    std::normal_distribution<double> nd(0.0, size);
    auto drift = [&](auto& M) {
      for (Eigen::Index i = 0; i < M.size(); ++i)
        if (M.data()[i] != 0.0 && std::isfinite(M.data()[i])) M.data()[i] += nd(rng);
    };
    drift(Je);
    drift(Js);
    drift(Jh);
    for (int i = 0; i < kSoftEq; ++i) re[i] += 5.0 * nd(rng);
    for (int i = 0; i < kHard; ++i) hlo[i] += nd(rng);
  }

  /// The builder calls of one cycle.
  template <int N, int M>
  [[nodiscard]] bool build(qp::QpBuilder<N, M>& b, qp::QpProblem<N, M>& p) const {
    bool ok = b.begin(p, kNq, kNchi, mu) == qp::BuildStatus::kOk;
    for (int j = 0; j < kNv; ++j) ok = ok && b.setBounds(j, -vmax[j], vmax[j]) == qp::BuildStatus::kOk;
    for (int i = 0; i < kSoftEq; ++i) ok = ok && b.addSoftEquality(Je.row(i), re[i], we[i]) == qp::BuildStatus::kOk;
    for (int i = 0; i < kSoftIneq; ++i)
      ok = ok && b.addSoftInequality(Js.row(i), slo[i], shi[i], ws[i]) == qp::BuildStatus::kOk;
    for (int i = 0; i < kHard; ++i) ok = ok && b.addHardInequality(Jh.row(i), hlo[i], hhi[i]) == qp::BuildStatus::kOk;
    return ok && b.finish() == qp::BuildStatus::kOk;
  }
};

/// The recorded sequence of bench_qp and of the work-counter test (test_qp_work): `count`
/// problems of a ControllerScene seeded with `seed`, each one cycle after the previous.
/// Returns false if the builder refused a row.
template <int N, int M>
[[nodiscard]] bool controllerSequence(int count, std::uint64_t seed, std::vector<qp::QpProblem<N, M>>& out) {
  out.clear();
  out.resize(static_cast<std::size_t>(count));  // default-constructed: build() sets every block read
  std::mt19937_64 rng(seed);
  ControllerScene scene(rng);
  auto b = std::make_unique<qp::QpBuilder<N, M>>();
  for (auto& p : out) {
    if (!scene.build(*b, p)) return false;
    scene.step(rng);
  }
  return true;
}

/// Seed and length of bench_qp's sequence.
inline constexpr std::uint64_t kBenchSequenceSeed = 20261213;
inline constexpr int kBenchSequenceLength = 1000;

}  // namespace ramo::test
