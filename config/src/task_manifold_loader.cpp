#include "ramo/config/task_manifold_loader.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

namespace ramo::config {
namespace {

constexpr double kPi = 3.14159265358979323846;

int lineOf(const YAML::Node& n) { return (n.IsDefined() && !n.Mark().is_null()) ? n.Mark().line + 1 : 0; }

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

/// Parses "1.5", "pi", "-pi/2", "0.25*pi", "3*pi/4" (rad). Returns false if not a number.
bool parseNumber(std::string s, double& out) {
  std::string t;
  for (char c : s)
    if (c != ' ') t += c;
  if (t.empty()) return false;
  auto full = [](const std::string& x, double& v) {
    if (x.empty()) return false;
    char* end = nullptr;
    v = std::strtod(x.c_str(), &end);
    return end == x.c_str() + x.size();
  };
  const std::size_t p = t.find("pi");
  if (p == std::string::npos) return full(t, out);
  std::string pre = t.substr(0, p), post = t.substr(p + 2);
  double a = 1.0, b = 1.0;
  if (pre == "-") {
    a = -1.0;
  } else if (pre.empty() || pre == "+") {
    a = 1.0;
  } else if (pre.back() == '*') {
    if (!full(pre.substr(0, pre.size() - 1), a)) return false;
  } else {
    return false;
  }
  if (!post.empty()) {
    if (post.front() != '/' || !full(post.substr(1), b) || b == 0.0) return false;
  }
  out = a * kPi / b;
  return true;
}

class Parser {
 public:
  explicit Parser(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const {
    throw ConfigError(file_, lineOf(at), what);
  }

  YAML::Node required(const YAML::Node& map, const std::string& key, const std::string& where) const {
    if (!map.IsMap()) fail(map, where + " must be a map");
    YAML::Node n = map[key];
    if (!n.IsDefined() || n.IsNull()) fail(map, "missing key '" + key + "' in " + where);
    return n;
  }

  void allowKeys(const YAML::Node& map, const std::vector<std::string>& keys, const std::string& where) const {
    if (!map.IsMap()) fail(map, where + " must be a map");
    std::map<std::string, int> seen;
    for (const auto& kv : map) {
      const std::string k = kv.first.as<std::string>();
      bool ok = false;
      for (const auto& a : keys) ok = ok || a == k;
      if (!ok) fail(kv.first, "unknown key '" + k + "' in " + where + " (expected one of: " + join(keys) + ")");
      if (seen.count(k)) fail(kv.first, "key '" + k + "' given twice in " + where);
      seen[k] = lineOf(kv.first);
    }
  }

  double number(const YAML::Node& n, const std::string& what) const {
    if (!n.IsScalar()) fail(n, what + " must be a number");
    double v = 0.0;
    if (!parseNumber(n.Scalar(), v)) fail(n, what + " must be a number (or k*pi/m), got '" + n.Scalar() + "'");
    if (!std::isfinite(v)) fail(n, what + " must be finite");
    return v;
  }

  double positive(const YAML::Node& n, const std::string& what) const {
    const double v = number(n, what);
    if (!(v > 0.0)) fail(n, what + " must be > 0, got " + n.Scalar());
    return v;
  }

  std::vector<double> numbers(const YAML::Node& n, std::size_t count, const std::string& what) const {
    if (!n.IsSequence() || n.size() != count) {
      fail(n, what + " must be a list of " + std::to_string(count) + " numbers");
    }
    std::vector<double> v;
    for (std::size_t i = 0; i < count; ++i) v.push_back(number(n[i], what + "[" + std::to_string(i) + "]"));
    return v;
  }

  std::string text(const YAML::Node& n, const std::string& what) const {
    if (!n.IsScalar()) fail(n, what + " must be a string");
    return n.Scalar();
  }

  Mat3 orientation(const YAML::Node& map, const std::string& where) const {
    const YAML::Node rpy = map["rpy"], quat = map["quaternion"];
    if (rpy.IsDefined() && quat.IsDefined()) fail(map, where + ": give either rpy or quaternion, not both");
    if (rpy.IsDefined()) {
      const auto a = numbers(rpy, 3, where + ".rpy");
      return so3::rpy(a[0], a[1], a[2]);
    }
    if (quat.IsDefined()) {
      allowKeys(quat, {"w", "x", "y", "z"}, where + ".quaternion");
      const double w = number(required(quat, "w", where + ".quaternion"), "quaternion w");
      const double x = number(required(quat, "x", where + ".quaternion"), "quaternion x");
      const double y = number(required(quat, "y", where + ".quaternion"), "quaternion y");
      const double z = number(required(quat, "z", where + ".quaternion"), "quaternion z");
      const Eigen::Quaterniond q(w, x, y, z);
      if (std::abs(q.norm() - 1.0) > 1e-3) {
        fail(quat, where + ".quaternion must have unit norm (got " + std::to_string(q.norm()) + ")");
      }
      return q.normalized().toRotationMatrix();
    }
    return Mat3::Identity();
  }

  Pose pose(const YAML::Node& n, const std::string& where) const {
    allowKeys(n, {"position", "rpy", "quaternion"}, where);
    Pose p;
    const auto xyz = numbers(required(n, "position", where), 3, where + ".position");
    p.p = Vec3(xyz[0], xyz[1], xyz[2]);
    p.R = orientation(n, where);
    return p;
  }

  manifold::AnySurface surface(const YAML::Node& n) const {
    using namespace manifold;
    const std::string where = "object.surface";
    if (!n.IsMap()) fail(n, where + " must be a map");
    const YAML::Node type_node = required(n, "type", where);
    const std::string type = text(type_node, where + ".type");
    if (type == PlanePatch::kName) {
      allowKeys(n, {"type", "size", "center"}, where + " (plane)");
      PlanePatch s;
      const YAML::Node size = required(n, "size", where);
      const auto v = numbers(size, 2, where + ".size");
      if (!(v[0] > 0.0 && v[1] > 0.0)) fail(size, where + ".size must be > 0");
      s.size_x = v[0];
      s.size_y = v[1];
      if (n["center"].IsDefined()) {
        const auto c = numbers(n["center"], 3, where + ".center");
        s.center = Vec3(c[0], c[1], c[2]);
      }
      return s;
    }
    if (type == Disk::kName) {
      allowKeys(n, {"type", "radius", "height"}, where + " (disk)");
      Disk s;
      s.radius = positive(required(n, "radius", where), where + ".radius");
      if (n["height"].IsDefined()) s.height = number(n["height"], where + ".height");
      return s;
    }
    if (type == CylinderSide::kName) {
      allowKeys(n, {"type", "radius", "height"}, where + " (cylinder_side)");
      CylinderSide s;
      s.radius = positive(required(n, "radius", where), where + ".radius");
      s.height = positive(required(n, "height", where), where + ".height");
      return s;
    }
    if (type == Sphere::kName) {
      allowKeys(n, {"type", "radius"}, where + " (sphere)");
      Sphere s;
      s.radius = positive(required(n, "radius", where), where + ".radius");
      return s;
    }
    if (type == BoxFace::kName) {
      allowKeys(n, {"type", "size", "face"}, where + " (box_face)");
      BoxFace s;
      const YAML::Node size = required(n, "size", where);
      const auto v = numbers(size, 3, where + ".size");
      if (!(v[0] > 0.0 && v[1] > 0.0 && v[2] > 0.0)) fail(size, where + ".size must be > 0");
      s.size = Vec3(v[0], v[1], v[2]);
      const YAML::Node face = required(n, "face", where);
      const std::string f = text(face, where + ".face");
      static const std::map<std::string, BoxFaceId> kFaces = {{"+x", BoxFaceId::kPlusX}, {"-x", BoxFaceId::kMinusX},
                                                              {"+y", BoxFaceId::kPlusY}, {"-y", BoxFaceId::kMinusY},
                                                              {"+z", BoxFaceId::kPlusZ}, {"-z", BoxFaceId::kMinusZ}};
      const auto it = kFaces.find(f);
      if (it == kFaces.end()) fail(face, where + ".face must be one of +x, -x, +y, -y, +z, -z, got '" + f + "'");
      s.face = it->second;
      return s;
    }
    fail(type_node, "unknown surface type '" + type + "' (expected one of: plane, disk, cylinder_side, sphere, box_face)");
  }

  static bool toolDofFromName(const std::string& name, manifold::ToolDof& out) {
    for (int k = 0; k < 2; ++k) {
      for (int a = 0; a < 3; ++a) {
        const manifold::ToolDof d{k == 0 ? manifold::ToolDofKind::kTranslation : manifold::ToolDofKind::kRotation, a};
        if (name == manifold::toolDofName(d)) {
          out = d;
          return true;
        }
      }
    }
    return false;
  }

  /// Reads a {name: [lo, hi]} map; every name must be in `names`.
  void boundsMap(const YAML::Node& n, const std::vector<std::string>& names, const std::string& where,
                 std::vector<std::optional<std::pair<double, double>>>& out, std::vector<int>& lines) const {
    allowKeys(n, names, where);
    for (const auto& kv : n) {
      const std::string k = kv.first.as<std::string>();
      const std::size_t i = index(names, k);
      const auto v = numbers(kv.second, 2, where + "." + k);
      if (v[0] > v[1]) {
        fail(kv.second, where + "." + k + ": lower bound " + std::to_string(v[0]) + " > upper bound " +
                            std::to_string(v[1]));
      }
      out[i] = std::make_pair(v[0], v[1]);
      lines[i] = lineOf(kv.second);
    }
  }

  void preferredMap(const YAML::Node& n, const std::vector<std::string>& names, const std::string& where,
                    std::vector<std::optional<double>>& out, std::vector<int>& lines) const {
    allowKeys(n, names, where);
    for (const auto& kv : n) {
      const std::string k = kv.first.as<std::string>();
      const std::size_t i = index(names, k);
      out[i] = number(kv.second, where + "." + k);
      lines[i] = lineOf(kv.second);
    }
  }

  static std::size_t index(const std::vector<std::string>& names, const std::string& k) {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == k) return i;
    return 0;
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

}  // namespace

TaskManifoldDescription parseTaskManifold(const YAML::Node& root, const std::string& file) {
  using namespace manifold;
  const Parser P(file);
  if (!root.IsMap()) P.fail(root, "a task file must be a map with 'object' and 'tool' sections");
  TaskManifoldDescription d;
  d.file = file;

  // --- object ------------------------------------------------------------------------------
  const YAML::Node object = P.required(root, "object", "the task file");
  P.allowKeys(object, {"pose", "surface", "bounds", "preferred"}, "object");
  d.object_pose = P.pose(P.required(object, "pose", "object"), "object.pose");
  d.surface = P.surface(P.required(object, "surface", "object"));
  const SurfaceDomain dom = d.surface.domain();

  // --- tool DOF set ----------------------------------------------------------------------------
  const YAML::Node tool = P.required(root, "tool", "the task file");
  P.allowKeys(tool, {"dofs", "translate_along", "initial_orientation", "bounds", "preferred"}, "tool");
  const YAML::Node dofs = P.required(tool, "dofs", "tool");
  d.tool_line = lineOf(dofs);
  if (dofs.IsScalar()) {
    d.tool_preset = dofs.Scalar();
    if (d.tool_preset == "gripper") {
      const auto g = gripperToolDofs();
      d.tool.assign(g.dofs.begin(), g.dofs.end());
    } else if (d.tool_preset == "suction") {
      const auto s = suctionToolDofs();
      d.tool.assign(s.dofs.begin(), s.dofs.end());
    } else {
      P.fail(dofs, "unknown tool preset '" + d.tool_preset +
                       "' (expected gripper, suction, or a list of phi_x, phi_y, phi_z, theta_x, theta_y, theta_z)");
    }
  } else if (dofs.IsSequence()) {
    std::map<std::string, int> seen;
    for (const auto& e : dofs) {
      const std::string name = P.text(e, "tool.dofs entry");
      ToolDof t;
      if (!Parser::toolDofFromName(name, t)) {
        P.fail(e, "unknown tool DOF '" + name + "' (expected phi_x, phi_y, phi_z, theta_x, theta_y, theta_z)");
      }
      if (seen.count(name)) {
        P.fail(e, "tool DOF '" + name + "' named twice (first at line " + std::to_string(seen[name]) + ")");
      }
      seen[name] = lineOf(e);
      d.tool.push_back(t);
    }
  } else {
    P.fail(dofs, "tool.dofs must be a preset name (gripper, suction) or a list of DOF names");
  }
  if (tool["translate_along"].IsDefined()) {
    const std::string t = P.text(tool["translate_along"], "tool.translate_along");
    if (t == "goal") {
      d.translate_along = TranslationFrame::kGoal;
    } else if (t == "normal") {
      d.translate_along = TranslationFrame::kNormal;
    } else {
      P.fail(tool["translate_along"], "tool.translate_along must be 'goal' or 'normal', got '" + t + "'");
    }
  }
  if (tool["initial_orientation"].IsDefined()) {
    const YAML::Node io = tool["initial_orientation"];
    P.allowKeys(io, {"rpy", "quaternion"}, "tool.initial_orientation");
    d.initial_tool_orientation = P.orientation(io, "tool.initial_orientation");
  }

  // --- bounds and preferred values ---------------------------------------------------------------
  d.dof_names = {"u", "v"};
  for (const auto& t : d.tool) d.dof_names.emplace_back(toolDofName(t));
  const std::size_t n = d.dof_names.size();
  std::vector<std::optional<std::pair<double, double>>> bounds(n);
  d.preferred.assign(n, std::nullopt);
  const std::vector<std::string> surf_names = {"u", "v"};
  const std::vector<std::string> tool_names(d.dof_names.begin() + 2, d.dof_names.end());
  if (object["bounds"].IsDefined()) {
    std::vector<std::optional<std::pair<double, double>>> b(2);
    std::vector<int> l(2, 0);
    P.boundsMap(object["bounds"], surf_names, "object.bounds", b, l);
    for (std::size_t i = 0; i < 2; ++i) bounds[i] = b[i];
  }
  if (object["preferred"].IsDefined()) {
    std::vector<std::optional<double>> p(2);
    std::vector<int> l(2, 0);
    P.preferredMap(object["preferred"], surf_names, "object.preferred", p, l);
    for (std::size_t i = 0; i < 2; ++i) d.preferred[i] = p[i];
  }
  if (!d.tool.empty()) {
    const YAML::Node tb = P.required(tool, "bounds", "tool");
    std::vector<std::optional<std::pair<double, double>>> b(tool_names.size());
    std::vector<int> l(tool_names.size(), 0);
    P.boundsMap(tb, tool_names, "tool.bounds", b, l);
    for (std::size_t i = 0; i < tool_names.size(); ++i) {
      if (!b[i]) P.fail(tb, "tool.bounds: missing bounds for tool DOF '" + tool_names[i] + "'");
      bounds[2 + i] = b[i];
    }
  } else if (tool["bounds"].IsDefined()) {
    P.allowKeys(tool["bounds"], {}, "tool.bounds");
  }
  if (tool["preferred"].IsDefined()) {
    std::vector<std::optional<double>> p(tool_names.size());
    std::vector<int> l(tool_names.size(), 0);
    P.preferredMap(tool["preferred"], tool_names, "tool.preferred", p, l);
    for (std::size_t i = 0; i < tool_names.size(); ++i) d.preferred[2 + i] = p[i];
  }

  // Surface bounds: default to the natural domain; must stay on the modelled surface.
  const ParameterRange ranges[2] = {dom.u, dom.v};
  for (std::size_t i = 0; i < 2; ++i) {
    const ParameterRange& r = ranges[i];
    if (!bounds[i]) {
      bounds[i] = std::make_pair(r.lower, r.upper);
      continue;
    }
    const auto [lo, hi] = *bounds[i];
    const YAML::Node at = object["bounds"][d.dof_names[i]];
    if (r.periodic) {
      if (hi - lo > 2.0 * kPi + 1e-12) {
        P.fail(at, "object.bounds." + d.dof_names[i] + " spans more than one turn (2 pi) of a periodic angle");
      }
    } else if (lo < r.lower - 1e-12 || hi > r.upper + 1e-12) {
      std::ostringstream os;
      os << "object.bounds." << d.dof_names[i] << " [" << lo << ", " << hi << "] leaves the " << d.surface.name()
         << " (its " << d.dof_names[i] << " range is [" << r.lower << ", " << r.upper << "])";
      P.fail(at, os.str());
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    d.lower.push_back(bounds[i]->first);
    d.upper.push_back(bounds[i]->second);
    if (d.preferred[i] && (*d.preferred[i] < d.lower[i] || *d.preferred[i] > d.upper[i])) {
      const YAML::Node at = i < 2 ? object["preferred"][d.dof_names[i]] : tool["preferred"][d.dof_names[i]];
      std::ostringstream os;
      os << "preferred value " << *d.preferred[i] << " of " << d.dof_names[i] << " is outside its bounds ["
         << d.lower[i] << ", " << d.upper[i] << "]";
      P.fail(at, os.str());
    }
  }
  // Preferred (u, v) must also satisfy the surface's nonlinear bounds (e.g. eq. 14).
  if (d.preferred[0] && d.preferred[1]) {
    NonlinearBounds nb;
    d.surface.nonlinearBounds(*d.preferred[0], *d.preferred[1], nb);
    for (int k = 0; k < nb.count; ++k) {
      if (nb.rows[static_cast<std::size_t>(k)].value > 1e-12) {
        P.fail(object["preferred"], "preferred (u, v) lies outside the " + std::string(d.surface.name()) +
                                        "'s nonlinear bound (e.g. u^2 + v^2 <= R^2)");
      }
    }
  }
  // The box of (u, v) must contain at least one point inside the nonlinear bounds.
  {
    NonlinearBounds nb;
    const double u = std::clamp(0.0, d.lower[0], d.upper[0]), v = std::clamp(0.0, d.lower[1], d.upper[1]);
    d.surface.nonlinearBounds(u, v, nb);
    for (int k = 0; k < nb.count; ++k) {
      if (nb.rows[static_cast<std::size_t>(k)].value > 1e-12) {
        P.fail(object["bounds"], "object.bounds leave no point of the " + std::string(d.surface.name()) +
                                     " inside its nonlinear bound");
      }
    }
  }
  return d;
}

TaskManifoldDescription loadTaskManifoldDescription(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path, 0, "cannot open task file");
  std::stringstream ss;
  ss << in.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(ss.str());
  } catch (const YAML::Exception& e) {
    throw ConfigError(path, e.mark.is_null() ? 0 : e.mark.line + 1, "malformed YAML: " + e.msg);
  }
  try {
    return parseTaskManifold(root, path);
  } catch (const YAML::Exception& e) {  // any conversion we did not anticipate
    throw ConfigError(path, e.mark.is_null() ? 0 : e.mark.line + 1, e.msg);
  }
}

}  // namespace ramo::config
