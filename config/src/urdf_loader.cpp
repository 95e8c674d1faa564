#include "ramo/config/urdf_loader.hpp"

#include <tinyxml2.h>

#include <cmath>
#include <console_bridge/console.h>
#include <fstream>
#include <map>
#include <sstream>
#include <urdf_parser/urdf_parser.h>

#include "ramo/config/file_check.hpp"
#include "ramo/config/yaml_reader.hpp"

namespace ramo::config {
namespace {

/// Collects urdfdom's console_bridge messages so they end up in our error text.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages += (messages.empty() ? "" : "; ") + text;
  }
  std::string messages;
};

struct ElementLines {
  std::map<std::string, int> joint;
  std::map<std::string, int> link;
};

ElementLines indexLines(const tinyxml2::XMLDocument& doc) {
  ElementLines out;
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) return out;
  for (auto* e = robot->FirstChildElement("joint"); e != nullptr; e = e->NextSiblingElement("joint")) {
    if (const char* n = e->Attribute("name")) out.joint[n] = e->GetLineNum();
  }
  for (auto* e = robot->FirstChildElement("link"); e != nullptr; e = e->NextSiblingElement("link")) {
    if (const char* n = e->Attribute("name")) out.link[n] = e->GetLineNum();
  }
  return out;
}

int lineOf(const std::map<std::string, int>& m, const std::string& name) {
  auto it = m.find(name);
  return it == m.end() ? 0 : it->second;
}

/// Line of the first joint whose name occurs in urdfdom's message, for parse failures.
int lineFromMessage(const ElementLines& lines, const std::string& msg) {
  int best = 0;
  std::size_t best_len = 0;
  for (const auto& [name, line] : lines.joint) {
    if (name.size() > best_len && msg.find("[" + name + "]") != std::string::npos) {
      best = line;
      best_len = name.size();
    }
  }
  return best;
}

Pose toPose(const urdf::Pose& p) {
  Pose out;
  const urdf::Rotation& r = p.rotation;
  out.R = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
  out.p = Vec3(p.position.x, p.position.y, p.position.z);
  return out;
}

}  // namespace

