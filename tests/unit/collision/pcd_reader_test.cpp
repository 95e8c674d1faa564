// PCD reader: good files (ascii, binary, binary_compressed, organised, extra fields, NaN)
// and bad ones (not PCD, header/data disagreement), with file:line in the message.
#include "ramo/config/pcd_reader.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include "../../support/robots.hpp"

namespace ramo::config {
namespace {

using ::testing::HasSubstr;

std::string header(const std::string& fields, const std::string& size, const std::string& type, int w, int h,
                   const std::string& data, const std::string& count = "") {
  std::string s = "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " + size + "\nTYPE " + type + "\n";
  if (!count.empty()) s += "COUNT " + count + "\n";
  s += "WIDTH " + std::to_string(w) + "\nHEIGHT " + std::to_string(h) + "\nVIEWPOINT 0.1 0 0 1 0 0 0\nPOINTS " +
       std::to_string(w * h) + "\nDATA " + data + "\n";
  return s;
}

template <class T>
void put(std::string& s, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  s.append(b, sizeof(T));
}

std::string errorOf(const std::string& bytes) {
  try {
    (void)parsePcd(bytes, "t.pcd");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(PcdReader, AsciiWithExtraFieldsCountsAndNan) {
  const std::string f = header("x y z intensity normal", "4 4 4 4 4", "F F F U F", 4, 1, "ascii", "1 1 1 1 3") +
                        "1 2 3 7 0 0 1\n"
                        "nan nan nan 0 0 0 0\n"
                        "0.5 -0.25 1e-3 9 1 0 0\n"
                        "inf 0 0 0 0 0 0\n";
  const PointCloudData c = parsePcd(f, "t.pcd");
  ASSERT_EQ(c.points.size(), 2u);
  EXPECT_EQ(c.skipped, 2);
  EXPECT_EQ(c.points[0], Vec3(1, 2, 3));
  EXPECT_EQ(c.points[1], Vec3(0.5, -0.25, 1e-3));
  EXPECT_EQ(c.width, 4);
  EXPECT_EQ(c.height, 1);
  EXPECT_EQ(c.data, "ascii");
  EXPECT_DOUBLE_EQ(c.viewpoint.p.x(), 0.1);
}

TEST(PcdReader, FieldOrderAndDoublesInBinary) {
  // Organised 2 x 2, fields z rgb y x with x/y/z as doubles: order must not matter.
  std::string f = header("z rgb y x", "8 4 8 8", "F F F F", 2, 2, "binary");
  const double nan = std::nan("");
  const double pts[4][3] = {{1, 2, 3}, {nan, nan, nan}, {-1, 0.5, 2}, {4, 5, 6}};
  for (const auto& p : pts) {
    put(f, p[2]);
    put(f, 0.0f);
    put(f, p[1]);
    put(f, p[0]);
  }
  const PointCloudData c = parsePcd(f, "t.pcd");
  ASSERT_EQ(c.points.size(), 3u);
  EXPECT_EQ(c.skipped, 1);
  EXPECT_EQ(c.height, 2);
  EXPECT_EQ(c.points[1], Vec3(-1, 0.5, 2));
  EXPECT_EQ(errorOf(f + "x"), "t.pcd:10: binary data has 1 bytes more than the header describes (PCL pads only with zeros)");
  EXPECT_EQ(parsePcd(f + std::string(100, '\0'), "t.pcd").points.size(), 3u);  // PCL's zero padding
  EXPECT_THAT(errorOf(f.substr(0, f.size() - 3)), HasSubstr("t.pcd:10: binary data has"));
}

TEST(PcdReader, BinaryCompressedLzf) {
  // 3 points of x y z float, column layout xxx yyy zzz = 36 bytes; LZF: one literal of
  // 4 bytes (x0 = 1.0f), a back reference copying it twice (8 bytes: x1 = x2 = 1.0f), then
  // a literal run of the remaining 24 bytes.
  std::string cols;
  for (float v : {1.0f, 1.0f, 1.0f, 2.0f, 3.0f, 4.0f, -1.0f, -2.0f, -3.0f}) put(cols, v);
  std::string lzf;
  lzf += static_cast<char>(3);
  lzf.append(cols, 0, 4);
  lzf += static_cast<char>((6 << 5) | 0);  // length 6 + 2 = 8, offset (0 << 8 | 3) + 1 = 4
  lzf += static_cast<char>(3);
  lzf += static_cast<char>(23);
  lzf.append(cols, 12, 24);
  std::string f = header("x y z", "4 4 4", "F F F", 3, 1, "binary_compressed");
  put(f, static_cast<std::uint32_t>(lzf.size()));
  put(f, static_cast<std::uint32_t>(36));
  f += lzf;
  const PointCloudData c = parsePcd(f, "t.pcd");
  ASSERT_EQ(c.points.size(), 3u);
  EXPECT_EQ(c.points[0], Vec3(1, 2, -1));
  EXPECT_EQ(c.points[2], Vec3(1, 4, -3));
  std::string bad = f;
  bad[bad.size() - 30] = static_cast<char>(0xff);  // corrupt a control byte
  EXPECT_THAT(errorOf(bad.substr(0, f.size() - 1)), HasSubstr("binary_compressed"));
}

TEST(PcdReader, RejectsNonPcdAndDisagreements) {
  EXPECT_EQ(errorOf(""), "t.pcd: end of file before the DATA line: not a complete PCD header");
  EXPECT_THAT(errorOf("\x89PNG\r\n\x1a\n"), HasSubstr("t.pcd:1: not a PCD file"));
  EXPECT_THAT(errorOf("ply\nformat ascii 1.0\n"), HasSubstr("t.pcd:1: not a PCD file"));
  const std::string good = header("x y z", "4 4 4", "F F F", 2, 1, "ascii");
  EXPECT_EQ(errorOf(good + "1 2 3\n"), "t.pcd:11: file ends after 1 data lines, the header says POINTS 2");
  EXPECT_EQ(errorOf(good + "1 2 3\n4 5 6\n7 8 9\n"), "t.pcd:13: more data lines than POINTS 2");
  EXPECT_EQ(errorOf(good + "1 2 3\n4 5\n"), "t.pcd:12: data line has 2 values, the header says 3");
  EXPECT_EQ(errorOf(good + "1 2 3\n4 x 6\n"), "t.pcd:12: y: 'x' is not a number");
  EXPECT_THAT(errorOf(header("x y", "4 4", "F F", 1, 1, "ascii") + "1 2\n"), HasSubstr("lack x, y or z"));
  EXPECT_THAT(errorOf(header("x y z", "4 4", "F F F", 1, 1, "ascii")), HasSubstr("t.pcd:4: SIZE has 2 entries but FIELDS has 3"));
  EXPECT_THAT(errorOf(header("x y z", "4 4 4", "F F U", 1, 1, "ascii")), HasSubstr("must be TYPE F"));
  EXPECT_THAT(errorOf(header("x y z", "4 4 4", "F F F", 1, 1, "lzma")), HasSubstr("DATA 'lzma'"));
  std::string wrong_points = header("x y z", "4 4 4", "F F F", 2, 1, "ascii");
  wrong_points.replace(wrong_points.find("POINTS 2"), 8, "POINTS 3");
  EXPECT_EQ(errorOf(wrong_points), "t.pcd:10: header disagrees with itself: POINTS 3 but WIDTH x HEIGHT = 2");
  std::string compressed = header("x y z", "4 4 4", "F F F", 2, 1, "binary_compressed");
  put(compressed, std::uint32_t{4});
  put(compressed, std::uint32_t{12});
  EXPECT_THAT(errorOf(compressed + "abcd"), HasSubstr("uncompressed size 12 but the header needs 24"));
  EXPECT_THROW((void)loadPcd("/nonexistent/x.pcd"), ConfigError);
}

// Files written by PCL 1.13 (pcl_convert_pcd_ascii_binary from organised_ascii.pcd, which
// has 12 NaN points): all encodings give the same points.
TEST(PcdReader, FilesWrittenByPcl) {
  const auto load = [](const char* f) { return loadPcd(test::sourcePath(std::string("tests/unit/collision/data/") + f)); };
  const PointCloudData a = load("organised_ascii.pcd");
  ASSERT_EQ(a.points.size(), 188u);
  EXPECT_EQ(a.skipped, 12);
  EXPECT_EQ(a.height, 10);
  for (const char* f : {"pcl_ascii.pcd", "pcl_binary.pcd", "pcl_binary_compressed.pcd"}) {
    const PointCloudData b = load(f);
    ASSERT_EQ(b.points.size(), a.points.size()) << f;
    EXPECT_EQ(b.skipped, 12) << f;
    for (std::size_t i = 0; i < a.points.size(); ++i) {
      // ascii holds 6 decimals, binary the float nearest to them.
      ASSERT_NEAR((b.points[i] - a.points[i]).norm(), 0.0, 2e-6) << f << " point " << i;
    }
  }
  EXPECT_EQ(load("pcl_binary.pcd").points, load("pcl_binary_compressed.pcd").points);
}

TEST(PcdReader, ShippedBinClutterCloud) {
  const PointCloudData c = loadPcd(test::sourcePath("config/clouds/bin_clutter.pcd"));
  EXPECT_EQ(c.width, 256);
  EXPECT_EQ(c.height, 192);
  EXPECT_EQ(c.data, "binary");
  EXPECT_EQ(static_cast<int>(c.points.size()) + c.skipped, 256 * 192);
  EXPECT_GT(c.skipped, 0);
  EXPECT_GT(c.points.size(), 30000u);
  for (const Vec3& p : c.points) {
    ASSERT_GT(p.z(), -0.03);
    ASSERT_LT(p.z(), 0.40);
  }
}

}  // namespace
}  // namespace ramo::config
