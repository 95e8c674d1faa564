#include "ramo/config/yaml_reader.hpp"

#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "ramo/config/file_check.hpp"

namespace ramo::config {

int lineOf(const YAML::Node& n) { return (n.IsDefined() && !n.Mark().is_null()) ? n.Mark().line + 1 : 0; }

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

bool parseNumber(std::string s, double& out) {
  std::string t;
  for (char c : s) {
    if (c != ' ') t += c;
  }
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

std::string outOfRange(const std::string& what, double value, double lo, double hi, const std::string& why) {
  std::ostringstream os;
  os << what << " = " << value << " is outside the plausible range [" << lo << ", " << hi << "]";
  if (!why.empty()) os << ": " << why;
  return os.str();
}

YAML::Node loadYamlFile(const std::string& path) {
  const std::string text = readInputFile(path, "YAML file");
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path, e.mark.is_null() ? 0 : e.mark.line + 1, "YAML syntax error: " + e.msg);
  }
}

void YamlReader::fail(const YAML::Node& at, const std::string& what) const {
  throw ConfigError(file_, lineOf(at), what);
}

YAML::Node YamlReader::required(const YAML::Node& map, const std::string& key, const std::string& where) const {
  if (!map.IsMap()) fail(map, where + " must be a map");
  YAML::Node n = map[key];
  if (!n.IsDefined() || n.IsNull()) fail(map, "missing key '" + key + "' in " + where);
  return n;
}

void YamlReader::allowKeys(const YAML::Node& map, const std::vector<std::string>& keys, const std::string& where) const {
  if (!map.IsMap()) fail(map, where + " must be a map");
  std::map<std::string, int> seen;
  for (const auto& kv : map) {
    // A key written as a list, a map or null ({[a]: 1}, {~: 1}) has no name: refused here,
    // before anything converts it to a string (yaml-cpp would throw its own exception).
    if (!kv.first.IsScalar()) fail(kv.first, "a key in " + where + " must be a name, not a list, a map or null");
    const std::string k = kv.first.Scalar();
    bool ok = false;
    for (const auto& a : keys) ok = ok || a == k;
    if (!ok) fail(kv.first, "unknown key '" + k + "' in " + where + " (expected one of: " + join(keys) + ")");
    if (seen.count(k) != 0) fail(kv.first, "key '" + k + "' given twice in " + where);
    seen[k] = lineOf(kv.first);
  }
}

double YamlReader::number(const YAML::Node& n, const std::string& what) const {
  if (!n.IsScalar()) fail(n, what + " must be a number");
  double v = 0.0;
  if (!parseNumber(n.Scalar(), v)) fail(n, what + " must be a number (or k*pi/m), got '" + n.Scalar() + "'");
  if (!std::isfinite(v)) fail(n, what + " must be finite");
  return v;
}

double YamlReader::positive(const YAML::Node& n, const std::string& what) const {
  const double v = number(n, what);
  if (!(v > 0.0)) fail(n, what + " must be > 0, got " + n.Scalar());
  return v;
}

double YamlReader::nonNegative(const YAML::Node& n, const std::string& what) const {
  const double v = number(n, what);
  if (!(v >= 0.0)) fail(n, what + " must be >= 0, got " + n.Scalar());
  return v;
}

double YamlReader::within(const YAML::Node& n, const std::string& what, double lo, double hi,
                          const std::string& why) const {
  const double v = number(n, what);
  allWithin(n, {v}, what, lo, hi, why);
  return v;
}

void YamlReader::allWithin(const YAML::Node& n, const std::vector<double>& v, const std::string& what, double lo,
                           double hi, const std::string& why) const {
  for (double x : v) {
    if (!(x >= lo && x <= hi)) fail(n, outOfRange(what, x, lo, hi, why));
  }
}

int YamlReader::integer(const YAML::Node& n, const std::string& what) const {
  const double v = number(n, what);
  if (v != std::floor(v) || std::abs(v) > 1e9) fail(n, what + " must be an integer, got " + n.Scalar());
  return static_cast<int>(v);
}

bool YamlReader::boolean(const YAML::Node& n, const std::string& what) const {
  if (!n.IsScalar()) fail(n, what + " must be true or false");
  const std::string& s = n.Scalar();
  if (s == "true" || s == "yes" || s == "on") return true;
  if (s == "false" || s == "no" || s == "off") return false;
  fail(n, what + " must be true or false, got '" + s + "'");
}

std::vector<double> YamlReader::numbers(const YAML::Node& n, std::size_t count, const std::string& what) const {
  if (!n.IsSequence() || n.size() != count) fail(n, what + " must be a list of " + std::to_string(count) + " numbers");
  std::vector<double> v;
  for (std::size_t i = 0; i < count; ++i) v.push_back(number(n[i], what + "[" + std::to_string(i) + "]"));
  return v;
}

std::string YamlReader::text(const YAML::Node& n, const std::string& what) const {
  if (!n.IsScalar()) fail(n, what + " must be a string");
  return n.Scalar();
}

Mat3 YamlReader::orientation(const YAML::Node& map, const std::string& where) const {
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

Pose YamlReader::pose(const YAML::Node& n, const std::string& where) const {
  allowKeys(n, {"position", "rpy", "quaternion"}, where);
  Pose p;
  const auto xyz = numbers(required(n, "position", where), 3, where + ".position");
  p.p = Vec3(xyz[0], xyz[1], xyz[2]);
  p.R = orientation(n, where);
  return p;
}

}  // namespace ramo::config
