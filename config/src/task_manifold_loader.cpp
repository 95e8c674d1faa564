#include "ramo/config/task_manifold_loader.hpp"

#include "ramo/config/file_check.hpp"
#include "ramo/config/yaml_reader.hpp"
#include "task_manifold_parse.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

namespace ramo::config {
namespace {

// Plausibility limits (docs/task-format.md, "Plausible values").
constexpr double kMaxObjectDistance = 5.0;  // m from the robot base
constexpr const char* kWhyObject = "no serial arm reaches farther than about 4.7 m: an object farther away is a unit or frame error";
constexpr double kMaxSurfaceRadius = 1.0;  // m
constexpr double kMaxSurfaceSize = 2.0;    // m
constexpr const char* kWhySurface =
    "a grasped or picked surface is millimetres to 1 m in radius and at most 2 m across (a radius of 40 is mm written as m)";
constexpr double kMaxToolTranslation = 0.5;  // m

class Parser : public YamlReader {
 public:
  using YamlReader::YamlReader;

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
      allWithin(size, v, where + ".size (m)", 1e-4, kMaxSurfaceSize, kWhySurface);
      s.size_x = v[0];
      s.size_y = v[1];
      if (n["center"].IsDefined()) {
        const auto c = numbers(n["center"], 3, where + ".center");
        allWithin(n["center"], c, where + ".center (m)", -kMaxSurfaceSize, kMaxSurfaceSize, kWhySurface);
        s.center = Vec3(c[0], c[1], c[2]);
      }
      return s;
    }
    if (type == Disk::kName) {
      allowKeys(n, {"type", "radius", "height"}, where + " (disk)");
      Disk s;
      s.radius = positive(required(n, "radius", where), where + ".radius");
      s.radius = within(n["radius"], where + ".radius (m)", 1e-4, kMaxSurfaceRadius, kWhySurface);
      if (n["height"].IsDefined()) {
        s.height = within(n["height"], where + ".height (m)", -kMaxSurfaceSize, kMaxSurfaceSize, kWhySurface);
      }
      return s;
    }
    if (type == CylinderSide::kName) {
      allowKeys(n, {"type", "radius", "height"}, where + " (cylinder_side)");
      CylinderSide s;
      s.radius = positive(required(n, "radius", where), where + ".radius");
      s.height = positive(required(n, "height", where), where + ".height");
      s.radius = within(n["radius"], where + ".radius (m)", 1e-4, kMaxSurfaceRadius, kWhySurface);
      s.height = within(n["height"], where + ".height (m)", 1e-4, kMaxSurfaceSize, kWhySurface);
      return s;
    }
    if (type == Sphere::kName) {
      allowKeys(n, {"type", "radius"}, where + " (sphere)");
      Sphere s;
      s.radius = positive(required(n, "radius", where), where + ".radius");
      s.radius = within(n["radius"], where + ".radius (m)", 1e-4, kMaxSurfaceRadius, kWhySurface);
      return s;
    }
    if (type == BoxFace::kName) {
      allowKeys(n, {"type", "size", "face"}, where + " (box_face)");
      BoxFace s;
      const YAML::Node size = required(n, "size", where);
      const auto v = numbers(size, 3, where + ".size");
      if (!(v[0] > 0.0 && v[1] > 0.0 && v[2] > 0.0)) fail(size, where + ".size must be > 0");
      allWithin(size, v, where + ".size (m)", 1e-4, kMaxSurfaceSize, kWhySurface);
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
      const std::string k = kv.first.Scalar();  // a name: allowKeys checked it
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
      const std::string k = kv.first.Scalar();  // a name: allowKeys checked it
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
  d.object_line = lineOf(object);
  d.object_pose = P.pose(P.required(object, "pose", "object"), "object.pose");
  if (!(d.object_pose.p.norm() <= kMaxObjectDistance)) {
    P.fail(object["pose"]["position"], outOfRange("object.pose.position: distance from the robot base (m)",
                                                  d.object_pose.p.norm(), 0.0, kMaxObjectDistance, kWhyObject));
  }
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
      const bool translation = d.tool[i].kind == ToolDofKind::kTranslation;
      const double lim = translation ? kMaxToolTranslation : 2.0 * kPi;
      P.allWithin(tb[tool_names[i]], {b[i]->first, b[i]->second}, "tool.bounds." + tool_names[i] + (translation ? " (m)" : " (rad)"),
                  -lim, lim,
                  translation ? "a tool translates at most 0.5 m along its axis" : "a tool rotates at most one turn either way");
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
    for (const NonlinearBound& b : nb) {
      if (b.value > 1e-12) {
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
    for (const NonlinearBound& b : nb) {
      if (b.value > 1e-12) {
        P.fail(object["bounds"], "object.bounds leave no point of the " + std::string(d.surface.name()) +
                                     " inside its nonlinear bound");
      }
    }
  }
  return d;
}

TaskManifoldDescription loadTaskManifoldDescription(const std::string& path) {
  const std::string text = readInputFile(path, "task file");
  YAML::Node root;
  try {
    root = YAML::Load(text);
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
