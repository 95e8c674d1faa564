// Offline learning: CSV reader errors (file:line), parameterisation and resampling,
// ML PPCA against a dense covariance eigen-decomposition, projection residuals tied to
// sigma^2 (also through the run-time MotionModel), d_aux.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "../support/source_path.hpp"
#include "ramo/core/trajectory/motion_model.hpp"
#include "ramo/learn/ppca.hpp"

namespace ramo::learn {
namespace {

std::string errorOf(const std::string& text) {
  try {
    parseDemonstrationCsv(text, "demo.csv");
  } catch (const LearnError& e) {
    return e.what();
  }
  return "no error";
}

TEST(DemonstrationCsv, ParsesAnyColumnOrderCommentsAndCrlf) {
  const Demonstration d = parseDemonstrationCsv(
      "# recorded by hand\r\n\r\n qw , \"Z\",x,t,y,extra\r\n1,0.3,0.1,0.0,0.2,a\r\n1,0.31,0.1,0.01,0.2,b\r\n", "d.csv");
  ASSERT_EQ(d.t.size(), 2u);
  EXPECT_EQ(d.header_line, 3);
  EXPECT_EQ(d.lines[1], 5);
  EXPECT_DOUBLE_EQ(d.t[1], 0.01);
  EXPECT_EQ(d.p[1], Vec3(0.1, 0.2, 0.31));
}

TEST(DemonstrationCsv, EveryBadInputNamesFileAndLine) {
  EXPECT_EQ(errorOf("t,x,y\n0,1,2\n"),
            "demo.csv:1: header 't,x,y' lacks column(s) z (a demonstration needs t, x, y, z: time in s, position in m)");
  EXPECT_EQ(errorOf("# c\nt,x,y,z,x\n"), "demo.csv:2: column 'x' appears twice in the header");
  EXPECT_EQ(errorOf("t,x,y,z\n0,0,0,0\n0.1,0,0\n"), "demo.csv:3: row has 3 cells, the header has 4");
  EXPECT_EQ(errorOf("t,x,y,z\n0,0,0,0\n0.1,abc,0,0\n"), "demo.csv:3: column 'x': 'abc' is not a number");
  EXPECT_EQ(errorOf("t,x,y,z\n0,0,0,0\n0.1,,0,0\n"), "demo.csv:3: column 'x': '' is not a number");
  EXPECT_EQ(errorOf("t,x,y,z\n0,0,0,0\n0.1,0,1.0.2,0\n"), "demo.csv:3: column 'y': '1.0.2' is not a number");
  EXPECT_EQ(errorOf("t,x,y,z\n0,0,0,0\n\n0.1,0,0,nan\n"), "demo.csv:4: column 'z' is nan (NaN and Inf are not allowed)");
  EXPECT_EQ(errorOf("t,x,y,z\n0,0,0,0\n0.1,0,-inf,0\n"), "demo.csv:3: column 'y' is -inf (NaN and Inf are not allowed)");
  EXPECT_EQ(errorOf("t,x,y,z\n0,0,0,0\n0.1,1,0,0\n0.1,2,0,0\n"),
            "demo.csv:4: time not increasing: t = 0.10000000000000001 after t = 0.10000000000000001 on line 3");
  EXPECT_EQ(errorOf("t,x,y,z\n0.2,0,0,0\n0.1,1,0,0\n"),
            "demo.csv:3: time not increasing: t = 0.10000000000000001 after t = 0.20000000000000001 on line 2");
  EXPECT_EQ(errorOf("t,x,y,z\n0,0,0,0\n"), "demo.csv:2: only 1 sample(s); a demonstration needs at least 2");
  EXPECT_EQ(errorOf("t,x,y,z\n"), "demo.csv:1: only 0 sample(s); a demonstration needs at least 2");
  EXPECT_EQ(errorOf("t,x,y,z\n0,1,2,3\n0.1,1,2,3\n0.2,1,2,3\n"),
            "demo.csv:2: zero-length path: all 3 samples are at the position of this row");
  EXPECT_EQ(errorOf(""), "demo.csv:1: no header line (expected a CSV header with t,x,y,z)");
  EXPECT_EQ(errorOf("# only a comment\n"), "demo.csv:1: no header line (expected a CSV header with t,x,y,z)");
  try {
    readDemonstrationCsv("/nonexistent/demo.csv");
    FAIL();
  } catch (const LearnError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/demo.csv: cannot open demonstration file");
  }
}

/// A straight 0.3 m line along `dir` with a minimum-jerk speed, pauses at both ends and
/// noise, sampled at `hz`.
Demonstration straightDemo(const Vec3& dir, double hz, double duration, double noise, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, noise);
  Demonstration d;
  d.file = "line";
  for (int i = 0;; ++i) {
    const double t = i / hz;
    if (t > duration + 1.0) break;
    const double tau = std::clamp((t - 0.5) / duration, 0.0, 1.0);
    const double u = tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);
    d.t.push_back(t);
    d.p.push_back(0.3 * u * dir + Vec3(g(rng), g(rng), g(rng)));
    d.lines.push_back(i + 2);
  }
  return d;
}

