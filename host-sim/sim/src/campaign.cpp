// Campaign files (docs/campaign-format.md): reading, and drawing one run's scenario.
#include "ramo/sim/campaign.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "ramo/config/yaml_reader.hpp"
#include "ramo/sim/scene.hpp"
#include "scenario_parse.hpp"

namespace ramo::sim {

namespace {

using config::YamlReader;

class CampaignLoader {
 public:
  explicit CampaignLoader(const std::string& path) : r_(path), dir_(std::filesystem::path(path).parent_path()) {}

  Campaign load() {
    const YAML::Node root = config::loadYamlFile(r_.file());
    if (!root.IsMap()) r_.fail(root, "a campaign file is a map (docs/campaign-format.md)");
    r_.allowKeys(root, {"name", "description", "base", "runs", "seed", "reseed_sensors", "duration", "expected", "vary", "pass"},
                 "campaign");
    Campaign c;
    c.file = r_.file();
    c.name = root["name"] ? r_.text(root["name"], "name") : std::filesystem::path(r_.file()).stem().string();
    if (root["description"]) c.description = r_.text(root["description"], "description");
    {
      const YAML::Node b = r_.required(root, "base", "campaign");
      std::filesystem::path p(r_.text(b, "base"));
      if (p.is_relative()) p = dir_ / p;
      if (!std::filesystem::is_regular_file(p)) r_.fail(b, "base: '" + p.string() + "' is not a scenario file");
      c.base_file = p.lexically_normal().string();
      c.base = loadScenario(c.base_file);
    }
    if (root["runs"]) {
      c.runs = r_.integer(root["runs"], "runs");
      if (c.runs < 1 || c.runs > 100000) r_.fail(root["runs"], "runs: 1 .. 100000");
    }
    if (root["seed"]) {
      const int s = r_.integer(root["seed"], "seed");
      if (s < 0) r_.fail(root["seed"], "seed: >= 0");
      c.seed = static_cast<std::uint64_t>(s);
    }
    if (root["reseed_sensors"]) c.reseed_sensors = r_.boolean(root["reseed_sensors"], "reseed_sensors");
    if (root["duration"]) {
      c.base.duration_s = r_.positive(root["duration"], "duration");
      if (c.base.duration_s > 600.0) r_.fail(root["duration"], "duration: at most 600 s");
      if (c.base.expected.max_time_s && *c.base.expected.max_time_s > c.base.duration_s) c.base.expected.max_time_s.reset();
    }
    if (root["expected"]) parseExpected(r_, root["expected"], c.base.duration_s, c.base.expected);
    if (root["vary"]) vary(root["vary"], c);
    if (root["pass"]) pass(root["pass"], c.thresholds);
    return c;
  }

 private:
  /// A number, [lo, hi] (uniform), {uniform: [lo, hi]} or {choice: [a, b, ...]}.
  Draw draw(const YAML::Node& map, const std::string& key, const std::string& where, double fallback) const {
    Draw d;
    d.lo = d.hi = fallback;
    const YAML::Node n = map[key];
    if (!n) return d;
    d.given = true;
    const std::string w = where + "." + key;
    auto range = [&](const YAML::Node& v) {
      const std::vector<double> x = r_.numbers(v, 2, w);
      if (!(x[1] >= x[0])) r_.fail(v, w + ": [lo, hi] with hi >= lo");
      d.kind = Draw::Kind::kUniform;
      d.lo = x[0];
      d.hi = x[1];
    };
    if (n.IsSequence()) {
      range(n);
    } else if (n.IsMap()) {
      r_.allowKeys(n, {"uniform", "choice"}, w);
      if (n["uniform"] && n["choice"]) r_.fail(n, w + ": either uniform or choice");
      if (n["uniform"]) {
        range(n["uniform"]);
      } else if (const YAML::Node ch = n["choice"]) {
        if (!ch.IsSequence() || ch.size() == 0) r_.fail(ch, w + ".choice: a non-empty list");
        d.kind = Draw::Kind::kChoice;
        for (std::size_t i = 0; i < ch.size(); ++i) d.choices.push_back(r_.text(ch[i], w + ".choice"));
      } else {
        r_.fail(n, w + ": a number, [lo, hi], {uniform: [lo, hi]} or {choice: [...]}");
      }
    } else {
      d.kind = Draw::Kind::kFixed;
      d.lo = d.hi = r_.number(n, w);
    }
    return d;
  }

