#pragma once
/// The RAMo controller (paper sec. V): constraints 1-8 composed into one QP per cycle.
///
/// Unknowns of the QP: x = [qdot (NJ) | chidot (NF) | slacks], with the feature variables
///   chi = [s | chi_lm (M) | chi_N (H) | chi_B (H) | u, v | chi_tool (T)]      (NF = D::kFeatures)
/// Every row is an eq. (12)/(13) velocity-resolved row  J [qdot; chidot] = -k e - de/dt:
///   1  manifold bounds          hard: bounds on chidot_am and the surface's nonlinear rows (eq. 14)
///   2  preferred values         soft equality, w2 (eq. 15)
///   3  trajectory end = goal    soft equality, 3 rows, w3 (eq. 16)
///   4  amplitudes -> 0          soft equality, 2H rows, w4 (eq. 17)
///   5  sdot = v_s               soft equality, w5; v_s a reactive trapezoid (eq. 18)
///   6  task frame follows f     soft equality, 3 position + 3 orientation rows, w6 (eq. 19-20)
///   7  hull distances >= d_th   soft inequality (one slack each), tool hull w_tool, trajectory
///                               hull w_traj (eq. 21-22); the kMaxDistanceRows nearest are kept
///   8  joint limits             hard bounds on qdot: velocity limit, stoppable position limit and
///                               the acceleration limit from the last command (no jumps)
///      skin proximity           soft inequality w_skin: a cell that senses something nearer
///                               than its influence distance limits its own velocity towards it,
///                               n' v_cell <= k_skin (d - d_stop): closer than d_stop it must retreat
///
/// The orientation of the end of the trajectory is the goal's by construction: the
/// orientation profile interpolates from the start orientation R_0 to R_G(chi_am).
///
/// step() never allocates, throws or blocks; when the QP gives no usable answer or an
/// input is not finite the command is the safe stop (safe_stop.hpp: synchronised, but a joint
/// the common ramp would carry past its position limit brakes harder, within a_max) and
/// Outputs::faults says why. Model/Data split: the configuration is const after
/// configure(); all per-cycle scratch lives in the object (a few hundred KB: allocate the
/// controller once at start-up, e.g. with std::make_unique).

#include <array>
#include <cstdint>
#include <limits>

#include "ramo/core/chain.hpp"
#include "ramo/core/collision/cloud_index.hpp"
#include "ramo/core/collision/convex.hpp"
#include "ramo/core/collision/hull.hpp"
#include "ramo/core/controller/faults.hpp"
#include "ramo/core/controller/profile.hpp"
#include "ramo/core/dims.hpp"
#include "ramo/core/manifold/manifold.hpp"
#include "ramo/core/qp/qp.hpp"
#include "ramo/core/qp/qp_builder.hpp"
#include "ramo/core/trajectory/trajectory.hpp"

