#pragma once
/// Demonstration files for `ramo learn` (offline; allocates and throws).
///
/// CSV, one sample per row, a header naming the columns. The header must contain t, x, y
/// and z (s, m; any order, case-insensitive, surrounding spaces and quotes ignored); every
/// other column (e.g. a quaternion qx,qy,qz,qw) is ignored. Blank lines and lines whose
/// first non-blank character is '#' are skipped. Every bad input throws LearnError with
/// the file and the 1-based line: no header, a missing or duplicated t/x/y/z column, a row
/// with a different number of cells than the header, a non-numeric, NaN or Inf value in
/// t/x/y/z, time not strictly increasing, fewer than 2 samples, a zero-length path.

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "ramo/core/so3.hpp"

namespace ramo::learn {

/// Bad demonstration or learning input: "file:line: what" (line 0 = the whole file,
/// empty file = not about one file).
class LearnError : public std::runtime_error {
 public:
  LearnError(std::string file, int line, const std::string& what)
      : std::runtime_error(format(file, line, what)), file_(std::move(file)), line_(line) {}
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] int line() const { return line_; }

 private:
  static std::string format(const std::string& file, int line, const std::string& what) {
    if (file.empty()) return what;
    return line > 0 ? file + ":" + std::to_string(line) + ": " + what : file + ": " + what;
  }
  std::string file_;
  int line_;
};

/// One demonstration as read from its file.
struct Demonstration {
  std::string file;          ///< path it was read from (or the name given to parse)
  std::vector<double> t;     ///< time stamps, s, strictly increasing
  std::vector<Vec3> p;       ///< positions, m
  std::vector<int> lines;    ///< 1-based line of each sample in the file
  int header_line = 0;       ///< 1-based line of the header
};

/// Reads and checks one CSV demonstration file. Throws LearnError.
Demonstration readDemonstrationCsv(const std::string& path);

/// Parses CSV text; `name` is used in error messages. Throws LearnError.
Demonstration parseDemonstrationCsv(std::string_view text, const std::string& name);

}  // namespace ramo::learn
