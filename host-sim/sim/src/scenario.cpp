#include "ramo/sim/scenario.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "ramo/config/file_check.hpp"
#include "ramo/config/yaml_reader.hpp"
#include "scenario_parse.hpp"

namespace ramo::sim {

const char* toString(ShapeKind k) {
  switch (k) {
    case ShapeKind::kSphere: return "sphere";
    case ShapeKind::kBox: return "box";
    case ShapeKind::kCylinder: return "cylinder";
  }
  return "?";
}

const char* toString(FaultKind k) {
  switch (k) {
    case FaultKind::kDropFrames: return "drop_frames";
    case FaultKind::kSilenceHeartbeat: return "silence_heartbeat";
    case FaultKind::kSilenceDrive: return "silence_drive";
    case FaultKind::kDriveFault: return "drive_fault";
    case FaultKind::kBusOff: return "bus_off";
    case FaultKind::kCameraStall: return "camera_stall";
  }
  return "?";
}

const char* toString(Outcome o) { return o == Outcome::kGoalReached ? "goal_reached" : "safe_stop"; }

void parseExpected(const config::YamlReader& r, const YAML::Node& n, double duration_s, Expected& out) {
  r.allowKeys(n, {"outcome", "min_clearance", "min_arm_clearance", "max_time", "faults", "hold_reason"}, "expected");
  const YAML::Node o = r.required(n, "outcome", "expected");
  const std::string v = r.text(o, "expected.outcome");
  if (v == "goal_reached") {
    out.outcome = Outcome::kGoalReached;
  } else if (v == "safe_stop") {
    out.outcome = Outcome::kSafeStop;
  } else {
    r.fail(o, "expected.outcome: '" + v + "' is not one of goal_reached, safe_stop");
  }
  out.min_clearance_m.reset();
  out.min_arm_clearance_m.reset();
  out.max_time_s.reset();
  out.faults.clear();
  out.hold_reason.clear();
  if (n["hold_reason"]) out.hold_reason = r.text(n["hold_reason"], "expected.hold_reason");
  if (n["min_clearance"]) out.min_clearance_m = r.number(n["min_clearance"], "expected.min_clearance");
  if (n["min_arm_clearance"]) out.min_arm_clearance_m = r.number(n["min_arm_clearance"], "expected.min_arm_clearance");
  if (n["max_time"]) {
    out.max_time_s = r.positive(n["max_time"], "expected.max_time");
    if (*out.max_time_s > duration_s) r.fail(n["max_time"], "expected.max_time: longer than the scenario's duration");
  }
  if (n["faults"]) {
    const YAML::Node f = n["faults"];
    if (!f.IsSequence()) r.fail(f, "expected.faults: a list of fault names");
    for (std::size_t i = 0; i < f.size(); ++i) out.faults.push_back(r.text(f[i], "expected.faults"));
  }
}

namespace {

using config::YamlReader;

// Plausibility limits (docs/scenario-format.md, "Plausible values"): a simulated cell.
constexpr double kCell = 10.0;      // m: every position within 10 m of the robot base
constexpr double kMaxRadius = 2.0;  // m
constexpr double kMaxSize = 5.0;    // m
constexpr const char* kWhyCell = "a robot cell: positions within 10 m of the base, solids up to 2 m radius and 5 m across";

class Loader {
 public:
  explicit Loader(const std::string& path) : r_(path), dir_(std::filesystem::path(path).parent_path()) {}

  std::string resolve(const YAML::Node& n, const std::string& what) const {
    const std::string rel = r_.text(n, what);
    std::filesystem::path p(rel);
    if (p.is_relative()) p = dir_ / p;
    std::error_code ec;
    if (!std::filesystem::exists(std::filesystem::symlink_status(p, ec)) || ec) r_.fail(n, what + ": file '" + p.string() + "' does not exist");
    if (const std::string e = config::inputFileProblem(p.string()); !e.empty()) r_.fail(n, what + ": '" + p.string() + "' " + e);
    return p.lexically_normal().string();
  }

