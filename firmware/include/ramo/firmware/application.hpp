#pragma once
/// The firmware application (issue 9): supervisor + deterministic cycle executor on the
/// CAN buses of bus.yaml, around Controller<D>. host-sim and the tests run this same code
/// against simulated drives (SimPlant) on a SimulatedClock; the target runs it with
/// SocketCanBus and MonotonicClock.
///
/// One cycle (cycle()):
///   advance every bus's clock, drain every bus into its drives (and the skin decoder)
///   -> update the drives (timeouts, faults) -> joint and skin states -> supervisor
///   (Controller::start / step, hold, safe stop) -> rate-limited position targets
///   -> RPDO1 of every drive + SYNC on every bus with drives.
/// The executor (runCycle()/run()) sleeps until the next deadline of its Clock, accounts
/// lateness and compute time (CycleStats) and trips the watchdog.
///
/// Construction allocates; cycle() and runCycle() never allocate, throw or block (except
/// the clock's sleep).

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "ramo/config/bus_loader.hpp"
#include "ramo/config/task_loader.hpp"
#include "ramo/core/controller/controller.hpp"
#include "ramo/firmware/clock.hpp"
#include "ramo/firmware/cycle_stats.hpp"
#include "ramo/firmware/perception.hpp"
#include "ramo/firmware/self_filter.hpp"
#include "ramo/firmware/supervisor.hpp"
#include "ramo/hal/cia402.hpp"
#include "ramo/hal/skin.hpp"

namespace ramo::firmware {

struct FirmwareOptions {
  double perception_max_age_s = 0.0;  ///< > 0: an object pose older than this is stale -> hold (0: static perception)
  /// The point cloud's own limit: < 0 (default) the same as perception_max_age_s, 0 a static
  /// cloud (a file loaded at start-up) that never goes stale; > 0 a cloud older than this,
  /// or none yet, is stale -> the same hold.
  double cloud_max_age_s = -1.0;
  [[nodiscard]] double cloudMaxAge() const { return cloud_max_age_s < 0.0 ? perception_max_age_s : cloud_max_age_s; }
  double hold_timeout_s = 2.0;        ///< stale perception for longer than this -> safe stop
  double watchdog_s = 0.005;          ///< wake-up later than this -> safe stop (0: off)
  int quick_stop_cycles = 10;         ///< cycles of CiA 402 quick stop after standstill, before disable
  int disable_timeout_cycles = 200;   ///< give up waiting for the drives to report disabled
  bool start_when_ready = true;       ///< Ready -> Approach as soon as perception is fresh
  /// The controller's stall monitor (no progress over its window) -> Hold as blocked, with
  /// the reason (holdReason()), still stepping, until progress resumes; blocked longer than
  /// this -> safe stop (kBlocked). 0: hold as long as it takes.
  double blocked_timeout_s = 0.0;

  /// SIGINT/SIGTERM flag (signals.hpp); set -> safe stop and a clean exit. May be null.
  const std::atomic<bool>* stop_flag = nullptr;
  /// Print the cycle statistics to stderr between cycles when set (SIGUSR1); cleared after. May be null.
  std::atomic<bool>* report_flag = nullptr;
  /// Optional monotonic clock (ns) for the per-component timing of every cycle
  /// (Application::lastCycleTiming(); ramo bench). Also given to the controller as
  /// ControllerConfig::clock_ns, so Outputs::timing is filled. Null (the default): no
  /// timing and no clock reads (when the task's ControllerConfig::clock_ns is null too).
  std::int64_t (*clock_ns)() = nullptr;
  /// Start-up check (docs/firmware.md): before Ready every measured joint must lie within its
  /// URDF limits widened by this margin (rad or m), else the drives are disabled and the
  /// firmware stops with fw_fault::kJointLimits. 0.01 rad covers a safe stop's target landing
  /// on the limit plus the drive's following error at rest; a wrong offset_rad or counts
  /// per radian is far larger.
  double start_limit_margin = 0.01;
};

/// Why the start-up check refused (Application::startUpRefusal()): joint index (-1: none),
/// its measured position and its URDF limits, rad or m.
struct StartUpRefusal {
  int joint = -1;
  double value = 0.0, lower = 0.0, upper = 0.0, margin = 0.0;
};

/// The time of one Application::cycle() by part, in ns (FirmwareOptions::clock_ns; all zero
/// without a clock). decode + supervisor + controller + warm_up + encode = total, up to the
/// few clock reads between them.
struct CycleTiming {
  std::int64_t decode = 0;      ///< advance and drain every bus, dispatch to the drives and the skin, drive updates, joint and skin states, perception read
  std::int64_t supervisor = 0;  ///< fault checks, the state machine, rate limiter and safe stop (without the step)
  std::int64_t controller = 0;  ///< Controller::step of this cycle (0 when none ran)
  StepTiming step;              ///< Outputs::timing of that step (zero when none ran)
  bool stepped = false;         ///< a controller step ran (Approach, Hold)
  /// Ready -> Approach only: the discarded warm-up step and the two start() calls around it.
  /// Kept out of `controller` and `step` (they describe the cycle's real step); in `total`.
  std::int64_t warm_up = 0;
  std::int64_t encode = 0;      ///< RPDO1 encode and send (+ SYNC) on every bus
  std::int64_t total = 0;       ///< the whole cycle()
};

/// Called by the executor after every cycle (host-sim: the plant's step). Must not allocate.
class CycleHook {
 public:
  virtual ~CycleHook() = default;
  virtual void afterCycle(std::uint64_t cycle) = 0;
};

template <class D>
class Application {
 public:
  static constexpr int kJ = D::kJoints;
  using VecJ = Eigen::Matrix<double, kJ, 1>;
  using Ctl = Controller<D>;
  using Perception = PerceptionHandoff<D::kCloudCapacity>;

