#pragma once
/// Campaigns (docs/campaign-format.md): many randomized variants of one base scenario, run
/// deterministically (same file, seed and run count -> byte-identical summaries) and in
/// parallel, judged by outcome counts against the file's thresholds. This is how a change
/// to the controller is judged and how an integrator validates a cell before the robot
/// moves. Host-side code: allocates, throws config::ConfigError(file, line, what).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ramo/sim/scenario.hpp"
#include "ramo/sim/simulator.hpp"

namespace ramo::sim {

/// One drawn quantity: a fixed value, uniform in [lo, hi], or a choice among names/numbers.
struct Draw {
  enum class Kind { kFixed, kUniform, kChoice };
  Kind kind = Kind::kFixed;
  double lo = 0.0, hi = 0.0;           ///< kFixed: lo; kUniform: [lo, hi]
  std::vector<std::string> choices;    ///< kChoice (numbers kept as their text)
  bool given = false;                  ///< false: the key was absent (the spec's default)
};

/// A drawn value as recorded in the summary.
struct DrawnValue {
  std::string name;    ///< e.g. "crossing.speed"
  double number = 0.0;
  std::string text;    ///< non-empty for a named choice
};

/// `vary.crossing`: one solid that crosses the nominal path (replaces the base's obstacles).
struct CrossingSpec {
  Draw shape, size, speed, along, heading, time, offset, height, travel, clear;
};
/// `vary.object`: the object's start pose shifted (x, y, z in m, yaw in rad).
struct ObjectShiftSpec {
  Draw x, y, z, yaw;
};
/// `vary.object_moves`: the object moved once or more during the approach.
struct ObjectMovesSpec {
  Draw count, distance, yaw, time, duration, gap;
};
/// `vary.solids[i]`: the scene solids whose name starts with `match`, shifted together
/// (or each on its own with `each: true`, e.g. clutter re-placed).
struct SolidShiftSpec {
  std::string match;
  bool each = false;
  Draw x, y, z, yaw;
  int line = 0;
};
/// `vary.hand` and `vary.obstacles[i]`: a scripted path shifted in space and time:
/// t' = t * time_scale + time_shift, position + (x, y, z).
struct PathShiftSpec {
  std::string name;  ///< obstacle name ("" for the hand)
  Draw x, y, z, time_shift, time_scale;
  int line = 0;
};
/// `vary.reach`: a person's hand reaching towards a drawn point of the arm (issue 18): it
/// comes from `distance` m away along a drawn direction at `speed`, stops `stop` m short of
/// where the link's surface was at `time` in the nominal run, stays `hold` s and withdraws
/// (replaces the base's hand; seen by the camera and the skin).
struct ReachSpec {
  Draw link, along, time, speed, heading, elevation, stop, hold, distance, radius;
  int line = 0;
};
/// `vary.fault`: one fault of a drawn type on a drawn joint or bus at a drawn time.
struct FaultSpec {
  Draw type, joint, bus, time;
};

/// The fractions a campaign must reach to pass (absent: not checked).
struct CampaignThresholds {
  std::optional<double> expected_met;  ///< runs meeting their expected outcome
  std::optional<double> contact_free;  ///< runs whose ground-truth clearance stayed > 0
  std::optional<double> goal_reached;  ///< runs that reached the goal
};

struct Campaign {
  std::string file, name, description;
  std::string base_file;
  Scenario base;
  int runs = 20;
  std::uint64_t seed = 1;
  bool reseed_sensors = true;  ///< each run draws its own cloud / object / skin seeds
  std::optional<CrossingSpec> crossing;
  std::optional<ObjectShiftSpec> object;
  std::optional<ObjectMovesSpec> object_moves;
  std::vector<SolidShiftSpec> solids;
  std::optional<PathShiftSpec> hand;
  std::optional<ReachSpec> reach;
  std::vector<PathShiftSpec> obstacles;
  std::optional<FaultSpec> fault;
  CampaignThresholds thresholds;
};

/// Reads and validates a campaign file (docs/campaign-format.md); loads its base scenario.
[[nodiscard]] Campaign loadCampaign(const std::string& path);

/// The tool path of the base scenario without obstacles, hand, faults or object moves:
/// where "along the nominal path" is measured.
struct NominalPath {
  std::vector<double> t;
  std::vector<Vec3> p;
  std::vector<double> arc;  ///< cumulative length, m
  std::optional<double> time_to_goal_s;
  /// The arm's capsules (the simulator's ground truth) at each t: where `vary.reach` aims.
  std::vector<std::string> capsule_link;
  std::vector<double> capsule_radius;
  std::vector<std::vector<std::pair<Vec3, Vec3>>> arm;  ///< [sample][capsule] segment ends, world
  std::vector<std::vector<Vec3>> tool;                  ///< [sample][sphere] the tool hull's centres, world
  std::vector<double> tool_radius;
  Vec3 axis_origin = Vec3::Zero(), axis_dir = Vec3::UnitZ();  ///< joint 1's axis at the start, world
  [[nodiscard]] double length() const { return arc.empty() ? 0.0 : arc.back(); }
  /// Point at a fraction of the length (clamped to [0, 1]) and the time the nominal run was there.
  void at(double fraction, Vec3& point, double& time) const;
  /// The last arm/tool sample at or before `time` (the first one before it starts).
  [[nodiscard]] std::size_t sampleAt(double time) const;
};
[[nodiscard]] NominalPath nominalPath(const Campaign& c);

/// The scenario of run `index` and the values drawn for it (pure function of the campaign,
/// the index and the nominal path).
[[nodiscard]] Scenario drawRun(const Campaign& c, int index, const NominalPath& nominal, std::vector<DrawnValue>& drawn);

/// How a run ended, most severe first.
enum class RunOutcome { kContact, kSafeStop, kBlocked, kTimeout, kGoalReached };
[[nodiscard]] const char* toString(RunOutcome o);

struct RunRecord {
  int index = 0;
  std::vector<DrawnValue> drawn;
  RunOutcome outcome = RunOutcome::kTimeout;
  bool expected_met = false, contact = false;
  std::vector<std::string> unmet, faults;
  std::string final_state, hold_reason;
  double min_clearance_m = 0.0;
  double min_arm_clearance_m = 0.0;   ///< the arm's link capsules (measured, not judged)
  std::string min_arm_clearance_link;
  double min_skin_distance_m = 0.0;   ///< nearest the skin cells measured anything (ground truth; inf: nothing seen)
  std::optional<double> time_to_goal_s, time_to_stop_s;
  double final_position_error_m = 0.0, final_orientation_error_rad = 0.0;
  double max_chi_lm = 0.0;     ///< max |chi_lm,i| (PPCA prior units: the latent prior is N(0, I))
  int stall_events = 0;        ///< times the controller's stall monitor rose
  int qp_fallbacks = 0;
  double sim_time_s = 0.0;
  SimResult::SelfFilterTruth self_filter;  ///< the run's self-filter against ground truth
  std::string out_dir;         ///< failed runs keep their full outputs here ("" otherwise)
};

struct CampaignOptions {
  std::string out_dir;    ///< summary.json / .csv / .html and runs/NNNN of the failed runs
  int runs = 0;           ///< 0: the file's
  std::optional<std::uint64_t> seed;  ///< the file's unless given
  int jobs = 1;           ///< parallel runs
  bool progress = false;  ///< a progress bar on stderr
  bool keep_failed = true;///< re-run failed runs with full outputs (deterministic: the same run)
};

struct CampaignResult {
  std::string name;
  std::uint64_t seed = 0;
  std::vector<RunRecord> runs;  ///< in index order
  int expected_met = 0, contact_free = 0, goal_reached = 0;
  std::vector<std::string> threshold_failures;  ///< empty: the campaign passed
  double wall_time_s = 0.0;
  [[nodiscard]] bool passed() const { return threshold_failures.empty(); }
};

/// Runs every variant (deterministic in the results; only wall_time_s varies) and writes
/// the summaries when options.out_dir is set.
[[nodiscard]] CampaignResult runCampaign(const Campaign& c, const CampaignOptions& options);

/// summary.json / summary.csv / summary.html contents (deterministic: no wall-clock values).
[[nodiscard]] std::string campaignSummaryJson(const Campaign& c, const CampaignResult& r);
[[nodiscard]] std::string campaignSummaryCsv(const CampaignResult& r);
[[nodiscard]] std::string campaignSummaryHtml(const Campaign& c, const CampaignResult& r);

}  // namespace ramo::sim