  Shape shape(const YAML::Node& map, const std::string& where) const {
    Shape s;
    const std::string kind = r_.text(r_.required(map, "shape", where), where + ".shape");
    if (kind == "sphere") {
      s.kind = ShapeKind::kSphere;
      s.size = Vec3(r_.positive(r_.required(map, "radius", where), where + ".radius"), 0.0, 0.0);
      s.size.x() = r_.within(map["radius"], where + ".radius (m)", 1e-4, kMaxRadius, kWhyCell);
    } else if (kind == "box") {
      s.kind = ShapeKind::kBox;
      const YAML::Node n = r_.required(map, "size", where);
      const std::vector<double> v = r_.numbers(n, 3, where + ".size");
      for (double x : v) {
        if (!(x > 0.0)) r_.fail(n, where + ".size: every edge must be > 0 m");
      }
      r_.allWithin(n, v, where + ".size (m)", 1e-4, kMaxSize, kWhyCell);
      s.size = Vec3(v[0], v[1], v[2]);
    } else if (kind == "cylinder") {
      s.kind = ShapeKind::kCylinder;
      s.size = Vec3(r_.positive(r_.required(map, "radius", where), where + ".radius"),
                    r_.positive(r_.required(map, "length", where), where + ".length"), 0.0);
      s.size.x() = r_.within(map["radius"], where + ".radius (m)", 1e-4, kMaxRadius, kWhyCell);
      s.size.y() = r_.within(map["length"], where + ".length (m)", 1e-4, kMaxSize, kWhyCell);
    } else {
      r_.fail(map["shape"], where + ".shape: '" + kind + "' is not one of sphere, box, cylinder");
    }
    return s;
  }

  std::vector<Waypoint> path(const YAML::Node& n, const std::string& where) const {
    if (!n.IsSequence() || n.size() == 0) r_.fail(n, where + ": a non-empty list of {t, position} waypoints");
    std::vector<Waypoint> out;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const YAML::Node w = n[i];
      const std::string wi = where + "[" + std::to_string(i) + "]";
      r_.allowKeys(w, {"t", "position"}, wi);
      Waypoint p;
      p.t = r_.nonNegative(r_.required(w, "t", wi), wi + ".t");
      const std::vector<double> v = r_.numbers(r_.required(w, "position", wi), 3, wi + ".position");
      r_.allWithin(w["position"], v, wi + ".position (m)", -kCell, kCell, kWhyCell);
      p.position = Vec3(v[0], v[1], v[2]);
      if (!out.empty() && !(p.t > out.back().t)) r_.fail(w["t"], wi + ".t: waypoint times must increase");
      out.push_back(p);
    }
    return out;
  }

  void visible(const YAML::Node& map, MovingSolid& m, const std::string& where) const {
    if (!map["visible"]) return;
    const YAML::Node n = map["visible"];
    const std::vector<double> v = r_.numbers(n, 2, where + ".visible");
    if (!(v[1] > v[0])) r_.fail(n, where + ".visible: [from, to] with to > from (s)");
    m.visible_from = v[0];
    m.visible_to = v[1];
  }

