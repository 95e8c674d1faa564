#pragma once
/// Protective sphere hulls (constraint 7, eq. 21-22, fig. 3 and 8).
///
/// A hull is a set of spheres fixed to one frame: the tool hull on the tool frame, the
/// trajectory hull on the frame f(s, chi_traj) whose copies are placed at the H instances
/// along the trajectory. Here a hull only places its spheres given a Pose; the controller
/// composes the chain rule with the Jacobian helpers below. Units: m.
/// Nothing here allocates or throws.

#include <array>

#include "ramo/core/chain.hpp"
#include "ramo/core/fixed_vector.hpp"
#include "ramo/core/so3.hpp"

namespace ramo::collision {

/// One sphere of a hull: centre in the hull's frame (m), radius (m, > 0).
struct HullSphere {
  Vec3 centre = Vec3::Zero();
  double radius = 0.0;
};

/// A sphere in the world (base) frame.
struct WorldSphere {
  Vec3 centre = Vec3::Zero();
  double radius = 0.0;
};

/// Up to N spheres fixed to one frame; `count` <= N are used (a config may use fewer).
template <int N>
struct SphereHull {
  static_assert(N >= 1, "a hull has at least one sphere slot");
  static constexpr int kCapacity = N;
  std::array<HullSphere, static_cast<std::size_t>(N)> spheres{};
  int count = 0;
};

/// A sphere on one link of the arm (issue 18, "link hulls"): centre in the frame of chain
/// body `body` (1..NJ; the link frames of the URDF are folded into it by the loader), m.
struct LinkSphere {
  int body = 1;
  Vec3 centre = Vec3::Zero();
  double radius = 0.0;
};

/// Up to N spheres on the arm's links, checked against the cloud and the obstacles like the
/// tool hull, and against each other (self-collision) in the pairs of SelfPair.
template <int N>
using LinkHull = FixedVector<LinkSphere, static_cast<std::size_t>(N)>;

/// A pair of spheres that must keep apart (self-collision). Indices into the arm's sphere
/// list [link hull spheres | tool hull spheres]: a < link_count is a link sphere, otherwise
/// the tool hull's sphere a - link_count. The loader builds the pairs of spheres on bodies
/// at least two joints apart, less the pairs a robot's geometry keeps apart by
/// construction (its sphere file's `self_collision.ignore`).
struct SelfPair {
  int a = 0, b = 0;
};

/// The hull's spheres placed at `frame` (frame in world): out[i].centre = frame * sphere_i.centre.
/// Entries i >= hull.count are left untouched.
template <int N>
inline void placeHull(const SphereHull<N>& hull, const Pose& frame,
                      std::array<WorldSphere, static_cast<std::size_t>(N)>& out) {
  for (int i = 0; i < hull.count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    out[k].centre = frame * hull.spheres[k].centre;
    out[k].radius = hull.spheres[k].radius;
  }
}

/// Row dd/dq = grad^T * J_point(q) of a distance d whose gradient w.r.t. the sphere centre
/// is `grad` (unit, world frame), for a sphere rigidly attached to chain body `body`
/// (NJ for the tool hull) with world centre `centre`. Needs forwardKinematics() first.
template <int NJ>
inline void distanceRowJoints(const ChainData<NJ>& data, const Chain<NJ>& chain, int body, const Vec3& centre,
                              const Vec3& grad, Eigen::Matrix<double, 1, NJ>& row) {
  Eigen::Matrix<double, 3, NJ> Jv;
  pointJacobianLinear(data, chain, body, centre, Jv);
  row.noalias() = grad.transpose() * Jv;
}

/// Row dd/dx = grad^T * dc/dx for a sphere whose centre c moves with variables x (for a
/// trajectory-hull sphere x = (s, chi_traj), dc/dx = the 3 x K Jacobian of the placed
/// centre, provided by the trajectory model: d(f_p + R_f * offset)/dx).
template <int K>
inline void distanceRow(const Vec3& grad, const Eigen::Matrix<double, 3, K>& dc_dx, Eigen::Matrix<double, 1, K>& row) {
  row.noalias() = grad.transpose() * dc_dx;
}

/// Jacobian dc/dx (3 x K) of the centre c = p + R * offset of a sphere fixed to a frame
/// whose origin moves with dp/dx (3 x K) and whose orientation moves with the angular
/// Jacobian dw/dx (3 x K, world frame: dR/dx_k = [w_k]x R): dc/dx = dp/dx - [R offset]x dw/dx.
/// For a trajectory-hull sphere the frame is f(s, chi_traj) at one of the H instances.
template <int K>
inline void sphereCentreJacobian(const Pose& frame, const Vec3& offset, const Eigen::Matrix<double, 3, K>& dp_dx,
                                 const Eigen::Matrix<double, 3, K>& dw_dx, Eigen::Matrix<double, 3, K>& dc_dx) {
  dc_dx.noalias() = dp_dx - so3::hat(frame.R * offset) * dw_dx;
}

/// Time derivative of a distance caused by the obstacle moving (m/s): the obstacle frame
/// (origin `origin`) moves with linear velocity v and angular velocity w (world frame), so
/// its closest point p moves with v + w x (p - origin) and dd/dt = -grad . (v + w x (p - origin)).
/// The d/dt term of a constraint row on a moving obstacle.
[[nodiscard]] inline double distanceRateFromObstacleMotion(const Vec3& grad, const Vec3& point, const Vec3& origin,
                                                           const Vec3& v, const Vec3& w) {
  return -grad.dot(v + w.cross(point - origin));
}

}  // namespace ramo::collision