  /// Every value a draw can give is within [lo, hi] (numbers; choices are parsed as numbers).
  void within(const Draw& d, const YAML::Node& map, const std::string& key, const std::string& where, double lo, double hi,
              const std::string& unit) const {
    if (!d.given) return;
    auto bad = [&](double v) { return !(v >= lo && v <= hi); };
    bool wrong = false;
    if (d.kind == Draw::Kind::kChoice) {
      for (const std::string& s : d.choices) {
        double v = 0.0;
        wrong = wrong || !config::parseNumber(s, v) || bad(v);
      }
    } else {
      wrong = bad(d.lo) || bad(d.hi);
    }
    if (wrong) {
      r_.fail(map[key], where + "." + key + ": every value must be within [" + std::to_string(lo) + ", " + std::to_string(hi) +
                            "] " + unit);
    }
  }

  void names(const Draw& d, const YAML::Node& map, const std::string& key, const std::string& where,
             const std::vector<std::string>& allowed) const {
    if (!d.given) return;
    if (d.kind != Draw::Kind::kChoice) r_.fail(map[key], where + "." + key + ": {choice: [" + config::join(allowed) + "]}");
    for (const std::string& s : d.choices) {
      if (std::find(allowed.begin(), allowed.end(), s) == allowed.end()) {
        r_.fail(map[key], where + "." + key + ": '" + s + "' is not one of " + config::join(allowed));
      }
    }
  }

