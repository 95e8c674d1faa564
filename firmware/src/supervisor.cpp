#include "ramo/firmware/supervisor.hpp"

#include <cstdint>
#include <limits>

#include "ramo/core/controller/safe_stop.hpp"
#include "ramo/firmware/application.hpp"

namespace ramo::firmware {

const char* toString(SupervisorState s) {
  switch (s) {
    case SupervisorState::kBoot: return "boot";
    case SupervisorState::kConfigure: return "configure";
    case SupervisorState::kEnable: return "enable";
    case SupervisorState::kReady: return "ready";
    case SupervisorState::kApproach: return "approach";
    case SupervisorState::kHold: return "hold";
    case SupervisorState::kDone: return "done";
    case SupervisorState::kSafeStop: return "safe_stop";
    case SupervisorState::kQuickStop: return "quick_stop";
    case SupervisorState::kStopped: return "stopped";
  }
  return "?";
}

const char* toString(HoldReason r) {
  switch (r) {
    case HoldReason::kNone: return "";
    case HoldReason::kPerceptionStale: return "perception stale";
    case HoldReason::kCloudStale: return "point cloud stale";
    case HoldReason::kBlockedTool: return "blocked: obstacle at the tool";
    case HoldReason::kBlockedLink: return "blocked: obstacle at an arm link";
    case HoldReason::kBlockedSelf: return "blocked: the arm against itself (self-collision)";
    case HoldReason::kBlockedPath: return "blocked: obstacle on the path ahead";
    case HoldReason::kBlockedSkin: return "blocked: person near the skin";
    case HoldReason::kBlockedJointLimit: return "blocked: joint at its limit";
    case HoldReason::kBlockedSingularity: return "blocked: arm at a singularity";
    case HoldReason::kNoProgress: return "blocked: no progress";
  }
  return "?";
}

const char* fwFaultText(std::uint32_t bit) {
  switch (bit) {
    case fw_fault::kDriveFault: return "drive fault";
    case fw_fault::kEmcy: return "EMCY";
    case fw_fault::kHeartbeat: return "heartbeat/PDO loss";
    case fw_fault::kBusOff: return "bus-off";
    case fw_fault::kPerceptionStale: return "stale perception";
    case fw_fault::kQpFallback: return "QP fallback";
    case fw_fault::kWatchdog: return "loop watchdog";
    case fw_fault::kSignal: return "stop signal";
    case fw_fault::kStartUp: return "drive start-up";
    case fw_fault::kTaskStart: return "task start refused";
    case fw_fault::kJointLimits: return "joint outside its limits at start-up";
    case fw_fault::kBlocked: return "approach blocked";
    default: return "?";
  }
}

// Why a stalled approach is blocked, from the controller outputs of the cycle.
template <class D>
HoldReason Application<D>::blockedReason() const {
  const auto& cfg = task_->config;
  const double near = cfg.d_th + 0.01;
  if (out_.min_tool_distance < near) return HoldReason::kBlockedTool;
  if (out_.min_link_distance < near) return HoldReason::kBlockedLink;
  if (out_.min_self_distance < cfg.self_threshold + 0.01) return HoldReason::kBlockedSelf;
  if (out_.min_skin_distance < 0.15) return HoldReason::kBlockedSkin;
  if (out_.faults.has(Fault::kJointLimit)) return HoldReason::kBlockedJointLimit;
  if (out_.min_traj_distance < near) return HoldReason::kBlockedPath;
  // The path asks for a pose this configuration cannot take (e.g. the UR wrist centre pulled
  // onto the shoulder singularity when the object moved towards the base): the tool lags in
  // the direction the arm has lost, and no obstacle explains the stall (docs/controller.md).
  if (out_.sigma_min < cfg.gains.damping_zone) return HoldReason::kBlockedSingularity;
  return HoldReason::kNoProgress;
}

// The supervisor of Application<D>::cycle() (its steps 3 and 4, docs/firmware.md): the
// faults that stop whatever runs, the state machine boot -> configure -> enable -> ready ->
// approach/hold -> done, and the safe stop -> quick stop -> stopped sequence on the
// position targets. Called once per cycle after the buses are drained and in_ is filled;
// it sets target_ / target_v_ for step 5 (encode). Allocation-free.
template <class D>
void Application<D>::supervise(std::int64_t now_ns, std::int64_t lateness_ns) {
  std::int64_t (*const clock)() = clock_ns_;
  // 3. Faults that stop whatever is running.
  std::uint32_t stop = driveFaults();
  if (options_.watchdog_s > 0.0 && static_cast<double>(lateness_ns) * 1e-9 > options_.watchdog_s) stop |= fw_fault::kWatchdog;
  if (stop_requested_ || (options_.stop_flag != nullptr && options_.stop_flag->load(std::memory_order_relaxed))) {
    stop |= fw_fault::kSignal;
  }
  if (stop != 0u) safeStop(stop);

  // 4. The supervisor.
  switch (state_) {
    case SupervisorState::kBoot:
      for (auto& m : masters_) m->startAll();
      enter(SupervisorState::kConfigure);
      break;
    case SupervisorState::kConfigure: {
      bool running = true;
      for (int j = 0; j < kJ; ++j) running = running && drive(j).status().phase == hal::DrivePhase::kRunning;
      if (running) {
        for (auto& m : masters_) m->enableAll();
        enter(SupervisorState::kEnable);
      }
      break;
    }
    case SupervisorState::kEnable: {
      bool enabled = true;
      for (int j = 0; j < kJ; ++j) enabled = enabled && drive(j).status().operational();
      if (enabled) {
        // Start-up state check: a joint measured outside its limits (a wrong offset_rad or
        // counts per radian, a robot moved by hand past a limit) is never commanded.
        const double m = options_.start_limit_margin;
        for (int j = 0; j < kJ && refusal_.joint < 0; ++j) {
          if (!drive(j).status().position_valid || !(q_[j] >= lower_[j] - m && q_[j] <= upper_[j] + m)) {
            refusal_ = {j, q_[j], lower_[j], upper_[j], m};
          }
        }
        if (refusal_.joint >= 0) {
          safeStop(fw_fault::kJointLimits);
          break;
        }
        target_ = q_;
        target_v_.setZero();
        commanding_ = true;
        enter(SupervisorState::kReady);
      }
      break;
    }
    case SupervisorState::kReady:
      rateLimit(VecJ::Zero());
      if (options_.start_when_ready && in_.object_known) {
        in_.q = target_;  // start the task from the position the drives hold (no jump)
        in_.qd.setZero();
        // Warm-up: one discarded step from the started task ("save, step, restore": the
        // controller's State is everything a step carries on, so the restored controller
        // is bit for bit the one start() left). The first step of a freshly started task
        // costs 3-5x a normal cycle: some of it is the first touch of its storage and code
        // (bench_controller, first_us), most is the start posture's own work (every
        // instance hull ahead of the tool, a cold QP: measured in session 14, README bench
        // row), which the first Approach cycle then does again. Paying the first touch here,
        // in a cycle without motion, keeps the first Approach cycle within the moving
        // cycles' worst case. Deterministic: the same inputs give the same warm-up.
        const std::int64_t w0 = clock != nullptr ? clock() : 0;
        const bool started = ctl_->start(in_) == ControllerStatus::kOk;
        if (started) {
          warm_up_state_ = ctl_->state();
          ctl_->step(in_, warm_up_out_);
          ctl_->setState(warm_up_state_);
        }
        if (clock != nullptr) timing_.warm_up = clock() - w0;
        if (started) {
          enter(SupervisorState::kApproach);
        } else {
          safeStop(fw_fault::kTaskStart);
        }
      }
      break;
    case SupervisorState::kApproach:
    case SupervisorState::kHold: {
      const std::int64_t c0 = clock != nullptr ? clock() : 0;
      ctl_->step(in_, out_);
      if (clock != nullptr) {
        timing_.controller = clock() - c0;
        timing_.step = out_.timing;
        timing_.stepped = true;
      }
      ++controller_steps_;
      const FaultSet& f = out_.faults;
      const bool qp_failed = f.has(Fault::kQpInfeasible) || f.has(Fault::kQpNumerical) || f.has(Fault::kNonFiniteInput) ||
                             f.has(Fault::kNotStarted) || (f.has(Fault::kQpIterationLimit) && out_.fallback);
      if (qp_failed) {
        safeStop(fw_fault::kQpFallback);
        break;
      }
      if (!in_.object_known) {
        // A stale cloud reaches the controller as an unknown object (application.cpp), so
        // it holds the same way; the reason says which input went stale. The timeout runs
        // from the first stale cycle, whichever input it was.
        const HoldReason why = object_fresh_ ? HoldReason::kCloudStale : HoldReason::kPerceptionStale;
        if (state_ != SupervisorState::kHold || !isStale(hold_reason_)) {
          enter(SupervisorState::kHold);
          hold_reason_ = why;
          stale_since_ns_ = now_ns;
        } else if (static_cast<double>(now_ns - stale_since_ns_) * 1e-9 > options_.hold_timeout_s) {
          safeStop(fw_fault::kPerceptionStale);
          break;
        } else {
          hold_reason_ = why;
        }
      } else if (out_.stalled && !out_.goal_reached) {
        // No progress over the controller's stall window: Hold as blocked, with the reason,
        // still stepping (the approach resumes by itself when the way clears). A re-plan by
        // restarting the task from here was tried and measured worse: it runs the whole
        // s-profile again from s = 0 however short the remaining path (D: +7 s).
        if (state_ != SupervisorState::kHold || isStale(hold_reason_)) {
          enter(SupervisorState::kHold);
          hold_reason_ = blockedReason();
          blocked_since_ns_ = now_ns;
        } else if (options_.blocked_timeout_s > 0.0 &&
                   static_cast<double>(now_ns - blocked_since_ns_) * 1e-9 > options_.blocked_timeout_s) {
          safeStop(fw_fault::kBlocked);
          break;
        }
      } else if (state_ == SupervisorState::kHold) {
        enter(SupervisorState::kApproach);
      }
      rateLimit(out_.qd_cmd);
      if (out_.goal_reached) enter(SupervisorState::kDone);
      break;
    }
    case SupervisorState::kDone:
      rateLimit(VecJ::Zero());
      break;
    case SupervisorState::kSafeStop:
    case SupervisorState::kQuickStop:
    case SupervisorState::kStopped:
      break;
  }
  // Safe stop (possibly entered above in this cycle): deceleration within each joint's
  // acceleration limit, synchronised unless that would carry a joint past its URDF limit
  // (core/controller/safe_stop.hpp), then quick stop and disable. The stop is computed on
  // the position targets, not the measured positions: target_ is what the drives are told
  // to reach and it integrates exactly as target_ += v dt, the integration safeStopVelocity's
  // stopping distance is exact for, so the last target (where the drives come to rest) is
  // within the limits; the measured position lags the target by the drive's following
  // error (room from it would be too large) and is stale or absent for a drive that faulted
  // or fell silent, the very cases that start this stop.
  if (state_ == SupervisorState::kSafeStop) {
    const VecJ v = safeStopVelocity<kJ>(target_, lower_, upper_, a_max_, dt_, target_v_);
    target_ += v * dt_;
    target_v_ = v;
    if ((v.array() == 0.0).all()) {
      for (auto& m : masters_) {
        for (std::size_t k = 0; k < m->size(); ++k) m->drive(k).quickStop();
      }
      enter(SupervisorState::kQuickStop);
    }
  } else if (state_ == SupervisorState::kQuickStop) {
    if (cycle_ - state_since_ >= static_cast<std::uint64_t>(options_.quick_stop_cycles)) {
      for (auto& m : masters_) {
        for (std::size_t k = 0; k < m->size(); ++k) m->drive(k).disable();
      }
      enter(SupervisorState::kStopped);
      commanding_ = false;
    }
  }
}

template void Application<SuctionDims>::supervise(std::int64_t, std::int64_t);
template void Application<GripperDims>::supervise(std::int64_t, std::int64_t);
template HoldReason Application<SuctionDims>::blockedReason() const;
template HoldReason Application<GripperDims>::blockedReason() const;
#if RAMO_HAS_SUCTION7
template void Application<Suction7Dims>::supervise(std::int64_t, std::int64_t);
template HoldReason Application<Suction7Dims>::blockedReason() const;
#endif
#if RAMO_HAS_GRIPPER7
template void Application<Gripper7Dims>::supervise(std::int64_t, std::int64_t);
template HoldReason Application<Gripper7Dims>::blockedReason() const;
#endif

}  // namespace ramo::firmware
