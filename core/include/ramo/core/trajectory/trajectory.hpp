#pragma once
/// The whole trajectory f(s, chi_traj) of sec. III at one s: position profile (eq. 6)
/// and orientation profile (sec. III-B) with all their Jacobians, in one call — what the
/// controller evaluates each cycle for the task frame (constraints 3 and 6).
///
///   p_f       = f_p(s, chi_traj)                     out.position.p
///   p_f'      = dp_ds * s' + dp_dchi * chi_traj'     out.position.dp_ds, .dp_dchi (3 x (M+2H))
///   R_f       = exp(s log(R_G R_0^T)) R_0            out.orientation.R
///   w_f       = omega_s * s' + d_target * w_G        out.orientation.omega_s, .d_target

#include "ramo/core/trajectory/orientation_profile.hpp"
#include "ramo/core/trajectory/position_profile.hpp"

namespace ramo::traj {

template <int M, int H>
struct TrajectoryPoint {
  PositionPoint<M, H> position;
  OrientationPoint orientation;
};

/// Position and orientation profile at s. Allocation-free.
template <int K, int M, int H>
void evaluateTrajectory(const MotionModel<K, M>& model, const LocalDeformation<H>& deform,
                        const OrientationProfile& orientation, double s,
                        const Eigen::Matrix<double, M + 2 * H, 1>& chi_traj, TrajectoryPoint<M, H>& out) {
  evaluatePosition(model, deform, s, chi_traj, out.position);
  orientation.evaluate(s, out.orientation);
}

/// Sizes from a deployment's Dims.
template <class D>
using LocalDeformationFor = LocalDeformation<D::kBumps>;
template <class D>
using TrajectoryPointFor = TrajectoryPoint<D::kLatent, D::kBumps>;
template <class D>
using ChiTrajFor = Eigen::Matrix<double, D::kLatent + 2 * D::kBumps, 1>;

}  // namespace ramo::traj