TEST(Resample, ArcLengthIsUniformAlongThePathTimeIsNot) {
  const Demonstration d = straightDemo(Vec3::UnitX(), 250.0, 2.0, 0.15e-3, 1);
  LearnOptions o;
  o.samples = 50;
  const Eigen::MatrixXd a = resampleDemonstration(d, o);
  // Uniform spacing of 0.3 / 49 m to within the noise (pauses add no length).
  for (int k = 1; k < 50; ++k) EXPECT_NEAR(a(k, 0) - a(k - 1, 0), 0.3 / 49, 0.6e-3) << k;
  EXPECT_NEAR(a(0, 0), 0.0, 1e-3);
  EXPECT_NEAR(a(49, 0), 0.3, 1e-3);
  o.param = traj::Parameterisation::kTime;
  const Eigen::MatrixXd b = resampleDemonstration(d, o);
  EXPECT_NEAR(b(5, 0), 0.0, 1e-3);  // still resting at 10 % of the time
  // time parameterisation is exact linear interpolation
  const Demonstration e = parseDemonstrationCsv("t,x,y,z\n0,0,0,0\n1,1,0,0\n4,4,2,0\n", "e");
  o.samples = 5;
  const Eigen::MatrixXd c = resampleDemonstration(e, o);
  EXPECT_NEAR(c(1, 0), 1.0, 1e-15);
  EXPECT_NEAR(c(2, 0), 2.0, 1e-15);
  EXPECT_NEAR(c(2, 1), 2.0 / 3.0, 1e-15);
  // Without smoothing and dead-band, noise during the pauses inflates the arc length.
  o = LearnOptions{};
  o.samples = 50;
  o.smoothing_window = 0.0;
  o.arc_step = 0.0;
  const Eigen::MatrixXd raw = resampleDemonstration(d, o);
  EXPECT_LT(raw(10, 0), a(10, 0) - 0.01);
}

std::vector<Demonstration> curvedDemos(int N, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> g(0.0, 0.2e-3);
  std::vector<Demonstration> out;
  for (int n = 0; n < N; ++n) {
    Demonstration d;
    d.file = "demo" + std::to_string(n);
    const double a = 0.05 * u(rng), b = 0.05 * u(rng), c = 0.03 * u(rng), hz = 100.0 + 50.0 * n;
    for (int i = 0; i <= static_cast<int>(2.0 * hz); ++i) {
      const double t = i / hz, s = t / 2.0;
      d.t.push_back(t);
      d.p.emplace_back(0.4 * s + a * std::sin(M_PI * s), 0.2 * s * s + b * std::sin(2 * M_PI * s),
                       0.3 - 0.3 * s + c * std::sin(M_PI * s) + g(rng));
      d.lines.push_back(i + 2);
    }
    out.push_back(d);
  }
  return out;
}

