#pragma once
/// Learning the motion model of eq. (1) from demonstrations (offline; allocates, throws).
///
/// 1. Each demonstration is parameterised by s in [0, 1]: normalised arc length (default)
///    or normalised time, and resampled by linear interpolation at K uniform s_k = k/(K-1).
///    Arc length is measured on a smoothed copy (docs/learning.md): a centred moving
///    average over `smoothing_window` seconds, then a dead-band polyline whose vertices are
///    at least `arc_step` metres apart, so that sensor noise during pauses adds no length.
/// 2. Maximum-likelihood PPCA (Tipping & Bishop 1999) of the N stacked 3K-vectors y_n:
///    b = mean, S = 1/N sum (y_n - b)(y_n - b)^T with eigenvalues lambda_1 >= ...,
///    sigma^2 = 1/(3K - M) sum_{j > M} lambda_j, W = U_M (Lambda_M - sigma^2 I)^{1/2}.
///    The eigenvectors come from the N x N Gram matrix (snapshot method), never from the
///    3K x 3K covariance.
/// 3. d_aux (eq. 5): eigenvector of the smallest eigenvalue of the uncentred second moment
///    1/n sum t t^T of the unit tangents of all resampled demonstrations.

#include <Eigen/Core>
#include <vector>

#include "ramo/core/trajectory/learned_model.hpp"
#include "ramo/learn/demonstration.hpp"

namespace ramo::learn {

struct LearnOptions {
  int samples = 100;  ///< K, >= 2
  traj::Parameterisation param = traj::Parameterisation::kArcLength;
  int latent = 0;             ///< M fixed (1 <= M < N); 0 = choose by `explained`
  double explained = 0.95;    ///< with latent = 0: smallest M whose cumulative fraction >= this, in (0, 1]
  double smoothing_window = 0.04;  ///< s, moving-average width before measuring arc length (0 = none)
  double arc_step = 1e-3;          ///< m, dead-band of the arc-length polyline (0 = none)
};

/// The demonstration resampled at K uniform values of s: K x 3, m. Throws LearnError.
Eigen::MatrixXd resampleDemonstration(const Demonstration& d, const LearnOptions& o);

/// Learns the PPCA model of eq. (1) and d_aux. Throws LearnError (no files, K < 2,
/// M >= N, M larger than the number of independent variations, explained not in (0, 1]).
traj::LearnedModel learnModel(const std::vector<Demonstration>& demos, const LearnOptions& o);

/// Least-squares latent coordinates of a resampled trajectory (K x 3) in the model:
/// chi = argmin |y - b - W chi|^2. The residual is what PPCA attributes to sigma^2.
Eigen::VectorXd projectTrajectory(const traj::LearnedModel& m, const Eigen::MatrixXd& resampled);

/// b + W chi at the K samples, K x 3.
Eigen::MatrixXd reconstructTrajectory(const traj::LearnedModel& m, const Eigen::VectorXd& chi);

}  // namespace ramo::learn