namespace ramo {

/// Gains k (1/s) and weights w of the constraints; defaults are the paper's Table I.
struct ConstraintGains {
  double k1 = 2.0, w1 = 50.0;     ///< 1 manifold bounds (hard rows here: only k1 is used)
  double k2 = 1.0, w2 = 0.1;      ///< 2 preferred values
  double k3 = 8.0, w3 = 20.0;     ///< 3 trajectory end at the goal
  double k4 = 2.5, w4 = 5.0;      ///< 4 deformation amplitudes to zero
  double k5 = 0.0, w5 = 0.5;      ///< 5 sdot follows the profile (k5 unused: eq. 13 has no feedback)
  double k6 = 1.0, w6 = 10.0;     ///< 6 task frame follows f(s, chi_traj)
  double k_tool = 1.0, w_tool = 50.0;  ///< 7 tool-hull distances
  double k_traj = 8.0, w_traj = 10.0;  ///< 7 trajectory-hull distances
  double k_skin = 2.0, w_skin = 100.0; ///< 8 skin proximity (not in Table I; ours)
  double regularisation = 1e-4;   ///< mu on qdot and chidot (keeps H positive definite)
};

/// One proximity cell of the skin: a frame on a chain body whose +z axis is the sensing
/// direction (pointing away from the link surface).
struct SkinCellConfig {
  int body = 0;               ///< chain body (0 = base, NJ = the last link)
  Pose offset;                ///< cell frame in the body frame
  double influence = 0.15;    ///< m: farther readings are ignored
  double stop_distance = 0.05;///< m: nearer than this the cell must move away
};

/// One skin reading per configured cell (decoded by the HAL; stale/out-of-range -> !valid).
struct SkinReading {
  double distance = std::numeric_limits<double>::infinity();  ///< m along the cell's +z
  bool valid = false;
};

/// The controller's configuration (from the task YAML; start-up data).
template <class D>
struct ControllerConfig {
  using VecJ = Eigen::Matrix<double, D::kJoints, 1>;
  ConstraintGains gains;
  TrapezoidParams profile;        ///< v_max (1/s), a_max (1/s^2) of s
  double dt = 0.001;              ///< cycle period, s
  double d_th = 0.02;             ///< distance threshold of eq. (21)-(22), m
  double influence = 0.10;        ///< distances above d_th + influence give no row, m
  VecJ joint_acceleration = VecJ::Constant(5.0);  ///< rad/s^2 (deceleration for stops and limits)
  double goal_position_tol = 1e-3;     ///< m, monitor "goal reached"
  double goal_orientation_tol = 0.01;  ///< rad
  double stall_timeout = 2.0;          ///< s without progress of s -> monitor "stalled"
  double stall_progress = 1e-3;        ///< progress of s counted as progress
  collision::SphereHull<D::kToolHullSpheres> tool_hull;   ///< on the tool (task) frame
  collision::SphereHull<D::kTrajHullSpheres> traj_hull;   ///< on the frames of the H instances
  std::array<double, static_cast<std::size_t>(D::kBumps)> instance_s{};  ///< s of the H instances
  int skin_count = 0;
  std::array<SkinCellConfig, static_cast<std::size_t>(D::kSkinCells)> skin{};
  /// false: the learned model is in the world (robot base) frame. true: it moves with the
  /// object: at task start the model frame is object_now * model_reference^-1, where
  /// model_reference is the object pose (world) during the demonstrations (identity if the
  /// demonstrations were recorded in the object frame).
  bool model_in_object_frame = false;
  Pose model_reference;
  /// Keep a copy of every row of the last cycle (Controller::rows()); costs ~1 us.
  bool record_rows = false;
  /// Optional monotonic clock (ns) for the per-component timing in Outputs::timing; the
  /// core itself has no clock. Null: no timing (the default on the target).
  std::int64_t (*clock_ns)() = nullptr;
};

/// Per-component time of one step() in ns (all zero without ControllerConfig::clock_ns).
struct StepTiming {
  std::int64_t kinematics = 0;  ///< input checks, forward kinematics
  std::int64_t manifold = 0;    ///< goal pose and manifold rows
  std::int64_t trajectory = 0;  ///< f(s), f(1) and their Jacobians
  std::int64_t distances = 0;   ///< hull placement, cloud and obstacle queries, rows
  std::int64_t qp_build = 0;    ///< every other row and the builder's finish()
  std::int64_t qp_solve = 0;    ///< the active-set solve
  std::int64_t total = 0;
};

/// Everything that enters one cycle.
template <class D>
struct ControllerInputs {
  using VecJ = Eigen::Matrix<double, D::kJoints, 1>;
  using Cloud = collision::CloudIndex<D::kCloudCapacity>;
  double t = 0.0;                 ///< s, monotonic
  VecJ q = VecJ::Zero();          ///< measured joint positions, rad
  VecJ qd = VecJ::Zero();         ///< measured joint velocities, rad/s
  Pose object;                    ///< object frame in the world (base) frame
  bool object_known = true;       ///< false: perception lost/stale -> hold
  const Cloud* cloud = nullptr;   ///< current point-cloud index (may be null or empty)
  const collision::ConvexObstacle* obstacles = nullptr;  ///< obstacle_count of them, poses current
  int obstacle_count = 0;
  std::array<SkinReading, static_cast<std::size_t>(D::kSkinCells)> skin{};
};

/// Everything one cycle produces.
template <class D>
struct ControllerOutputs {
  using VecJ = Eigen::Matrix<double, D::kJoints, 1>;
  using VecF = Eigen::Matrix<double, D::kFeatures, 1>;
  VecJ qd_cmd = VecJ::Zero();     ///< joint velocity command, rad/s
  VecJ q_target = VecJ::Zero();   ///< next joint position target q + qd_cmd dt, rad
  VecF chi = VecF::Zero();        ///< feature variables after this cycle
  VecF chi_dot = VecF::Zero();    ///< their rates
  double v_s = 0.0;               ///< the profile's desired sdot, 1/s
  Pose tool;                      ///< task frame (measured q)
  Vec3 p_f = Vec3::Zero();        ///< f_p(s, chi_traj), world
  Vec3 f_lm = Vec3::Zero();       ///< f_lm(s, chi_lm), world (undeformed)
  Pose goal;                      ///< Gamma_G(chi_am)
  double goal_position_error = 0.0;     ///< |p_tool - p_G|, m
  double goal_orientation_error = 0.0;  ///< angle of R_tool R_G^T, rad
  double tracking_error = 0.0;          ///< |p_tool - p_f|, m
  double min_tool_distance = std::numeric_limits<double>::infinity();  ///< m, over rows kept
  double min_traj_distance = std::numeric_limits<double>::infinity();  ///< m
  double min_skin_distance = std::numeric_limits<double>::infinity();  ///< m, valid cells
  int distance_rows = 0;          ///< constraint-7 rows in this QP
  int distance_candidates = 0;    ///< distances within influence before the row cap
  int skin_rows = 0;
  int qp_variables = 0, qp_rows = 0;
  int active_constraints = 0;     ///< QP active set size
  qp::QpStatus qp_status = qp::QpStatus::kOptimal;
  int qp_iterations = 0;
  FaultSet faults;
  bool goal_reached = false;      ///< monitor: s = 1 and the pose error within tolerance
  bool stalled = false;           ///< monitor: s made no progress for stall_timeout
  bool fallback = false;          ///< the command is the safe stop, not the QP's
  StepTiming timing;              ///< with ControllerConfig::clock_ns
};

/// Constraint family of a logged row (the paper's numbering).
enum class RowFamily : std::uint8_t {
  kManifoldNonlinear,  ///< 1, eq. (14)
  kPreferred,          ///< 2, eq. (15)
  kGoal,               ///< 3, eq. (16), one row per axis
  kAmplitude,          ///< 4, eq. (17)
  kProgress,           ///< 5, eq. (18)
  kFollowPosition,     ///< 6, eq. (19)
  kFollowOrientation,  ///< 6, eq. (20)
  kToolDistance,       ///< 7, eq. (21)
  kTrajDistance,       ///< 7, eq. (22)
  kSkin,               ///< 8
};

/// One row as it entered the QP: the task expression's value e, its gain k, and its
/// Jacobian over [qdot, chidot], so that de/dt = coeffs [qdot; chidot] (tests check this
/// against finite differences; monitors read e). For kProgress and kSkin `value` is the
/// desired velocity and the sensed distance.
template <int NV>
struct LoggedRow {
  RowFamily family = RowFamily::kGoal;
  double value = 0.0;
  double gain = 0.0;
  Eigen::Matrix<double, 1, NV> coeffs = Eigen::Matrix<double, 1, NV>::Zero();
};
template <int NV, int Capacity>
struct RowLog {
  int count = 0;
  std::array<LoggedRow<NV>, static_cast<std::size_t>(Capacity)> rows{};
};

/// Result of configure()/start().
enum class [[nodiscard]] ControllerStatus : int {
  kOk = 0,
  kBadConfig = -1,        ///< non-positive dt, gains or weights, bad hull, bad instance s
  kBadSkinCell = -2,      ///< a skin cell on a body outside the chain
  kNotConfigured = -3,
  kNonFiniteStart = -4,   ///< start() got non-finite q or object pose
};
[[nodiscard]] const char* toString(ControllerStatus s);

template <class D>
class Controller {
 public:
  static constexpr int kJ = D::kJoints;
  static constexpr int kM = D::kLatent;
  static constexpr int kH = D::kBumps;
  static constexpr int kT = D::kToolDofs;
  static constexpr int kF = D::kFeatures;
  static constexpr int kTraj = kM + 2 * kH;  ///< |chi_traj|
  static constexpr int kAm = 2 + kT;         ///< |chi_am|
  static constexpr int kV = kJ + kF;         ///< QP velocity unknowns
  /// Feature layout inside chi.
  static constexpr int kIdxS = 0, kIdxLm = 1, kIdxN = 1 + kM, kIdxB = 1 + kM + kH, kIdxAm = 1 + kM + 2 * kH;
  static_assert(kIdxAm + kAm == kF, "feature layout must match D::kFeatures");
  static constexpr int kMaxSlacks = D::kMaxDistanceRows + D::kSkinCells;
  static constexpr int kQpN = kV + kMaxSlacks;
  static constexpr int kQpM = kMaxSlacks + manifold::kMaxNonlinearBounds + 1;

