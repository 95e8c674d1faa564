#pragma once
// Adversarial worst-case inputs for Controller<SuctionDims> (issue 11): inputs built to
// maximise the QP's work, for the adversarial unit/alloc tests, the adversarial benchmark
// and `ramo bench --adversarial`. Header-only, needs only ramo::core and ramo::learn (the
// fixture's synthetic model), so it builds for the host and for aarch64 without yaml.
//
// Cases (docs/adversarial.md):
//   crowded      a 50 000-point tube hugging the tool hull and every trajectory-hull
//                instance along the whole approach, 15-32 mm from the hull spheres
//                (d_th = 20 mm): every hull sphere has a cloud row, most of them active.
//   grazing      8 sphere obstacles (the controller's convex-obstacle input) orbiting the
//                tool hull and the trajectory instances tangentially, their distance to the
//                hull oscillating +-3 mm around d_th, so rows enter and leave the active set.
//   goal_at_bound  the base joint starts 0.05 rad from its URDF limit and the object is
//                placed where reaching it needs the joint beyond the limit; the preferred
//                values of u, v, theta_z lie outside their box bounds, so chi_am is pressed
//                against the bounds and s runs into its bound 1 while the goal stays out of reach.
//   combined     all of the above at once plus 16 skin cells all reading a hand near or
//                inside their stop distance: 32 distance rows (the cap) from > 100
//                candidates, 16 skin rows, joint and manifold bounds pressed.
//
// One run:
//   auto sc = ramo::test::adversarial::makeScenario(Case::kCrowded);
//   for (int k = 0; k < cycles; ++k) {
//     ramo::test::adversarial::prepareCycle(*sc, k);   // t, moving obstacles, skin
//     sc->controller->step(sc->inputs, out);
//     ramo::test::adversarial::advance(*sc, out);       // kinematic plant q += qd_cmd dt
//   }
// or runCase(), which does this and summarises every cycle.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <random>
#include <utility>
#include <vector>

#include "controller_fixture.hpp"

