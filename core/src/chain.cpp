#include "ramo/core/chain.hpp"

#include <cmath>

namespace ramo {

template <int NJ>
ChainStatus buildChain(const ChainDescription& desc, Chain<NJ>& out) {
  if (static_cast<int>(desc.joints.size()) != NJ) return ChainStatus::kJointCountMismatch;
  for (int i = 0; i < NJ; ++i) {
    const JointDescription& j = desc.joints[static_cast<std::size_t>(i)];
    const double n = j.axis.norm();
    if (!std::isfinite(n) || n < 1e-12) return ChainStatus::kBadAxis;
    const JointLimits& l = j.limits;
    if (!std::isfinite(l.lower) || !std::isfinite(l.upper) || !std::isfinite(l.velocity) || l.lower > l.upper ||
        !(l.velocity > 0.0)) {
      return ChainStatus::kBadLimits;
    }
    out.origin[static_cast<std::size_t>(i)] = j.origin;
    out.axis[static_cast<std::size_t>(i)] = j.axis / n;
    out.type[static_cast<std::size_t>(i)] = j.type;
    out.lower[i] = l.lower;
    out.upper[i] = l.upper;
    out.velocity_limit[i] = l.velocity;
    out.effort_limit[i] = l.effort;
  }
  out.tip_offset = desc.tip_offset;
  out.description = desc;
  return ChainStatus::kOk;
}

template <int NJ>
void forwardKinematics(const Chain<NJ>& chain, ChainData<NJ>& data, const typename Chain<NJ>::VecJ& q) {
  data.body[0] = Pose::identity();
  for (int i = 0; i < NJ; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Pose& parent = data.body[k];
    // Joint frame in the base frame.
    Mat3 Rj = parent.R * chain.origin[k].R;
    const Vec3 pj = parent.R * chain.origin[k].p + parent.p;
    const Vec3& a = chain.axis[k];
    data.axis_world[k] = Rj * a;
    data.origin_world[k] = pj;
    Pose& b = data.body[k + 1];
    if (chain.type[k] == JointType::kRevolute) {
      b.R = Rj * so3::axisAngle(a, q[i]);
      b.p = pj;
    } else {
      b.R = Rj;
      b.p = pj + data.axis_world[k] * q[i];
    }
  }
  data.tip = data.body[NJ] * chain.tip_offset;
  data.tool = data.tip * chain.tool;
}

template <int NJ>
void pointJacobianLinear(const ChainData<NJ>& data, const Chain<NJ>& chain, int body, const Vec3& point,
                         Eigen::Matrix<double, 3, NJ>& Jv) {
  for (int j = 0; j < NJ; ++j) {
    const auto k = static_cast<std::size_t>(j);
    if (j >= body) {
      Jv.col(j).setZero();
    } else if (chain.type[k] == JointType::kRevolute) {
      Jv.col(j) = data.axis_world[k].cross(point - data.origin_world[k]);
    } else {
      Jv.col(j) = data.axis_world[k];
    }
  }
}

template <int NJ>
void pointJacobian(const ChainData<NJ>& data, const Chain<NJ>& chain, int body, const Vec3& point,
                   typename Chain<NJ>::Jacobian& J) {
  for (int j = 0; j < NJ; ++j) {
    const auto k = static_cast<std::size_t>(j);
    if (j >= body) {
      J.col(j).setZero();
    } else if (chain.type[k] == JointType::kRevolute) {
      const Vec3& z = data.axis_world[k];
      J.template block<3, 1>(0, j) = z.cross(point - data.origin_world[k]);
      J.template block<3, 1>(3, j) = z;
    } else {
      J.template block<3, 1>(0, j) = data.axis_world[k];
      J.template block<3, 1>(3, j).setZero();
    }
  }
}

template <int NJ>
int findLink(const Chain<NJ>& chain, const std::string& name) {
  const auto& links = chain.description.links;
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

template struct Chain<6>;
template struct Chain<7>;
template ChainStatus buildChain<6>(const ChainDescription&, Chain<6>&);
template ChainStatus buildChain<7>(const ChainDescription&, Chain<7>&);
template void forwardKinematics<6>(const Chain<6>&, ChainData<6>&, const Chain<6>::VecJ&);
template void forwardKinematics<7>(const Chain<7>&, ChainData<7>&, const Chain<7>::VecJ&);
template void pointJacobian<6>(const ChainData<6>&, const Chain<6>&, int, const Vec3&, Chain<6>::Jacobian&);
template void pointJacobian<7>(const ChainData<7>&, const Chain<7>&, int, const Vec3&, Chain<7>::Jacobian&);
template void pointJacobianLinear<6>(const ChainData<6>&, const Chain<6>&, int, const Vec3&,
                                     Eigen::Matrix<double, 3, 6>&);
template void pointJacobianLinear<7>(const ChainData<7>&, const Chain<7>&, int, const Vec3&,
                                     Eigen::Matrix<double, 3, 7>&);
template int findLink<6>(const Chain<6>&, const std::string&);
template int findLink<7>(const Chain<7>&, const std::string&);

}  // namespace ramo