  Scenario load() {
    const YAML::Node root = config::loadYamlFile(r_.file());
    if (!root.IsMap()) r_.fail(root, "a scenario file is a map (docs/scenario-format.md)");
    Scenario s;
    s.file = r_.file();
    r_.allowKeys(root, {"name", "description", "task", "bus", "robot", "deployment", "duration", "initial", "plant",
                        "perception_max_age", "blocked_timeout", "object", "scene", "obstacles", "hand", "sensors", "faults", "expected"},
                 "scenario");
    s.name = root["name"] ? r_.text(root["name"], "name") : std::filesystem::path(r_.file()).stem().string();
    if (root["description"]) s.description = r_.text(root["description"], "description");
    s.task_file = resolve(r_.required(root, "task", "scenario"), "task");
    s.bus_file = resolve(r_.required(root, "bus", "scenario"), "bus");
    if (root["robot"]) s.robot_file = resolve(root["robot"], "robot");
    {
      const YAML::Node n = r_.required(root, "deployment", "scenario");
      const std::string d = r_.text(n, "deployment");
      const std::optional<config::Deployment> named = config::deploymentNamed(d);
      if (!named) r_.fail(n, "deployment: '" + d + "' is not one of " + config::deploymentNames());
      s.deployment = *named;
    }
    s.duration_s = r_.positive(r_.required(root, "duration", "scenario"), "duration");
    if (s.duration_s > 600.0) r_.fail(root["duration"], "duration: at most 600 s");
    if (root["perception_max_age"]) s.perception_max_age_s = r_.nonNegative(root["perception_max_age"], "perception_max_age");
    if (root["blocked_timeout"]) {
      s.blocked_timeout_s = r_.nonNegative(root["blocked_timeout"], "blocked_timeout");
      if (s.blocked_timeout_s > 600.0) r_.fail(root["blocked_timeout"], "blocked_timeout: at most 600 s (0: hold as long as it takes)");
    }
    initial(r_.required(root, "initial", "scenario"), s);
    if (root["plant"]) {
      const YAML::Node p = root["plant"];
      r_.allowKeys(p, {"drive_lag"}, "plant");
      if (p["drive_lag"]) s.drive_lag_s = r_.nonNegative(p["drive_lag"], "plant.drive_lag");
      if (s.drive_lag_s > 0.1) r_.fail(p["drive_lag"], "plant.drive_lag: at most 0.1 s");
    }
    if (root["object"]) object(root["object"], s);
    if (root["scene"]) scene(root["scene"], s);
    if (root["obstacles"]) {
      const YAML::Node n = root["obstacles"];
      if (!n.IsSequence()) r_.fail(n, "obstacles: a list");
      for (std::size_t i = 0; i < n.size(); ++i) {
        const std::string w = "obstacles[" + std::to_string(i) + "]";
        const YAML::Node o = n[i];
        r_.allowKeys(o, {"name", "shape", "radius", "size", "length", "rpy", "quaternion", "path", "visible", "in_cloud", "on_skin"}, w);
        MovingSolid m;
        m.name = o["name"] ? r_.text(o["name"], w + ".name") : "obstacle_" + std::to_string(i);
        m.shape = shape(o, w);
        m.R = r_.orientation(o, w);
        m.path = path(r_.required(o, "path", w), w + ".path");
        visible(o, m, w);
        if (o["in_cloud"]) m.in_cloud = r_.boolean(o["in_cloud"], w + ".in_cloud");
        if (o["on_skin"]) m.on_skin = r_.boolean(o["on_skin"], w + ".on_skin");
        s.obstacles.push_back(std::move(m));
      }
    }
    if (root["hand"]) {
      const YAML::Node h = root["hand"];
      r_.allowKeys(h, {"radius", "path", "visible", "in_cloud", "keep_off"}, "hand");
      MovingSolid m;
      m.name = "hand";
      m.shape.kind = ShapeKind::kSphere;
      m.shape.size = Vec3(h["radius"] ? r_.within(h["radius"], "hand.radius (m)", 1e-3, 0.5, "a hand or arm is up to 0.5 m across") : 0.04, 0.0, 0.0);
      m.path = path(r_.required(h, "path", "hand"), "hand.path");
      visible(h, m, "hand");
      m.in_cloud = h["in_cloud"] ? r_.boolean(h["in_cloud"], "hand.in_cloud") : false;
      if (h["keep_off"]) m.keep_off = r_.within(h["keep_off"], "hand.keep_off (m)", 0.0, 1.0, "a person stops millimetres to 1 m short");
      m.on_skin = true;
      s.hand = std::move(m);
    }
    if (root["sensors"]) sensors(root["sensors"], s);
    // The firmware holds on a cloud older than perception_max_age: a camera whose frames
    // are further apart (plus their latency) would hold the approach between every two.
    if (s.perception_max_age_s > 0.0 && 1.0 / s.cloud.rate_hz + s.cloud.latency_s > s.perception_max_age_s + 1e-9) {
      const YAML::Node c = root["sensors"] ? root["sensors"]["cloud"] : YAML::Node();
      const YAML::Node at = c && c["rate"] ? c["rate"] : (root["perception_max_age"] ? root["perception_max_age"] : root);
      std::ostringstream m;
      m << "sensors.cloud: a frame every " << 1.0 / s.cloud.rate_hz << " s";
      if (s.cloud.latency_s > 0.0) m << " plus " << s.cloud.latency_s << " s latency";
      m << " is older than perception_max_age (" << s.perception_max_age_s
        << " s) before the next one arrives, so the approach would hold between frames: raise the rate or "
           "perception_max_age";
      r_.fail(at, m.str());
    }
    if (root["faults"]) faults(root["faults"], s);
    expected(r_.required(root, "expected", "scenario"), s);
    return s;
  }

