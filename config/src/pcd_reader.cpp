// PCD reader (see pcd_reader.hpp). The header grammar follows PCL's pcd_io.cpp: one
// keyword per line in the order VERSION FIELDS SIZE TYPE COUNT WIDTH HEIGHT VIEWPOINT
// POINTS DATA (COUNT and VIEWPOINT optional), '#' comments.
#include "ramo/config/pcd_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "ramo/config/file_check.hpp"

namespace ramo::config {
namespace {

struct Field {
  std::string name;
  int size = 0;
  char type = 0;
  int count = 1;
  std::size_t offset = 0;  // byte offset in a binary record
  int value_index = 0;     // first value index in an ascii line
};

std::vector<std::string> tokens(std::string_view line) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
    if (j > i) out.emplace_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

long toInt(const std::string& s, const std::string& name, int line, const char* what) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || errno != 0) throw ConfigError(name, line, std::string(what) + ": '" + s + "' is not an integer");
  return v;
}

double toDouble(const std::string& s, const std::string& name, int line, const char* what) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0') throw ConfigError(name, line, std::string(what) + ": '" + s + "' is not a number");
  return v;
}

// LZF decompression (liblzf's format, as PCL's binary_compressed uses it).
bool lzfDecompress(const unsigned char* in, std::size_t in_len, unsigned char* out, std::size_t out_len) {
  std::size_t ip = 0, op = 0;
  while (ip < in_len) {
    unsigned ctrl = in[ip++];
    if (ctrl < 32) {  // literal run of ctrl + 1 bytes
      const std::size_t n = ctrl + 1u;
      if (ip + n > in_len || op + n > out_len) return false;
      std::memcpy(out + op, in + ip, n);
      ip += n;
      op += n;
    } else {  // back reference
      std::size_t len = ctrl >> 5;
      if (len == 7) {
        if (ip >= in_len) return false;
        len += in[ip++];
      }
      if (ip >= in_len) return false;
      const std::size_t back = ((ctrl & 0x1fu) << 8) + in[ip++] + 1u;
      len += 2;
      if (back > op || op + len > out_len) return false;
      for (std::size_t k = 0; k < len; ++k, ++op) out[op] = out[op - back];
    }
  }
  return op == out_len;
}

double readValue(const unsigned char* p, int size) {
  if (size == 4) {
    float f;
    std::memcpy(&f, p, 4);
    return static_cast<double>(f);
  }
  double d;
  std::memcpy(&d, p, 8);
  return d;
}

// PCL sizes binary files by page, so they may end in zero bytes after the data.
bool allZero(const unsigned char* p, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i)
    if (p[i] != 0) return false;
  return true;
}

// Plausibility (docs/collision.md, "Plausible values"): no sensor of a robot cell reports a point
// 1 km away; such a value is a unit error or garbage bytes. NaN/Inf stay PCL's "no return".
constexpr double kMaxCoordinate = 1000.0;  // m

void addPoint(PointCloudData& out, double x, double y, double z, const std::string& name, int line, const char* kind,
              std::size_t index) {
  for (const double v : {x, y, z}) {
    if (std::isfinite(v) && std::abs(v) > kMaxCoordinate) {
      throw ConfigError(name, line, std::string(kind) + " " + std::to_string(index) + ": coordinate " + std::to_string(v) + " m is outside the plausible range [-1000, 1000] m "
                                    "of a point cloud in a robot cell");
    }
  }
  if (std::isfinite(x) && std::isfinite(y) && std::isfinite(z)) {
    out.points.emplace_back(x, y, z);
  } else {
    ++out.skipped;
  }
}

}  // namespace