namespace ramo::test::adversarial {

using Controller6 = SuctionController;
using Inputs = Controller6::Inputs;
using Outputs = Controller6::Outputs;
using Config = Controller6::Config;
using Cloud = collision::CloudIndex<SuctionDims::kCloudCapacity>;

/// The adversarial cases.
enum class Case : int { kCrowded = 0, kGrazing = 1, kGoalAtBound = 2, kCombined = 3 };
inline constexpr std::array<Case, 4> kAllCases = {Case::kCrowded, Case::kGrazing, Case::kGoalAtBound, Case::kCombined};

/// "crowded", "grazing", "goal_at_bound", "combined".
inline const char* caseName(Case c) {
  switch (c) {
    case Case::kCrowded: return "crowded";
    case Case::kGrazing: return "grazing";
    case Case::kGoalAtBound: return "goal_at_bound";
    case Case::kCombined: return "combined";
  }
  return "?";
}

/// Parses a caseName(); false for an unknown name.
inline bool parseCase(const char* name, Case& out) {
  for (Case c : kAllCases) {
    if (std::strcmp(name, caseName(c)) == 0) {
      out = c;
      return true;
    }
  }
  return false;
}

/// Knobs of the inputs (defaults: the figures in docs/adversarial.md).
struct Options {
  int cloud_points = 50000;     ///< points of the crowded tube (crowded, combined)
  double tube_radius = 0.05;    ///< m, tube around the tool axis / trajectory: 10-25 mm from the hull spheres
  double graze_amplitude = 0.003;  ///< m, +- oscillation of the grazing distance around d_th
  double base_margin = 0.05;    ///< rad, base joint start distance from its lower limit (goal_at_bound)
  double base_overshoot = 0.35; ///< rad, azimuth of the object beyond what the limit allows
  std::uint64_t seed = 11;      ///< cloud jitter
  /// crowded only: restart the approach (q, qd and start() back to the start state) when s
  /// passes the first trajectory instance, so every hull sphere keeps its cloud row for the
  /// whole run (later instances are dropped once the tool has passed them). false: never.
  bool restart_crowded = true;
  /// Forget the QP's warm start before every step (every solve cold: the solver's worst case).
  bool cold_qp = false;
};

/// The state of one adversarial run. Build with makeScenario(); `inputs` is the current
/// cycle's input (the start state before the first prepareCycle()).
struct Scenario {
  Case kind = Case::kCrowded;
  Options options;
  std::unique_ptr<Controller6> controller;
  std::unique_ptr<Cloud> cloud;  ///< empty unless crowded/combined
  std::array<collision::ConvexObstacle, static_cast<std::size_t>(SuctionDims::kConvexObstacles)> obstacles{};
  int obstacle_count = 0;
  Inputs inputs;
  Inputs start;      ///< the start state (restarts)
  int restarts = 0;  ///< approaches restarted by prepareCycle
  ChainData<6> kin;  ///< scratch for prepareCycle
};

namespace detail {

inline const Controller6::Model& model() {
  static const Controller6::Model m = syntheticModel();
  return m;
}

constexpr double kPi = 3.141592653589793;

/// The sphere manifold; for goal_at_bound the preferred values lie outside the bounds.
inline Controller6::Manifold manifoldFor(Case c) {
  Controller6::Manifold m = sphereManifold();
  if (c == Case::kGoalAtBound || c == Case::kCombined) {
    m.bounds.lower << -0.6, -0.6, -0.5;
    m.bounds.upper << 0.6, 0.6, 0.5;
    m.bounds.preferred << 0.9, -0.9, 0.8;
    m.bounds.has_preferred = {true, true, true};
  }
  return m;
}

/// 16 skin cells on the wrist and forearm links, sensing radially in four directions.
inline void addSkin(Config& cfg) {
  cfg.skin_count = SuctionDims::kSkinCells;
  for (int c = 0; c < SuctionDims::kSkinCells; ++c) {
    auto& cell = cfg.skin[static_cast<std::size_t>(c)];
    cell.body = 3 + c / 4;  // bodies 3, 4, 5, 6
    const double a = 0.5 * kPi * (c % 4) + 0.3 * (c / 4);
    cell.offset.R = so3::rotZ(a) * so3::rotY(0.5 * kPi);
    cell.offset.p = cell.offset.R.col(2) * 0.05;
    cell.influence = 0.15;
    cell.stop_distance = 0.05;
  }
}

inline Vec3 anyPerpendicular(const Vec3& t) {
  const Vec3 a = std::abs(t.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return t.cross(a).normalized();
}

/// A tube of radius `radius` around the polyline axis[0..n), with seeded jitter.
inline void tubeCloud(const std::vector<Vec3>& axis, double radius, int points, std::uint64_t seed, std::vector<Vec3>& out) {
  std::vector<double> len(axis.size(), 0.0);
  for (std::size_t i = 1; i < axis.size(); ++i) len[i] = len[i - 1] + (axis[i] - axis[i - 1]).norm();
  const double total = len.back();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-1.0, 1.0);
  // Regular grid over (arc length, angle): ~2 mm spacing for 50 000 points.
  const double circumference = 2.0 * kPi * radius;
  const int around = std::max(8, static_cast<int>(std::sqrt(points * circumference / total)));
  const int along = std::max(2, points / around);
  std::size_t seg = 1;
  for (int i = 0; i < along && static_cast<int>(out.size()) < points; ++i) {
    const double l = total * (i + 0.5) / along;
    while (seg + 1 < axis.size() && len[seg] < l) ++seg;
    const Vec3 t = (axis[seg] - axis[seg - 1]).normalized();
    const double f = (l - len[seg - 1]) / std::max(len[seg] - len[seg - 1], 1e-12);
    const Vec3 c = axis[seg - 1] + f * (axis[seg] - axis[seg - 1]);
    const Vec3 n1 = anyPerpendicular(t), n2 = t.cross(n1);
    for (int j = 0; j < around && static_cast<int>(out.size()) < points; ++j) {
      const double a = 2.0 * kPi * (j + 0.5 * (i % 2)) / around;
      const double r = radius * (1.0 + 0.01 * jitter(rng));
      out.push_back(c + r * (std::cos(a) * n1 + std::sin(a) * n2) + 0.0005 * jitter(rng) * t);
    }
  }
}

/// Places `o` so that its smallest distance to the hull spheres (centres given in the
/// frame `f`, all on its z axis offsets) is exactly `d`: at height z along f's z axis,
/// angle theta around it (eq. 21 distance, sphere-sphere).
template <int N>
void graze(const Pose& f, const collision::SphereHull<N>& hull, double z, double theta, double d, collision::ConvexObstacle& o) {
  double rho = 0.0;
  for (int i = 0; i < hull.count; ++i) {
    const auto& s = hull.spheres[static_cast<std::size_t>(i)];
    const double reach = d + s.radius + o.radius;
    const double dz = z - s.centre.z();
    const double lateral = std::hypot(s.centre.x(), s.centre.y());
    if (reach * reach > dz * dz) rho = std::max(rho, lateral + std::sqrt(reach * reach - dz * dz));
  }
  o.pose.p = f * Vec3(rho * std::cos(theta), rho * std::sin(theta), z);
  o.pose.R = Mat3::Identity();
}

}  // namespace detail

/// Builds the controller (configured with `base` plus the case's skin cells and manifold),
/// the cloud and obstacles, and start()s the task. Allocates (start-up only). `base` is
/// normally suctionConfig() with clock_ns / record_rows set by the caller.
inline std::unique_ptr<Scenario> makeScenario(Case c, Config base = suctionConfig(), const Options& opt = Options{}) {
  auto sc = std::make_unique<Scenario>();
  sc->kind = c;
  sc->options = opt;
  const bool crowded = c == Case::kCrowded || c == Case::kCombined;
  const bool grazing = c == Case::kGrazing || c == Case::kCombined;
  const bool at_bound = c == Case::kGoalAtBound || c == Case::kCombined;
  if (c == Case::kCombined) detail::addSkin(base);
  sc->controller = std::make_unique<Controller6>();
  const Chain<6> chain = suctionChain();
  if (sc->controller->configure(chain, detail::model(), traj::LocalDeformation<5>::evenlySpaced(), detail::manifoldFor(c),
                                base) != ControllerStatus::kOk) {
    std::abort();
  }
  Chain<6>::VecJ q = nominalQ();
  if (at_bound) q[0] = chain.lower[0] + opt.base_margin;  // 0.05 rad from the URDF limit
  Pose object = objectBelowTool(chain, q, Vec3::Zero(), 0.0);
  if (at_bound) {
    // The object turned about the base axis so that below it the base joint would be at
    // lower - base_overshoot: the goal needs the joint beyond its limit.
    const double beyond = -(opt.base_margin + opt.base_overshoot);
    object.p = so3::rotZ(beyond) * object.p;
    object.R = so3::rotZ(beyond) * object.R;
  }
  Inputs& in = sc->inputs;
  in.q = q;
  in.qd.setZero();
  in.object = object;
  if (sc->controller->start(in) != ControllerStatus::kOk) std::abort();
  if (at_bound) {
    // Start chi_am on its bounds (start() put it at the out-of-bounds preferred values).
    auto st = sc->controller->state();
    const auto& b = sc->controller->manifold().bounds;
    for (int i = 0; i < Controller6::kAm; ++i) {
      st.chi[Controller6::kIdxAm + i] = std::clamp(st.chi[Controller6::kIdxAm + i], b.lower[i], b.upper[i]);
    }
    sc->controller->setState(st);
  }
  sc->cloud = std::make_unique<Cloud>();
  if (crowded) {
    // The tube's axis: 0.2 m above the start along the tool's -z (the tool hull trails the
    // cup by 0.19 m), then the planned trajectory f(s), then 0.05 m beyond the goal.
    std::vector<Vec3> axis;
    Pose p0, p1;
    sc->controller->trajectoryAt(0.0, p0);
    for (int i = 20; i >= 1; --i) axis.push_back(p0.p - p0.R.col(2) * (0.01 * i));
    for (int i = 0; i <= 200; ++i) {
      Pose p;
      sc->controller->trajectoryAt(i / 200.0, p);
      axis.push_back(p.p);
    }
    sc->controller->trajectoryAt(1.0, p1);
    for (int i = 1; i <= 5; ++i) axis.push_back(p1.p + p1.R.col(2) * (0.01 * i));
    std::vector<Vec3> pts;
    pts.reserve(static_cast<std::size_t>(opt.cloud_points));
    detail::tubeCloud(axis, opt.tube_radius, opt.cloud_points, opt.seed, pts);
    if (sc->cloud->build(pts.data(), static_cast<int>(pts.size())) != collision::CloudBuildStatus::kOk) std::abort();
    in.cloud = sc->cloud.get();
  }
  if (grazing) {
    sc->obstacle_count = SuctionDims::kConvexObstacles;
    for (auto& o : sc->obstacles) o = collision::makeSphereObstacle(0.02, Pose{Mat3::Identity(), Vec3(5, 5, 5)});
    in.obstacles = sc->obstacles.data();
    in.obstacle_count = sc->obstacle_count;
  }
  sc->start = in;
  return sc;
}

/// Sets the inputs of cycle k: t = k dt, the grazing obstacles around the hulls at the
/// current q and chi, and the skin readings. Allocation-free.
inline void prepareCycle(Scenario& sc, int k) {
  const Config& cfg = sc.controller->config();
  Inputs& in = sc.inputs;
  in.t = k * cfg.dt;
  if (sc.kind == Case::kCrowded && sc.options.restart_crowded &&
      sc.controller->chi()[Controller6::kIdxS] > cfg.instance_s[0]) {
    in.q = sc.start.q;
    in.qd = sc.start.qd;
    if (sc.controller->start(in) != ControllerStatus::kOk) std::abort();
    ++sc.restarts;
  }
  if (sc.options.cold_qp) sc.controller->solver().resetWarmStart();
  const double t = in.t;
  if (sc.obstacle_count > 0) {
    const double d_th = cfg.d_th, amp = sc.options.graze_amplitude;
    forwardKinematics(sc.controller->chain(), sc.kin, in.q);
    // 4 obstacles around the tool hull, sliding along it and orbiting (tangential).
    for (int i = 0; i < 4; ++i) {
      const double ph = 0.5 * detail::kPi * i;
      const double z = -0.09 + 0.07 * std::sin(1.7 * t + ph);
      const double d = d_th + amp * std::sin(9.0 * t + 1.3 * i);
      detail::graze(sc.kin.tool, cfg.tool_hull, z, 2.0 * t + ph, d, sc.obstacles[static_cast<std::size_t>(i)]);
    }
    // 4 around the trajectory instances still ahead of the tool (the last 4 instances
    // while s is small; the nearest ahead ones later).
    const double s = sc.controller->chi()[Controller6::kIdxS];
    int first = 0;
    while (first < SuctionDims::kBumps - 1 && cfg.instance_s[static_cast<std::size_t>(first)] < s) ++first;
    for (int i = 0; i < 4; ++i) {
      const int h = std::min(SuctionDims::kBumps - 1, first + i);
      Pose f;
      sc.controller->trajectoryAt(cfg.instance_s[static_cast<std::size_t>(h)], f);
      const double ph = 0.5 * detail::kPi * i + 0.25 * detail::kPi;
      const double z = -0.09 + 0.06 * std::sin(1.3 * t + ph);
      const double d = d_th + amp * std::sin(7.0 * t + 0.7 * i);
      detail::graze(f, cfg.traj_hull, z, -1.5 * t + ph, d, sc.obstacles[static_cast<std::size_t>(4 + i)]);
    }
  }
  for (int c = 0; c < cfg.skin_count; ++c) {
    const auto& cell = cfg.skin[static_cast<std::size_t>(c)];
    // A hand hovering around the stop distance: +-20 mm, each cell in its own phase.
    in.skin[static_cast<std::size_t>(c)] = {cell.stop_distance + 0.005 + 0.02 * std::sin(3.0 * t + 0.4 * c), true};
  }
}

/// The kinematic plant: the drives follow the command exactly (q <- q_target, qd <- qd_cmd).
inline void advance(Scenario& sc, const Outputs& out) {
  sc.inputs.q = out.q_target;
  sc.inputs.qd = out.qd_cmd;
}

/// Distance rows (constraint 7) of the last step() at or beyond their bound
/// -k (d - d_th) <= a v (binding, or violated with the slack taking up the rest), for the
/// command `out` of that step. Needs config.record_rows; 0 without it or after a fallback.
inline int activeDistanceRows(const Controller6& c, const Outputs& out, double tol = 1e-9) {
  if (out.fallback) return 0;
  Eigen::Matrix<double, Controller6::kV, 1> v;
  v << out.qd_cmd, out.chi_dot;
  int n = 0;
  const auto& log = c.rows();
  for (int i = 0; i < log.count; ++i) {
    const auto& r = log.rows[static_cast<std::size_t>(i)];
    if (r.family != RowFamily::kToolDistance && r.family != RowFamily::kTrajDistance) continue;
    const double lower = -r.gain * (r.value - c.config().d_th);
    if (r.coeffs.dot(v) <= lower + tol * (1.0 + std::abs(lower))) ++n;
  }
  return n;
}

/// Per-cycle figures of a run (what runCase() summarises).
struct CycleFigures {
  int iterations = 0;
  int distance_rows = 0;
  int distance_candidates = 0;
  int active_distance_rows = 0;  ///< needs config.record_rows
  int skin_rows = 0;
  int active_constraints = 0;
  qp::QpStatus status = qp::QpStatus::kOptimal;
  bool fallback = false;
  std::int64_t total_ns = 0;     ///< needs config.clock_ns
  std::int64_t qp_solve_ns = 0;
};

/// Summary of a run of `cycles` cycles.
struct RunSummary {
  Case kind = Case::kCrowded;
  int cycles = 0;
  int iteration_cap = SuctionDims::kQpIterationCap;
  int max_iterations = 0;
  long total_iterations = 0;
  int max_distance_rows = 0, min_distance_rows = 1 << 30;
  int max_candidates = 0;
  int max_active_distance_rows = 0;
  double mean_active_distance_rows = 0.0;
  int max_skin_rows = 0;
  int max_active_constraints = 0;
  int iteration_limit_cycles = 0;  ///< cycles that hit the cap (used if feasible, else fallback)
  int fallback_cycles = 0;
  int non_optimal_unflagged = 0;   ///< must be 0: a non-optimal, unusable status without fallback
  double max_velocity_ratio = 0.0; ///< max |qd_cmd_j| / velocity_limit_j
  bool all_finite = true;
  double min_limit_margin = 1e9;   ///< rad, smallest distance of q to a joint limit
  std::int64_t median_ns = 0, max_ns = 0, max_qp_solve_ns = 0;  ///< with config.clock_ns
  std::uint64_t command_hash = 0;  ///< FNV-1a over the bits of every qd_cmd (determinism)
};

/// Runs `cycles` cycles of `sc` on the kinematic plant; `each(k, out, figures)` is called
/// after every step (e.g. for an allocation guard's count; it may be a no-op lambda).
/// Allocates only before the loop (the per-cycle figures vector).
template <class Each>
RunSummary runScenario(Scenario& sc, int cycles, Each&& each, std::vector<CycleFigures>* figures_out = nullptr) {
  RunSummary r;
  r.kind = sc.kind;
  r.cycles = cycles;
  std::vector<CycleFigures> figs(static_cast<std::size_t>(cycles));
  const auto& chain = sc.controller->chain();
  Outputs out;
  std::uint64_t h = 1469598103934665603ull;
  for (int k = 0; k < cycles; ++k) {
    prepareCycle(sc, k);
    sc.controller->step(sc.inputs, out);
    CycleFigures& f = figs[static_cast<std::size_t>(k)];
    f.iterations = out.qp_iterations;
    f.distance_rows = out.distance_rows;
    f.distance_candidates = out.distance_candidates;
    f.active_distance_rows = sc.controller->config().record_rows ? activeDistanceRows(*sc.controller, out) : 0;
    f.skin_rows = out.skin_rows;
    f.active_constraints = out.active_constraints;
    f.status = out.qp_status;
    f.fallback = out.fallback;
    f.total_ns = out.timing.total;
    f.qp_solve_ns = out.timing.qp_solve;
    each(k, out, f);
    for (int j = 0; j < 6; ++j) {
      std::uint64_t bits = 0;
      std::memcpy(&bits, &out.qd_cmd[j], sizeof bits);
      h = (h ^ bits) * 1099511628211ull;
      r.max_velocity_ratio = std::max(r.max_velocity_ratio, std::abs(out.qd_cmd[j]) / chain.velocity_limit[j]);
    }
    r.all_finite = r.all_finite && out.qd_cmd.allFinite() && out.q_target.allFinite() && out.chi.allFinite();
    advance(sc, out);
    for (int j = 0; j < 6; ++j) {
      r.min_limit_margin =
          std::min({r.min_limit_margin, sc.inputs.q[j] - chain.lower[j], chain.upper[j] - sc.inputs.q[j]});
    }
  }
  r.command_hash = h;
  double active_sum = 0.0;
  std::vector<std::int64_t> totals;
  totals.reserve(figs.size());
  for (const CycleFigures& f : figs) {
    r.max_iterations = std::max(r.max_iterations, f.iterations);
    r.total_iterations += f.iterations;
    r.max_distance_rows = std::max(r.max_distance_rows, f.distance_rows);
    r.min_distance_rows = std::min(r.min_distance_rows, f.distance_rows);
    r.max_candidates = std::max(r.max_candidates, f.distance_candidates);
    r.max_active_distance_rows = std::max(r.max_active_distance_rows, f.active_distance_rows);
    active_sum += f.active_distance_rows;
    r.max_skin_rows = std::max(r.max_skin_rows, f.skin_rows);
    r.max_active_constraints = std::max(r.max_active_constraints, f.active_constraints);
    if (f.status == qp::QpStatus::kIterationLimit) ++r.iteration_limit_cycles;
    if (f.fallback) ++r.fallback_cycles;
    const bool usable_optimal = f.status == qp::QpStatus::kOptimal || f.status == qp::QpStatus::kIterationLimit;
    if (!usable_optimal && !f.fallback) ++r.non_optimal_unflagged;
    totals.push_back(f.total_ns);
    r.max_qp_solve_ns = std::max(r.max_qp_solve_ns, f.qp_solve_ns);
  }
  r.mean_active_distance_rows = cycles > 0 ? active_sum / cycles : 0.0;
  if (!totals.empty()) {
    std::sort(totals.begin(), totals.end());
    r.median_ns = totals[totals.size() / 2];
    r.max_ns = totals.back();
  }
  if (figures_out != nullptr) *figures_out = std::move(figs);
  return r;
}

/// makeScenario() + runScenario() without a per-cycle hook.
inline RunSummary runCase(Case c, int cycles, const Config& base = suctionConfig(), const Options& opt = Options{},
                          std::vector<CycleFigures>* figures_out = nullptr) {
  auto sc = makeScenario(c, base, opt);
  return runScenario(*sc, cycles, [](int, const Outputs&, const CycleFigures&) {}, figures_out);
}

}  // namespace ramo::test::adversarial