  void vary(const YAML::Node& v, Campaign& c) const {
    r_.allowKeys(v, {"crossing", "object", "object_moves", "solids", "hand", "reach", "obstacles", "fault"}, "vary");
    constexpr double kPi = config::kPi;
    if (const YAML::Node n = v["crossing"]) {
      const std::string w = "vary.crossing";
      r_.allowKeys(n, {"shape", "size", "speed", "along", "heading", "time", "offset", "height", "travel", "clear"}, w);
      CrossingSpec s;
      s.shape = draw(n, "shape", w, 0.0);
      names(s.shape, n, "shape", w, {"sphere", "box"});
      s.size = draw(n, "size", w, 0.04);
      within(s.size, n, "size", w, 0.005, 0.5, "m");
      s.speed = draw(n, "speed", w, 0.1);
      within(s.speed, n, "speed", w, 0.0, 3.0, "m/s");
      s.along = draw(n, "along", w, 0.5);
      within(s.along, n, "along", w, 0.0, 1.0, "(fraction of the nominal path)");
      s.heading = draw(n, "heading", w, 0.0);
      within(s.heading, n, "heading", w, -4 * kPi, 4 * kPi, "rad");
      s.time = draw(n, "time", w, 5.0);
      within(s.time, n, "time", w, 0.0, 600.0, "s");
      s.offset = draw(n, "offset", w, 0.0);
      within(s.offset, n, "offset", w, -2.0, 2.0, "m");
      s.height = draw(n, "height", w, 0.0);
      within(s.height, n, "height", w, -2.0, 2.0, "m");
      s.travel = draw(n, "travel", w, 0.8);
      within(s.travel, n, "travel", w, 0.05, 10.0, "m");
      s.clear = draw(n, "clear", w, 0.1);
      within(s.clear, n, "clear", w, 0.0, 1.0, "m");
      c.crossing = s;
    }
    if (const YAML::Node n = v["object"]) {
      const std::string w = "vary.object";
      r_.allowKeys(n, {"x", "y", "z", "yaw"}, w);
      ObjectShiftSpec s{shift(n, "x", w), shift(n, "y", w), shift(n, "z", w), draw(n, "yaw", w, 0.0)};
      within(s.yaw, n, "yaw", w, -kPi, kPi, "rad");
      c.object = s;
    }
    if (const YAML::Node n = v["object_moves"]) {
      const std::string w = "vary.object_moves";
      r_.allowKeys(n, {"count", "distance", "yaw", "time", "duration", "gap"}, w);
      ObjectMovesSpec s;
      s.count = draw(n, "count", w, 1.0);
      within(s.count, n, "count", w, 1.0, 5.0, "moves");
      s.distance = draw(n, "distance", w, 0.05);
      within(s.distance, n, "distance", w, 0.0, 0.5, "m");
      s.yaw = draw(n, "yaw", w, 0.0);
      within(s.yaw, n, "yaw", w, -kPi, kPi, "rad");
      s.time = draw(n, "time", w, 3.0);
      within(s.time, n, "time", w, 0.0, 600.0, "s");
      s.duration = draw(n, "duration", w, 1.0);
      within(s.duration, n, "duration", w, 0.01, 60.0, "s");
      s.gap = draw(n, "gap", w, 1.0);
      within(s.gap, n, "gap", w, 0.0, 60.0, "s");
      c.object_moves = s;
    }
    if (const YAML::Node n = v["solids"]) {
      if (!n.IsSequence()) r_.fail(n, "vary.solids: a list of {match, x, y, z, yaw, each}");
      for (std::size_t i = 0; i < n.size(); ++i) {
        const std::string w = "vary.solids[" + std::to_string(i) + "]";
        const YAML::Node e = n[i];
        r_.allowKeys(e, {"match", "each", "x", "y", "z", "yaw"}, w);
        SolidShiftSpec s;
        s.match = r_.text(r_.required(e, "match", w), w + ".match");
        s.each = e["each"] ? r_.boolean(e["each"], w + ".each") : false;
        s.x = shift(e, "x", w);
        s.y = shift(e, "y", w);
        s.z = shift(e, "z", w);
        s.yaw = draw(e, "yaw", w, 0.0);
        within(s.yaw, e, "yaw", w, -kPi, kPi, "rad");
        s.line = config::lineOf(e);
        const bool any = std::any_of(c.base.solids.begin(), c.base.solids.end(),
                                     [&](const SceneSolid& so) { return so.name.rfind(s.match, 0) == 0; });
        if (!any) r_.fail(e["match"], w + ".match: no solid of the base scenario's scene is named '" + s.match + "...'");
        c.solids.push_back(s);
      }
    }
    if (const YAML::Node n = v["hand"]) {
      if (!c.base.hand) r_.fail(n, "vary.hand: the base scenario has no hand");
      c.hand = pathShift(n, "vary.hand", "");
    }
    if (const YAML::Node n = v["reach"]) {
      const std::string w = "vary.reach";
      if (v["hand"]) r_.fail(n, "vary.reach replaces the base's hand: give vary.hand or vary.reach, not both");
      r_.allowKeys(n, {"link", "along", "time", "speed", "heading", "elevation", "stop", "hold", "distance", "radius"}, w);
      ReachSpec s;
      s.line = config::lineOf(n);
      s.link = draw(n, "link", w, 0.0);
      if (!s.link.given || s.link.kind != Draw::Kind::kChoice) {
        r_.fail(n, w + ".link: {choice: [link, ...]}, links of the arm model (<robot>.capsules.yaml)");
      }
      s.along = draw(n, "along", w, 0.5);
      within(s.along, n, "along", w, 0.0, 1.0, "(fraction along the link's capsules)");
      s.time = draw(n, "time", w, 5.0);
      within(s.time, n, "time", w, 0.0, 600.0, "s");
      s.speed = draw(n, "speed", w, 0.4);
      within(s.speed, n, "speed", w, 0.01, 3.0, "m/s");
      s.heading = draw(n, "heading", w, 0.0);
      within(s.heading, n, "heading", w, -4 * kPi, 4 * kPi, "rad");
      s.elevation = draw(n, "elevation", w, 0.0);
      within(s.elevation, n, "elevation", w, -kPi / 2, kPi / 2, "rad");
      s.stop = draw(n, "stop", w, 0.04);
      within(s.stop, n, "stop", w, 0.0, 1.0, "m");
      s.hold = draw(n, "hold", w, 1.0);
      within(s.hold, n, "hold", w, 0.0, 600.0, "s");
      s.distance = draw(n, "distance", w, 0.4);
      within(s.distance, n, "distance", w, 0.05, 3.0, "m");
      s.radius = draw(n, "radius", w, 0.04);
      within(s.radius, n, "radius", w, 0.01, 0.3, "m");
      c.reach = s;
    }
    if (const YAML::Node n = v["obstacles"]) {
      if (!n.IsSequence()) r_.fail(n, "vary.obstacles: a list of {name, x, y, z, time_shift, time_scale}");
      for (std::size_t i = 0; i < n.size(); ++i) {
        const std::string w = "vary.obstacles[" + std::to_string(i) + "]";
        const std::string name = r_.text(r_.required(n[i], "name", w), w + ".name");
        const bool known = std::any_of(c.base.obstacles.begin(), c.base.obstacles.end(),
                                       [&](const MovingSolid& m) { return m.name == name; });
        if (!known) r_.fail(n[i]["name"], w + ".name: the base scenario has no obstacle '" + name + "'");
        c.obstacles.push_back(pathShift(n[i], w, name));
      }
    }
    if (const YAML::Node n = v["fault"]) {
      const std::string w = "vary.fault";
      r_.allowKeys(n, {"type", "joint", "bus", "time"}, w);
      FaultSpec s;
      static_cast<void>(r_.required(n, "type", w));
      s.type = draw(n, "type", w, 0.0);
      std::vector<std::string> kinds;
      for (FaultKind k : {FaultKind::kDropFrames, FaultKind::kSilenceHeartbeat, FaultKind::kSilenceDrive, FaultKind::kDriveFault,
                          FaultKind::kBusOff}) {
        kinds.emplace_back(toString(k));
      }
      names(s.type, n, "type", w, kinds);
      s.joint = draw(n, "joint", w, 0.0);
      s.bus = draw(n, "bus", w, 0.0);
      if (s.joint.given && s.joint.kind != Draw::Kind::kChoice) r_.fail(n["joint"], w + ".joint: {choice: [URDF joint names]}");
      if (s.bus.given && s.bus.kind != Draw::Kind::kChoice) r_.fail(n["bus"], w + ".bus: {choice: [bus interface names]}");
      static_cast<void>(r_.required(n, "time", w));
      s.time = draw(n, "time", w, 1.0);
      within(s.time, n, "time", w, 0.0, c.base.duration_s, "s (within the duration)");
      c.fault = s;
    }
  }