 private:
  void initial(const YAML::Node& n, Scenario& s) const {
    r_.allowKeys(n, {"joints", "tool_position", "rpy", "quaternion", "seed"}, "initial");
    s.initial_line = config::lineOf(n);
    if (n["joints"]) {
      if (n["tool_position"]) r_.fail(n["tool_position"], "initial: give either joints or tool_position, not both");
      const YAML::Node j = n["joints"];
      if (!j.IsSequence() || j.size() == 0) r_.fail(j, "initial.joints: a list of joint positions (rad, URDF order)");
      s.initial_joints = r_.numbers(j, j.size(), "initial.joints");
    } else if (n["tool_position"]) {
      const std::vector<double> p = r_.numbers(n["tool_position"], 3, "initial.tool_position");
      r_.allWithin(n["tool_position"], p, "initial.tool_position (m)", -kCell, kCell, kWhyCell);
      s.initial_tool_position = Vec3(p[0], p[1], p[2]);
      if (n["rpy"] || n["quaternion"]) s.initial_tool_orientation = r_.orientation(n, "initial");
      if (n["seed"]) {
        const YAML::Node j = n["seed"];
        if (!j.IsSequence() || j.size() == 0) r_.fail(j, "initial.seed: a list of joint positions (rad)");
        s.ik_seed = r_.numbers(j, j.size(), "initial.seed");
      }
    } else {
      r_.fail(n, "initial: needs joints: [...] or tool_position: [x, y, z]");
    }
  }

  void object(const YAML::Node& n, Scenario& s) const {
    r_.allowKeys(n, {"pose", "shape", "radius", "size", "length", "moves"}, "object");
    s.object_line = config::lineOf(n);
    if (n["pose"]) {
      s.object_pose = r_.pose(n["pose"], "object.pose");
      r_.allWithin(n["pose"], {s.object_pose->p.x(), s.object_pose->p.y(), s.object_pose->p.z()}, "object.pose.position (m)",
                   -kCell, kCell, kWhyCell);
    }
    if (n["shape"]) s.object_shape = shape(n, "object");
    if (n["moves"]) {
      const YAML::Node m = n["moves"];
      if (!m.IsSequence()) r_.fail(m, "object.moves: a list of {t, duration, pose}");
      double last = -1.0;
      for (std::size_t i = 0; i < m.size(); ++i) {
        const std::string w = "object.moves[" + std::to_string(i) + "]";
        r_.allowKeys(m[i], {"t", "duration", "pose"}, w);
        ObjectMove mv;
        mv.t = r_.nonNegative(r_.required(m[i], "t", w), w + ".t");
        mv.duration = m[i]["duration"] ? r_.nonNegative(m[i]["duration"], w + ".duration") : 0.0;
        mv.pose = r_.pose(r_.required(m[i], "pose", w), w + ".pose");
        r_.allWithin(m[i]["pose"], {mv.pose.p.x(), mv.pose.p.y(), mv.pose.p.z()}, w + ".pose.position (m)", -kCell, kCell,
                     kWhyCell);
        if (mv.t < last) r_.fail(m[i]["t"], w + ".t: moves must not overlap (start after the previous one ends)");
        last = mv.t + mv.duration;
        s.object_moves.push_back(mv);
      }
    }
  }