PointCloudData parsePcd(std::string_view bytes, const std::string& name) {
  PointCloudData out;
  std::vector<Field> fields;
  long points = -1;
  bool have_size = false, have_type = false, have_count = false, have_width = false, have_height = false;
  std::size_t pos = 0;
  int line_no = 0;
  int data_line = 0;
  bool saw_keyword = false;
  // Header.
  while (true) {
    if (pos >= bytes.size()) throw ConfigError(name, line_no, "end of file before the DATA line: not a complete PCD header");
    std::size_t eol = bytes.find('\n', pos);
    if (eol == std::string_view::npos) eol = bytes.size();
    const std::string_view line = bytes.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_no;
    const auto t = tokens(line);
    if (t.empty() || t[0][0] == '#') continue;
    const std::string& key = t[0];
    const auto expectFields = [&](const char* k) {
      if (fields.empty()) throw ConfigError(name, line_no, std::string(k) + " before FIELDS");
      if (t.size() - 1 != fields.size())
        throw ConfigError(name, line_no, std::string(k) + " has " + std::to_string(t.size() - 1) + " entries but FIELDS has " +
                                             std::to_string(fields.size()));
    };
    if (key == "VERSION") {
      if (t.size() != 2 || (t[1] != "0.7" && t[1] != ".7" && t[1] != "0.6" && t[1] != ".6"))
        throw ConfigError(name, line_no, "unsupported PCD VERSION (expected 0.7 or 0.6)");
    } else if (key == "FIELDS" || key == "COLUMNS") {
      if (t.size() < 2) throw ConfigError(name, line_no, "FIELDS lists no field");
      fields.clear();
      for (std::size_t i = 1; i < t.size(); ++i) fields.push_back(Field{t[i], 0, 0, 1, 0, 0});
    } else if (key == "SIZE") {
      expectFields("SIZE");
      for (std::size_t i = 1; i < t.size(); ++i) {
        const long s = toInt(t[i], name, line_no, "SIZE");
        if (s != 1 && s != 2 && s != 4 && s != 8) throw ConfigError(name, line_no, "SIZE " + t[i] + " is not 1, 2, 4 or 8");
        fields[i - 1].size = static_cast<int>(s);
      }
      have_size = true;
    } else if (key == "TYPE") {
      expectFields("TYPE");
      for (std::size_t i = 1; i < t.size(); ++i) {
        if (t[i].size() != 1 || std::strchr("FIU", t[i][0]) == nullptr)
          throw ConfigError(name, line_no, "TYPE " + t[i] + " is not F, I or U");
        fields[i - 1].type = t[i][0];
      }
      have_type = true;
    } else if (key == "COUNT") {
      expectFields("COUNT");
      for (std::size_t i = 1; i < t.size(); ++i) {
        const long c = toInt(t[i], name, line_no, "COUNT");
        if (c < 1 || c > 1'000'000) throw ConfigError(name, line_no, "COUNT " + t[i] + " out of range");
        fields[i - 1].count = static_cast<int>(c);
      }
      have_count = true;
    } else if (key == "WIDTH") {
      if (t.size() != 2) throw ConfigError(name, line_no, "WIDTH needs one value");
      const long w = toInt(t[1], name, line_no, "WIDTH");
      if (w < 0 || w > 100'000'000) throw ConfigError(name, line_no, "WIDTH out of range");
      out.width = static_cast<int>(w);
      have_width = true;
    } else if (key == "HEIGHT") {
      if (t.size() != 2) throw ConfigError(name, line_no, "HEIGHT needs one value");
      const long h = toInt(t[1], name, line_no, "HEIGHT");
      if (h < 1 || h > 100'000'000) throw ConfigError(name, line_no, "HEIGHT out of range");
      out.height = static_cast<int>(h);
      have_height = true;
    } else if (key == "VIEWPOINT") {
      if (t.size() != 8) throw ConfigError(name, line_no, "VIEWPOINT needs 7 values: tx ty tz qw qx qy qz");
      double v[7];
      for (std::size_t i = 0; i < 7; ++i) v[i] = toDouble(t[i + 1], name, line_no, "VIEWPOINT");
      Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
      if (!(q.norm() > 1e-9)) throw ConfigError(name, line_no, "VIEWPOINT quaternion is zero");
      out.viewpoint.R = q.normalized().toRotationMatrix();
      out.viewpoint.p = Vec3(v[0], v[1], v[2]);
    } else if (key == "POINTS") {
      if (t.size() != 2) throw ConfigError(name, line_no, "POINTS needs one value");
      points = toInt(t[1], name, line_no, "POINTS");
      if (points < 0) throw ConfigError(name, line_no, "POINTS is negative");
    } else if (key == "DATA") {
      if (t.size() != 2) throw ConfigError(name, line_no, "DATA needs one of ascii, binary, binary_compressed");
      out.data = t[1];
      data_line = line_no;
      break;
    } else {
      throw ConfigError(name, line_no,
                        saw_keyword ? "unknown PCD header keyword '" + key + "'"
                                    : "not a PCD file (expected a '# .PCD' comment or VERSION/FIELDS, found '" + key + "')");
    }
    saw_keyword = true;
  }
  (void)have_count;
  if (fields.empty()) throw ConfigError(name, data_line, "PCD header has no FIELDS line");
  if (!have_size || !have_type) throw ConfigError(name, data_line, "PCD header lacks SIZE or TYPE");
  if (!have_width) throw ConfigError(name, data_line, "PCD header lacks WIDTH");
  if (!have_height) out.height = 1;
  const long wh = static_cast<long>(out.width) * out.height;
  if (points < 0) points = wh;
  if (points != wh)
    throw ConfigError(name, data_line, "header disagrees with itself: POINTS " + std::to_string(points) + " but WIDTH x HEIGHT = " +
                                           std::to_string(wh));
  std::size_t record = 0;
  int values = 0;
  int ix = -1, iy = -1, iz = -1;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    Field& f = fields[i];
    if (f.size == 0 || f.type == 0) throw ConfigError(name, data_line, "field '" + f.name + "' lacks SIZE or TYPE");
    if (f.type == 'F' && f.size != 4 && f.size != 8) throw ConfigError(name, data_line, "float field '" + f.name + "' has SIZE " + std::to_string(f.size));
    f.offset = record;
    f.value_index = values;
    record += static_cast<std::size_t>(f.size) * static_cast<std::size_t>(f.count);
    values += f.count;
    int* slot = f.name == "x" ? &ix : f.name == "y" ? &iy : f.name == "z" ? &iz : nullptr;
    if (slot != nullptr) {
      if (*slot >= 0) throw ConfigError(name, data_line, "field '" + f.name + "' appears twice");
      if (f.type != 'F' || f.count != 1) throw ConfigError(name, data_line, "field '" + f.name + "' must be TYPE F with COUNT 1");
      *slot = static_cast<int>(i);
    }
  }
  if (record > (std::size_t{1} << 20)) throw ConfigError(name, data_line, "a point record of " + std::to_string(record) + " bytes is larger than 1 MiB");
  if (points > 1'000'000'000L) throw ConfigError(name, data_line, "POINTS " + std::to_string(points) + " is more than 10^9");
  if (ix < 0 || iy < 0 || iz < 0) throw ConfigError(name, data_line, "PCD fields lack x, y or z (this reader needs all three)");
  const Field& fx = fields[static_cast<std::size_t>(ix)];
  const Field& fy = fields[static_cast<std::size_t>(iy)];
  const Field& fz = fields[static_cast<std::size_t>(iz)];
  const auto n = static_cast<std::size_t>(points);
  out.points.reserve(std::min(n, bytes.size()));  // never more than the file can hold

  if (out.data == "ascii") {
    std::size_t read = 0;
    int ln = line_no;
    while (pos < bytes.size()) {
      std::size_t eol = bytes.find('\n', pos);
      if (eol == std::string_view::npos) eol = bytes.size();
      const std::string_view line = bytes.substr(pos, eol - pos);
      pos = eol + 1;
      ++ln;
      const auto t = tokens(line);
      if (t.empty()) continue;
      if (read == n) throw ConfigError(name, ln, "more data lines than POINTS " + std::to_string(points));
      if (t.size() != static_cast<std::size_t>(values))
        throw ConfigError(name, ln, "data line has " + std::to_string(t.size()) + " values, the header says " + std::to_string(values));
      const auto val = [&](const Field& f) {
        const double v = toDouble(t[static_cast<std::size_t>(f.value_index)], name, ln, f.name.c_str());
        if (f.size == 4 && std::isfinite(v) && std::abs(v) > static_cast<double>(std::numeric_limits<float>::max())) {
          throw ConfigError(name, ln, "field '" + f.name + "': " + t[static_cast<std::size_t>(f.value_index)] +
                                          " does not fit the declared float32 (SIZE 4, at most 3.4e38)");
        }
        return v;
      };
      addPoint(out, val(fx), val(fy), val(fz), name, ln, "point", read);
      ++read;
    }
    if (read != n)
      throw ConfigError(name, ln, "file ends after " + std::to_string(read) + " data lines, the header says POINTS " + std::to_string(points));
    return out;
  }

  const auto* raw = reinterpret_cast<const unsigned char*>(bytes.data()) + std::min(pos, bytes.size());
  const std::size_t avail = pos < bytes.size() ? bytes.size() - pos : 0;
  if (out.data == "binary") {
    if (avail < n * record)
      throw ConfigError(name, data_line, "binary data has " + std::to_string(avail) + " bytes, the header needs " +
                                             std::to_string(n * record) + " (" + std::to_string(points) + " x " + std::to_string(record) + ")");
    if (!allZero(raw + n * record, avail - n * record))
      throw ConfigError(name, data_line, "binary data has " + std::to_string(avail - n * record) +
                                             " bytes more than the header describes (PCL pads only with zeros)");
    for (std::size_t i = 0; i < n; ++i) {
      const unsigned char* r = raw + i * record;
      addPoint(out, readValue(r + fx.offset, fx.size), readValue(r + fy.offset, fy.size), readValue(r + fz.offset, fz.size), name,
               data_line, "binary point", i);
    }
    return out;
  }
  if (out.data == "binary_compressed") {
    if (avail < 8) throw ConfigError(name, data_line, "binary_compressed data lacks its 8-byte size header");
    std::uint32_t csize = 0, usize = 0;
    std::memcpy(&csize, raw, 4);
    std::memcpy(&usize, raw + 4, 4);
    if (usize != n * record)
      throw ConfigError(name, data_line, "binary_compressed uncompressed size " + std::to_string(usize) + " but the header needs " +
                                             std::to_string(n * record));
    if (usize > 256u * static_cast<std::size_t>(csize) + 64u)
      throw ConfigError(name, data_line, "binary_compressed sizes are impossible for LZF (" + std::to_string(csize) + " -> " +
                                             std::to_string(usize) + " bytes)");
    if (csize > avail - 8) throw ConfigError(name, data_line, "binary_compressed data is truncated (" + std::to_string(csize) + " bytes announced)");
    if (!allZero(raw + 8 + csize, avail - 8 - csize))
      throw ConfigError(name, data_line, "binary_compressed data has bytes after the compressed block (PCL pads only with zeros)");
    std::vector<unsigned char> buf(usize);
    if (usize > 0 && !lzfDecompress(raw + 8, csize, buf.data(), usize))
      throw ConfigError(name, data_line, "binary_compressed data is corrupt (LZF decompression failed)");
    // Decompressed layout is per field: all points' values of field 0, then field 1, ...
    const auto col = [&](const Field& f, std::size_t i) {
      return readValue(buf.data() + f.offset * n + i * static_cast<std::size_t>(f.size), f.size);
    };
    for (std::size_t i = 0; i < n; ++i) {
      addPoint(out, col(fx, i), col(fy, i), col(fz, i), name, data_line, "binary_compressed point", i);
    }
    return out;
  }
  throw ConfigError(name, data_line, "DATA '" + out.data + "' is not ascii, binary or binary_compressed");
}

PointCloudData loadPcd(const std::string& path) {
  return parsePcd(readInputFile(path, "point cloud file"), path);
}

}  // namespace ramo::config