  Draw shift(const YAML::Node& n, const std::string& key, const std::string& w) const {
    Draw d = draw(n, key, w, 0.0);
    within(d, n, key, w, -1.0, 1.0, "m");
    return d;
  }

  PathShiftSpec pathShift(const YAML::Node& n, const std::string& w, const std::string& name) const {
    r_.allowKeys(n, {"name", "x", "y", "z", "time_shift", "time_scale"}, w);
    PathShiftSpec s;
    s.name = name;
    s.x = shift(n, "x", w);
    s.y = shift(n, "y", w);
    s.z = shift(n, "z", w);
    s.time_shift = draw(n, "time_shift", w, 0.0);
    within(s.time_shift, n, "time_shift", w, -600.0, 600.0, "s");
    s.time_scale = draw(n, "time_scale", w, 1.0);
    within(s.time_scale, n, "time_scale", w, 0.05, 20.0, "(a factor)");
    s.line = config::lineOf(n);
    return s;
  }

  void pass(const YAML::Node& n, CampaignThresholds& t) const {
    r_.allowKeys(n, {"expected_met", "contact_free", "goal_reached"}, "pass");
    auto frac = [&](const char* key, std::optional<double>& out) {
      if (!n[key]) return;
      const double v = r_.number(n[key], std::string("pass.") + key);
      if (!(v >= 0.0 && v <= 1.0)) r_.fail(n[key], std::string("pass.") + key + ": a fraction in [0, 1]");
      out = v;
    };
    frac("expected_met", t.expected_met);
    frac("contact_free", t.contact_free);
    frac("goal_reached", t.goal_reached);
  }

  YamlReader r_;
  std::filesystem::path dir_;
};

/// Draws in a fixed order from the run's own generator; records every given draw.
class Drawer {
 public:
  Drawer(std::uint64_t seed, std::vector<DrawnValue>& out) : rng_(seed), out_(out) {}
  double number(const Draw& d, const std::string& name) {
    double v = d.lo;
    if (d.kind == Draw::Kind::kUniform) {
      v = d.lo + (d.hi - d.lo) * rng_.uniform();
    } else if (d.kind == Draw::Kind::kChoice) {
      static_cast<void>(config::parseNumber(pick(d), v));  // validated by the loader
    }
    if (d.given) out_.push_back({name, v, ""});
    return v;
  }
  std::string text(const Draw& d, const std::string& name, const std::string& fallback) {
    if (!d.given) return fallback;
    const std::string s = d.kind == Draw::Kind::kChoice ? pick(d) : fallback;
    out_.push_back({name, 0.0, s});
    return s;
  }
  double uniform() { return rng_.uniform(); }
  std::uint64_t seed() { return rng_.next() >> 33; }

 private:
  const std::string& pick(const Draw& d) {
    const auto n = static_cast<std::uint64_t>(d.choices.size());
    return d.choices[static_cast<std::size_t>(std::min<std::uint64_t>(n - 1, static_cast<std::uint64_t>(rng_.uniform() * static_cast<double>(n))))];
  }
  SensorRng rng_;
  std::vector<DrawnValue>& out_;
};

Mat3 yawRotation(double yaw) { return so3::exp(Vec3(0.0, 0.0, yaw)); }

void shiftPath(MovingSolid& m, const Vec3& d, double scale, double shift) {
  for (Waypoint& w : m.path) {
    w.t = std::max(0.0, w.t * scale + shift);
    w.position += d;
  }
  // Keep the times strictly increasing after clamping at 0.
  for (std::size_t i = 1; i < m.path.size(); ++i) m.path[i].t = std::max(m.path[i].t, m.path[i - 1].t + 1e-3);
  if (m.visible_from > -1e299) m.visible_from = std::max(0.0, m.visible_from * scale + shift);
  if (m.visible_to < 1e299) m.visible_to = std::max(m.visible_from + 1e-3, m.visible_to * scale + shift);
}

}  // namespace

Campaign loadCampaign(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw config::ConfigError(path, 0, "not a readable campaign file");
  return CampaignLoader(path).load();
}

std::size_t NominalPath::sampleAt(double time) const {
  const auto it = std::upper_bound(t.begin(), t.end(), time);
  return it == t.begin() ? 0 : static_cast<std::size_t>(it - t.begin()) - 1;
}

void NominalPath::at(double fraction, Vec3& point, double& time) const {
  if (p.empty()) {
    point = Vec3::Zero();
    time = 0.0;
    return;
  }
  const double target = std::clamp(fraction, 0.0, 1.0) * length();
  const auto it = std::lower_bound(arc.begin(), arc.end(), target);
  const auto i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, it - arc.begin()));
  if (i >= p.size()) {
    point = p.back();
    time = t.back();
    return;
  }
  const double seg = arc[i] - arc[i - 1];
  const double a = seg > 0.0 ? (target - arc[i - 1]) / seg : 0.0;
  point = p[i - 1] + a * (p[i] - p[i - 1]);
  time = t[i - 1] + a * (t[i] - t[i - 1]);
}