  void scene(const YAML::Node& n, Scenario& s) const {
    r_.allowKeys(n, {"bin", "boxes", "spheres"}, "scene");
    if (n["bin"]) {
      const YAML::Node b = n["bin"];
      r_.allowKeys(b, {"centre", "floor_z", "size", "height", "wall", "floor"}, "scene.bin");
      const std::vector<double> c = r_.numbers(r_.required(b, "centre", "scene.bin"), 2, "scene.bin.centre");
      const double floor_z = r_.within(r_.required(b, "floor_z", "scene.bin"), "scene.bin.floor_z (m)", -kCell, kCell, kWhyCell);
      const std::vector<double> sz = r_.numbers(r_.required(b, "size", "scene.bin"), 2, "scene.bin.size");
      if (!(sz[0] > 0.0 && sz[1] > 0.0)) r_.fail(b["size"], "scene.bin.size: [sx, sy] > 0 m");
      r_.allWithin(b["size"], sz, "scene.bin.size (m)", 1e-3, kMaxSize, kWhyCell);
      r_.allWithin(b["centre"], c, "scene.bin.centre (m)", -kCell, kCell, kWhyCell);
      const double h = r_.within(r_.required(b, "height", "scene.bin"), "scene.bin.height (m)", 1e-3, kMaxSize, kWhyCell);
      const double w = b["wall"] ? r_.within(b["wall"], "scene.bin.wall (m)", 1e-4, 0.5, "a bin wall is up to 0.5 m thick") : 0.01;
      const bool floor = b["floor"] ? r_.boolean(b["floor"], "scene.bin.floor") : true;
      auto add = [&](const std::string& name, const Vec3& size, const Vec3& centre) {
        SceneSolid so;
        so.name = name;
        so.shape.kind = ShapeKind::kBox;
        so.shape.size = size;
        so.pose.p = centre;
        s.solids.push_back(so);
      };
      const double hx = sz[0] / 2, hy = sz[1] / 2, zc = floor_z + h / 2;
      add("bin_wall_+x", Vec3(w, sz[1] + 2 * w, h), Vec3(c[0] + hx + w / 2, c[1], zc));
      add("bin_wall_-x", Vec3(w, sz[1] + 2 * w, h), Vec3(c[0] - hx - w / 2, c[1], zc));
      add("bin_wall_+y", Vec3(sz[0], w, h), Vec3(c[0], c[1] + hy + w / 2, zc));
      add("bin_wall_-y", Vec3(sz[0], w, h), Vec3(c[0], c[1] - hy - w / 2, zc));
      if (floor) add("bin_floor", Vec3(sz[0] + 2 * w, sz[1] + 2 * w, w), Vec3(c[0], c[1], floor_z - w / 2));
    }
    for (const char* key : {"boxes", "spheres"}) {
      if (!n[key]) continue;
      const YAML::Node l = n[key];
      if (!l.IsSequence()) r_.fail(l, std::string("scene.") + key + ": a list");
      const bool boxes = std::string(key) == "boxes";
      for (std::size_t i = 0; i < l.size(); ++i) {
        const std::string w = std::string("scene.") + key + "[" + std::to_string(i) + "]";
        const YAML::Node e = l[i];
        SceneSolid so;
        if (boxes) {
          r_.allowKeys(e, {"name", "size", "position", "rpy", "quaternion", "in_cloud"}, w);
          so.shape.kind = ShapeKind::kBox;
          const YAML::Node sn = r_.required(e, "size", w);
          const std::vector<double> v = r_.numbers(sn, 3, w + ".size");
          if (!(v[0] > 0 && v[1] > 0 && v[2] > 0)) r_.fail(sn, w + ".size: every edge must be > 0 m");
          r_.allWithin(sn, v, w + ".size (m)", 1e-4, kMaxSize, kWhyCell);
          so.shape.size = Vec3(v[0], v[1], v[2]);
          so.pose.R = r_.orientation(e, w);
        } else {
          r_.allowKeys(e, {"name", "radius", "position", "in_cloud"}, w);
          so.shape.kind = ShapeKind::kSphere;
          so.shape.size = Vec3(r_.within(r_.required(e, "radius", w), w + ".radius (m)", 1e-4, kMaxRadius, kWhyCell), 0.0, 0.0);
        }
        const std::vector<double> p = r_.numbers(r_.required(e, "position", w), 3, w + ".position");
        r_.allWithin(e["position"], p, w + ".position (m)", -kCell, kCell, kWhyCell);
        so.pose.p = Vec3(p[0], p[1], p[2]);
        so.name = e["name"] ? r_.text(e["name"], w + ".name") : std::string(boxes ? "box_" : "sphere_") + std::to_string(i);
        if (e["in_cloud"]) so.in_cloud = r_.boolean(e["in_cloud"], w + ".in_cloud");
        s.solids.push_back(so);
      }
    }
  }

