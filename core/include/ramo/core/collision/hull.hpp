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

}  // namespace ramo::collision
