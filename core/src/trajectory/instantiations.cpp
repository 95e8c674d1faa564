// Explicit instantiations of the trajectory templates for the deployed sizes
// (K = 100, M = 4, H = 5: GripperDims and SuctionDims).
#include "ramo/core/trajectory/position_profile.hpp"

namespace ramo::traj {

template class MotionModel<100, 4>;
template void evaluatePosition<100, 4, 5>(const MotionModel<100, 4>&, const LocalDeformation<5>&, double,
                                          const Eigen::Matrix<double, 14, 1>&, PositionPoint<4, 5>&);

}  // namespace ramo::traj