TEST(Ppca, MatchesDenseCovarianceEigenDecomposition) {
  const auto demos = curvedDemos(7, 3);
  LearnOptions o;
  o.samples = 12;
  o.latent = 3;
  o.param = traj::Parameterisation::kTime;
  const traj::LearnedModel m = learnModel(demos, o);
  const int K = 12, D = 36, N = 7, M = 3;
  Eigen::MatrixXd Y(N, D);
  for (int n = 0; n < N; ++n) {
    const Eigen::MatrixXd r = resampleDemonstration(demos[static_cast<std::size_t>(n)], o);
    for (int k = 0; k < K; ++k) Y.block<1, 3>(n, 3 * k) = r.row(k);
  }
  const Eigen::RowVectorXd b = Y.colwise().mean();
  const Eigen::MatrixXd X = Y.rowwise() - b;
  const Eigen::MatrixXd S = X.transpose() * X / N;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(S);
  const Eigen::VectorXd lam = eig.eigenvalues().reverse();
  const double sigma2 = lam.tail(D - M).sum() / (D - M);
  EXPECT_NEAR(m.sigma2, sigma2, 1e-12 * lam(0));
  for (int j = 0; j < M; ++j) EXPECT_NEAR(m.eigenvalues(j), lam(j), 1e-12 * lam(0));
  Eigen::MatrixXd U = eig.eigenvectors().rowwise().reverse().leftCols(M);
  Eigen::VectorXd diag = (lam.head(M).array() - sigma2).matrix();
  const Eigen::MatrixXd WWt = U * diag.asDiagonal() * U.transpose();
  EXPECT_LT((m.basis * m.basis.transpose() - WWt).norm(), 1e-10 * lam(0));
  for (int k = 0; k < K; ++k) EXPECT_LT((m.mean.row(k) - b.segment<3>(3 * k)).norm(), 1e-15);
  EXPECT_NEAR(m.explained(M - 1), lam.head(M).sum() / lam.sum(), 1e-12);
  EXPECT_EQ(m.source_count, N);
  EXPECT_EQ(m.source_files.size(), 7u);
}

TEST(Ppca, ProjectionResidualIsWhatSigma2Accounts) {
  const auto demos = curvedDemos(6, 4);
  for (int M = 1; M <= 5; ++M) {
    LearnOptions o;
    o.samples = 40;
    o.latent = M;
    const traj::LearnedModel m = learnModel(demos, o);
    double sum = 0.0;
    const double D = 3.0 * o.samples;
    for (const auto& d : demos) {
      const Eigen::MatrixXd y = resampleDemonstration(d, o);
      const Eigen::MatrixXd r = y - reconstructTrajectory(m, projectTrajectory(m, y));
      const double sq = r.squaredNorm();
      sum += sq;
      // One demonstration can carry at most all of the residual variance.
      EXPECT_LE(sq / D, 6.0 * (D - M) * m.sigma2 / D + 1e-18) << M;
    }
    // ML identity: mean squared residual = sum of the discarded eigenvalues = (3K - M) sigma^2.
    EXPECT_NEAR(sum / 6.0, (D - M) * m.sigma2, 1e-9 * m.eigenvalues(0)) << M;
    if (M == 5) {
      EXPECT_EQ(m.sigma2, 0.0);  // M = N - 1 explains everything
    }
  }
}

TEST(Ppca, ShippedDemonstrationsProjectThroughTheRuntimeModel) {
  for (const char* set : {"gripper", "bin"}) {
    std::vector<Demonstration> demos;
    for (int n = 1; n <= 5; ++n) {
      demos.push_back(readDemonstrationCsv(test::sourcePath(std::string("config/demos/") + set + "/demo_" +
                                                            std::to_string(n) + ".csv")));
    }
    LearnOptions o;
    o.latent = 2;
    const traj::LearnedModel m = learnModel(demos, o);
    ASSERT_GT(m.sigma2, 0.0);
    traj::MotionModel<100, 2> mm;
    ASSERT_EQ(mm.load(m), traj::ModelStatus::kOk);
    for (const auto& d : demos) {
      const Eigen::MatrixXd y = resampleDemonstration(d, o);
      const Eigen::Vector2d chi = projectTrajectory(m, y);
      double sq = 0.0;
      for (int k = 0; k < 100; ++k) sq += (mm.position(m.samples(k), chi) - y.row(k).transpose()).squaredNorm();
      EXPECT_LE(sq / 300.0, 5.0 * 298.0 * m.sigma2 / 300.0) << set << " " << d.file;
    }
    o.latent = 4;
    const traj::LearnedModel m4 = learnModel(demos, o);
    traj::MotionModel<100, 4> mm4;
    ASSERT_EQ(mm4.load(m4), traj::ModelStatus::kOk);
    for (const auto& d : demos) {
      const Eigen::MatrixXd y = resampleDemonstration(d, o);
      const Eigen::Vector4d chi = projectTrajectory(m4, y);
      for (int k = 0; k < 100; ++k) {
        EXPECT_LT((mm4.position(m4.samples(k), chi) - y.row(k).transpose()).norm(), 1e-9) << set;
      }
    }
  }
}

