// Explicit instantiations of the allowable manifold for the shipped deployments
// (GripperDims: 3 tool DOF, SuctionDims / Suction7Dims: 1).
#include "ramo/core/manifold/manifold.hpp"

namespace ramo::manifold {

const char* toolDofName(const ToolDof& d) {
  static constexpr const char* kNames[2][3] = {{"phi_x", "phi_y", "phi_z"}, {"theta_x", "theta_y", "theta_z"}};
  if (d.axis < 0 || d.axis > 2) return "invalid";
  return kNames[d.kind == ToolDofKind::kRotation ? 1 : 0][d.axis];
}

#define RAMO_MANIFOLD_INSTANTIATE(T_)                                                                        \
  template ManifoldStatus goalPose<T_, AnySurface>(const AllowableManifold<T_, AnySurface>&, const Pose&,   \
                                                   const AllowableManifold<T_, AnySurface>::Chi&,           \
                                                   GoalPose<T_>&);                                          \
  template void manifoldRows<T_, AnySurface>(const AllowableManifold<T_, AnySurface>&,                      \
                                             const AllowableManifold<T_, AnySurface>::Chi&, ManifoldRows<T_>&);
RAMO_MANIFOLD_INSTANTIATE(1)
RAMO_MANIFOLD_INSTANTIATE(3)
#undef RAMO_MANIFOLD_INSTANTIATE

}  // namespace ramo::manifold
