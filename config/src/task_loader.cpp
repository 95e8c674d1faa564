#include "ramo/config/task_loader.hpp"

#include <filesystem>

#include "ramo/config/yaml_reader.hpp"
#include "task_manifold_parse.hpp"

namespace ramo::config {
namespace {

// Plausibility limits (docs/task-format.md, "Plausible values"): what a real cell can have.
constexpr double kMaxJointAcceleration = 50.0;  // rad/s^2
constexpr const char* kWhyAcceleration =
    "industrial arm joints accelerate at up to ~15-40 rad/s^2 (UR10e ~14, fast SCARA axes ~40); more is a unit error";
constexpr double kMaxToolLength = 1.0;  // m
constexpr double kMaxHullRadius = 0.5;  // m
constexpr double kMaxHullOffset = 1.5;  // m
constexpr const char* kWhyHull = "hull spheres cover a tool or a link: radii of millimetres to 0.5 m, centres within 1.5 m of their frame";
constexpr double kMaxDistance = 1.0;  // m
constexpr const char* kWhyDistance = "distance thresholds and influence ranges in a cell are millimetres to 1 m";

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
      const YAML::Node cn = required(n[i], "centre", w);
      const auto c = numbers(cn, 3, w + ".centre");
      allWithin(cn, c, w + ".centre (m)", -kMaxHullOffset, kMaxHullOffset, kWhyHull);
      const YAML::Node rn = required(n[i], "radius", w);
      double r = positive(rn, w + ".radius");
      r = within(rn, w + ".radius (m)", 1e-4, kMaxHullRadius, kWhyHull);
      out.push_back({Vec3(c[0], c[1], c[2]), r});
    }
    return out;
  }

  /// perception.self_filter: `false`, or a map of margins, switches and the object's solid.
  void selfFilter(const YAML::Node& n, SelfFilterDescription& f) const {
    f.line = lineOf(n);
    if (n.IsScalar()) {
      if (boolean(n, "perception.self_filter")) return;  // true: the defaults
      f.robot = f.object = false;
      return;
    }
    const std::string w = "perception.self_filter";
    if (!n.IsMap()) {
      fail(n, w + " must be false or a map {robot, robot_model, robot_margin, object, object_margin, solid, max_joint_lag}");
    }
    allowKeys(n, {"robot", "robot_model", "robot_margin", "object", "object_margin", "solid", "max_joint_lag"}, w);
    if (n["robot_model"].IsDefined()) {
      f.robot_model = resolve(file(), text(n["robot_model"], w + ".robot_model"));
      f.robot_model_line = lineOf(n["robot_model"]);
      if (!std::filesystem::exists(f.robot_model)) {
        fail(n["robot_model"], w + ".robot_model: the capsule file " + f.robot_model + " does not exist");
      }
    }
    constexpr const char* kWhyMargin =
        "a self-filter margin covers the camera's noise and the arm's travel in a frame: millimetres to 10 cm";
    if (n["robot"].IsDefined()) f.robot = boolean(n["robot"], w + ".robot");
    if (n["object"].IsDefined()) f.object = boolean(n["object"], w + ".object");
    if (n["robot_margin"].IsDefined()) f.robot_margin = within(n["robot_margin"], w + ".robot_margin (m)", 0.0, 0.1, kWhyMargin);
    if (n["object_margin"].IsDefined()) {
      f.object_margin = within(n["object_margin"], w + ".object_margin (m)", 0.0, 0.1, kWhyMargin);
    }
    if (n["max_joint_lag"].IsDefined()) {
      f.max_joint_lag = within(n["max_joint_lag"], w + ".max_joint_lag (s)", 0.0, 0.1,
                               "the newest joint state is at most a few cycles older than a frame");
    }
    if (const YAML::Node s = n["solid"]; s.IsDefined()) {
      const std::string ws = w + ".solid";
      if (!s.IsMap()) fail(s, ws + " must be a map {type: sphere | box | cylinder | capsule, sizes, position, rpy}");
      const std::string type = text(required(s, "type", ws), ws + ".type");
      constexpr const char* kWhySolid = "a target object is millimetres to 2 m";
      Pose pose;
      if (s["position"].IsDefined()) {
        const auto xyz = numbers(s["position"], 3, ws + ".position");
        allWithin(s["position"], xyz, ws + ".position (m)", -2.0, 2.0, "the solid's centre within 2 m of the object frame");
        pose.p = Vec3(xyz[0], xyz[1], xyz[2]);
      }
      pose.R = orientation(s, ws);
      if (type == "sphere") {
        allowKeys(s, {"type", "radius", "position", "rpy", "quaternion"}, ws);
        f.solid = collision::makeSphereObstacle(within(required(s, "radius", ws), ws + ".radius (m)", 1e-3, 2.0, kWhySolid), pose);
      } else if (type == "box") {
        allowKeys(s, {"type", "size", "position", "rpy", "quaternion"}, ws);
        const YAML::Node sz = required(s, "size", ws);
        const auto e = numbers(sz, 3, ws + ".size");
        allWithin(sz, e, ws + ".size (m)", 1e-3, 2.0, kWhySolid);
        f.solid = collision::makeBoxObstacle(0.5 * Vec3(e[0], e[1], e[2]), pose);
      } else if (type == "cylinder" || type == "capsule") {
        allowKeys(s, {"type", "radius", type == "cylinder" ? "height" : "length", "position", "rpy", "quaternion"}, ws);
        const double r = within(required(s, "radius", ws), ws + ".radius (m)", 1e-3, 2.0, kWhySolid);
        const std::string lk = type == "cylinder" ? "height" : "length";
        const double h = within(required(s, lk, ws), ws + "." + lk + " (m)", 1e-3, 2.0, kWhySolid);
        f.solid = type == "cylinder" ? collision::makeCylinderObstacle(r, h / 2, pose)
                                     : collision::makeCapsuleObstacle(r, h / 2, pose);
      } else {
        fail(s["type"], ws + ".type: '" + type + "' is not one of sphere, box, cylinder, capsule");
      }
      f.has_solid = true;
    }
  }

  /// hulls.links' spheres: a list of {link, centre, radius}.
  void linkSpheres(const YAML::Node& n, const std::string& where, std::vector<LinkSphereDescription>& out) const {
    if (!n.IsSequence() || n.size() == 0) {
      fail(n, where + " must be a non-empty list of {link: name, centre: [x, y, z], radius: r}");
    }
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string w = where + "[" + std::to_string(i) + "]";
      allowKeys(n[i], {"link", "centre", "radius"}, w);
      LinkSphereDescription ls;
      ls.link = text(required(n[i], "link", w), w + ".link");
      const YAML::Node cn = required(n[i], "centre", w);
      const auto c = numbers(cn, 3, w + ".centre");
      allWithin(cn, c, w + ".centre (m)", -kMaxHullOffset, kMaxHullOffset, kWhyHull);
      ls.centre = Vec3(c[0], c[1], c[2]);
      ls.radius = within(required(n[i], "radius", w), w + ".radius (m)", 1e-3, kMaxHullRadius, kWhyHull);
      ls.file = file();
      ls.line = lineOf(n[i]);
      out.push_back(ls);
    }
  }

  /// self_collision: false, or {ignore: [[link_a, link_b], ...]}.
  void selfCollision(const YAML::Node& n, const std::string& where, TaskDescription& d) const {
    if (n.IsScalar()) {
      d.self_collision = boolean(n, where);
      return;
    }
    if (!n.IsMap()) fail(n, where + " must be false or {threshold: m, ignore: [[link_a, link_b], ...]}");
    allowKeys(n, {"ignore", "threshold"}, where);
    if (n["threshold"].IsDefined()) {
      d.self_threshold = within(n["threshold"], where + ".threshold (m)", 0.0, 0.1,
                                "the arm's spheres already cover its links: a few millimetres keep them apart");
    }
    if (!n["ignore"].IsDefined()) return;
    const YAML::Node ig = n["ignore"];
    if (!ig.IsSequence()) fail(ig, where + ".ignore must be a list of [link_a, link_b] pairs");
    for (std::size_t i = 0; i < ig.size(); ++i) {
      const std::string w = where + ".ignore[" + std::to_string(i) + "]";
      if (!ig[i].IsSequence() || ig[i].size() != 2) fail(ig[i], w + " must be a pair [link_a, link_b]");
      d.self_ignore.push_back({text(ig[i][0], w + "[0]"), text(ig[i][1], w + "[1]"), file(), lineOf(ig[i])});
    }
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
               "monitors", "skin", "perception"},
              "the task file");
  TaskDescription d;
  d.file = path;
  d.manifold = parseTaskManifold(root, path);

  // robot
  const YAML::Node robot = P.required(root, "robot", "the task file");
  d.robot_line = lineOf(robot);
  P.allowKeys(robot, {"urdf", "base", "tip", "tool_offset", "joint_acceleration", "rest_posture"}, "robot");
  if (robot["rest_posture"].IsDefined()) d.rest_posture = P.list(robot["rest_posture"], "robot.rest_posture");
  d.urdf = resolve(path, P.text(P.required(robot, "urdf", "robot"), "robot.urdf"));
  d.base_link = P.text(P.required(robot, "base", "robot"), "robot.base");
  d.tip_link = P.text(P.required(robot, "tip", "robot"), "robot.tip");
  if (robot["tool_offset"].IsDefined()) {
    d.tool_offset = P.pose(robot["tool_offset"], "robot.tool_offset");
    if (!(d.tool_offset.p.norm() <= kMaxToolLength)) {
      P.fail(robot["tool_offset"], outOfRange("robot.tool_offset.position length (m)", d.tool_offset.p.norm(), 0.0,
                                              kMaxToolLength, "a tool on a flange is at most about 1 m long"));
    }
  }
  const YAML::Node acc = P.required(robot, "joint_acceleration", "robot");
  if (acc.IsSequence()) {
    d.joint_acceleration = P.list(acc, "robot.joint_acceleration");
    for (double a : d.joint_acceleration) {
      if (!(a > 0.0)) P.fail(acc, "robot.joint_acceleration values must be > 0 (rad/s^2)");
    }
    P.allWithin(acc, d.joint_acceleration, "robot.joint_acceleration (rad/s^2)", 0.01, kMaxJointAcceleration, kWhyAcceleration);
  } else {
    d.joint_acceleration = {P.positive(acc, "robot.joint_acceleration (rad/s^2)")};
    P.allWithin(acc, d.joint_acceleration, "robot.joint_acceleration (rad/s^2)", 0.01, kMaxJointAcceleration, kWhyAcceleration);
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
      P.allWithin(def["widths"], d.bump_widths, "deformation.widths (in s)", 1e-3, 1.0,
                  "a bump is a part of the path s in [0, 1]");
    }
    if (def["overlap"].IsDefined()) {
      d.bump_overlap = P.within(def["overlap"], "deformation.overlap", 1e-3, 100.0, "an overlap factor of neighbouring bumps");
    }
  }

  // hulls
  const YAML::Node hulls = P.required(root, "hulls", "the task file");
  d.hulls_line = lineOf(hulls);
  P.allowKeys(hulls, {"tool", "trajectory", "instances", "links", "self_collision"}, "hulls");
  d.tool_hull = P.spheres(P.required(hulls, "tool", "hulls"), "hulls.tool");
  d.tool_hull_line = lineOf(hulls["tool"]);
  d.traj_hull = P.spheres(P.required(hulls, "trajectory", "hulls"), "hulls.trajectory");
  d.traj_hull_line = lineOf(hulls["trajectory"]);
  if (const YAML::Node links = hulls["links"]; links.IsDefined()) {
    // Inline, or the robot's sphere file (one per robot, shared by its tasks).
    d.link_hull_line = lineOf(links);
    if (links.IsScalar()) {
      d.link_hull_file = resolve(path, P.text(links, "hulls.links"));
      if (!std::filesystem::exists(d.link_hull_file)) {
        P.fail(links, "hulls.links: the sphere file " + d.link_hull_file + " does not exist");
      }
      const YAML::Node sr = loadYamlFile(d.link_hull_file);
      const TaskParser S(d.link_hull_file);
      if (!sr.IsMap()) S.fail(sr, "a sphere file is a map with 'spheres' (and 'self_collision')");
      S.allowKeys(sr, {"spheres", "self_collision", "filter_only"}, "the sphere file");
      S.linkSpheres(S.required(sr, "spheres", "the sphere file"), "spheres", d.link_hull);
      if (sr["filter_only"].IsDefined()) S.linkSpheres(sr["filter_only"], "filter_only", d.filter_spheres);
      if (sr["self_collision"].IsDefined()) S.selfCollision(sr["self_collision"], "self_collision", d);
      if (hulls["self_collision"].IsDefined()) P.selfCollision(hulls["self_collision"], "hulls.self_collision", d);
    } else {
      d.link_hull_file = path;
      P.linkSpheres(links, "hulls.links", d.link_hull);
      if (hulls["self_collision"].IsDefined()) P.selfCollision(hulls["self_collision"], "hulls.self_collision", d);
    }
  } else if (hulls["self_collision"].IsDefined()) {
    P.fail(hulls["self_collision"], "hulls.self_collision needs hulls.links (the spheres it checks)");
  }
  if (hulls["instances"].IsDefined()) {
    d.instances = P.list(hulls["instances"], "hulls.instances");
    d.instances_line = lineOf(hulls["instances"]);
    P.unitInterval(hulls["instances"], d.instances, "hulls.instances");
  }

  // distances
  if (const YAML::Node n = root["distances"]; n.IsDefined()) {
    P.allowKeys(n, {"threshold", "influence"}, "distances");
    if (n["threshold"].IsDefined()) d.d_th = P.within(n["threshold"], "distances.threshold (m)", 0.0, kMaxDistance, kWhyDistance);
    if (n["influence"].IsDefined()) {
      d.influence = P.within(n["influence"], "distances.influence (m)", 1e-3, kMaxDistance, kWhyDistance);
    }
  }
  // profile
  const YAML::Node prof = P.required(root, "profile", "the task file");
  P.allowKeys(prof, {"v_max", "a_max"}, "profile");
  d.profile.v_max = P.positive(P.required(prof, "v_max", "profile"), "profile.v_max (1/s)");
  d.profile.a_max = P.positive(P.required(prof, "a_max", "profile"), "profile.a_max (1/s^2)");
  d.profile.v_max = P.within(prof["v_max"], "profile.v_max (1/s)", 1e-3, 10.0,
                             "s runs from 0 to 1: an approach of 0.1 s to 1000 s");
  d.profile.a_max = P.within(prof["a_max"], "profile.a_max (1/s^2)", 1e-4, 100.0,
                             "s runs from 0 to 1: reaching v_max in no less than about 10 ms");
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
                             {"k_skin", &g.k_skin}, {"w_skin", &g.w_skin}, {"regularisation", &g.regularisation},
                             {"k_prior", &g.k_prior}, {"w_prior", &g.w_prior}, {"latent_bound", &g.latent_bound},
                             {"k_safe", &g.k_safe},  {"w_safe", &g.w_safe},  {"safe_fraction", &g.safe_fraction},
                             {"damping_max", &g.damping_max}, {"damping_zone", &g.damping_zone},
                             {"orientation_floor", &g.orientation_floor}, {"skin_reaction_time", &g.skin_reaction_time},
                             {"k_limit", &g.k_limit}, {"w_limit", &g.w_limit}, {"limit_zone", &g.limit_zone},
                             {"k_rest", &g.k_rest}, {"w_rest", &g.w_rest}, {"rest_speed", &g.rest_speed}};
    std::vector<std::string> keys;
    for (const Entry& e : entries) keys.emplace_back(e.key);
    P.allowKeys(n, keys, "gains");
    for (const Entry& e : entries) {
      if (!n[e.key].IsDefined()) continue;
      // k5 is the only gain the paper sets to 0 (eq. 13 has no feedback term).
      const std::string key = e.key, what = "gains." + key;
      const bool may_be_zero = key == "k5" || key == "w_prior" || key == "damping_max" || key == "safe_fraction" ||
                                key == "orientation_floor" || key == "skin_reaction_time" || key == "limit_zone";
      *e.value = may_be_zero ? P.nonNegative(n[e.key], what) : P.positive(n[e.key], what);
      if (key == "latent_bound") {
        *e.value = P.within(n[e.key], what, 0.5, 10.0, "PPCA prior standard deviations: below 0.5 the path can hardly adapt, "
                                                      "beyond 10 it leaves the demonstrated space");
      } else if (key == "safe_fraction") {
        *e.value = P.within(n[e.key], what, 0.0, 0.95, "d_safe = safe_fraction * d_th lies below the threshold");
      } else if (key == "damping_max" || key == "damping_zone") {
        *e.value = P.within(n[e.key], what, key == "damping_max" ? 0.0 : 1e-6, 0.5,
                            "a singular value of the task Jacobian (m/rad for the linear rows)");
      } else if (key == "orientation_floor") {
        *e.value = P.within(n[e.key], what, 0.0, 1.0, "the fraction of w6 the orientation rows keep at a singularity (1: no yield)");
      } else if (key == "skin_reaction_time") {
        *e.value = P.within(n[e.key], what + " (s)", 0.0, 0.5,
                            "the skin's sample period, bus and cycle: above 0.5 s a person walks 0.8 m before the arm reacts");
      } else if (key == "limit_zone") {
        *e.value = P.within(n[e.key], what + " (rad)", 0.0, 1.0, "a zone near a joint's position limit (0: no damper)");
      } else if (key == "regularisation") {
        *e.value = P.within(n[e.key], what, 1e-12, 1.0, "a regularisation keeps H positive definite; above 1 it outweighs the task");
      } else if (key[0] == 'k') {
        // A feedback gain k (1/s) above the cycle rate overshoots in one cycle (k dt > 1).
        *e.value = P.within(n[e.key], what + " (1/s)", 0.0, 1000.0, "a feedback gain above 1/dt = 1000 1/s overshoots in one cycle");
      } else {
        *e.value = P.within(n[e.key], what, 1e-9, 1e6, "weights of more than 1e6 : 1 ruin the QP's conditioning");
      }
    }
  }
  // cycle
  if (const YAML::Node n = root["cycle"]; n.IsDefined()) {
    P.allowKeys(n, {"period"}, "cycle");
    d.dt = P.positive(P.required(n, "period", "cycle"), "cycle.period (s)");
    d.dt = P.within(n["period"], "cycle.period (s)", 1e-4, 0.1, "a joint-space controller cycles at 10 Hz to 10 kHz");
  }
  // monitors
  if (const YAML::Node n = root["monitors"]; n.IsDefined()) {
    P.allowKeys(n, {"goal_position_tolerance", "goal_orientation_tolerance", "stall_timeout"}, "monitors");
    if (n["goal_position_tolerance"].IsDefined()) {
      d.goal_position_tol = P.within(n["goal_position_tolerance"], "monitors.goal_position_tolerance (m)", 1e-6, 0.1,
                                     "a goal is reached to micrometres .. 10 cm");
    }
    if (n["goal_orientation_tolerance"].IsDefined()) {
      d.goal_orientation_tol = P.within(n["goal_orientation_tolerance"], "monitors.goal_orientation_tolerance (rad)",
                                        1e-6, 0.5, "an orientation tolerance above 0.5 rad (29 deg) accepts any grasp");
    }
    if (n["stall_timeout"].IsDefined()) {
      d.stall_timeout = P.within(n["stall_timeout"], "monitors.stall_timeout (s)", 0.01, 600.0,
                                 "a stall is noticed within 10 ms .. 10 min");
    }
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
      P.allWithin(n[i]["position"], xyz, w + ".position (m)", -kMaxHullOffset, kMaxHullOffset,
                  "a skin cell sits on its link, within 1.5 m of the link frame");
      c.offset.p = Vec3(xyz[0], xyz[1], xyz[2]);
      c.offset.R = P.orientation(n[i], w);
      if (n[i]["influence"].IsDefined()) {
        c.influence = P.within(n[i]["influence"], w + ".influence (m)", 1e-3, kMaxDistance,
                               "proximity skins sense millimetres to about 1 m");
      }
      if (n[i]["stop_distance"].IsDefined()) {
        c.stop_distance = P.within(n[i]["stop_distance"], w + ".stop_distance (m)", 0.0, kMaxDistance,
                                   "proximity skins sense millimetres to about 1 m");
      }
      if (c.stop_distance >= c.influence) P.fail(n[i], w + ": stop_distance must be smaller than influence");
      d.skin.push_back(c);
    }
  }
  // perception
  if (const YAML::Node n = root["perception"]; n.IsDefined()) {
    if (!n.IsMap()) P.fail(n, "perception must be a map with 'self_filter'");
    P.allowKeys(n, {"self_filter"}, "perception");
    if (const YAML::Node f = n["self_filter"]; f.IsDefined()) P.selfFilter(f, d.self_filter);
  }
  return d;
}

bool objectSolid(const TaskDescription& d, collision::ConvexObstacle& solid) {
  if (d.self_filter.has_solid) {
    solid = d.self_filter.solid;
    return true;
  }
  if (const auto* sph = d.manifold.surface.get<manifold::Sphere>()) {
    solid = collision::makeSphereObstacle(sph->radius, Pose());
    return true;
  }
  if (const auto* cyl = d.manifold.surface.get<manifold::CylinderSide>()) {
    Pose standing;
    standing.p = Vec3(0.0, 0.0, cyl->height / 2);  // the object frame is at the base of the side
    solid = collision::makeCylinderObstacle(cyl->radius, cyl->height / 2, standing);
    return true;
  }
  return false;
}

}  // namespace ramo::config