NominalPath nominalPath(const Campaign& c) {
  Scenario s = c.base;
  s.obstacles.clear();
  s.hand.reset();
  s.faults.clear();
  s.object_moves.clear();
  SimOptions o;
  o.record_arm_path = c.reach.has_value() || c.crossing.has_value();
  const SimResult r = runScenario(s, o);
  NominalPath n;
  n.t = r.tool_path_t;
  n.p = r.tool_path;
  n.arm = r.arm_path;
  n.capsule_link = r.arm_capsule_link;
  n.capsule_radius = r.arm_capsule_radius;
  n.tool = r.tool_sphere_path;
  n.tool_radius = r.tool_sphere_radius;
  n.axis_origin = r.axis_origin;
  n.axis_dir = r.axis_dir;
  n.time_to_goal_s = r.time_to_goal_s;
  double acc = 0.0;
  for (std::size_t i = 0; i < n.p.size(); ++i) {
    if (i > 0) acc += (n.p[i] - n.p[i - 1]).norm();
    n.arc.push_back(acc);
  }
  return n;
}

namespace {

/// vary.reach: the hand's path towards the point of the link drawn, as the nominal run had it.
void reachHand(const Campaign& c, const ReachSpec& x, const NominalPath& nominal, Drawer& d, Scenario& s,
               std::vector<DrawnValue>& drawn) {
  const std::string link = d.text(x.link, "reach.link", "");
  std::vector<std::size_t> caps;
  for (std::size_t i = 0; i < nominal.capsule_link.size(); ++i) {
    if (nominal.capsule_link[i] == link) caps.push_back(i);
  }
  if (caps.empty() || nominal.arm.empty()) {
    throw config::ConfigError(c.file, x.line, "vary.reach.link: '" + link + "' has no capsule in the arm model of " +
                                                  c.base.task_file + " (<robot>.capsules.yaml beside the URDF)");
  }
  const double along = d.number(x.along, "reach.along");
  const double when = d.number(x.time, "reach.time");
  const double speed = d.number(x.speed, "reach.speed");
  const double heading = d.number(x.heading, "reach.heading");
  const double elevation = d.number(x.elevation, "reach.elevation");
  const double stop = d.number(x.stop, "reach.stop");
  const double hold = d.number(x.hold, "reach.hold");
  const double distance = d.number(x.distance, "reach.distance");
  const double radius = d.number(x.radius, "reach.radius");
  // The nominal sample nearest `when` (the run's own time if it ended earlier).
  const auto& segs = nominal.arm[std::min(nominal.sampleAt(when), nominal.arm.size() - 1)];
  // The point `along` the link's capsules laid end to end, and that capsule's axis and radius.
  double total = 0.0;
  for (std::size_t i : caps) total += (segs[i].second - segs[i].first).norm();
  double at = along * total;
  std::size_t ci = caps.back();
  for (std::size_t i : caps) {
    const double len = (segs[i].second - segs[i].first).norm();
    ci = i;
    if (at <= len) break;
    at -= len;
  }
  const Vec3 a = segs[ci].first, b = segs[ci].second;
  const double len = (b - a).norm();
  const Vec3 axis = len > 1e-9 ? Vec3((b - a) / len) : Vec3::UnitZ();
  const Vec3 point = a + std::clamp(at, 0.0, len) * axis;
  // The direction it comes from, made normal to the link's axis. A person reaches past
  // nothing: a direction whose straight path (out, approach, hold, back) would bring the hand
  // nearer than `stop` to any part of the nominal arm, other links included, is drawn again
  // (up to 32 times; the first 200 runs of B_reach_any_link went through the shoulder or the
  // forearm on their way to another link in 11 of their 15 contacts).
  const double travel = distance / std::max(1e-3, speed);
  const double t0 = std::max(0.0, when - travel);
  const auto capsuleGap = [&](const Vec3& p, std::size_t sample) {
    double g = 1e9;
    const auto& sg = nominal.arm[std::min(sample, nominal.arm.size() - 1)];
    for (std::size_t j = 0; j < sg.size(); ++j) {
      g = std::min(g, segmentDistance(p, sg[j].first, sg[j].second) - nominal.capsule_radius[j] - radius);
    }
    return g;
  };
  double h_heading = heading, h_elevation = elevation;
  Vec3 stop_at, start;
  double best = -1e9;  // the nearest the best direction so far comes to the nominal arm, beyond `stop`
  int attempts = 0;
  for (; attempts < 32 && best < -1e-3;) {
    ++attempts;
    Vec3 u(std::cos(h_elevation) * std::cos(h_heading), std::cos(h_elevation) * std::sin(h_heading), std::sin(h_elevation));
    u -= u.dot(axis) * axis;
    if (u.norm() < 1e-6) u = axis.unitOrthogonal();
    u.normalize();
    const Vec3 at_stop = point + (nominal.capsule_radius[ci] + stop + radius) * u, at_start = at_stop + distance * u;
    double worst = 1e9;
    for (double t = t0; t <= when + hold + travel; t += 0.05) {
      const double w = t < when ? (when - t) / std::max(1e-9, when - t0) : t <= when + hold ? 0.0 : (t - when - hold) / travel;
      worst = std::min(worst, capsuleGap(at_stop + w * (at_start - at_stop), nominal.sampleAt(t)) - stop);
    }
    if (worst > best) {  // none clear after 32: the least obstructed (the run's hand.keep_off still holds)
      best = worst;
      stop_at = at_stop;
      start = at_start;
      for (DrawnValue& v : drawn) {
        if (v.name == "reach.heading") v.number = h_heading;
        if (v.name == "reach.elevation") v.number = h_elevation;
      }
    }
    const auto redraw = [&](const Draw& dr, double v) { return dr.kind == Draw::Kind::kUniform ? dr.lo + (dr.hi - dr.lo) * d.uniform() : v; };
    h_heading = redraw(x.heading, h_heading);
    h_elevation = redraw(x.elevation, h_elevation);
  }
  drawn.push_back({"reach.attempts", static_cast<double>(attempts), ""});
  MovingSolid h;
  h.name = "hand";
  h.shape = {ShapeKind::kSphere, Vec3(radius, 0.0, 0.0)};
  h.path.push_back({t0, start});
  h.path.push_back({when, stop_at});
  if (hold > 1e-3) h.path.push_back({when + hold, stop_at});
  h.path.push_back({when + hold + travel, start});
  h.visible_from = t0;
  h.visible_to = when + hold + travel;
  h.in_cloud = true;  // a depth camera over the cell sees the hand as well as the skin does
  h.on_skin = true;
  // A person stops short of the arm as it is, not as it was in the nominal run (the object and
  // the bin move the arm's path by centimetres): never nearer than `stop` to any link.
  h.keep_off = stop;
  s.hand = h;
}

/// The part of the arm that cannot get out of a solid's way: the stretch of the first joint's
/// axis that the nominal arm's capsules cover at the start (the J1 column, and the shoulder
/// housing where it contains the axis), continued 1 m down (the mount under the base), as a
/// capsule: no joint moves a point of it. radius 0: no capsule covers the axis. (The second
/// axis's housing was a fixed part too for a while: only J1 turns it, but turning J1 does take
/// it out of the way of a solid that comes from the side, and the runs that rule removed were a
/// weakness of the controller, not an unavoidable contact: docs/campaign-format.md.)
struct FixedPart {
  Vec3 bottom = Vec3::Zero(), top = Vec3::Zero();
  double radius = 0.0;
};

FixedPart mountColumn(const NominalPath& n) {
  FixedPart m;
  if (n.arm.empty()) return m;
  const Vec3 o = n.axis_origin, u = n.axis_dir.normalized();
  double lo = 1e9, hi = -1e9;
  for (std::size_t j = 0; j < n.arm[0].size(); ++j) {
    for (double a = -2.0; a <= 2.0; a += 0.005) {
      if (segmentDistance(o + a * u, n.arm[0][j].first, n.arm[0][j].second) > n.capsule_radius[j]) continue;
      lo = std::min(lo, a);
      hi = std::max(hi, a);
      m.radius = std::max(m.radius, n.capsule_radius[j]);
    }
  }
  if (m.radius > 0.0) {
    m.bottom = o + (lo - 1.0) * u;
    m.top = o + hi * u;
  }
  return m;
}

/// vary.crossing: a solid on a straight horizontal line through a point of the nominal tool
/// path. Something that walks past a robot comes from somewhere: a heading whose solid would
/// appear nearer than `clear` to the nominal arm or tool (within the first 0.3 s it is there:
/// a cloud frame or two) or whose line passes nearer than `clear` to the mount column (no joint
/// can move it out of the way) is drawn again, up to 32 times, else the best of them is kept. Measured before the rule (200 runs each): of A_panda_crossing's 8 arm contacts, 6
/// solids appeared inside a link and 2 drove along the approach axis into the shoulder.
void crossingSolid(const CrossingSpec& x, const NominalPath& nominal, Drawer& d, Scenario& s, std::vector<DrawnValue>& drawn) {
  MovingSolid m;
  m.name = "crossing";
  const std::string shape = d.text(x.shape, "crossing.shape", "sphere");
  const double size = d.number(x.size, "crossing.size");
  const double speed = std::max(1e-3, d.number(x.speed, "crossing.speed"));
  const double along = d.number(x.along, "crossing.along");
  double heading = d.number(x.heading, "crossing.heading");
  const double when = d.number(x.time, "crossing.time");
  const double offset = d.number(x.offset, "crossing.offset");
  const double height = d.number(x.height, "crossing.height");
  const double travel = d.number(x.travel, "crossing.travel");
  const double clear = d.number(x.clear, "crossing.clear");
  Vec3 on_path;
  double nominal_t = 0.0;
  nominal.at(along, on_path, nominal_t);
  const double bound = shape == "box" ? std::sqrt(3.0) * size : size;  // the solid's bounding sphere
  const double half = 0.5 * travel / speed;
  const double t0 = std::max(0.0, when - half), t1 = when + half;
  const FixedPart column = mountColumn(nominal);
  Vec3 p0, p1;
  // How far beyond `clear` the heading's solid stays from the mount column and, on appearing,
  // from the arm and the tool (< 0: nearer).
  const auto margin = [&](double h, Vec3& a, Vec3& b) {
    const Vec3 dir(std::cos(h), std::sin(h), 0.0), side(-dir.y(), dir.x(), 0.0);
    const Vec3 point = on_path + offset * side + Vec3(0.0, 0.0, height);
    a = point - dir * speed * (when - t0);
    b = point + dir * speed * (t1 - when);
    double worst = 1e9;
    for (double f = 0.0; f <= 1.0 && column.radius > 0.0; f += 0.01) {
      worst = std::min(worst, segmentDistance(a + f * (b - a), column.bottom, column.top) - column.radius);
    }
    for (double t = t0; t <= t0 + 0.3 && !nominal.arm.empty(); t += 0.05) {
      const Vec3 c = a + dir * speed * (t - t0);
      const std::size_t k = std::min(nominal.sampleAt(t), nominal.arm.size() - 1);
      for (std::size_t j = 0; j < nominal.arm[k].size(); ++j) {
        worst = std::min(worst, segmentDistance(c, nominal.arm[k][j].first, nominal.arm[k][j].second) - nominal.capsule_radius[j]);
      }
      if (k >= nominal.tool.size()) continue;  // a nominal path recorded without the tool hull
      for (std::size_t j = 0; j < nominal.tool[k].size() && j < nominal.tool_radius.size(); ++j) {
        worst = std::min(worst, (c - nominal.tool[k][j]).norm() - nominal.tool_radius[j]);
      }
    }
    return worst - bound - clear;
  };
  double best = margin(heading, p0, p1);
  int attempts = 1;
  while (attempts < 32 && best < 0.0 && x.heading.kind == Draw::Kind::kUniform) {
    ++attempts;
    const double h = x.heading.lo + (x.heading.hi - x.heading.lo) * d.uniform();
    Vec3 a, b;
    const double g = margin(h, a, b);
    if (g > best) {
      best = g;
      heading = h;
      p0 = a;
      p1 = b;
    }
  }
  for (DrawnValue& v : drawn) {
    if (v.name == "crossing.heading") v.number = heading;
  }
  drawn.push_back({"crossing.attempts", static_cast<double>(attempts), ""});
  if (shape == "box") {
    m.shape = {ShapeKind::kBox, Vec3::Constant(2.0 * size)};
    m.R = yawRotation(heading);
  } else {
    m.shape = {ShapeKind::kSphere, Vec3(size, 0.0, 0.0)};
  }
  m.path.push_back({t0, p0});
  m.path.push_back({t1, p1});
  m.visible_from = t0;
  m.visible_to = t1;
  s.obstacles.clear();
  s.obstacles.push_back(std::move(m));
}

}  // namespace