ChainDescription loadUrdfChain(const std::string& path, const std::string& base_link, const std::string& tip_link) {
  const std::string xml = readInputFile(path, "URDF file");

  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
    throw ConfigError(path, doc.ErrorLineNum(), std::string("malformed XML: ") + doc.ErrorStr());
  }
  if (doc.FirstChildElement("robot") == nullptr) throw ConfigError(path, 1, "expected a <robot> root element");
  const ElementLines lines = indexLines(doc);

  CapturingHandler handler;
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  console_bridge::restorePreviousOutputHandler();
  if (!model) {
    throw ConfigError(path, lineFromMessage(lines, handler.messages),
                      "not a valid URDF: " + (handler.messages.empty() ? std::string("urdfdom rejected it")
                                                                       : handler.messages));
  }

  urdf::LinkConstSharedPtr base = model->getLink(base_link);
  if (!base) throw ConfigError(path, 0, "base link '" + base_link + "' is not in robot '" + model->getName() + "'");
  urdf::LinkConstSharedPtr tip = model->getLink(tip_link);
  if (!tip) throw ConfigError(path, 0, "tip link '" + tip_link + "' is not in robot '" + model->getName() + "'");

  // Walk from the tip up to the base.
  std::vector<urdf::JointConstSharedPtr> joints_up;
  std::vector<std::string> links_up{tip->name};
  for (urdf::LinkConstSharedPtr l = tip; l->name != base_link;) {
    urdf::JointConstSharedPtr j = l->parent_joint;
    urdf::LinkConstSharedPtr parent = l->getParent();
    if (!j || !parent) {
      throw ConfigError(path, lineOf(lines.link, tip_link),
                        "tip link '" + tip_link + "' is not below base link '" + base_link + "'");
    }
    joints_up.push_back(j);
    links_up.push_back(parent->name);
    l = parent;
  }

  ChainDescription d;
  d.base_link = base_link;
  d.tip_link = tip_link;
  d.links.push_back({base_link, 0, Pose::identity()});
  Pose pending = Pose::identity();  // fixed transforms accumulated since the last movable joint
  for (std::size_t i = joints_up.size(); i-- > 0;) {
    const urdf::Joint& j = *joints_up[i];
    const std::string& child = links_up[i];
    const int line = lineOf(lines.joint, j.name);
    const Pose origin = toPose(j.parent_to_joint_origin_transform);
    if (!(origin.p.norm() <= 5.0) || !origin.R.allFinite()) {
      throw ConfigError(path, line, outOfRange("joint '" + j.name + "' <origin xyz> length (m)", origin.p.norm(), 0.0, 5.0,
                                               "one link of an arm is at most 5 m long"));
    }
    switch (j.type) {
      case urdf::Joint::FIXED:
        pending = pending * origin;
        d.links.push_back({child, static_cast<int>(d.joints.size()), pending});
        break;
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::PRISMATIC: {
        if (!j.limits) throw ConfigError(path, line, "joint '" + j.name + "' has no <limit> element");
        JointDescription jd;
        jd.name = j.name;
        jd.type = j.type == urdf::Joint::REVOLUTE ? JointType::kRevolute : JointType::kPrismatic;
        jd.origin = pending * origin;
        jd.axis = Vec3(j.axis.x, j.axis.y, j.axis.z);
        jd.limits = {j.limits->lower, j.limits->upper, j.limits->velocity, j.limits->effort};
        if (!(jd.axis.norm() > 1e-12)) throw ConfigError(path, line, "joint '" + j.name + "' has a zero <axis>");
        if (!(jd.limits.lower <= jd.limits.upper)) {
          throw ConfigError(path, line, "joint '" + j.name + "' has <limit lower> greater than upper");
        }
        if (!(jd.limits.velocity > 0.0)) {
          throw ConfigError(path, line, "joint '" + j.name + "' needs a positive <limit velocity> (rad/s or m/s)");
        }
        // Plausibility (docs/task-format.md, "Plausible values"): revolute joints turn at
        // most +-2 turns (int32 CSP counts, cable wraps) and at most 20 rad/s; prismatic
        // axes are at most 10 m long and 10 m/s fast; a link is at most 5 m.
        const bool rev = jd.type == JointType::kRevolute;
        const double pos_max = rev ? 4.0 * 3.14159265358979323846 : 10.0, vel_max = rev ? 20.0 : 10.0;
        const char* unit = rev ? "rad" : "m";
        if (!(std::abs(jd.limits.lower) <= pos_max && std::abs(jd.limits.upper) <= pos_max)) {
          throw ConfigError(path, line, outOfRange("joint '" + j.name + "' <limit lower/upper> (" + unit + ")",
                                                   std::max(std::abs(jd.limits.lower), std::abs(jd.limits.upper)), -pos_max,
                                                   pos_max, rev ? "a revolute joint turns at most two turns either way"
                                                                : "a linear axis is at most 10 m long"));
        }
        if (!(jd.limits.velocity <= vel_max)) {
          throw ConfigError(path, line, outOfRange("joint '" + j.name + "' <limit velocity> (" + std::string(unit) + "/s)",
                                                   jd.limits.velocity, 0.0, vel_max,
                                                   rev ? "industrial arm joints turn at up to ~10 rad/s"
                                                       : "linear axes move at up to a few m/s"));
        }
        d.joints.push_back(jd);
        pending = Pose::identity();
        d.links.push_back({child, static_cast<int>(d.joints.size()), Pose::identity()});
        break;
      }
      case urdf::Joint::CONTINUOUS:
        throw ConfigError(path, line,
                          "joint '" + j.name + "' is continuous; the controller needs position limits: "
                          "make it revolute with a <limit lower upper velocity effort>");
      default:
        throw ConfigError(path, line, "joint '" + j.name + "' is floating, planar or unknown; only revolute, "
                                      "prismatic and fixed joints can be part of the chain");
    }
  }
  d.tip_offset = pending;
  return d;
}

}  // namespace ramo::config
