#include "run_outcome.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "ramo/config/error.hpp"
#include "ramo/firmware/supervisor.hpp"
#include "ramo/sim/report.hpp"

namespace ramo::sim {

Json poseJson(const Pose& p) {
  const Eigen::Quaterniond q(p.R);
  return Json::array({p.p.x(), p.p.y(), p.p.z(), q.w(), q.x(), q.y(), q.z()});
}
Json vec3Json(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }
Json numOrNull(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }
Json shapeSize(const Shape& s) {
  switch (s.kind) {
    case ShapeKind::kSphere: return Json::array({s.size.x()});
    case ShapeKind::kCylinder: return Json::array({s.size.x(), s.size.y()});
    case ShapeKind::kBox: return vec3Json(s.size);
  }
  return Json::array();
}
Json solidJson(const Shape& s, const Pose& p, const std::string& name) {
  Json j = {{"shape", toString(s.kind)}, {"size", shapeSize(s)}, {"pose", poseJson(p)}};
  if (!name.empty()) j["name"] = name;
  return j;
}

std::string faultList(std::uint32_t faults, std::vector<std::string>& out) {
  std::string all;
  for (int b = 0; b < firmware::fw_fault::kCount; ++b) {
    const std::uint32_t bit = 1u << static_cast<unsigned>(b);
    if ((faults & bit) != 0u) {
      out.emplace_back(firmware::fwFaultText(bit));
      all += (all.empty() ? "" : ", ") + out.back();
    }
  }
  return all;
}

void checkExpectations(const Expected& ex, bool safe_stopped, const std::string& fault_text, SimResult& res) {
  if (ex.outcome == Outcome::kGoalReached) {
    if (!res.goal_reached) {
      res.unmet.push_back("outcome: expected goal_reached, the run ended in " + res.final_state +
                          (res.faults.empty() ? "" : " (faults: " + fault_text + ")"));
    } else if (ex.max_time_s && *res.time_to_goal_s > *ex.max_time_s) {
      res.unmet.push_back("time: goal reached at " + std::to_string(*res.time_to_goal_s) + " s, expected by " +
                          std::to_string(*ex.max_time_s) + " s");
    }
    if (!res.faults.empty() && res.goal_reached) {
      res.unmet.push_back("faults: expected none, got " + fault_text);
    }
  } else {
    if (!safe_stopped) {
      res.unmet.push_back("outcome: expected safe_stop, the run ended in " + res.final_state);
    } else if (ex.max_time_s && *res.time_to_stop_s > *ex.max_time_s) {
      res.unmet.push_back("time: safe stop at " + std::to_string(*res.time_to_stop_s) + " s, expected by " +
                          std::to_string(*ex.max_time_s) + " s");
    }
    for (const std::string& f : ex.faults) {
      if (std::find(res.faults.begin(), res.faults.end(), f) == res.faults.end()) {
        res.unmet.push_back("faults: expected '" + f + "' among the reasons");
      }
    }
  }
  if (!ex.hold_reason.empty() && res.hold_reason != ex.hold_reason) {
    res.unmet.push_back("hold_reason: expected '" + ex.hold_reason + "', got '" + res.hold_reason + "'");
  }
  if (ex.min_clearance_m && !(res.min_clearance_m >= *ex.min_clearance_m)) {
    res.unmet.push_back("min_clearance: " + std::to_string(res.min_clearance_m) + " m, expected >= " +
                        std::to_string(*ex.min_clearance_m) + " m");
  }
  if (ex.min_arm_clearance_m && !res.arm_modelled) {
    res.unmet.push_back("min_arm_clearance: cannot be judged, the arm model is " + res.arm_model);
  } else if (ex.min_arm_clearance_m && !(res.min_arm_clearance_m >= *ex.min_arm_clearance_m)) {
    res.unmet.push_back("min_arm_clearance: " + std::to_string(res.min_arm_clearance_m) + " m (" +
                        (res.min_arm_clearance_link.empty() ? res.arm_model : res.min_arm_clearance_link) + "), expected >= " +
                        std::to_string(*ex.min_arm_clearance_m) + " m");
  }
  res.expected_met = res.unmet.empty();
}

Json metricsJson(const SimResult& res, std::uint64_t overruns) {
  return {
      {"scenario", res.scenario},
      {"goal_reached", res.goal_reached},
      {"time_to_goal_s", res.time_to_goal_s ? Json(*res.time_to_goal_s) : Json(nullptr)},
      {"time_to_stop_s", res.time_to_stop_s ? Json(*res.time_to_stop_s) : Json(nullptr)},
      {"final_position_error_m", res.final_position_error_m},
      {"final_orientation_error_rad", res.final_orientation_error_rad},
      {"min_clearance_m", numOrNull(res.min_clearance_m)},
      {"min_arm_clearance_m", numOrNull(res.min_arm_clearance_m)},
      {"min_arm_clearance_link", res.min_arm_clearance_link},
      {"arm_model", res.arm_model},
      {"max_joint_velocity_ratio", res.max_joint_velocity_ratio},
      {"qp_fallbacks", res.qp_fallbacks},
      {"max_chi_lm", res.max_chi_lm},
      {"stall_events", res.stall_events},
      {"hold_reason", res.hold_reason},
      {"cycles", res.cycles},
      {"max_step_us", res.max_step_us},
      {"faults", res.faults},
      {"final_state", res.final_state},
      {"expected_met", res.expected_met},
      {"unmet", res.unmet},
      {"sim_time_s", res.sim_time_s},
      {"wall_time_s", res.wall_time_s},
      {"real_time_factor", res.real_time_factor},
      {"cpu_time_s", res.cpu_time_s},
      {"main_thread_cpu_s", res.main_thread_cpu_s},
      {"real_time_factor_cpu", res.cpu_time_s > 0.0 ? res.sim_time_s / res.cpu_time_s : 0.0},
      {"skin_frames_sent", res.skin_frames_sent},
      {"min_skin_distance_true_m", numOrNull(res.min_skin_true_m)},
      {"min_skin_distance_controller_m", numOrNull(res.min_skin_controller_m)},
      {"cloud_frames", res.cloud_frames},
      {"cloud_points", res.cloud_points},
      {"self_filter", selfFilterJson(res.self_filter)},
      {"overruns", overruns},
  };
}

Json selfFilterJson(const SimResult::SelfFilterTruth& f) {
  if (!f.active) return nullptr;
  const auto pct = [](std::uint64_t part, std::uint64_t whole) { return whole > 0 ? Json(100.0 * static_cast<double>(part) / static_cast<double>(whole)) : Json(nullptr); };
  return {{"frames", f.frames},
          {"frames_unfiltered", f.frames_unfiltered},
          {"frames_dropped", f.frames_dropped},
          {"robot_points", f.robot_points},
          {"robot_removed", f.robot_removed},
          {"robot_removed_pct", pct(f.robot_removed, f.robot_points)},
          {"object_points", f.object_points},
          {"object_removed", f.object_removed},
          {"object_removed_pct", pct(f.object_removed, f.object_points)},
          {"other_points", f.other_points},
          {"other_removed", f.other_removed},
          {"other_removed_pct", pct(f.other_removed, f.other_points)}};
}

Json expectedJson(const Expected& ex) {
  return {{"outcome", toString(ex.outcome)},
          {"min_clearance_m", ex.min_clearance_m ? Json(*ex.min_clearance_m) : Json(nullptr)},
          {"min_arm_clearance_m", ex.min_arm_clearance_m ? Json(*ex.min_arm_clearance_m) : Json(nullptr)},
          {"max_time_s", ex.max_time_s ? Json(*ex.max_time_s) : Json(nullptr)}};
}

Json sceneJson(const Scenario& sc, const Shape& object_shape, const Pose& object_world,
               const std::vector<Vec3>& first_cloud) {
  Json scene;
  scene["object"] = solidJson(object_shape, object_world, "");
  scene["object"].erase("name");
  scene["boxes"] = Json::array();
  scene["spheres"] = Json::array();
  for (const SceneSolid& so : sc.solids) {
    if (so.shape.kind == ShapeKind::kBox) {
      scene["boxes"].push_back({{"size", shapeSize(so.shape)}, {"pose", poseJson(so.pose)}, {"name", so.name}});
    } else {
      scene["spheres"].push_back(solidJson(so.shape, so.pose, so.name));
    }
  }
  Json cl = Json::array();
  const std::size_t stride = std::max<std::size_t>(1, (first_cloud.size() + 19999) / 20000);
  for (std::size_t i = 0; i < first_cloud.size(); i += stride) {
    const Vec3& p = first_cloud[i];
    cl.push_back(Json::array({std::round(p.x() * 1e5) / 1e5, std::round(p.y() * 1e5) / 1e5, std::round(p.z() * 1e5) / 1e5}));
  }
  scene["cloud"] = cl;
  return scene;
}

void writeRunFiles(const std::string& dir, const SimResult& res) {
  for (const auto& [name, text] : {std::pair<std::string, const std::string*>{"metrics.json", &res.metrics_json},
                                   std::pair<std::string, const std::string*>{"report_data.json", &res.report_data_json}}) {
    std::FILE* f = std::fopen((dir + name).c_str(), "wb");
    if (f == nullptr) throw config::ConfigError(dir + name, 0, "cannot create the file");
    const bool written = std::fwrite(text->data(), 1, text->size(), f) == text->size();
    if (std::fclose(f) != 0 || !written) throw config::ConfigError(dir + name, 0, "write failed (disk full?)");
  }
  try {
    writeReport(dir + "report.html", res.report_data_json);
  } catch (const std::runtime_error& e) {
    throw config::ConfigError(dir + "report.html", 0, e.what());
  }
}

}  // namespace ramo::sim