  static std::uint64_t seedOf(const YamlReader& r, const YAML::Node& n, const std::string& what) {
    const int v = r.integer(n, what);
    if (v < 0) r.fail(n, what + ": a seed is >= 0");
    return static_cast<std::uint64_t>(v);
  }

  void sensors(const YAML::Node& n, Scenario& s) const {
    r_.allowKeys(n, {"cloud", "object_pose", "skin"}, "sensors");
    if (const YAML::Node c = n["cloud"]) {
      r_.allowKeys(c, {"rate", "points_per_m2", "noise", "seed", "include_object", "include_robot", "max_points", "latency"},
                   "sensors.cloud");
      if (c["rate"]) s.cloud.rate_hz = r_.positive(c["rate"], "sensors.cloud.rate");
      if (c["points_per_m2"]) s.cloud.points_per_m2 = r_.nonNegative(c["points_per_m2"], "sensors.cloud.points_per_m2");
      if (c["noise"]) s.cloud.noise_m = r_.within(c["noise"], "sensors.cloud.noise (m)", 0.0, 0.1, "depth sensors are accurate to centimetres");
      if (c["points_per_m2"]) {
        s.cloud.points_per_m2 = r_.within(c["points_per_m2"], "sensors.cloud.points_per_m2", 0.0, 1e7, "1e7 points/m^2 is a point every 0.3 mm");
      }
      if (c["seed"]) s.cloud.seed = seedOf(r_, c["seed"], "sensors.cloud.seed");
      if (c["include_object"]) s.cloud.include_object = r_.boolean(c["include_object"], "sensors.cloud.include_object");
      if (c["include_robot"]) s.cloud.include_robot = r_.boolean(c["include_robot"], "sensors.cloud.include_robot");
      if (c["max_points"]) {
        s.cloud.max_points = r_.integer(c["max_points"], "sensors.cloud.max_points");
        if (s.cloud.max_points < 0 || s.cloud.max_points > 131072) {
          r_.fail(c["max_points"], "sensors.cloud.max_points: 0 .. 131072 (the compiled cloud capacity)");
        }
      }
      if (c["latency"]) s.cloud.latency_s = r_.within(c["latency"], "sensors.cloud.latency (s)", 0.0, 10.0, "perception latency is ms .. s");
      if (s.cloud.rate_hz > 1000.0) r_.fail(c["rate"], "sensors.cloud.rate: at most the cycle rate, 1000 Hz");
    }
    if (const YAML::Node o = n["object_pose"]) {
      r_.allowKeys(o, {"rate", "position_noise", "orientation_noise", "seed"}, "sensors.object_pose");
      if (o["rate"]) s.object_sensor.rate_hz = r_.positive(o["rate"], "sensors.object_pose.rate");
      if (o["position_noise"]) s.object_sensor.position_noise_m = r_.nonNegative(o["position_noise"], "sensors.object_pose.position_noise");
      if (o["orientation_noise"]) {
        s.object_sensor.orientation_noise_rad = r_.nonNegative(o["orientation_noise"], "sensors.object_pose.orientation_noise");
      }
      if (o["seed"]) s.object_sensor.seed = seedOf(r_, o["seed"], "sensors.object_pose.seed");
      if (s.object_sensor.rate_hz > 1000.0) r_.fail(o["rate"], "sensors.object_pose.rate: at most 1000 Hz");
    }
    if (const YAML::Node k = n["skin"]) {
      r_.allowKeys(k, {"rate", "noise", "field_of_view", "seed"}, "sensors.skin");
      if (k["rate"]) s.skin.rate_hz = r_.positive(k["rate"], "sensors.skin.rate");
      if (k["noise"]) s.skin.noise_m = r_.nonNegative(k["noise"], "sensors.skin.noise");
      if (k["field_of_view"]) s.skin.field_of_view_rad = r_.positive(k["field_of_view"], "sensors.skin.field_of_view");
      if (k["seed"]) s.skin.seed = seedOf(r_, k["seed"], "sensors.skin.seed");
      if (s.skin.rate_hz > 1000.0) r_.fail(k["rate"], "sensors.skin.rate: at most 1000 Hz");
      if (s.skin.field_of_view_rad > 1.5) r_.fail(k["field_of_view"], "sensors.skin.field_of_view: half-angle at most 1.5 rad");
    }
  }