  /// `buses[i]` is the transport of `bus.buses[i]` (not owned; must outlive the
  /// application). Checks the URDF joint names against the bus's joints and configures
  /// the controller; throws config::ConfigError on a mismatch (start-up).
  Application(std::unique_ptr<config::Task<D>> task, const config::BusConfig& bus, std::vector<hal::CanBus*> buses,
              const FirmwareOptions& options = {});
  Application(const Application&) = delete;
  Application& operator=(const Application&) = delete;

  /// One cycle at cycle-clock time `now_ns`; `lateness_ns` is how late the cycle is for
  /// the watchdog (runCycle: the wake-up lateness, or how far the previous cycle ran past
  /// its next deadline, whichever is larger). Allocation-free.
  void cycle(std::int64_t now_ns, std::int64_t lateness_ns = 0);

  /// Sleeps until the next deadline on `clock`, runs one cycle, accounts it, then calls
  /// the hook. The first call starts the schedule at clock.nowNs(). A cycle that ends after
  /// the next deadline (a compute overrun: the deadlines it covered are dropped, so the next
  /// wake-up is on time) counts for the watchdog of the next cycle by how far it ran over.
  /// Allocation-free.
  void runCycle(Clock& clock, CycleHook* hook = nullptr);
  /// runCycle() until kStopped (or kDone with `stop_when_done`) or `max_cycles` (0: no
  /// limit). Returns the cycles run.
  std::uint64_t run(Clock& clock, std::uint64_t max_cycles = 0, CycleHook* hook = nullptr, bool stop_when_done = false);

  /// Requests a safe stop (the same path as a signal).
  void requestStop() { stop_requested_ = true; }

  [[nodiscard]] SupervisorState state() const { return state_; }
  [[nodiscard]] std::uint32_t faults() const { return faults_; }
  /// Why the supervisor holds (or last held) the approach.
  [[nodiscard]] HoldReason holdReason() const { return hold_reason_; }

  [[nodiscard]] const CycleStats& stats() const { return stats_; }
  [[nodiscard]] std::uint64_t cycles() const { return cycle_; }
  [[nodiscard]] double period() const { return dt_; }
  /// Position targets sent this cycle (rad, per URDF joint) and their rate (rad/s).
  [[nodiscard]] const VecJ& targets() const { return target_; }
  [[nodiscard]] const VecJ& targetVelocity() const { return target_v_; }
  /// Measured joint positions and velocities of this cycle.
  [[nodiscard]] const VecJ& measuredPositions() const { return q_; }
  /// True while targets come from the rate limiter (Ready .. QuickStop); before that the
  /// drivers send the actual position.
  [[nodiscard]] bool commanding() const { return commanding_; }
  [[nodiscard]] const typename Ctl::Outputs& controllerOutputs() const { return out_; }
  /// Per-part time of the last cycle() (all zero without FirmwareOptions::clock_ns).
  [[nodiscard]] const CycleTiming& lastCycleTiming() const { return timing_; }
  [[nodiscard]] Ctl& controller() { return *ctl_; }
  [[nodiscard]] Perception& perception() { return *perception_; }
  /// The perception side's self-filter (self_filter.hpp); null when the task filters
  /// nothing (no link hull and no object solid, or perception.self_filter: false).
  [[nodiscard]] const SelfFilter<kJ>* selfFilter() const { return self_filter_.get(); }
  [[nodiscard]] const config::Task<D>& task() const { return *task_; }
  [[nodiscard]] const VecJ& velocityLimit() const { return v_max_; }
  [[nodiscard]] const VecJ& accelerationLimit() const { return a_max_; }
  /// The driver of URDF joint j.
  [[nodiscard]] const hal::Cia402Drive& drive(int j) const;
  [[nodiscard]] std::size_t busCount() const { return buses_.size(); }
  /// Controller steps so far (cycles in Approach or Hold that ran Controller::step; the
  /// discarded warm-up step is not counted). controllerOutputs() is the last step's.
  [[nodiscard]] std::uint64_t controllerSteps() const { return controller_steps_; }
  /// Cycles spent in each state so far.
  [[nodiscard]] std::uint64_t cyclesIn(SupervisorState s) const { return state_cycles_[static_cast<std::size_t>(s)]; }
  /// The first joint found outside its limits at start-up (fw_fault::kJointLimits); joint -1 when none.
  [[nodiscard]] const StartUpRefusal& startUpRefusal() const { return refusal_; }