Scenario drawRun(const Campaign& c, int index, const NominalPath& nominal, std::vector<DrawnValue>& drawn) {
  drawn.clear();
  // splitmix64 of (seed, index): independent, order-free streams per run.
  constexpr std::uint64_t kGolden = 0x9E3779B97F4A7C15u, kOdd = 0xD1B54A32D192ED03u;
  const auto run = static_cast<std::uint64_t>(static_cast<unsigned>(index));
  std::uint64_t z = c.seed * kGolden + run * kOdd + kOdd;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  Drawer d(z ^ (z >> 31), drawn);
  Scenario s = c.base;
  s.name = c.name + "_" + std::to_string(index);
  if (c.reseed_sensors) {
    s.cloud.seed = d.seed();
    s.object_sensor.seed = d.seed();
    s.skin.seed = d.seed();
  }
  if (c.object) {
    const ObjectShiftSpec& o = *c.object;
    const Vec3 off(d.number(o.x, "object.x"), d.number(o.y, "object.y"), d.number(o.z, "object.z"));
    const double yaw = d.number(o.yaw, "object.yaw");
    s.object_offset += off;
    s.object_yaw += yaw;
  }
  if (c.object_moves) {
    const ObjectMovesSpec& m = *c.object_moves;
    const int count = static_cast<int>(std::lround(d.number(m.count, "object_moves.count")));
    double t = d.number(m.time, "object_moves.time");
    for (int i = 0; i < count; ++i) {
      const std::string k = "object_moves." + std::to_string(i + 1) + ".";
      const double dist = d.number(m.distance, k + "distance");
      const double heading = 2.0 * config::kPi * d.uniform();
      drawn.push_back({k + "heading", heading, ""});
      const double yaw = d.number(m.yaw, k + "yaw");
      const double dur = d.number(m.duration, k + "duration");
      ObjectMove mv;
      mv.t = t;
      mv.duration = dur;
      mv.relative = true;  // relative to the pose at the move's start (the simulator composes)
      mv.pose.p = dist * Vec3(std::cos(heading), std::sin(heading), 0.0);
      mv.pose.R = yawRotation(yaw);
      s.object_moves.push_back(mv);
      t += dur + (i + 1 < count ? d.number(m.gap, k + "gap") : 0.0);
    }
  }
  for (const SolidShiftSpec& sh : c.solids) {
    Vec3 off = Vec3::Zero();
    double yaw = 0.0;
    bool drawn_once = false;
    for (SceneSolid& so : s.solids) {
      if (so.name.rfind(sh.match, 0) != 0) continue;
      if (sh.each || !drawn_once) {
        const std::string k = sh.each ? so.name + "." : sh.match + "*.";
        off = Vec3(d.number(sh.x, k + "x"), d.number(sh.y, k + "y"), d.number(sh.z, k + "z"));
        yaw = d.number(sh.yaw, k + "yaw");
        drawn_once = true;
      }
      so.pose.p += off;
      so.pose.R = yawRotation(yaw) * so.pose.R;
    }
  }
  auto path = [&](const PathShiftSpec& ps, MovingSolid& m, const std::string& k) {
    const Vec3 off(d.number(ps.x, k + "x"), d.number(ps.y, k + "y"), d.number(ps.z, k + "z"));
    const double scale = d.number(ps.time_scale, k + "time_scale");
    const double shift = d.number(ps.time_shift, k + "time_shift");
    shiftPath(m, off, scale, shift);
  };
  if (c.hand && s.hand) path(*c.hand, *s.hand, "hand.");
  for (const PathShiftSpec& ps : c.obstacles) {
    for (MovingSolid& m : s.obstacles) {
      if (m.name == ps.name) path(ps, m, ps.name + ".");
    }
  }
  if (c.crossing) crossingSolid(*c.crossing, nominal, d, s, drawn);
  if (c.reach) reachHand(c, *c.reach, nominal, d, s, drawn);
  if (c.fault) {
    const FaultSpec& f = *c.fault;
    FaultEvent e;
    const std::string type = d.text(f.type, "fault.type", "drive_fault");
    e.t = d.number(f.time, "fault.time");
    for (FaultKind k : {FaultKind::kDropFrames, FaultKind::kSilenceHeartbeat, FaultKind::kSilenceDrive, FaultKind::kDriveFault,
                        FaultKind::kBusOff}) {
      if (type == toString(k)) e.kind = k;
    }
    if (e.kind == FaultKind::kDropFrames || e.kind == FaultKind::kBusOff) {
      e.bus = d.text(f.bus, "fault.bus", "can0");
      e.drop_rate = 1.0;
    } else {
      e.joint = d.text(f.joint, "fault.joint", "elbow_joint");
    }
    s.faults.clear();
    s.faults.push_back(e);
  }
  return s;
}

}  // namespace ramo::sim
