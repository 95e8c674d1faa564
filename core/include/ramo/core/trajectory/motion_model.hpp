#pragma once
/// Run-time PPCA motion model, eq. (1): f_lm(s, chi_lm) = W(s) chi_lm + b(s), s in [0, 1].
///
/// b(s) and every column of W(s) are natural cubic splines (C^2) through the K learned
/// samples, precomputed once in load(); evaluate() is allocation-free and exception-free
/// and returns the value, df/ds, d^2f/ds^2, W(s) = df/dchi_lm and dW/ds in one call.
/// Outside [s_0, s_{K-1}] = [0, 1] the parameter is clamped: value and derivatives are
/// those at the end sample (one-sided), and the point is flagged kFlagClamped.

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "ramo/core/so3.hpp"
#include "ramo/core/trajectory/eval_flags.hpp"
#include "ramo/core/trajectory/learned_model.hpp"
#include "ramo/core/trajectory/trajectory_status.hpp"

namespace ramo::traj {



/// Everything eq. (1) gives at one s.
template <int M>
struct MotionModelPoint {
  using Mat3M = Eigen::Matrix<double, 3, M>;
  Vec3 f = Vec3::Zero();        ///< f_lm(s, chi_lm), m
  Vec3 df_ds = Vec3::Zero();    ///< d f_lm / ds, m per unit s (the unnormalised tangent)
  Vec3 d2f_ds2 = Vec3::Zero();  ///< d^2 f_lm / ds^2, m per unit s^2
  Mat3M W = Mat3M::Zero();      ///< W(s) = d f_lm / d chi_lm, m
  Mat3M dW_ds = Mat3M::Zero();  ///< dW/ds = d^2 f_lm / (ds d chi_lm), m per unit s
  double s = 0.0;               ///< the (clamped) s actually evaluated
  std::uint8_t flags = 0;       ///< EvalFlag bits
};

/// PPCA motion model with K samples and M latent variables, sized at compile time.
template <int K, int M>
class MotionModel {
 public:
  static_assert(K >= 2, "a motion model needs at least 2 samples");
  static_assert(M >= 1, "a motion model needs at least 1 latent variable");
  static constexpr int kSamples = K;
  static constexpr int kLatent = M;
  /// Splined signals: rows 0..2 the mean b, rows 3+3j..5+3j column j of W.
  static constexpr int kSignals = 3 * (M + 1);
  using VecM = Eigen::Matrix<double, M, 1>;
  using Point = MotionModelPoint<M>;
  using Coeffs = Eigen::Matrix<double, kSignals, 4>;  ///< c0 + c1 t + c2 t^2 + c3 t^3, t = s - s_i

  /// Copies and splines a learned model (start-up; no allocation, no exception).
  [[nodiscard]] ModelStatus load(const LearnedModel& m);

  /// Evaluates eq. (1) and its derivatives at s (clamped to [0, 1]). Allocation-free.
  void evaluate(double s, const VecM& chi_lm, Point& out) const;

  /// f_lm only (m), e.g. for drawing. Allocation-free.
  [[nodiscard]] Vec3 position(double s, const VecM& chi_lm) const;

  [[nodiscard]] const Vec3& dAux() const { return d_aux_; }
  [[nodiscard]] double sigma2() const { return sigma2_; }
  [[nodiscard]] double knot(int k) const { return knots_[static_cast<std::size_t>(k)]; }
  /// Typical tangent length |db/ds| (m per unit s), mean over the samples; the
  /// regularisation scale of the deformation frame.
  [[nodiscard]] double tangentScale() const { return tangent_scale_; }
  [[nodiscard]] bool loaded() const { return loaded_; }

 private:
  [[nodiscard]] int interval(double s) const;