 private:
  struct JointMap {
    std::size_t bus = 0, drive = 0;
  };
  void enter(SupervisorState s);
  void safeStop(std::uint32_t reason);
  /// Steps 3 and 4 of cycle(): stop faults, the state machine, the safe stop (supervisor.cpp).
  void supervise(std::int64_t now_ns, std::int64_t lateness_ns);
  std::uint32_t driveFaults();
  void rateLimit(const VecJ& v_wanted);
  [[nodiscard]] HoldReason blockedReason() const;
  void makeSelfFilter();

  std::unique_ptr<config::Task<D>> task_;
  std::unique_ptr<Ctl> ctl_;
  std::unique_ptr<Perception> perception_;
  std::unique_ptr<SelfFilter<kJ>> self_filter_;  ///< perception_'s filter (destroyed first; perception_ no longer calls it then)
  FirmwareOptions options_;
  std::vector<hal::CanBus*> buses_;
  std::vector<std::unique_ptr<hal::Cia402BusMaster>> masters_;
  std::vector<std::unique_ptr<hal::SkinDecoder>> skins_;  ///< per bus, may be null
  std::vector<std::vector<double>> bus_targets_;          ///< per bus, per drive (start-up sized)
  std::vector<bool> bus_sync_;
  std::array<JointMap, static_cast<std::size_t>(kJ)> joints_{};
  int skin_bus_ = -1;

  double dt_ = 0.001;
  std::uint64_t cycle_ = 0;
  std::uint64_t controller_steps_ = 0;
  SupervisorState state_ = SupervisorState::kBoot;
  std::array<std::uint64_t, 10> state_cycles_{};
  StartUpRefusal refusal_;
  std::uint64_t state_since_ = 0;
  std::uint32_t faults_ = 0;
  bool stop_requested_ = false;
  bool commanding_ = false;
  bool have_prev_q_ = false;
  std::int64_t stale_since_ns_ = -1;
  bool object_fresh_ = false;  ///< this cycle's object pose is within perception_max_age_s
  std::int64_t blocked_since_ns_ = -1;
  HoldReason hold_reason_ = HoldReason::kNone;

  VecJ q_ = VecJ::Zero(), qd_ = VecJ::Zero(), q_prev_ = VecJ::Zero();
  VecJ target_ = VecJ::Zero(), target_v_ = VecJ::Zero();
  VecJ v_max_ = VecJ::Zero(), a_max_ = VecJ::Zero(), lower_ = VecJ::Zero(), upper_ = VecJ::Zero();
  typename Ctl::Inputs in_;
  typename Ctl::Outputs out_;
  typename Ctl::Outputs warm_up_out_;  ///< the discarded warm-up step of Ready -> Approach
  typename Ctl::State warm_up_state_;  ///< the state the warm-up step restores

  std::int64_t (*clock_ns_)() = nullptr;  ///< options_.clock_ns, else the controller config's
  CycleTiming timing_;

  CycleStats stats_;
  bool scheduled_ = false;
  std::int64_t next_deadline_ns_ = 0;
  std::int64_t missed_ns_ = 0;  ///< how far the last cycle ended after its next deadline (watchdog)
  std::int64_t period_ns_ = 1000000;
};

extern template class Application<SuctionDims>;
extern template class Application<GripperDims>;
#if RAMO_HAS_SUCTION7
extern template class Application<Suction7Dims>;
#endif
#if RAMO_HAS_GRIPPER7
extern template class Application<Gripper7Dims>;
#endif

}  // namespace ramo::firmware
