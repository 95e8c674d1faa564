#pragma once
/// PCD (Point Cloud Library) reader: VERSION 0.7 (and .7 / 0.6 headers), DATA ascii,
/// binary and binary_compressed (LZF), any fields, x y z required (TYPE F, SIZE 4 or 8),
/// organised (HEIGHT > 1) or not, as PCL writes them. Points with a NaN or infinite
/// coordinate are skipped and counted. Start-up code: throws ConfigError(file, line, what)
/// for a file that is not PCD or whose header and data disagree.

#include <string>
#include <string_view>
#include <vector>

#include "ramo/config/error.hpp"
#include "ramo/core/so3.hpp"

namespace ramo::config {

struct PointCloudData {
  std::vector<Vec3> points;  ///< finite points, file order (m, sensor frame)
  int skipped = 0;           ///< points dropped for a NaN/Inf coordinate
  int width = 0;             ///< header WIDTH
  int height = 0;            ///< header HEIGHT (> 1: organised)
  std::string data;          ///< "ascii", "binary" or "binary_compressed"
  Pose viewpoint;            ///< header VIEWPOINT (sensor pose; not applied to the points)
};

/// Reads a PCD file.
[[nodiscard]] PointCloudData loadPcd(const std::string& path);

/// Parses PCD bytes; `name` is used in error messages (the file name).
[[nodiscard]] PointCloudData parsePcd(std::string_view bytes, const std::string& name);

}  // namespace ramo::config