  using VecJ = Eigen::Matrix<double, kJ, 1>;
  using VecF = Eigen::Matrix<double, kF, 1>;
  using ChiTraj = Eigen::Matrix<double, kTraj, 1>;
  using ChiAm = Eigen::Matrix<double, kAm, 1>;
  using Model = traj::MotionModel<D::kSamples, kM>;
  using Deformation = traj::LocalDeformation<kH>;
  using Manifold = manifold::AllowableManifold<kT, manifold::AnySurface>;
  using Inputs = ControllerInputs<D>;
  using Outputs = ControllerOutputs<D>;
  using Config = ControllerConfig<D>;
  using Problem = qp::QpProblem<kQpN, kQpM>;
  using Solver = qp::QpSolver<kQpN, kQpM>;
  using Builder = qp::QpBuilder<kQpN, kQpM>;

  Controller();

  /// Copies the models (start-up). The chain's tool offset is the task frame.
  ControllerStatus configure(const Chain<kJ>& chain, const Model& model, const Deformation& deformation,
                             const Manifold& manifold, const Config& config);

  /// Starts a task from the measured state: R_0 = the task frame now, s = 0, chi_am at
  /// the preferred values (else the middle of the bounds), chi_N = chi_B = 0 and chi_lm the
  /// PPCA posterior mean that best puts f(0) at the tool and f(1) at the goal.
  ControllerStatus start(const Inputs& in);