TEST(Ppca, AuxiliaryDirectionIsLeastAlignedWithTheTangents) {
  std::vector<Demonstration> line;
  const Vec3 dir = Vec3(1.0, 2.0, -0.5).normalized();
  for (int n = 0; n < 3; ++n) line.push_back(straightDemo((dir + 0.02 * n * Vec3::UnitZ()).normalized(), 200.0, 1.5, 1e-4, static_cast<std::uint64_t>(10 + n)));
  LearnOptions o;
  o.latent = 1;
  const traj::LearnedModel m = learnModel(line, o);
  EXPECT_NEAR(m.d_aux.norm(), 1.0, 1e-12);
  EXPECT_LT(std::abs(m.d_aux.dot(dir)), 0.05);  // a straight set still gets a perpendicular d_aux
  // Planar demonstrations in a plane z = const (x-y curves): d_aux is the plane normal.
  auto planar = curvedDemos(4, 5);
  for (auto& d : planar)
    for (auto& p : d.p) p.z() = 0.1;
  const traj::LearnedModel mp = learnModel(planar, o);
  EXPECT_GT(std::abs(mp.d_aux.z()), 0.999);
}

std::string learnError(const std::vector<Demonstration>& demos, const LearnOptions& o) {
  try {
    learnModel(demos, o);
  } catch (const LearnError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Ppca, RefusesBadRequests) {
  const auto demos = curvedDemos(4, 6);
  LearnOptions o;
  EXPECT_EQ(learnError({}, o), "no demonstration files given");
  o.latent = 4;
  EXPECT_EQ(learnError(demos, o),
            "--latent 4 needs more than 4 demonstrations (M < N), got N = 4 (demo0, demo1, demo2, demo3)");
  o.latent = 1;
  EXPECT_NE(learnError({demos[0]}, o).find("M < N"), std::string::npos);
  o.samples = 1;
  EXPECT_EQ(learnError(demos, o), "--samples must be at least 2, got 1");
  o = LearnOptions{};
  o.latent = 2;
  EXPECT_NE(learnError({demos[0], demos[0], demos[0]}, o).find("identical"), std::string::npos);
  EXPECT_NE(learnError({demos[0], demos[1], demos[0]}, o).find("only 1 independent"), std::string::npos);
  o = LearnOptions{};
  o.explained = 1.5;
  EXPECT_EQ(learnError(demos, o), "--explained must be in (0, 1]");
}

TEST(Ppca, ExplainedPicksTheSmallestM) {
  const auto demos = curvedDemos(6, 7);
  LearnOptions o;
  o.latent = 5;
  const traj::LearnedModel full = learnModel(demos, o);
  o.latent = 0;
  for (double f : {0.5, 0.9, 0.99, 0.999, 1.0}) {
    o.explained = f;
    const traj::LearnedModel m = learnModel(demos, o);
    const int M = m.latentCount();
    EXPECT_GE(m.explained(M - 1), f - 1e-9) << f;
    if (M > 1) {
      EXPECT_LT(full.explained(M - 2), f) << f;
    }
    EXPECT_LT(M, 6);
  }
}

}  // namespace
}  // namespace ramo::learn
