// Trajectory benchmarks (issue 3):
//  - one full evaluation at one s: f_p (eq. 6) + orientation profile + every Jacobian,
//    M = 4, H = 5, K = 100, on the shipped bin model; anchor: the same Jacobians by
//    central finite differences of the value (what one would do without analytic ones).
//  - `ramo learn` work on 5 demonstrations x 1000 rows (read CSV files, resample, PPCA,
//    write the YAML); anchor: the same PPCA with the dense 3K x 3K covariance eigen-
//    decomposition the Gram trick avoids.
#include <benchmark/benchmark.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "../support/source_path.hpp"
#include "ramo/config/model_loader.hpp"
#include "ramo/core/trajectory/trajectory.hpp"
#include "ramo/learn/ppca.hpp"

namespace {

using namespace ramo;
using namespace ramo::traj;

struct Fixture {
  MotionModel<100, 4> model;
  LocalDeformation<5> def = LocalDeformation<5>::evenlySpaced();
  OrientationProfile op;
  Eigen::Matrix<double, 14, 1> chi;
  Fixture() {
    config::loadMotionModel(test::sourcePath("config/models/bin.yaml"), model);
    op.setStart(so3::rotX(M_PI));
    op.setTarget(so3::rotZ(0.3) * so3::rotX(M_PI));
    chi << 0.3, -0.2, 0.1, 0.05, 0.01, 0.02, -0.01, 0.0, 0.03, -0.02, 0.01, 0.0, 0.02, 0.01;
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_TrajectoryFullEvaluation(benchmark::State& state) {
  Fixture& f = fixture();
  TrajectoryPoint<4, 5> tp;
  double s = 0.0;
  for (auto _ : state) {
    s += 0.0123;
    if (s > 1.0) s -= 1.0;
    evaluateTrajectory(f.model, f.def, f.op, s, f.chi, tp);
    benchmark::DoNotOptimize(tp);
  }
}
BENCHMARK(BM_TrajectoryFullEvaluation);

void BM_TrajectoryFullEvaluationWithNewTarget(benchmark::State& state) {
  Fixture& f = fixture();
  TrajectoryPoint<4, 5> tp;
  double s = 0.0;
  const Mat3 RG = f.op.target();
  for (auto _ : state) {
    s += 0.0123;
    if (s > 1.0) s -= 1.0;
    f.op.setTarget(RG);  // the controller sets the target once per cycle
    evaluateTrajectory(f.model, f.def, f.op, s, f.chi, tp);
    benchmark::DoNotOptimize(tp);
  }
}
BENCHMARK(BM_TrajectoryFullEvaluationWithNewTarget);

void BM_PositionProfileOnly(benchmark::State& state) {
  Fixture& f = fixture();
  PositionPoint<4, 5> p;
  double s = 0.0;
  for (auto _ : state) {
    s += 0.0123;
    if (s > 1.0) s -= 1.0;
    evaluatePosition(f.model, f.def, s, f.chi, p);
    benchmark::DoNotOptimize(p);
  }
}
BENCHMARK(BM_PositionProfileOnly);

// Anchor: position Jacobians (s and 14 chi) by central differences of the value + the
// orientation maps by central differences of R_f.
void BM_AnchorFiniteDifferenceJacobians(benchmark::State& state) {
  Fixture& f = fixture();
  PositionPoint<4, 5> a, b;
  Eigen::Matrix<double, 3, 15> J;
  Mat3 D;
  double s = 0.0;
  for (auto _ : state) {
    s += 0.0123;
    if (s > 1.0) s -= 1.0;
    const double h = 1e-6;
    evaluatePosition(f.model, f.def, s + h, f.chi, a);
    evaluatePosition(f.model, f.def, s - h, f.chi, b);
    J.col(0) = (a.p - b.p) / (2 * h);
    for (int j = 0; j < 14; ++j) {
      auto c1 = f.chi, c2 = f.chi;
      c1(j) += h;
      c2(j) -= h;
      evaluatePosition(f.model, f.def, s, c1, a);
      evaluatePosition(f.model, f.def, s, c2, b);
      J.col(j + 1) = (a.p - b.p) / (2 * h);
    }
    for (int c = 0; c < 3; ++c) {
      const Mat3 Rp = so3::interpolate(f.op.start(), so3::exp(h * Vec3::Unit(c)) * f.op.target(), s);
      const Mat3 Rm = so3::interpolate(f.op.start(), so3::exp(-h * Vec3::Unit(c)) * f.op.target(), s);
      D.col(c) = so3::log(Rp * Rm.transpose()) / (2 * h);
    }
    benchmark::DoNotOptimize(J);
    benchmark::DoNotOptimize(D);
  }
}
BENCHMARK(BM_AnchorFiniteDifferenceJacobians);

// ---- learning -------------------------------------------------------------------------

std::vector<std::string> demoFiles() {
  static std::vector<std::string> files = [] {
    std::vector<std::string> out;
    const auto dir = std::filesystem::temp_directory_path() / "ramo_bench_learn";
    std::filesystem::create_directories(dir);
    std::mt19937_64 rng(99);
    std::normal_distribution<double> g(0.0, 0.15e-3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int n = 0; n < 5; ++n) {
      const auto p = dir / ("demo_" + std::to_string(n) + ".csv");
      std::ofstream f(p);
      f << "t,x,y,z,qx,qy,qz,qw\n";
      const double a = 0.05 * u(rng), b = 0.04 * u(rng), T = 3.0 + n * 0.3;
      for (int i = 0; i < 1000; ++i) {
        const double t = T * i / 999.0, tau = std::clamp((t - 0.3) / (T - 0.6), 0.0, 1.0);
        const double s = tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);
        f << t << "," << 0.2 + 0.35 * s + a * std::sin(M_PI * s) + g(rng) << "," << -0.2 + 0.3 * s * s + g(rng) << ","
          << 0.55 - 0.4 * s * s * s + b * std::sin(M_PI * s) + g(rng) << ",1,0,0,0\n";
      }
      out.push_back(p.string());
    }
    return out;
  }();
  return files;
}

void BM_Learn5x1000(benchmark::State& state) {
  const auto files = demoFiles();
  const std::string out = (std::filesystem::temp_directory_path() / "ramo_bench_learn" / "model.yaml").string();
  learn::LearnOptions o;
  o.latent = 4;
  for (auto _ : state) {
    std::vector<learn::Demonstration> demos;
    for (const auto& f : files) demos.push_back(learn::readDemonstrationCsv(f));
    const traj::LearnedModel m = learn::learnModel(demos, o);
    config::saveLearnedModel(m, out);
    benchmark::DoNotOptimize(m.sigma2);
  }
}
BENCHMARK(BM_Learn5x1000)->Unit(benchmark::kMillisecond);

void BM_LearnPpcaOnly(benchmark::State& state) {
  const auto files = demoFiles();
  std::vector<learn::Demonstration> demos;
  for (const auto& f : files) demos.push_back(learn::readDemonstrationCsv(f));
  learn::LearnOptions o;
  o.latent = 4;
  for (auto _ : state) {
    const traj::LearnedModel m = learn::learnModel(demos, o);
    benchmark::DoNotOptimize(m.sigma2);
  }
}
BENCHMARK(BM_LearnPpcaOnly)->Unit(benchmark::kMillisecond);

// Anchor: resampling + the dense 300 x 300 covariance eigen-decomposition.
void BM_AnchorDenseCovariancePpca(benchmark::State& state) {
  const auto files = demoFiles();
  std::vector<learn::Demonstration> demos;
  for (const auto& f : files) demos.push_back(learn::readDemonstrationCsv(f));
  learn::LearnOptions o;
  for (auto _ : state) {
    Eigen::MatrixXd Y(5, 300);
    for (int n = 0; n < 5; ++n) {
      const Eigen::MatrixXd r = learn::resampleDemonstration(demos[static_cast<std::size_t>(n)], o);
      for (int k = 0; k < 100; ++k) Y.block<1, 3>(n, 3 * k) = r.row(k);
    }
    const Eigen::MatrixXd X = Y.rowwise() - Y.colwise().mean();
    const Eigen::MatrixXd S = X.transpose() * X / 5.0;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(S);
    benchmark::DoNotOptimize(eig.eigenvalues().data());
  }
}
BENCHMARK(BM_AnchorDenseCovariancePpca)->Unit(benchmark::kMillisecond);

}  // namespace
BENCHMARK_MAIN();
