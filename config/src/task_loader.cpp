#include "ramo/config/task_loader.hpp"

#include <filesystem>

#include "ramo/config/yaml_reader.hpp"

namespace ramo::config {
namespace {

std::string resolve(const std::string& task_file, const std::string& rel) {
  const std::filesystem::path p(rel);
  if (p.is_absolute()) return rel;
  return (std::filesystem::path(task_file).parent_path() / p).lexically_normal().string();
}

class TaskParser : public YamlReader {
 public:
  using YamlReader::YamlReader;

  std::vector<HullSphereDescription> spheres(const YAML::Node& n, const std::string& where) const {
    if (!n.IsSequence() || n.size() == 0) fail(n, where + " must be a non-empty list of {centre: [x, y, z], radius: r}");
    std::vector<HullSphereDescription> out;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string w = where + "[" + std::to_string(i) + "]";
      allowKeys(n[i], {"centre", "radius"}, w);
      const auto c = numbers(required(n[i], "centre", w), 3, w + ".centre");
      out.push_back({Vec3(c[0], c[1], c[2]), positive(required(n[i], "radius", w), w + ".radius")});
    }
    return out;
  }

  std::vector<double> list(const YAML::Node& n, const std::string& what) const {
    if (!n.IsSequence() || n.size() == 0) fail(n, what + " must be a non-empty list of numbers");
    std::vector<double> v;
    for (std::size_t i = 0; i < n.size(); ++i) v.push_back(number(n[i], what + "[" + std::to_string(i) + "]"));
    return v;
  }

  void unitInterval(const YAML::Node& n, const std::vector<double>& v, const std::string& what) const {
    for (double x : v) {
      if (!(x >= 0.0 && x <= 1.0)) fail(n, what + " values must lie in [0, 1], got " + std::to_string(x));
    }
  }
};

}  // namespace

