#pragma once
// Builds a KDL chain straight from urdfdom's model (the way kdl_parser does), so the
// oracle does not share our loader's folding of fixed joints.
#include <kdl/chain.hpp>
#include <stdexcept>
#include <string>
#include <urdf_parser/urdf_parser.h>
#include <vector>

namespace ramo::test {

inline KDL::Frame toKdl(const urdf::Pose& p) {
  return KDL::Frame(KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
                    KDL::Vector(p.position.x, p.position.y, p.position.z));
}

inline KDL::Chain kdlChainFromUrdf(const std::string& path, const std::string& base, const std::string& tip) {
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(path);
  if (!model) throw std::runtime_error("urdfdom failed on " + path);
  std::vector<urdf::JointConstSharedPtr> joints;
  for (auto l = model->getLink(tip); l && l->name != base; l = l->getParent()) joints.push_back(l->parent_joint);
  KDL::Chain chain;
  for (auto it = joints.rbegin(); it != joints.rend(); ++it) {
    const urdf::Joint& j = **it;
    const KDL::Frame F = toKdl(j.parent_to_joint_origin_transform);
    const KDL::Vector axis(j.axis.x, j.axis.y, j.axis.z);
    KDL::Joint kj = j.type == urdf::Joint::FIXED ? KDL::Joint(j.name, KDL::Joint::None)
                    : j.type == urdf::Joint::PRISMATIC
                        ? KDL::Joint(j.name, F.p, F.M * axis, KDL::Joint::TransAxis)
                        : KDL::Joint(j.name, F.p, F.M * axis, KDL::Joint::RotAxis);
    chain.addSegment(KDL::Segment(j.child_link_name, kj, F));
  }
  return chain;
}

}  // namespace ramo::test