  void faults(const YAML::Node& n, Scenario& s) const {
    if (!n.IsSequence()) r_.fail(n, "faults: a list of {t, type, ...}");
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string w = "faults[" + std::to_string(i) + "]";
      const YAML::Node f = n[i];
      r_.allowKeys(f, {"t", "type", "bus", "joint", "duration", "rate", "emcy"}, w);
      FaultEvent e;
      e.line = config::lineOf(f);
      e.t = r_.nonNegative(r_.required(f, "t", w), w + ".t");
      if (e.t > s.duration_s) r_.fail(f["t"], w + ".t = " + f["t"].Scalar() + " s is after the scenario's duration");
      const YAML::Node tn = r_.required(f, "type", w);
      const std::string type = r_.text(tn, w + ".type");
      auto need = [&](const char* key) { return r_.text(r_.required(f, key, w), w + "." + key); };
      auto forbid = [&](const char* key) {
        if (f[key]) r_.fail(f[key], w + "." + key + ": not a parameter of a " + type + " fault");
      };
      if (type == "drop_frames") {
        e.kind = FaultKind::kDropFrames;
        e.bus = need("bus");
        if (f["duration"]) e.duration = r_.nonNegative(f["duration"], w + ".duration");
        if (f["rate"]) e.drop_rate = r_.nonNegative(f["rate"], w + ".rate");
        if (e.drop_rate > 1.0) r_.fail(f["rate"], w + ".rate: a probability in [0, 1]");
        forbid("joint");
        forbid("emcy");
      } else if (type == "silence_heartbeat" || type == "silence_drive") {
        e.kind = type == "silence_heartbeat" ? FaultKind::kSilenceHeartbeat : FaultKind::kSilenceDrive;
        e.joint = need("joint");
        forbid("bus");
        forbid("rate");
        forbid("emcy");
        forbid("duration");
      } else if (type == "drive_fault") {
        e.kind = FaultKind::kDriveFault;
        e.joint = need("joint");
        if (f["emcy"]) {
          const int c = r_.integer(f["emcy"], w + ".emcy");
          if (c <= 0 || c > 0xFFFF) r_.fail(f["emcy"], w + ".emcy: an EMCY error code 0x0001 .. 0xFFFF");
          e.emcy_code = static_cast<std::uint16_t>(c);
        }
        forbid("bus");
        forbid("rate");
        forbid("duration");
      } else if (type == "bus_off") {
        e.kind = FaultKind::kBusOff;
        e.bus = need("bus");
        forbid("joint");
        forbid("rate");
        forbid("emcy");
        forbid("duration");
      } else if (type == "camera_stall") {
        // The depth camera delivers no cloud from t for `duration` (0: to the end); the
        // object pose keeps coming (another sensor).
        e.kind = FaultKind::kCameraStall;
        if (f["duration"]) e.duration = r_.nonNegative(f["duration"], w + ".duration");
        forbid("bus");
        forbid("joint");
        forbid("rate");
        forbid("emcy");
      } else {
        r_.fail(tn, w + ".type: '" + type +
                        "' is not one of drop_frames, silence_heartbeat, silence_drive, drive_fault, bus_off, camera_stall");
      }
      s.faults.push_back(e);
    }
  }

  void expected(const YAML::Node& n, Scenario& s) const { parseExpected(r_, n, s.duration_s, s.expected); }

  YamlReader r_;
  std::filesystem::path dir_;
};

}  // namespace

Scenario loadScenario(const std::string& path) {
  config::requireInputFile(path, "scenario file");
  return Loader(path).load();
}

}  // namespace ramo::sim