  std::array<double, static_cast<std::size_t>(K)> knots_{};
  std::array<Coeffs, static_cast<std::size_t>(K - 1)> coeffs_{};
  Vec3 d_aux_ = Vec3::UnitX();
  double sigma2_ = 0.0;
  double inv_h_ = 1.0;  // 1 / uniform knot spacing
  double tangent_scale_ = 1.0;
  bool uniform_ = true;
  bool loaded_ = false;
};

/// The model a deployment `D` compiles (K = D::kSamples, M = D::kLatent).
template <class D>
using MotionModelFor = MotionModel<D::kSamples, D::kLatent>;

// ---------------------------------------------------------------------------------------

template <int K, int M>
ModelStatus MotionModel<K, M>::load(const LearnedModel& m) {
  loaded_ = false;
  if (m.samples.size() != K) return ModelStatus::kSampleCountMismatch;
  if (m.basis.cols() != M) return ModelStatus::kLatentCountMismatch;
  if (m.mean.rows() != K || m.mean.cols() != 3 || m.basis.rows() != 3 * K) return ModelStatus::kBadShape;
  if (!m.mean.allFinite() || !m.basis.allFinite() || !m.samples.allFinite() || !std::isfinite(m.sigma2) ||
      !m.d_aux.allFinite()) {
    return ModelStatus::kNotFinite;
  }
  constexpr double kEndTol = 1e-9;
  if (std::abs(m.samples(0)) > kEndTol || std::abs(m.samples(K - 1) - 1.0) > kEndTol) return ModelStatus::kBadSamples;
  for (int k = 1; k < K; ++k) {
    if (!(m.samples(k) > m.samples(k - 1))) return ModelStatus::kBadSamples;
  }
  const double daux_norm = m.d_aux.norm();
  if (daux_norm < 1e-9) return ModelStatus::kBadAuxDirection;

  using Sig = Eigen::Matrix<double, kSignals, 1>;
  std::array<Sig, static_cast<std::size_t>(K)> y;
  for (int k = 0; k < K; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    knots_[ku] = m.samples(k);
    y[ku].template head<3>() = m.mean.row(k).transpose();
    for (int j = 0; j < M; ++j) y[ku].template segment<3>(3 + 3 * j) = m.basis.template block<3, 1>(3 * k, j);
  }
  knots_[0] = 0.0;
  knots_[K - 1] = 1.0;

  // Natural cubic spline: second derivatives m_k with m_0 = m_{K-1} = 0, tridiagonal
  // system solved by the Thomas algorithm for all signals at once.
  std::array<Sig, static_cast<std::size_t>(K)> mm;
  for (auto& v : mm) v.setZero();
  if (K > 2) {
    std::array<double, static_cast<std::size_t>(K)> cp{};
    std::array<Sig, static_cast<std::size_t>(K)> dp;
    for (int k = 1; k < K - 1; ++k) {
      const auto ku = static_cast<std::size_t>(k);
      const double h0 = knots_[ku] - knots_[ku - 1];
      const double h1 = knots_[ku + 1] - knots_[ku];
      const Sig rhs = 6.0 * ((y[ku + 1] - y[ku]) / h1 - (y[ku] - y[ku - 1]) / h0);
      const double a = (k == 1) ? 0.0 : h0;  // sub-diagonal (m_0 = 0 is known)
      const double b = 2.0 * (h0 + h1);
      const double c = (k == K - 2) ? 0.0 : h1;  // super-diagonal (m_{K-1} = 0)
      if (k == 1) {
        cp[ku] = c / b;
        dp[ku] = rhs / b;
      } else {
        const double denom = b - a * cp[ku - 1];
        cp[ku] = c / denom;
        dp[ku] = (rhs - a * dp[ku - 1]) / denom;
      }
    }
    mm[static_cast<std::size_t>(K - 2)] = dp[static_cast<std::size_t>(K - 2)];
    for (int k = K - 3; k >= 1; --k) {
      const auto ku = static_cast<std::size_t>(k);
      mm[ku] = dp[ku] - cp[ku] * mm[ku + 1];
    }
  }
  for (int i = 0; i < K - 1; ++i) {
    const auto iu = static_cast<std::size_t>(i);
    const double h = knots_[iu + 1] - knots_[iu];
    Coeffs& c = coeffs_[iu];
    c.col(0) = y[iu];
    c.col(1) = (y[iu + 1] - y[iu]) / h - h * (2.0 * mm[iu] + mm[iu + 1]) / 6.0;
    c.col(2) = 0.5 * mm[iu];
    c.col(3) = (mm[iu + 1] - mm[iu]) / (6.0 * h);
  }

  const double h_uniform = 1.0 / (K - 1);
  uniform_ = true;
  for (int k = 0; k < K; ++k) {
    if (std::abs(knots_[static_cast<std::size_t>(k)] - k * h_uniform) > 1e-12) uniform_ = false;
  }
  inv_h_ = static_cast<double>(K - 1);
  d_aux_ = m.d_aux / daux_norm;
  sigma2_ = m.sigma2;
  double ts = 0.0;
  for (int i = 0; i < K - 1; ++i) ts += coeffs_[static_cast<std::size_t>(i)].template block<3, 1>(0, 1).norm();
  tangent_scale_ = std::max(ts / (K - 1), 1e-12);
  loaded_ = true;
  return ModelStatus::kOk;
}

template <int K, int M>
int MotionModel<K, M>::interval(double s) const {
  if (uniform_) {
    const int i = static_cast<int>(s * inv_h_);
    return std::clamp(i, 0, K - 2);
  }
  const auto it = std::upper_bound(knots_.begin(), knots_.end(), s);
  const auto i = static_cast<int>(it - knots_.begin()) - 1;
  return std::clamp(i, 0, K - 2);
}

template <int K, int M>
void MotionModel<K, M>::evaluate(double s, const VecM& chi_lm, Point& out) const {
  out.flags = 0;
  if (!(s >= 0.0)) {  // also catches NaN: treated as s = 0
    s = 0.0;
    out.flags |= kFlagClamped;
  } else if (s > 1.0) {
    s = 1.0;
    out.flags |= kFlagClamped;
  }
  out.s = s;
  const int i = interval(s);
  const Coeffs& c = coeffs_[static_cast<std::size_t>(i)];
  const double t = s - knots_[static_cast<std::size_t>(i)];
  const Eigen::Vector4d p0(1.0, t, t * t, t * t * t);
  const Eigen::Vector4d p1(0.0, 1.0, 2.0 * t, 3.0 * t * t);
  const Eigen::Vector4d p2(0.0, 0.0, 2.0, 6.0 * t);
  const Eigen::Matrix<double, kSignals, 1> v = c * p0;
  const Eigen::Matrix<double, kSignals, 1> d1 = c * p1;
  const Eigen::Matrix<double, kSignals, 1> d2 = c * p2;
  out.f = v.template head<3>();
  out.df_ds = d1.template head<3>();
  out.d2f_ds2 = d2.template head<3>();
  for (int j = 0; j < M; ++j) {
    out.W.col(j) = v.template segment<3>(3 + 3 * j);
    out.dW_ds.col(j) = d1.template segment<3>(3 + 3 * j);
    out.f.noalias() += chi_lm(j) * out.W.col(j);
    out.df_ds.noalias() += chi_lm(j) * out.dW_ds.col(j);
    out.d2f_ds2.noalias() += chi_lm(j) * d2.template segment<3>(3 + 3 * j);
  }
}

template <int K, int M>
Vec3 MotionModel<K, M>::position(double s, const VecM& chi_lm) const {
  s = (s >= 0.0) ? std::min(s, 1.0) : 0.0;
  const int i = interval(s);
  const Coeffs& c = coeffs_[static_cast<std::size_t>(i)];
  const double t = s - knots_[static_cast<std::size_t>(i)];
  const Eigen::Matrix<double, kSignals, 1> v = c * Eigen::Vector4d(1.0, t, t * t, t * t * t);
  Vec3 f = v.template head<3>();
  for (int j = 0; j < M; ++j) f.noalias() += chi_lm(j) * v.template segment<3>(3 + 3 * j);
  return f;
}

extern template class MotionModel<100, 4>;

}  // namespace ramo::traj
