#pragma once
/// host-sim: runs the firmware application (supervisor, cycle executor, controller, HAL
/// codecs: ramo::firmware::Application<D>) against the simulated plant of a scenario
/// (docs/scenario-format.md) on a simulated clock, deterministically, and writes
/// signals.csv, bus.log, metrics.json and report_data.json (docs/report-data.md).

#include <optional>
#include <string>
#include <vector>

#include "ramo/core/so3.hpp"
#include "ramo/sim/scenario.hpp"

namespace ramo::sim {

struct SimOptions {
  std::string out_dir;    ///< where the files go ("" = write nothing)
  bool realtime = false;  ///< pace the simulated clock to the wall clock
  bool progress = false;  ///< a progress bar on stderr
  /// Also write the run as a replayable session into out_dir (docs/recording.md):
  /// session.yaml, bus.log.gz, perception.bin.gz and golden.txt.gz (the commands this run
  /// sent, for `ramo session replay` and tests/replay).
  bool record = false;
  /// Fill SimResult::arm_path (the campaigns' nominal run: where `vary.reach` aims).
  bool record_arm_path = false;
};

struct SimResult {
  std::string scenario, out_dir;
  bool goal_reached = false;
  std::optional<double> time_to_goal_s;   ///< sim time of the supervisor's Done
  std::optional<double> time_to_stop_s;   ///< sim time the supervisor entered SafeStop (or Stopped)
  double final_position_error_m = 0.0;    ///< |tool - goal| at the end (tool from the drives' positions)
  double final_orientation_error_rad = 0.0;
  double min_clearance_m = 0.0;           ///< ground truth: tool hull vs scene solids, obstacles, hand (not the object)
  double min_arm_clearance_m = 0.0;       ///< the same for the arm's link capsules (inf: no arm model)
  std::string min_arm_clearance_link;     ///< the link whose capsule was nearest at min_arm_clearance_m
  std::string arm_model;                  ///< the capsules' file, or why there is none
  bool arm_modelled = false;              ///< an arm model was found (min_arm_clearance_m means something)
  double max_joint_velocity_ratio = 0.0;  ///< max over cycles and joints of |q̇ measured| / URDF limit
  int qp_fallbacks = 0;                   ///< cycles whose command was the controller's fallback
  double max_chi_lm = 0.0;                ///< max |chi_lm,i| while stepping (PPCA prior units: N(0, I))
  int stall_events = 0;                   ///< rising edges of the controller's stall monitor
  std::string hold_reason;                ///< why the supervisor holds/held the approach ("" = never)
  std::vector<double> tool_path_t;        ///< s: the tool position every 10 cycles (campaigns' nominal path)
  std::vector<Vec3> tool_path;            ///< m, world
  /// With SimOptions::record_arm_path: the arm's capsules at each tool_path_t (segment ends,
  /// world), their links and radii.
  std::vector<std::vector<std::pair<Vec3, Vec3>>> arm_path;
  std::vector<std::string> arm_capsule_link;
  std::vector<double> arm_capsule_radius;
  /// With record_arm_path: the task's tool-hull spheres at each tool_path_t (centre, world; radius).
  std::vector<std::vector<Vec3>> tool_sphere_path;
  std::vector<double> tool_sphere_radius;
  /// With record_arm_path: the first joint's axis at the start (a point on it and its unit
  /// direction, world): no joint moves a point of it (the campaigns' mount column).
  Vec3 axis_origin = Vec3::Zero(), axis_dir = Vec3::UnitZ();
  std::uint64_t cycles = 0;
  double max_step_us = 0.0;               ///< wall clock, worst application cycle (not deterministic)
  std::vector<std::string> faults;        ///< supervisor fault reasons (fwFaultText)
  std::string final_state;
  bool expected_met = false;
  std::vector<std::string> unmet;         ///< one line per expectation that failed
  double sim_time_s = 0.0, wall_time_s = 0.0, real_time_factor = 0.0;  ///< factor: sim time / wall time
  double cpu_time_s = 0.0;         ///< CPU time of the process during the run (both threads)
  double main_thread_cpu_s = 0.0;  ///< CPU time of the cycle thread (firmware + plant + outputs)
  // skin (issue 9's open item: skin frames from the plant)
  std::uint64_t skin_frames_sent = 0;
  double min_skin_true_m = 0.0;        ///< smallest distance the plant's cells measured (ground truth, m)
  double min_skin_controller_m = 0.0;  ///< smallest valid skin distance in the controller's inputs (m)
  int skin_rows_max = 0;               ///< most skin rows in one QP
  std::uint64_t cloud_frames = 0;
  int cloud_points = 0;                ///< points of the last cloud
  /// The self-filter against ground truth (issue 18): over every frame the firmware filtered,
  /// the points the camera saw of the robot, of the object and of the rest, and how many of
  /// each the filter removed. Frames it passed unfiltered or dropped are counted apart.
  struct SelfFilterTruth {
    bool active = false;  ///< the firmware has a self-filter
    std::uint64_t robot_points = 0, robot_removed = 0;
    std::uint64_t object_points = 0, object_removed = 0;
    std::uint64_t other_points = 0, other_removed = 0;
    std::uint64_t frames = 0, frames_unfiltered = 0, frames_dropped = 0;
  } self_filter;
  std::string metrics_json;            ///< the content of metrics.json
  std::string report_data_json;        ///< the content of report_data.json
};

/// The files a run writes into SimOptions::out_dir; with --record also
/// firmware::kSessionFiles (the run's output set is both).
inline constexpr const char* kOutputFiles[] = {"signals.csv", "bus.log", "metrics.json", "report_data.json", "report.html"};

/// Runs a loaded scenario. Throws config::ConfigError for inputs that do not fit together
/// (task/bus/deployment counts, names in faults, unreachable initial pose).
/// With an output folder the run's output set is never a mix of two runs: the previous
/// run's files (kOutputFiles, firmware::kSessionFiles) are removed before the run starts, and when the run fails
/// (an exception: bad input, a full disk) the files it had begun are removed before the
/// error propagates. A folder holds either one complete run or none.
[[nodiscard]] SimResult runScenario(const Scenario& scenario, const SimOptions& options = {});
/// loadScenario() + runScenario().
[[nodiscard]] SimResult runScenarioFile(const std::string& path, const SimOptions& options = {});
/// The report data JSON (schema: docs/report-data.md) of a run, for the report writer.
[[nodiscard]] std::string reportDataJson(const SimResult& result);
/// Default output directory of a scenario: out/<name>.
[[nodiscard]] std::string defaultOutDir(const Scenario& scenario);

}  // namespace ramo::sim