TaskDescription loadTaskDescription(const std::string& path) {
  const YAML::Node root = loadYamlFile(path);
  const TaskParser P(path);
  if (!root.IsMap()) P.fail(root, "a task file must be a map of sections");
  P.allowKeys(root,
              {"object", "tool", "robot", "model", "deformation", "hulls", "distances", "profile", "gains", "cycle",
               "monitors", "skin"},
              "the task file");
  TaskDescription d;
  d.file = path;
  d.manifold = parseTaskManifold(root, path);

  // robot
  const YAML::Node robot = P.required(root, "robot", "the task file");
  d.robot_line = lineOf(robot);
  P.allowKeys(robot, {"urdf", "base", "tip", "tool_offset", "joint_acceleration"}, "robot");
  d.urdf = resolve(path, P.text(P.required(robot, "urdf", "robot"), "robot.urdf"));
  d.base_link = P.text(P.required(robot, "base", "robot"), "robot.base");
  d.tip_link = P.text(P.required(robot, "tip", "robot"), "robot.tip");
  if (robot["tool_offset"].IsDefined()) d.tool_offset = P.pose(robot["tool_offset"], "robot.tool_offset");
  const YAML::Node acc = P.required(robot, "joint_acceleration", "robot");
  if (acc.IsSequence()) {
    d.joint_acceleration = P.list(acc, "robot.joint_acceleration");
    for (double a : d.joint_acceleration) {
      if (!(a > 0.0)) P.fail(acc, "robot.joint_acceleration values must be > 0 (rad/s^2)");
    }
  } else {
    d.joint_acceleration = {P.positive(acc, "robot.joint_acceleration (rad/s^2)")};
  }

  // model
  const YAML::Node model = P.required(root, "model", "the task file");
  d.model_line = lineOf(model);
  P.allowKeys(model, {"file", "frame", "demonstrated_object_pose"}, "model");
  d.model = resolve(path, P.text(P.required(model, "file", "model"), "model.file"));
  if (model["frame"].IsDefined()) {
    const std::string f = P.text(model["frame"], "model.frame");
    if (f != "world" && f != "object") P.fail(model["frame"], "model.frame must be 'world' or 'object', got '" + f + "'");
    d.model_in_object_frame = f == "object";
  }
  if (model["demonstrated_object_pose"].IsDefined()) {
    if (!d.model_in_object_frame) {
      P.fail(model["demonstrated_object_pose"], "model.demonstrated_object_pose needs model.frame: object");
    }
    d.model_reference = P.pose(model["demonstrated_object_pose"], "model.demonstrated_object_pose");
  }

  // deformation (optional: evenly spaced bumps)
  if (const YAML::Node def = root["deformation"]; def.IsDefined()) {
    d.deformation_line = lineOf(def);
    P.allowKeys(def, {"centres", "widths", "overlap"}, "deformation");
    if (def["centres"].IsDefined() != def["widths"].IsDefined()) {
      P.fail(def, "deformation: give both centres and widths, or neither (evenly spaced bumps)");
    }
    if (def["centres"].IsDefined()) {
      d.bump_centres = P.list(def["centres"], "deformation.centres");
      d.bump_widths = P.list(def["widths"], "deformation.widths");
      P.unitInterval(def["centres"], d.bump_centres, "deformation.centres");
      for (double w : d.bump_widths) {
        if (!(w > 0.0)) P.fail(def["widths"], "deformation.widths must be > 0");
      }
    }
    if (def["overlap"].IsDefined()) d.bump_overlap = P.positive(def["overlap"], "deformation.overlap");
  }

  // hulls
  const YAML::Node hulls = P.required(root, "hulls", "the task file");
  d.hulls_line = lineOf(hulls);
  P.allowKeys(hulls, {"tool", "trajectory", "instances"}, "hulls");
  d.tool_hull = P.spheres(P.required(hulls, "tool", "hulls"), "hulls.tool");
  d.tool_hull_line = lineOf(hulls["tool"]);
  d.traj_hull = P.spheres(P.required(hulls, "trajectory", "hulls"), "hulls.trajectory");
  d.traj_hull_line = lineOf(hulls["trajectory"]);
  if (hulls["instances"].IsDefined()) {
    d.instances = P.list(hulls["instances"], "hulls.instances");
    d.instances_line = lineOf(hulls["instances"]);
    P.unitInterval(hulls["instances"], d.instances, "hulls.instances");
  }

  // distances
  if (const YAML::Node n = root["distances"]; n.IsDefined()) {
    P.allowKeys(n, {"threshold", "influence"}, "distances");
    if (n["threshold"].IsDefined()) d.d_th = P.nonNegative(n["threshold"], "distances.threshold (m)");
    if (n["influence"].IsDefined()) d.influence = P.positive(n["influence"], "distances.influence (m)");
  }
  // profile
  const YAML::Node prof = P.required(root, "profile", "the task file");
  P.allowKeys(prof, {"v_max", "a_max"}, "profile");
  d.profile.v_max = P.positive(P.required(prof, "v_max", "profile"), "profile.v_max (1/s)");
  d.profile.a_max = P.positive(P.required(prof, "a_max", "profile"), "profile.a_max (1/s^2)");
  // gains (optional; Table I defaults)
  if (const YAML::Node n = root["gains"]; n.IsDefined()) {
    ConstraintGains& g = d.gains;
    struct Entry {
      const char* key;
      double* value;
    };
    const Entry entries[] = {{"k1", &g.k1},         {"w1", &g.w1},         {"k2", &g.k2},         {"w2", &g.w2},
                             {"k3", &g.k3},         {"w3", &g.w3},         {"k4", &g.k4},         {"w4", &g.w4},
                             {"k5", &g.k5},         {"w5", &g.w5},         {"k6", &g.k6},         {"w6", &g.w6},
                             {"k_tool", &g.k_tool}, {"w_tool", &g.w_tool}, {"k_traj", &g.k_traj}, {"w_traj", &g.w_traj},
                             {"k_skin", &g.k_skin}, {"w_skin", &g.w_skin}, {"regularisation", &g.regularisation}};
    std::vector<std::string> keys;
    for (const Entry& e : entries) keys.emplace_back(e.key);
    P.allowKeys(n, keys, "gains");
    for (const Entry& e : entries) {
      if (!n[e.key].IsDefined()) continue;
      // k5 is the only gain the paper sets to 0 (eq. 13 has no feedback term).
      *e.value = std::string(e.key) == "k5" ? P.nonNegative(n[e.key], std::string("gains.") + e.key)
                                            : P.positive(n[e.key], std::string("gains.") + e.key);
    }
  }
  // cycle
  if (const YAML::Node n = root["cycle"]; n.IsDefined()) {
    P.allowKeys(n, {"period"}, "cycle");
    d.dt = P.positive(P.required(n, "period", "cycle"), "cycle.period (s)");
  }
  // monitors
  if (const YAML::Node n = root["monitors"]; n.IsDefined()) {
    P.allowKeys(n, {"goal_position_tolerance", "goal_orientation_tolerance", "stall_timeout"}, "monitors");
    if (n["goal_position_tolerance"].IsDefined()) {
      d.goal_position_tol = P.positive(n["goal_position_tolerance"], "monitors.goal_position_tolerance (m)");
    }
    if (n["goal_orientation_tolerance"].IsDefined()) {
      d.goal_orientation_tol = P.positive(n["goal_orientation_tolerance"], "monitors.goal_orientation_tolerance (rad)");
    }
    if (n["stall_timeout"].IsDefined()) d.stall_timeout = P.positive(n["stall_timeout"], "monitors.stall_timeout (s)");
  }
  // skin
  if (const YAML::Node n = root["skin"]; n.IsDefined()) {
    d.skin_line = lineOf(n);
    if (!n.IsSequence()) P.fail(n, "skin must be a list of cells");
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string w = "skin[" + std::to_string(i) + "]";
      P.allowKeys(n[i], {"link", "position", "rpy", "quaternion", "influence", "stop_distance"}, w);
      SkinCellDescription c;
      c.line = lineOf(n[i]);
      c.link = P.text(P.required(n[i], "link", w), w + ".link");
      const auto xyz = P.numbers(P.required(n[i], "position", w), 3, w + ".position");
      c.offset.p = Vec3(xyz[0], xyz[1], xyz[2]);
      c.offset.R = P.orientation(n[i], w);
      if (n[i]["influence"].IsDefined()) c.influence = P.positive(n[i]["influence"], w + ".influence (m)");
      if (n[i]["stop_distance"].IsDefined()) c.stop_distance = P.nonNegative(n[i]["stop_distance"], w + ".stop_distance (m)");
      if (c.stop_distance >= c.influence) P.fail(n[i], w + ": stop_distance must be smaller than influence");
      d.skin.push_back(c);
    }
  }
  return d;
}

}  // namespace ramo::config
