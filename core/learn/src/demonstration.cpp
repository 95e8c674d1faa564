#include "ramo/learn/demonstration.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace ramo::learn {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::string_view unquote(std::string_view s) {
  s = trim(s);
  if (s.size() >= 2 && ((s.front() == '"' && s.back() == '"') || (s.front() == '\'' && s.back() == '\''))) {
    s = trim(s.substr(1, s.size() - 2));
  }
  return s;
}

void splitCells(std::string_view line, std::vector<std::string_view>& cells) {
  cells.clear();
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      cells.push_back(line.substr(start));
      return;
    }
    cells.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

constexpr std::array<const char*, 4> kColumns = {"t", "x", "y", "z"};

}  // namespace

Demonstration parseDemonstrationCsv(std::string_view text, const std::string& name) {
  Demonstration d;
  d.file = name;
  std::array<int, 4> col{-1, -1, -1, -1};
  std::size_t header_cells = 0;
  std::vector<std::string_view> cells;
  std::size_t pos = 0;
  int line_no = 0;
  bool have_header = false;
  while (pos <= text.size()) {
    const std::size_t nl = text.find('\n', pos);
    const std::string_view raw = text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    pos = (nl == std::string_view::npos) ? text.size() + 1 : nl + 1;
    ++line_no;
    const std::string_view line = trim(raw);
    if (line.empty() || line.front() == '#') continue;
    splitCells(line, cells);
    if (!have_header) {
      have_header = true;
      d.header_line = line_no;
      header_cells = cells.size();
      for (std::size_t c = 0; c < cells.size(); ++c) {
        const std::string key = lower(unquote(cells[c]));
        for (std::size_t k = 0; k < kColumns.size(); ++k) {
          if (key == kColumns[k]) {
            if (col[k] >= 0) throw LearnError(name, line_no, std::string("column '") + kColumns[k] + "' appears twice in the header");
            col[k] = static_cast<int>(c);
          }
        }
      }
      std::string missing;
      for (std::size_t k = 0; k < kColumns.size(); ++k) {
        if (col[k] < 0) missing += (missing.empty() ? "" : ", ") + std::string(kColumns[k]);
      }
      if (!missing.empty()) {
        throw LearnError(name, line_no,
                         "header '" + std::string(line) + "' lacks column(s) " + missing +
                             " (a demonstration needs t, x, y, z: time in s, position in m)");
      }
      continue;
    }
    if (cells.size() != header_cells) {
      throw LearnError(name, line_no,
                       "row has " + std::to_string(cells.size()) + " cells, the header has " + std::to_string(header_cells));
    }
    std::array<double, 4> v{};
    for (std::size_t k = 0; k < kColumns.size(); ++k) {
      const std::string_view cell = unquote(cells[static_cast<std::size_t>(col[k])]);
      std::string_view num = cell;
      if (!num.empty() && num.front() == '+') num.remove_prefix(1);
      const auto [end, ec] = std::from_chars(num.data(), num.data() + num.size(), v[k]);
      if (num.empty() || ec != std::errc() || end != num.data() + num.size()) {
        throw LearnError(name, line_no,
                         std::string("column '") + kColumns[k] + "': '" + std::string(cell) + "' is not a number");
      }
      if (!std::isfinite(v[k])) {
        throw LearnError(name, line_no, std::string("column '") + kColumns[k] + "' is " + std::string(cell) +
                                            " (NaN and Inf are not allowed)");
      }
      // Plausibility (docs/learning.md): a demonstration lies in the robot's cell and lasts
      // less than an hour; 1e308 is a typo that would dominate every eigenvalue.
      const double lim = k == 0 ? 3600.0 : 10.0;
      if (!(std::abs(v[k]) <= lim)) {
        throw LearnError(name, line_no, std::string("column '") + kColumns[k] + "' = " + std::string(cell) +
                                            " is outside the plausible range [-" + (k == 0 ? "3600 s" : "10 m") + ", " +
                                            (k == 0 ? "3600 s" : "10 m") + "] of a demonstration in a robot cell");
      }
    }
    if (!d.t.empty() && !(v[0] > d.t.back())) {
      std::ostringstream os;
      os.precision(17);
      os << "time not increasing: t = " << v[0] << " after t = " << d.t.back() << " on line " << d.lines.back();
      throw LearnError(name, line_no, os.str());
    }
    d.t.push_back(v[0]);
    d.p.emplace_back(v[1], v[2], v[3]);
    d.lines.push_back(line_no);
  }
  if (!have_header) throw LearnError(name, line_no > 0 ? 1 : 0, "no header line (expected a CSV header with t,x,y,z)");
  if (d.t.size() < 2) {
    throw LearnError(name, d.lines.empty() ? d.header_line : d.lines.back(),
                     "only " + std::to_string(d.t.size()) + " sample(s); a demonstration needs at least 2");
  }
  double max_dist = 0.0;
  for (const Vec3& p : d.p) max_dist = std::max(max_dist, (p - d.p.front()).norm());
  if (max_dist < 1e-9) {
    throw LearnError(name, d.lines.front(),
                     "zero-length path: all " + std::to_string(d.p.size()) + " samples are at the position of this row");
  }
  return d;
}

Demonstration readDemonstrationCsv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw LearnError(path, 0, "cannot open demonstration file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parseDemonstrationCsv(ss.str(), path);
}

}  // namespace ramo::learn
