#pragma once
/// Serial-chain kinematics with a compile-time joint count (Pinocchio-style model/data
/// split): `Chain<NJ>` is the const model built once at start-up, `ChainData<NJ>` holds
/// every per-cycle quantity, and the algorithms are free functions. Nothing allocates
/// after `buildChain()`; nothing throws.
///
/// Frames: body 0 is the base link; body k (1..NJ) is the rigid body moved by joint k-1
/// (fixed joints are folded into the origin of the next movable joint or into the tip
/// offset). The tip frame is body NJ composed with the tip offset, the tool frame is the
/// tip frame composed with the tool offset. Units: m, rad.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "ramo/core/chain_status.hpp"
#include "ramo/core/so3.hpp"

namespace ramo {

enum class JointType : std::uint8_t { kRevolute, kPrismatic };

/// Joint limits: position in rad (revolute) or m (prismatic), velocity in rad/s or m/s,
/// effort in N m or N.
struct JointLimits {
  double lower = 0.0;
  double upper = 0.0;
  double velocity = 0.0;
  double effort = 0.0;
};

/// One movable joint of a chain description (start-up data; may allocate).
struct JointDescription {
  std::string name;
  JointType type = JointType::kRevolute;
  Pose origin;                 ///< pose of the joint frame in the previous body frame (fixed joints folded in)
  Vec3 axis = Vec3::UnitZ();   ///< unit axis in the joint frame
  JointLimits limits;
};

/// A named link of the chain and where it sits: link frame = body frame * offset.
struct LinkDescription {
  std::string name;
  int body = 0;
  Pose offset;
};

/// Everything needed to build a Chain; produced by the URDF loader (config/).
struct ChainDescription {
  std::string base_link;
  std::string tip_link;
  std::vector<JointDescription> joints;  ///< movable joints, base to tip
  Pose tip_offset;                       ///< tip link frame in the frame of body joints.size()
  std::vector<LinkDescription> links;    ///< every link between base and tip
};

template <int NJ>
struct Chain {
  static_assert(NJ >= 1 && NJ <= 12, "Chain supports 1 to 12 joints");
  static constexpr std::size_t kN = static_cast<std::size_t>(NJ);
  static constexpr int kJoints = NJ;
  using VecJ = Eigen::Matrix<double, NJ, 1>;
  using Jacobian = Eigen::Matrix<double, 6, NJ>;

  std::array<Pose, kN> origin;         ///< joint frame in the previous body frame
  std::array<Vec3, kN> axis;           ///< unit axis in the joint frame
  std::array<JointType, kN> type{};
  VecJ lower = VecJ::Zero();           ///< position limits
  VecJ upper = VecJ::Zero();
  VecJ velocity_limit = VecJ::Zero();  ///< rad/s or m/s
  VecJ effort_limit = VecJ::Zero();
  Pose tip_offset;                     ///< tip frame in body NJ
  Pose tool;                           ///< tool frame in the tip frame
  ChainDescription description;        ///< names, kept for start-up look-ups and messages
};

/// Builds `out` from `desc`. Start-up only (copies names).
template <int NJ>
[[nodiscard]] ChainStatus buildChain(const ChainDescription& desc, Chain<NJ>& out);

/// Per-cycle kinematic state, all storage inline.
template <int NJ>
struct ChainData {
  static constexpr std::size_t kN = static_cast<std::size_t>(NJ);
  std::array<Pose, kN + 1> body;      ///< body frames in the base frame; body[0] = identity
  std::array<Vec3, kN> axis_world;    ///< joint axes in the base frame
  std::array<Vec3, kN> origin_world;  ///< joint origins in the base frame
  Pose tip;                           ///< tip frame in the base frame
  Pose tool;                          ///< tool frame in the base frame
};

/// Forward kinematics of every body, the tip and the tool at joint positions q.
template <int NJ>
void forwardKinematics(const Chain<NJ>& chain, ChainData<NJ>& data, const typename Chain<NJ>::VecJ& q);

/// Geometric Jacobian (rows: linear velocity of `point` then angular velocity, base
/// frame) of a point `point` (base-frame coordinates) rigidly attached to body `body`.
/// Columns of joints that do not move `body` are zero. Needs forwardKinematics() first.
template <int NJ>
void pointJacobian(const ChainData<NJ>& data, const Chain<NJ>& chain, int body, const Vec3& point,
                   typename Chain<NJ>::Jacobian& J);

/// Translational rows only (3 x NJ) of pointJacobian(), for distance constraints.
template <int NJ>
void pointJacobianLinear(const ChainData<NJ>& data, const Chain<NJ>& chain, int body, const Vec3& point,
                         Eigen::Matrix<double, 3, NJ>& Jv);

/// Jacobian of the tool frame origin (the task frame).
template <int NJ>
void toolJacobian(const ChainData<NJ>& data, const Chain<NJ>& chain, typename Chain<NJ>::Jacobian& J) {
  pointJacobian(data, chain, NJ, data.tool.p, J);
}

/// Index of a link by name in chain.description.links, or -1. Start-up only.
template <int NJ>
[[nodiscard]] int findLink(const Chain<NJ>& chain, const std::string& name);

extern template struct Chain<6>;
extern template struct Chain<7>;
extern template ChainStatus buildChain<6>(const ChainDescription&, Chain<6>&);
extern template ChainStatus buildChain<7>(const ChainDescription&, Chain<7>&);
extern template void forwardKinematics<6>(const Chain<6>&, ChainData<6>&, const Chain<6>::VecJ&);
extern template void forwardKinematics<7>(const Chain<7>&, ChainData<7>&, const Chain<7>::VecJ&);
extern template void pointJacobian<6>(const ChainData<6>&, const Chain<6>&, int, const Vec3&, Chain<6>::Jacobian&);
extern template void pointJacobian<7>(const ChainData<7>&, const Chain<7>&, int, const Vec3&, Chain<7>::Jacobian&);
extern template void pointJacobianLinear<6>(const ChainData<6>&, const Chain<6>&, int, const Vec3&,
                                            Eigen::Matrix<double, 3, 6>&);
extern template void pointJacobianLinear<7>(const ChainData<7>&, const Chain<7>&, int, const Vec3&,
                                            Eigen::Matrix<double, 3, 7>&);
extern template int findLink<6>(const Chain<6>&, const std::string&);
extern template int findLink<7>(const Chain<7>&, const std::string&);

}  // namespace ramo
