// ramo cloud FILE.pcd [--nearest x,y,z]
// Prints what the controller will see of a point cloud, as JSON:
// {"points":n,"skipped":k,"min":[x,y,z],"max":[x,y,z]} and, with --nearest,
// "nearest":[x,y,z],"distance":d (m, from the given point to the nearest cloud point,
// found with the controller's own index).
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "ramo/config/pcd_reader.hpp"
#include "ramo/core/collision/cloud_index.hpp"
#include "ramo/core/dims.hpp"

namespace ramo::cli {
namespace {

constexpr int kCapacity = SuctionDims::kCloudCapacity;

struct CloudOptions {
  std::string file;
  std::vector<double> nearest;
};

nlohmann::ordered_json vec(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

int runCloud(const CloudOptions& o) {
  if (!o.nearest.empty()) {
    if (o.nearest.size() != 3) {
      std::cerr << "ramo cloud: --nearest needs three values x,y,z (m), got " << o.nearest.size() << "\n";
      return kExitBadInput;
    }
    for (double v : o.nearest) {
      if (!std::isfinite(v)) {
        std::cerr << "ramo cloud: --nearest values must be finite\n";
        return kExitBadInput;
      }
    }
  }
  const config::PointCloudData cloud = config::loadPcd(o.file);
  auto index = std::make_unique<collision::CloudIndex<kCapacity>>();
  if (cloud.points.size() > static_cast<std::size_t>(kCapacity) ||
      index->build(cloud.points.data(), static_cast<int>(cloud.points.size())) != collision::CloudBuildStatus::kOk) {
    std::cerr << "ramo cloud: " << o.file << ": " << cloud.points.size() << " finite points, more than the controller's index holds ("
              << kCapacity << ")\n";
    return kExitBadInput;
  }
  nlohmann::ordered_json out;
  out["points"] = index->size();
  out["skipped"] = cloud.skipped;
  if (index->size() > 0) {
    out["min"] = vec(index->boundsMin());
    out["max"] = vec(index->boundsMax());
  } else {
    out["min"] = nullptr;
    out["max"] = nullptr;
  }
  if (!o.nearest.empty()) {
    const Vec3 c(o.nearest[0], o.nearest[1], o.nearest[2]);
    Vec3 p;
    double d2 = 0.0;
    if (index->nearest(c, std::numeric_limits<double>::max(), p, d2)) {
      out["nearest"] = vec(p);
      out["distance"] = std::sqrt(d2);
    } else {
      out["nearest"] = nullptr;
      out["distance"] = nullptr;
    }
  }
  std::cout << out.dump() << "\n";
  return kExitOk;
}

void addCloudCommand(CLI::App& app, Runner& run) {
  auto opts = std::make_shared<CloudOptions>();
  CLI::App* cmd = app.add_subcommand("cloud", "summary of a PCD point cloud and its nearest point to x,y,z, as JSON");
  cmd->add_option("file", opts->file, "point cloud (.pcd: ascii, binary or binary_compressed)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--nearest", opts->nearest, "query point x,y,z (m)")->delimiter(',');
  cmd->callback([&run, opts] { run = [opts] { return runCloud(*opts); }; });
}

const CommandRegistrar kRegisterCloud(addCloudCommand);

}  // namespace
}  // namespace ramo::cli