  /// One cycle. Allocation-free, exception-free, bounded (QP iteration cap).
  void step(const Inputs& in, Outputs& out);

  [[nodiscard]] const VecF& chi() const { return chi_; }
  [[nodiscard]] const Config& config() const { return config_; }
  [[nodiscard]] const Chain<kJ>& chain() const { return chain_; }
  [[nodiscard]] const Model& model() const { return model_; }
  [[nodiscard]] const Manifold& manifold() const { return manifold_; }
  [[nodiscard]] const Problem& lastProblem() const { return problem_; }
  [[nodiscard]] Solver& solver() { return solver_; }
  [[nodiscard]] bool started() const { return started_; }
  static constexpr int kLogCapacity = 16 + 2 * kH + D::kMaxDistanceRows + D::kSkinCells + manifold::kMaxNonlinearBounds + kAm;
  using Log = RowLog<kV, kLogCapacity>;
  /// Rows of the last step() when config.record_rows is set.
  [[nodiscard]] const Log& rows() const { return log_; }
  /// Overrides the feature variables (tests, and restoring a saved state).
  void setChi(const VecF& chi) { chi_ = chi; }
  /// The trajectory f(s, chi_traj) in the world at any s for the current chi (for
  /// drawing and for the H instances). Allocation-free.
  void trajectoryAt(double s, Pose& out) const;

 private:
  struct DistanceCandidate {
    double distance = 0.0;
    Eigen::Matrix<double, 1, kV> row;  ///< over [qdot, chidot]
    bool tool = true;
  };
  using RowV = Eigen::Matrix<double, 1, kV>;

  bool inputsFinite(const Inputs& in) const;
  void logRow(RowFamily f, double value, double gain, const RowV& coeffs) {
    if (!config_.record_rows || log_.count >= kLogCapacity) return;
    auto& r = log_.rows[static_cast<std::size_t>(log_.count++)];
    r.family = f;
    r.value = value;
    r.gain = gain;
    r.coeffs = coeffs;
  }
  void evaluateTrajectoryWorld(double s, traj::TrajectoryPoint<kM, kH>& pt) const;
  void addDistanceCandidate(double d, const RowV& row, bool tool);
  void collectToolHull(const Inputs& in);
  void collectTrajectoryHull(const Inputs& in);
  void fallbackCommand(const Inputs& in, Outputs& out);
  void fillOutputs(const Inputs& in, Outputs& out);

  Chain<kJ> chain_;
  Model model_;
  Deformation deformation_;
  Manifold manifold_;
  Config config_;
  bool configured_ = false, started_ = false;

  // State (the cycle is a pure function of it and the inputs).
  VecF chi_ = VecF::Zero();
  VecF chi_dot_ = VecF::Zero();
  VecJ qd_cmd_ = VecJ::Zero();
  double v_s_ = 0.0;  ///< the profile's desired sdot of the last cycle
  Pose model_frame_;  ///< world <- model
  traj::OrientationProfile orientation_;
  double last_progress_t_ = 0.0, last_progress_s_ = 0.0;

  // Per-cycle scratch.
  ChainData<kJ> kin_;
  manifold::GoalPose<kT> goal_;
  manifold::ManifoldRows<kT> manifold_rows_;
  traj::TrajectoryPoint<kM, kH> here_, end_, inst_;
  std::array<DistanceCandidate, static_cast<std::size_t>(D::kMaxDistanceRows * 4)> candidates_;
  std::array<int, static_cast<std::size_t>(D::kMaxDistanceRows * 4)> order_{};
  int candidate_count_ = 0;
  double min_tool_ = 0.0, min_traj_ = 0.0;
  Log log_;
  Problem problem_;
  Builder builder_;
  Solver solver_;
  qp::QpSolution<kQpN, kQpM> solution_;
};

extern template class Controller<GripperDims>;
extern template class Controller<SuctionDims>;
extern template class Controller<Suction7Dims>;

}  // namespace ramo
