#pragma once
/// Shared YAML reading for every loader of config/: typed access with file:line errors.
/// Not a public header of ramo::config (issue 20: yaml-cpp stays out of config/include, which
/// the firmware's translation units include): the loaders outside config that read YAML
/// (firmware's session manifest, host-sim's scenarios and campaigns) link ramo::config_yaml.
/// Numbers may be written as plain decimals or as k*pi/m ("pi", "-pi/2", "3*pi/4").

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "ramo/config/error.hpp"
#include "ramo/core/so3.hpp"

namespace ramo::config {

inline constexpr double kPi = 3.14159265358979323846;

/// 1-based line of a node, 0 when unknown.
[[nodiscard]] int lineOf(const YAML::Node& n);
/// "a, b, c".
[[nodiscard]] std::string join(const std::vector<std::string>& v);
/// Parses "1.5", "pi", "-pi/2", "0.25*pi", "3*pi/4". False if it is not a number.
[[nodiscard]] bool parseNumber(std::string s, double& out);
/// "<what> = <value> is outside the plausible range [lo, hi]: <why>" (every loader's wording).
[[nodiscard]] std::string outOfRange(const std::string& what, double value, double lo, double hi, const std::string& why);
/// Reads and parses a YAML file; a syntax error becomes ConfigError with its line.
[[nodiscard]] YAML::Node loadYamlFile(const std::string& path);

/// Typed accessors that throw ConfigError(file, line of the node, what).
class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const;
  /// map[key], which must exist and not be null.
  [[nodiscard]] YAML::Node required(const YAML::Node& map, const std::string& key, const std::string& where) const;
  /// Every key of `map` is one of `keys`, none twice.
  void allowKeys(const YAML::Node& map, const std::vector<std::string>& keys, const std::string& where) const;
  [[nodiscard]] double number(const YAML::Node& n, const std::string& what) const;
  [[nodiscard]] double positive(const YAML::Node& n, const std::string& what) const;
  [[nodiscard]] double nonNegative(const YAML::Node& n, const std::string& what) const;
  /// A number in [lo, hi]: the plausibility limits documented with each format (docs/*-format.md).
  /// `what` names the key and its unit; `why` says what a real cell can have (in the error).
  [[nodiscard]] double within(const YAML::Node& n, const std::string& what, double lo, double hi,
                              const std::string& why) const;
  /// Each of `v` (read from `n`) in [lo, hi]; the error names the first one outside.
  void allWithin(const YAML::Node& n, const std::vector<double>& v, const std::string& what, double lo, double hi,
                 const std::string& why) const;
  [[nodiscard]] int integer(const YAML::Node& n, const std::string& what) const;
  [[nodiscard]] bool boolean(const YAML::Node& n, const std::string& what) const;
  [[nodiscard]] std::vector<double> numbers(const YAML::Node& n, std::size_t count, const std::string& what) const;
  [[nodiscard]] std::string text(const YAML::Node& n, const std::string& what) const;
  /// `rpy: [r, p, y]` (rad, URDF convention) or `quaternion: {w, x, y, z}`; identity if neither.
  [[nodiscard]] Mat3 orientation(const YAML::Node& map, const std::string& where) const;
  /// `{position: [x, y, z], rpy | quaternion}`.
  [[nodiscard]] Pose pose(const YAML::Node& n, const std::string& where) const;
  [[nodiscard]] const std::string& file() const { return file_; }

 private:
  std::string file_;
};

}  // namespace ramo::config
