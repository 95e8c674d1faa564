#include "ramo/learn/ppca.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>

namespace ramo::learn {
namespace {

using Eigen::Index;

/// Linear interpolation of the polyline (param u strictly increasing in [0, 1]) at K
/// uniform values.
Eigen::MatrixXd resampleLinear(const std::vector<double>& u, const std::vector<Vec3>& p, int K) {
  Eigen::MatrixXd out(K, 3);
  std::size_t j = 0;
  const std::size_t n = u.size();
  for (int k = 0; k < K; ++k) {
    const double s = (k == K - 1) ? 1.0 : static_cast<double>(k) / (K - 1);
    while (j + 2 < n && u[j + 1] < s) ++j;
    const double du = u[j + 1] - u[j];
    const double a = du > 0.0 ? std::clamp((s - u[j]) / du, 0.0, 1.0) : 0.0;
    out.row(k) = ((1.0 - a) * p[j] + a * p[j + 1]).transpose();
  }
  return out;
}

/// Centred moving average with a half-width of `hw` samples, truncated symmetrically at
/// the ends (so the first and last samples are kept as recorded).
std::vector<Vec3> movingAverage(const std::vector<Vec3>& p, std::size_t hw) {
  const std::size_t n = p.size();
  std::vector<Vec3> prefix(n + 1, Vec3::Zero());
  for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + p[i];
  std::vector<Vec3> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t h = std::min({hw, i, n - 1 - i});
    out[i] = (prefix[i + h + 1] - prefix[i - h]) / static_cast<double>(2 * h + 1);
  }
  return out;
}

/// Sign convention for eigenvectors: the component of largest magnitude is positive.
template <class V>
void fixSign(V&& v) {
  Index k = 0;
  v.cwiseAbs().maxCoeff(&k);
  if (v(k) < 0.0) v = -v;
}

std::string joinFiles(const std::vector<Demonstration>& demos) {
  std::string s;
  for (const auto& d : demos) s += (s.empty() ? "" : ", ") + d.file;
  return s;
}

}  // namespace

Eigen::MatrixXd resampleDemonstration(const Demonstration& d, const LearnOptions& o) {
  if (o.samples < 2) throw LearnError("", 0, "--samples must be at least 2, got " + std::to_string(o.samples));
  const std::size_t n = d.t.size();
  if (n < 2) throw LearnError(d.file, d.header_line, "a demonstration needs at least 2 samples");
  if (o.param == traj::Parameterisation::kTime) {
    std::vector<double> u(n);
    const double t0 = d.t.front(), span = d.t.back() - d.t.front();
    for (std::size_t i = 0; i < n; ++i) u[i] = (d.t[i] - t0) / span;
    u.back() = 1.0;
    return resampleLinear(u, d.p, o.samples);
  }
  // Arc length on a smoothed copy: moving average over the time window (half-width from
  // the median sample period), then a dead-band polyline.
  std::vector<double> dt(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) dt[i] = d.t[i + 1] - d.t[i];
  std::nth_element(dt.begin(), dt.begin() + static_cast<std::ptrdiff_t>(dt.size() / 2), dt.end());
  const double median_dt = dt[dt.size() / 2];
  const auto hw = static_cast<std::size_t>(std::max(0.0, std::floor(0.5 * o.smoothing_window / median_dt + 0.5)));
  const std::vector<Vec3> q = hw > 0 ? movingAverage(d.p, hw) : d.p;

  std::vector<Vec3> poly{q.front()};
  std::vector<double> len{0.0};
  for (std::size_t i = 1; i < n; ++i) {
    const double step = (q[i] - poly.back()).norm();
    const bool last = (i == n - 1);
    if (step >= o.arc_step || (last && step > 0.0)) {
      if (last && step < 0.5 * o.arc_step && poly.size() > 1) {
        // end point closer than half a step to the last vertex: move that vertex there
        poly.back() = q[i];
        len.back() = len[len.size() - 2] + (q[i] - poly[poly.size() - 2]).norm();
      } else {
        poly.push_back(q[i]);
        len.push_back(len.back() + step);
      }
    }
  }
  const double total = len.back();
  if (poly.size() < 2 || !(total > 1e-9)) {
    throw LearnError(d.file, d.lines.front(), "zero-length path after smoothing (the path never leaves its start)");
  }
  for (double& l : len) l /= total;
  len.back() = 1.0;
  return resampleLinear(len, poly, o.samples);
}

