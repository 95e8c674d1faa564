#pragma once
/// Position profile, eq. (6): f_p(s, chi_traj) = f_lm(s, chi_lm) + f_bf(s, chi_N, chi_B),
/// chi_traj = [chi_lm (M), chi_N (H), chi_B (H)], with every derivative the controller
/// needs at one s, in one allocation-free call.

#include <Eigen/Core>

#include "ramo/core/trajectory/local_deformation.hpp"
#include "ramo/core/trajectory/motion_model.hpp"

namespace ramo::traj {

/// f_p and its derivatives at one s (eq. 6).
template <int M, int H>
struct PositionPoint {
  static constexpr int kTraj = M + 2 * H;  ///< |chi_traj|
  using VecH = Eigen::Matrix<double, H, 1>;
  using JacTraj = Eigen::Matrix<double, 3, kTraj>;
  Vec3 p = Vec3::Zero();                ///< f_p(s, chi_traj), m
  Vec3 dp_ds = Vec3::Zero();            ///< d f_p / ds, m per unit s
  JacTraj dp_dchi = JacTraj::Zero();    ///< d f_p / d chi_traj, columns [chi_lm | chi_N | chi_B], m per unit
  Vec3 f_lm = Vec3::Zero();             ///< the undeformed f_lm(s, chi_lm), m
  Vec3 T = Vec3::Zero(), N = Vec3::Zero(), B = Vec3::Zero();  ///< frame of eq. (5)
  VecH a = VecH::Zero();                ///< bump values a_h(s), eq. (3)
  double s = 0.0;                       ///< the (clamped) s evaluated
  std::uint8_t flags = 0;               ///< EvalFlag bits
};

/// Evaluates eq. (6) at s for chi_traj = [chi_lm, chi_N, chi_B]. Allocation-free.
template <int K, int M, int H>
void evaluatePosition(const MotionModel<K, M>& model, const LocalDeformation<H>& deform, double s,
                      const Eigen::Matrix<double, M + 2 * H, 1>& chi_traj, PositionPoint<M, H>& out) {
  MotionModelPoint<M> mp;
  model.evaluate(s, chi_traj.template head<M>(), mp);
  typename LocalDeformation<H>::VecH a, da;
  deform.evaluate(mp.s, a, da);

  Eigen::Matrix<double, 3, 1 + M> dt;
  dt.col(0) = mp.d2f_ds2;
  dt.template rightCols<M>() = mp.dW_ds;
  DeformationFrame<M> fr;
  deformationFrame<M>(model.dAux(), mp.df_ds, dt, kTangentEps * model.tangentScale(), fr);

  const auto chi_n = chi_traj.template segment<H>(M);
  const auto chi_b = chi_traj.template segment<H>(M + H);
  const double an = a.dot(chi_n), ab = a.dot(chi_b);      // eq. (2) amplitudes along N, B
  const double dan = da.dot(chi_n), dab = da.dot(chi_b);  // their s-derivatives

  out.f_lm = mp.f;
  out.p = mp.f + an * fr.N + ab * fr.B;
  out.dp_ds = mp.df_ds + dan * fr.N + dab * fr.B + an * fr.dN.col(0) + ab * fr.dB.col(0);
  out.dp_dchi.template leftCols<M>() = mp.W + an * fr.dN.template rightCols<M>() + ab * fr.dB.template rightCols<M>();
  out.dp_dchi.template middleCols<H>(M).noalias() = fr.N * a.transpose();
  out.dp_dchi.template rightCols<H>().noalias() = fr.B * a.transpose();
  out.T = fr.T;
  out.N = fr.N;
  out.B = fr.B;
  out.a = a;
  out.s = mp.s;
  out.flags = static_cast<std::uint8_t>(mp.flags | fr.flags);
}

extern template void evaluatePosition<100, 4, 5>(const MotionModel<100, 4>&, const LocalDeformation<5>&, double,
                                                 const Eigen::Matrix<double, 14, 1>&, PositionPoint<4, 5>&);

}  // namespace ramo::traj
