#pragma once
// What a simulator run reports besides its signals: the expectations checked, metrics.json,
// the scene part of report_data.json (docs/report-data.md), and the files written at the
// end (internal to ramo::sim; the cycle loop stays in simulator.cpp).

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ramo/sim/scenario.hpp"
#include "ramo/sim/scene.hpp"
#include "ramo/sim/simulator.hpp"

namespace ramo::sim {

using Json = nlohmann::json;

[[nodiscard]] Json poseJson(const Pose& p);  ///< [x, y, z, qw, qx, qy, qz]
[[nodiscard]] Json vec3Json(const Vec3& v);
[[nodiscard]] Json numOrNull(double v);  ///< null for inf and NaN (JSON has neither)
[[nodiscard]] Json shapeSize(const Shape& s);
[[nodiscard]] Json solidJson(const Shape& s, const Pose& p, const std::string& name);

/// The fault reasons set in `faults` (fwFaultText) appended to `out`; returns them joined by ", ".
std::string faultList(std::uint32_t faults, std::vector<std::string>& out);

/// Fills res.unmet (one line per expectation not met) and res.expected_met from the run's
/// results already in `res`. `safe_stopped`: the supervisor ended in Stopped with a fault.
void checkExpectations(const Expected& ex, bool safe_stopped, const std::string& fault_text, SimResult& res);

/// metrics.json (docs/report-data.md "metrics"); `overruns` from the cycle statistics.
[[nodiscard]] Json metricsJson(const SimResult& res, std::uint64_t overruns);
/// The scenario's expectations as report_data.json carries them.
/// metrics.json's self_filter: the filter against ground truth (null without a filter).
[[nodiscard]] Json selfFilterJson(const SimResult::SelfFilterTruth& f);
[[nodiscard]] Json expectedJson(const Expected& ex);
/// report_data.json's "scene" without "manifold": the object at `object_world`, the
/// scenario's solids and the first cloud (at most ~20000 points, 10 um grid).
[[nodiscard]] Json sceneJson(const Scenario& sc, const Shape& object_shape, const Pose& object_world,
                             const std::vector<Vec3>& first_cloud);

/// Writes metrics.json, report_data.json and report.html into `dir` (ends with '/').
/// Throws config::ConfigError naming the file that could not be written.
void writeRunFiles(const std::string& dir, const SimResult& res);

}  // namespace ramo::sim