traj::LearnedModel learnModel(const std::vector<Demonstration>& demos, const LearnOptions& o) {
  if (demos.empty()) throw LearnError("", 0, "no demonstration files given");
  if (o.samples < 2) throw LearnError("", 0, "--samples must be at least 2, got " + std::to_string(o.samples));
  const int N = static_cast<int>(demos.size());
  const int K = o.samples;
  const int D = 3 * K;
  if (o.latent < 0) throw LearnError("", 0, "--latent must be at least 1");
  if (o.latent >= N) {
    throw LearnError("", 0,
                     "--latent " + std::to_string(o.latent) + " needs more than " + std::to_string(o.latent) +
                         " demonstrations (M < N), got N = " + std::to_string(N) + " (" + joinFiles(demos) + ")");
  }
  if (o.latent == 0 && !(o.explained > 0.0 && o.explained <= 1.0)) {
    throw LearnError("", 0, "--explained must be in (0, 1]");
  }
  if (N < 2) throw LearnError("", 0, "PPCA needs at least 2 demonstrations (M < N with M >= 1), got 1: " + joinFiles(demos));

  // Y: N x 3K, row n = [x_0 y_0 z_0 x_1 ...] of demonstration n.
  Eigen::MatrixXd Y(N, D);
  Mat3 second_moment = Mat3::Zero();
  int tangents = 0;
  for (int n = 0; n < N; ++n) {
    const Eigen::MatrixXd r = resampleDemonstration(demos[static_cast<std::size_t>(n)], o);
    for (int k = 0; k < K; ++k) Y.block<1, 3>(n, 3 * k) = r.row(k);
    for (int k = 0; k + 1 < K; ++k) {
      const Vec3 t = (r.row(k + 1) - r.row(k)).transpose();
      const double len = t.norm();
      if (len < 1e-12) continue;
      const Vec3 u = t / len;
      second_moment.noalias() += u * u.transpose();
      ++tangents;
    }
  }
  const Eigen::RowVectorXd b = Y.colwise().mean();
  const Eigen::MatrixXd X = Y.rowwise() - b;

  // Snapshot method: S = X^T X / N (3K x 3K) and G = X X^T / N (N x N) share their
  // non-zero eigenvalues; u_j = X^T v_j / sqrt(N lambda_j).
  const Eigen::MatrixXd G = (X * X.transpose()) / static_cast<double>(N);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(G);
  const Eigen::VectorXd lam_asc = eig.eigenvalues();
  Eigen::VectorXd lam(N);
  for (int j = 0; j < N; ++j) lam(j) = std::max(0.0, lam_asc(N - 1 - j));
  const double trace = std::max(G.trace(), 0.0);
  if (!(trace > 1e-24 * b.squaredNorm())) {  // identical up to round-off
    throw LearnError("", 0, "the " + std::to_string(N) + " demonstrations are identical after resampling (" +
                                joinFiles(demos) + "): no variation to learn");
  }
  int rank = 0;
  for (int j = 0; j < N; ++j) {
    if (lam(j) > 1e-12 * trace) ++rank;
  }
  int M = o.latent;
  if (M == 0) {
    double cum = 0.0;
    for (M = 1; M <= N - 1; ++M) {
      cum += lam(M - 1);
      if (cum >= o.explained * trace * (1.0 - 1e-12)) break;
    }
    M = std::min(M, std::min(N - 1, rank));
  }
  if (M > rank) {
    throw LearnError("", 0,
                     "--latent " + std::to_string(M) + " but the demonstrations vary in only " + std::to_string(rank) +
                         " independent direction(s); use --latent " + std::to_string(std::max(rank, 1)) +
                         " or fewer (or more distinct demonstrations)");
  }
  double kept = 0.0;
  for (int j = 0; j < M; ++j) kept += lam(j);
  double sigma2 = std::max(0.0, (trace - kept) / static_cast<double>(D - M));
  if (sigma2 < 1e-12 * trace / D) sigma2 = 0.0;  // round-off of a fully explained set (M = N - 1)

  traj::LearnedModel m;
  m.samples.resize(K);
  for (int k = 0; k < K; ++k) m.samples(k) = (k == K - 1) ? 1.0 : static_cast<double>(k) / (K - 1);
  m.mean.resize(K, 3);
  for (int k = 0; k < K; ++k) m.mean.row(k) = b.segment<3>(3 * k);
  m.basis.resize(D, M);
  m.eigenvalues.resize(M);
  m.explained.resize(M);
  double cum = 0.0;
  for (int j = 0; j < M; ++j) {
    const Eigen::VectorXd v = eig.eigenvectors().col(N - 1 - j);
    Eigen::VectorXd u = X.transpose() * v;
    u.normalize();  // = X^T v / sqrt(N lambda)
    fixSign(u);
    m.basis.col(j) = u * std::sqrt(std::max(lam(j) - sigma2, 0.0));
    m.eigenvalues(j) = lam(j);
    cum += lam(j);
    m.explained(j) = std::min(1.0, cum / trace);
  }
  m.sigma2 = sigma2;

  // d_aux, eq. (5): least principal direction of the uncentred tangent second moment.
  if (tangents > 0) second_moment /= static_cast<double>(tangents);
  Eigen::SelfAdjointEigenSolver<Mat3> teig(second_moment);
  Vec3 daux = teig.eigenvectors().col(0);
  fixSign(daux);
  m.d_aux = daux.normalized();

  m.param = o.param;
  for (const auto& d : demos) m.source_files.push_back(d.file);
  m.source_count = N;
  return m;
}

Eigen::VectorXd projectTrajectory(const traj::LearnedModel& m, const Eigen::MatrixXd& resampled) {
  const Eigen::Index K = m.samples.size();
  Eigen::VectorXd r(3 * K);
  for (Eigen::Index k = 0; k < K; ++k) r.segment<3>(3 * k) = (resampled.row(k) - m.mean.row(k)).transpose();
  return m.basis.completeOrthogonalDecomposition().solve(r);
}

Eigen::MatrixXd reconstructTrajectory(const traj::LearnedModel& m, const Eigen::VectorXd& chi) {
  const Eigen::Index K = m.samples.size();
  const Eigen::VectorXd y = m.basis * chi;
  Eigen::MatrixXd out(K, 3);
  for (Eigen::Index k = 0; k < K; ++k) out.row(k) = m.mean.row(k) + y.segment<3>(3 * k).transpose();
  return out;
}

}  // namespace ramo::learn
