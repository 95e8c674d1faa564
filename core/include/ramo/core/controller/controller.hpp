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
///                               hull w_traj (eq. 21-22); the kMaxDistanceRows nearest are kept.
///                               Beyond the paper (issue 18): the link hull (spheres on every
///                               link of the arm) against the cloud and the obstacles, and
///                               self-collision between spheres on bodies two or more joints
///                               apart, with the tool hull's weights and safety layer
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
#include "ramo/core/controller/controller_status.hpp"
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
  /// Skin separation (speed and separation monitoring in the spirit of ISO/TS 15066,
  /// docs/controller.md "The skin protects people"): the protective separation distance of
  /// a cell is S_p = stop_distance + v_h * skin_reaction_time, v_h the person's approach
  /// speed measured by the cell. skin_reaction_time covers the skin's sample period, the
  /// bus and the cycle (100 Hz skin: 10 ms sample + 1 frame + 1 cycle, with margin).
  double skin_reaction_time = 0.05;   ///< s
  double regularisation = 1e-4;   ///< mu on qdot and chidot (keeps H positive definite)
  // Beyond the paper (docs/controller.md, "Robustness"):
  /// PPCA latent prior N(0, I) on chi_lm as a soft row chidot_lm = -k_prior chi_lm (w_prior),
  /// and hard bounds |chi_lm,i| <= latent_bound (prior standard deviations).
  /// The row's weight fades as w_prior (1 - s): at the goal the perceived goal pose, not the
  /// prior, decides (a constant w_prior left a 1.13 mm steady bias against constraint 3 on
  /// the kinematic plant, more than the 1 mm goal tolerance).
  double k_prior = 0.5, w_prior = 0.02;
  double latent_bound = 3.0;
  /// Safety layer under the tool-hull rows: below d_th the row tightens to
  /// ddot >= -k_safe (d - d_safe) - (obstacle closing rate) and its weight rises from
  /// w_tool (at d_th) to w_safe (at d_safe = safe_fraction * d_th): the hull is kept out of
  /// contact whenever the joint bounds leave a way out.
  double k_safe = 10.0, w_safe = 1e4, safe_fraction = 0.5;
  /// Singularity robustness: damping on qdot, weight w6 * lambda^2 with
  /// lambda^2 = damping_max^2 (1 - (sigma_min / damping_zone)^2) below damping_zone.
  double damping_max = 0.04, damping_zone = 0.04;
  /// In the same zone the orientation follow rows yield to the position: their weight is
  /// w6 (orientation_floor + (1 - orientation_floor)(sigma_min / damping_zone)^2); 1 turns
  /// this off (a measured choice, docs/controller.md "Orientation yields at a singularity").
  double orientation_floor = 0.01;
  /// Joint-limit damper (session 9): within limit_zone (rad) of a position limit a joint's
  /// speed towards it is held to k_limit * (distance to the limit), a soft inequality of
  /// weight w_limit (above the follow rows, below the safety layer): the joint approaches
  /// its limit exponentially instead of running onto it. 0 turns it off. The reason: the
  /// UR elbow's limits +-pi are its folded singularity, where first-order rows cannot unfold
  /// it (docs/controller.md "Joint limits").
  double k_limit = 2.0, w_limit = 100.0, limit_zone = 0.3, limit_margin = 0.1;
  /// Rest posture (issue 18, with ControllerConfig::rest_posture; arms with more than six
  /// joints): a soft row along each joint direction the task leaves free (the right singular
  /// vectors of the tool Jacobian beyond the sixth), n.qdot = n.(k_rest (q_rest - q)) with
  /// each joint's part limited to rest_speed, of weight w_rest: no task row sees these
  /// directions, so the weight only has to beat the regularisation, which alone let the
  /// self-motion drift (docs/controller.md "Rest posture").
  double k_rest = 1.0, w_rest = 1.0, rest_speed = 0.3;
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
  double age = 0.0;  ///< s since the sample was taken (0: this cycle); dates the person's speed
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
  /// d_th of the self-collision rows, m: their distances are the sphere model's own, exact, so
  /// the cloud's sampling margin in d_th does not belong (the UR10e's wrist-1 and wrist-3
  /// housing spheres sit 2.4 cm apart in the usual wrist posture: with d_th = 3 cm their row
  /// held the wrist and the approach crawled). The spheres already cover the links with margin.
  double self_threshold = 0.005;
  VecJ joint_acceleration = VecJ::Constant(5.0);  ///< rad/s^2 (deceleration for stops and limits)
  /// The posture the redundant arm keeps to where the task leaves it free (gains k_rest,
  /// w_rest); off unless has_rest_posture.
  bool has_rest_posture = false;
  VecJ rest_posture = VecJ::Zero();  ///< rad (or m), URDF joint order
  double goal_position_tol = 1e-3;     ///< m, monitor "goal reached"
  double goal_orientation_tol = 0.01;  ///< rad
  /// Stall monitor, judged over windows of stall_timeout: stalled when s advanced by less
  /// than stall_fraction of what the profile asked and the goal error shrank by less than
  /// stall_fraction of itself (a crawl counts as a stall); cleared by a window with progress.
  double stall_timeout = 2.0;          ///< s, the window
  double stall_fraction = 0.2;
  /// Obstacle motion from the point cloud (eq. 12's -de/dt for the tool-hull rows): the
  /// closing rate of each tool sphere's distance between cloud frames at a fixed sphere
  /// position, low-pass filtered with this factor per frame, limited to obstacle_rate_max.
  /// A static surface re-sampled by the camera shows an apparent rate of a few cm/s (the
  /// nearest sample changes from frame to frame), hence the dead band: only a closing rate
  /// beyond it is fed forward, less the band.
  double obstacle_rate_filter = 0.3;
  double obstacle_rate_deadband = 0.02;  ///< m/s
  double obstacle_rate_max = 1.0;        ///< m/s
  /// The object's velocity is estimated from successive perceived poses (a new pose
  /// within object_pose_gap of the last one), low-pass filtered with this factor per pose;
  /// no new pose for object_pose_gap -> at rest.
  double object_rate_filter = 0.5;
  double object_pose_gap = 0.1;        ///< s
  /// An extra trajectory-hull instance at s = 1 (the goal region; its rows move chi_traj and
  /// chi_am, i.e. the goal on the manifold, away from obstacles there). Off by default: with
  /// an obstacle in front of the grasp point and the manifold bound reached (use case D) the
  /// row (k_traj = 8 on a 4.7 cm overlap) kept dragging chi_lm and held the approach at
  /// s = 0.15 instead of at the obstacle (measured; docs/controller.md).
  bool goal_instance = false;
  collision::SphereHull<D::kToolHullSpheres> tool_hull;   ///< on the tool (task) frame
  collision::SphereHull<D::kTrajHullSpheres> traj_hull;   ///< on the frames of the H instances
  /// Spheres on the arm's links (issue 18): rows like the tool hull's, with its gains and
  /// safety layer, against the cloud and the obstacles. Empty: only the tool is checked.
  collision::LinkHull<D::kLinkHullSpheres> link_hull;
  /// Self-collision: sphere pairs over [link_hull | tool_hull] that must keep d_th apart.
  FixedVector<collision::SelfPair, static_cast<std::size_t>(D::kSelfPairs)> self_pairs;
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
  Vec3 object_velocity = Vec3::Zero();  ///< the object's estimated velocity, m/s (fed forward)
  Vec3 f_lm = Vec3::Zero();       ///< f_lm(s, chi_lm), world (undeformed)
  Pose goal;                      ///< Gamma_G(chi_am)
  double goal_position_error = 0.0;     ///< |p_tool - p_G|, m
  double goal_orientation_error = 0.0;  ///< angle of R_tool R_G^T, rad
  double tracking_error = 0.0;          ///< |p_tool - p_f|, m
  double tracking_rotation = 0.0;       ///< |log(R_tool R_f^T)|, rad: the orientation's lag behind f(s)
  double min_tool_distance = std::numeric_limits<double>::infinity();  ///< m, over rows kept
  double min_traj_distance = std::numeric_limits<double>::infinity();  ///< m
  double min_link_distance = std::numeric_limits<double>::infinity();  ///< m, link hull to the cloud and obstacles
  int closest_link_body = -1;     ///< chain body of the link sphere at min_link_distance (-1: none within reach)
  double min_self_distance = std::numeric_limits<double>::infinity();  ///< m, over the self-collision pairs
  double min_skin_distance = std::numeric_limits<double>::infinity();  ///< m, valid cells
  double obstacle_rate = 0.0;     ///< m/s, the fastest closing rate fed forward (<= 0)
  double sigma_min = 0.0;         ///< smallest singular value of the tool Jacobian
  double damping = 0.0;           ///< lambda^2 of the singularity damping this cycle
  int distance_rows = 0;          ///< constraint-7 rows in this QP
  int distance_candidates = 0;    ///< distances within influence before the row cap
  int skin_rows = 0;
  double skin_sdot_max = std::numeric_limits<double>::infinity();  ///< 1/s, the skin's cap on sdot (inf: none)
  double person_speed = 0.0;      ///< m/s, the fastest approach of a person measured by a cell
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
  kLatentPrior,        ///< ours: chi_lm towards the PPCA prior mean 0
  kDamping,            ///< ours: singularity damping of qdot (value: lambda^2)
  kJointLimit,         ///< ours: joint-limit damper (value: distance to the nearer limit)
  kLinkDistance,       ///< 7 beyond the paper: a link-hull sphere's distance (issue 18)
  kSelfDistance,       ///< 7 beyond the paper: two arm spheres' distance (self-collision)
};
/// Number of RowFamily values (keep equal to the last one + 1): sizes tables indexed by family.
inline constexpr std::size_t kRowFamilyCount = static_cast<std::size_t>(RowFamily::kSelfDistance) + 1;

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
  static constexpr int kMaxSlacks = D::kMaxDistanceRows + D::kSkinCells + D::kJoints;  // + one damper row per joint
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

  [[nodiscard]] const VecF& chi() const { return state_.chi; }
  [[nodiscard]] const Config& config() const { return config_; }
  [[nodiscard]] const Chain<kJ>& chain() const { return chain_; }
  [[nodiscard]] const Model& model() const { return model_; }
  [[nodiscard]] const Manifold& manifold() const { return manifold_; }
  [[nodiscard]] const Problem& lastProblem() const { return problem_; }
  [[nodiscard]] Solver& solver() { return solver_; }
  [[nodiscard]] bool started() const { return state_.started; }
  static constexpr int kLogCapacity = 16 + 2 * kH + D::kMaxDistanceRows + D::kSkinCells + manifold::kMaxNonlinearBounds + kAm + kM + 2 * kJ;  // kJ damping + kJ joint-limit rows
  using Log = RowLog<kV, kLogCapacity>;
  /// Rows of the last step() when config.record_rows is set.
  [[nodiscard]] const Log& rows() const { return log_; }
  struct SphereTrack { std::uint64_t stamp = 0; bool valid = false; Vec3 point = Vec3::Zero(); double rate = 0.0; };
  struct SkinTrack { double t = 0.0, distance = 0.0; double speed = 0.0; bool valid = false; };
  /// Everything a cycle carries to the next: with the configuration, it determines the next
  /// step() bit for bit. state() / setState() make a restart, and the firmware's warm-up step
  /// ("save, step, restore": firmware/src/supervisor.cpp), exact by construction; a state may
  /// be set on another controller configured alike (tests/unit/controller_restart_test.cpp).
  /// A plain value: no heap, copyable in a cycle.
  struct State {
    bool started = false;
    VecF chi = VecF::Zero(); VecF chi_dot = VecF::Zero(); VecJ qd_cmd = VecJ::Zero(); double v_s = 0.0;
    Pose model_frame; traj::OrientationProfile orientation; std::int64_t steps = 0;
    Pose last_object; std::int64_t last_object_step = 0; bool have_object = false;
    Vec3 object_v = Vec3::Zero(), object_w = Vec3::Zero();
    std::int64_t stall_check_step = 0; double stall_check_s = 0.0, stall_check_goal = 0.0; double expected_progress = 0.0; bool stalled = false;
    std::array<SphereTrack, static_cast<std::size_t>(D::kToolHullSpheres + D::kLinkHullSpheres)> tracks{};
    std::array<SkinTrack, static_cast<std::size_t>(D::kSkinCells)> skin_tracks{};
    typename Solver::WarmStart warm_start;
    Mat3 reference_obj = Mat3::Identity();  ///< the manifold's R_0 in the object frame (set by start())
  };
  [[nodiscard]] State state() const { State s = state_; s.warm_start = solver_.warmStart(); s.reference_obj = manifold_.reference_obj; return s; }
  void setState(const State& s) { state_ = s; solver_.setWarmStart(s.warm_start); manifold_.reference_obj = s.reference_obj; }
  /// The trajectory f(s, chi_traj) in the world at any s for the current chi (for
  /// drawing and for the H instances). Allocation-free.
  void trajectoryAt(double s, Pose& out) const;

 private:
  struct DistanceCandidate {
    double distance = 0.0;
    Eigen::Matrix<double, 1, kV> row;  ///< over [qdot, chidot]
    RowFamily family = RowFamily::kToolDistance;  ///< tool, link, self or trajectory distance
    double rate = 0.0;  ///< m/s, the obstacle's closing rate (<= 0), fed forward
    int body = -1;      ///< the link sphere's body (kLinkDistance)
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
  void addDistanceCandidate(double d, const RowV& row, RowFamily family, double rate = 0.0, int body = -1);
  /// Rows of one sphere on body `body` (world centre ws) against the cloud and the
  /// obstacles; `track` is its slot in tracks_.
  void collectArmSphere(const Inputs& in, int body, const collision::WorldSphere& ws, int track, RowFamily family);
  double trackSphere(int sphere, const Inputs& in, const collision::WorldSphere& ws, const collision::Proximity* prox);
  /// r = min(1, sigma_min / damping_zone): where sigma_min lies in the damping zone.
  void addDamping(double r, const VecJ& v_min, Outputs& out);
  void updateStallMonitor(double v_s, Outputs& out);
  void trackObject(const Inputs& in);
  /// Velocity of a point fixed in the moving model frame (0 for a world-frame model), m/s.
  [[nodiscard]] Vec3 frameVelocity(const Vec3& p, const Pose& object) const {
    if (!config_.model_in_object_frame) return Vec3::Zero();
    return state_.object_v + state_.object_w.cross(p - object.p);
  }
  /// Keeps the first builder error of the cycle (every row and bound must enter the QP).
  void status(qp::BuildStatus st, Outputs& /*out*/) {
    if (st != qp::BuildStatus::kOk && build_error_ == qp::BuildStatus::kOk) build_error_ = st;
  }
  qp::BuildStatus build_error_ = qp::BuildStatus::kOk;
  void collectToolHull(const Inputs& in);
  void collectLinkHull(const Inputs& in);
  /// Self-collision rows; needs collectToolHull() and collectLinkHull() first (arm_spheres_).
  void collectSelfPairs();
  /// Distance of self pair `p` at the current arm_spheres_ (m), and its unit normal a <- b.
  double selfPairDistance(const collision::SelfPair& p, Vec3& n) const;
  /// Places every arm sphere [link hull | tool hull] at the current kinematics.
  void placeArmSpheres();
  [[nodiscard]] int armSphereBody(int i) const {
    return i < static_cast<int>(config_.link_hull.size()) ? config_.link_hull[static_cast<std::size_t>(i)].body : kJ;
  }
  void collectTrajectoryHull(const Inputs& in);
  void fallbackCommand(const Inputs& in, Outputs& out);
  void fillOutputs(const Inputs& in, Outputs& out);

  Chain<kJ> chain_;
  Model model_;
  Deformation deformation_;
  Manifold manifold_;
  Config config_;
  bool configured_ = false;

  double skinSeparation(int cell, const Inputs& in, const RowV& row);

  State state_;

  // Per-cycle scratch.
  ChainData<kJ> kin_;
  manifold::GoalPose<kT> goal_;
  manifold::ManifoldRows<kT> manifold_rows_;
  traj::TrajectoryPoint<kM, kH> here_, end_, inst_;
  static constexpr std::size_t kCandidateCapacity = static_cast<std::size_t>(D::kMaxDistanceRows * 8);
  std::array<DistanceCandidate, kCandidateCapacity> candidates_;
  std::array<int, kCandidateCapacity> order_{};
  int candidate_count_ = 0;
  double min_tool_ = 0.0, min_traj_ = 0.0, min_link_ = 0.0, min_self_ = 0.0;
  int closest_link_body_ = -1;
  /// Arm spheres [link hull | tool hull] in the world this cycle.
  std::array<collision::WorldSphere, static_cast<std::size_t>(D::kLinkHullSpheres + D::kToolHullSpheres)> arm_spheres_{};
  Log log_;
  Problem problem_;
  Builder builder_;
  Solver solver_;
  qp::QpSolution<kQpN, kQpM> solution_;
};

extern template class Controller<GripperDims>;
extern template class Controller<SuctionDims>;
extern template class Controller<Suction7Dims>;
#if RAMO_HAS_GRIPPER7
extern template class Controller<Gripper7Dims>;  // the Panda gripper (docs/panda.md), where built
#endif

}  // namespace ramo
