#include "ramo/firmware/application.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "ramo/config/arm_capsules.hpp"
#include "ramo/core/controller/safe_stop.hpp"

namespace ramo::firmware {

namespace {
constexpr std::size_t kMaxFramesPerBus = 256;
}

template <class D>
Application<D>::Application(std::unique_ptr<config::Task<D>> task, const config::BusConfig& bus,
                            std::vector<hal::CanBus*> buses, const FirmwareOptions& options)
    : task_(std::move(task)), ctl_(std::make_unique<Ctl>()), options_(options), buses_(std::move(buses)) {
  const std::string& urdf = task_->description.urdf;
  if (buses_.size() != bus.buses.size()) {
    throw config::ConfigError(bus.file, 0, "firmware: " + std::to_string(bus.buses.size()) + " buses configured but " +
                                               std::to_string(buses_.size()) + " transports given");
  }
  for (hal::CanBus* b : buses_) {
    if (b == nullptr) throw config::ConfigError(bus.file, 0, "firmware: a bus has no transport");
  }
  std::vector<std::string> names;
  for (const JointDescription& j : task_->chain.description.joints) names.push_back(j.name);
  config::checkJointNames(bus, names, urdf);
  const double dt_task = task_->config.dt;
  if (std::abs(bus.cycle_period_s - dt_task) > 1e-9) {
    throw config::ConfigError(bus.file, 0, "cycle period " + std::to_string(bus.cycle_period_s) +
                                               " s differs from the task's cycle.period " + std::to_string(dt_task) +
                                               " s (" + task_->description.file + ")");
  }
  dt_ = dt_task;
  period_ns_ = static_cast<std::int64_t>(std::llround(dt_ * 1e9));

  for (std::size_t b = 0; b < bus.buses.size(); ++b) {
    const config::BusEntry& e = bus.buses[b];
    auto m = std::make_unique<hal::Cia402BusMaster>();
    for (std::size_t k = 0; k < e.drives.size(); ++k) {
      if (!m->addDrive(e.drives[k].drive)) {
        throw config::ConfigError(bus.file, e.drives[k].line, "firmware: too many drives or a duplicate node id on bus " + e.name);
      }
      for (int j = 0; j < kJ; ++j) {
        if (names[static_cast<std::size_t>(j)] == e.drives[k].joint) joints_[static_cast<std::size_t>(j)] = {b, k};
      }
    }
    masters_.push_back(std::move(m));
    bus_targets_.emplace_back(e.drives.size(), 0.0);
    bus_sync_.push_back(e.sync && !e.drives.empty());
    if (e.skin) {
      skins_.push_back(std::make_unique<hal::SkinDecoder>(e.skin->skin));
      if (skin_bus_ < 0) skin_bus_ = static_cast<int>(b);
    } else {
      skins_.push_back(nullptr);
    }
  }
  if (task_->config.skin_count > 0) {
    if (skin_bus_ < 0) {
      throw config::ConfigError(task_->description.file, task_->description.skin_line,
                                "the task has skin cells but " + bus.file + " has no skin bus");
    }
    const std::size_t cells = skins_[static_cast<std::size_t>(skin_bus_)]->cells();
    if (static_cast<std::size_t>(task_->config.skin_count) > cells) {
      throw config::ConfigError(task_->description.file, task_->description.skin_line,
                                "the task has " + std::to_string(task_->config.skin_count) + " skin cells, the skin bus only " +
                                    std::to_string(cells));
    }
  }
  if (options_.clock_ns != nullptr) task_->config.clock_ns = options_.clock_ns;  // Outputs::timing too
  clock_ns_ = task_->config.clock_ns;
  if (ctl_->configure(task_->chain, task_->model, task_->deformation, task_->manifold, task_->config) != ControllerStatus::kOk) {
    throw config::ConfigError(task_->description.file, 0, "the controller refused the task's configuration");
  }
  v_max_ = task_->chain.velocity_limit;
  a_max_ = task_->config.joint_acceleration;
  lower_ = task_->chain.lower;
  upper_ = task_->chain.upper;
  perception_ = std::make_unique<Perception>(options_.perception_max_age_s, options_.cloudMaxAge());
  makeSelfFilter();
  // Start-up warm-up: one controller step from a plausible state (the middle of the joint
  // ranges, at rest, the task's object pose, the empty cloud), so that the storage and code
  // of a step are first touched here, at start-up, and not in a cycle: the first step of a
  // fresh controller costs 0.25-0.3 ms (ramo bench --rerun of the Ready -> Approach cycle),
  // a later one ~0.02 ms. Restoring the configured state then returns the controller to not
  // started (the State is all a step changes), so no output changes.
  {
    typename Ctl::Inputs w = in_;
    w.q = 0.5 * (lower_ + upper_);
    w.qd.setZero();
    w.object = task_->object_pose;
    w.object_known = true;
    w.cloud = &perception_->cloud();
    warm_up_state_ = ctl_->state();
    if (ctl_->start(w) == ControllerStatus::kOk) ctl_->step(w, warm_up_out_);
    ctl_->setState(warm_up_state_);
  }
}

template <class D>
const hal::Cia402Drive& Application<D>::drive(int j) const {
  const JointMap& m = joints_[static_cast<std::size_t>(j)];
  return masters_[m.bus]->drive(m.drive);
}

template <class D>
void Application<D>::enter(SupervisorState s) {
  state_ = s;
  state_since_ = cycle_;
}

template <class D>
std::uint32_t Application<D>::driveFaults() {
  namespace df = hal::drive_fault;
  std::uint32_t out = 0;
  for (std::size_t b = 0; b < masters_.size(); ++b) {
    if (buses_[b]->state() == hal::BusState::kBusOff) out |= fw_fault::kBusOff;
    const hal::Cia402BusMaster& m = *masters_[b];
    for (std::size_t k = 0; k < m.size(); ++k) {
      const std::uint32_t f = m.drive(k).status().faults;
      if ((f & (df::kDriveFault | df::kFollowingError | df::kLeftOperation)) != 0u) out |= fw_fault::kDriveFault;
      if ((f & df::kEmcy) != 0u) out |= fw_fault::kEmcy;
      if ((f & (df::kHeartbeatTimeout | df::kPdoTimeout | df::kNmtStateLost | df::kUnexpectedBoot)) != 0u) out |= fw_fault::kHeartbeat;
      if ((f & df::kBusOff) != 0u) out |= fw_fault::kBusOff;
      if ((f & (df::kSdoAbort | df::kSdoTimeout | df::kBootTimeout | df::kEnableTimeout)) != 0u) out |= fw_fault::kStartUp;
      if (m.drive(k).status().phase == hal::DrivePhase::kFailed) out |= fw_fault::kStartUp;
    }
  }
  return out;
}

template <class D>
void Application<D>::rateLimit(const VecJ& v_wanted) {
  // Velocity- and acceleration-limited integration of the position target: never a jump.
  // Last, the position limits on the target itself: the controller keeps the *measured*
  // position stoppable (row 8), and a drive that lags its target lets the target run
  // v * lag past a limit (issue 19: 66 counts); here the target, which is what the drives
  // are sent and what a safe stop integrates, stays stoppable inside the limits too.
  // Bit-identical wherever this bound does not bind (away from the limits).
  VecJ lb, ub;
  stoppableVelocityBounds<kJ>(target_, lower_, upper_, v_max_, a_max_, dt_, lb, ub);
  for (int j = 0; j < kJ; ++j) {
    double v = std::isfinite(v_wanted[j]) ? v_wanted[j] : 0.0;
    v = std::clamp(v, -v_max_[j], v_max_[j]);
    const double dv = a_max_[j] * dt_;
    v = std::clamp(v, target_v_[j] - dv, target_v_[j] + dv);
    v = std::clamp(v, std::min(lb[j], 0.0), std::max(ub[j], 0.0));
    target_v_[j] = v;
    target_[j] += v * dt_;
  }
}

template <class D>
void Application<D>::safeStop(std::uint32_t reason) {
  faults_ |= reason;
  if (state_ == SupervisorState::kSafeStop || state_ == SupervisorState::kQuickStop || state_ == SupervisorState::kStopped) return;
  if (!commanding_) {
    // Nothing was commanded: the drives are not enabled (or just enabling); disable them.
    for (auto& m : masters_) {
      for (std::size_t k = 0; k < m->size(); ++k) m->drive(k).disable();
    }
    enter(SupervisorState::kStopped);
    return;
  }
  enter(SupervisorState::kSafeStop);
}

template <class D>
void Application<D>::cycle(std::int64_t now_ns, std::int64_t lateness_ns) {
  // Timing (FirmwareOptions::clock_ns): a branch per mark when off, a clock read when on.
  std::int64_t (*const clock)() = clock_ns_;
  const std::int64_t t_begin = clock != nullptr ? clock() : 0;
  if (clock != nullptr) timing_ = CycleTiming{};
  const std::int64_t now_us = now_ns / 1000;
  // 1. Drain every bus into its drives and the skin decoder; update the drives.
  for (std::size_t b = 0; b < buses_.size(); ++b) {
    hal::CanBus& bus = *buses_[b];
    hal::Cia402BusMaster& m = *masters_[b];
    hal::SkinDecoder* skin = skins_[b].get();
    bus.advanceTo(now_us);
    hal::CanFrame f;
    for (std::size_t n = 0; n < kMaxFramesPerBus && bus.receive(f) == hal::ReceiveResult::kOk; ++n) {
      const hal::FrameResult r = m.size() > 0 ? m.dispatch(f) : hal::FrameResult::kNotMine;
      if (r == hal::FrameResult::kNotMine && skin != nullptr) static_cast<void>(skin->onFrame(f, cycle_));
    }
    m.update(cycle_, bus.state());
  }
  // 2. Joint and skin states.
  for (int j = 0; j < kJ; ++j) {
    const hal::Cia402Drive& d = drive(j);
    q_[j] = d.status().position_rad;
    if (d.config().tpdo_velocity) {
      qd_[j] = d.status().velocity_rad_s;
    } else {
      qd_[j] = have_prev_q_ ? (q_[j] - q_prev_[j]) / dt_ : 0.0;
    }
  }
  q_prev_ = q_;
  have_prev_q_ = true;
  // The self-filter's history: only positions every drive has reported (a joint at 0 before
  // its first TPDO would place the arm's spheres where the arm is not).
  if (self_filter_ != nullptr) {
    bool all_valid = true;
    for (int j = 0; j < kJ; ++j) all_valid = all_valid && drive(j).status().position_valid;
    if (all_valid) self_filter_->recordJoints(now_ns, q_);
  }
  in_.t = static_cast<double>(cycle_) * dt_;
  in_.q = q_;
  in_.qd = qd_;
  object_fresh_ = perception_->object(now_ns, in_.object);
  in_.cloud = &perception_->cloud();
  // A stale point cloud holds as a stale object pose does (the controller is told the
  // object is unknown and stands still): avoiding what an old cloud showed does not avoid
  // what has moved since. The supervisor names the input that went stale.
  in_.object_known = object_fresh_ && perception_->cloudFresh(now_ns);
  if (skin_bus_ >= 0) {
    const hal::SkinDecoder& sd = *skins_[static_cast<std::size_t>(skin_bus_)];
    for (int i = 0; i < task_->config.skin_count; ++i) {
      const hal::SkinCellReading r = sd.cell(static_cast<std::size_t>(i), cycle_);
      // The sample's age dates it for the controller's estimate of the person's speed.
      in_.skin[static_cast<std::size_t>(i)] = {r.valid() ? r.distance_m : std::numeric_limits<double>::infinity(), r.valid(),
                                               static_cast<double>(r.age_cycles) * dt_};
    }
  }

  const std::int64_t t_decoded = clock != nullptr ? clock() : 0;
  if (clock != nullptr) timing_.decode = t_decoded - t_begin;

  // 3.-4. Faults, the supervisor's state machine and the safe stop (supervisor.cpp).
  supervise(now_ns, lateness_ns);

  const std::int64_t t_supervised = clock != nullptr ? clock() : 0;

  // 5. RPDO1 targets + SYNC on every bus with drives.
  for (std::size_t b = 0; b < buses_.size(); ++b) {
    hal::Cia402BusMaster& m = *masters_[b];
    if (m.size() == 0) continue;
    std::vector<double>& t = bus_targets_[b];
    for (int j = 0; j < kJ; ++j) {
      if (joints_[static_cast<std::size_t>(j)].bus == b) t[joints_[static_cast<std::size_t>(j)].drive] = target_[j];
    }
    hal::TxBatch tx;
    m.encode(t.data(), t.size(), tx, bus_sync_[b]);
    m.send(*buses_[b], tx);
  }
  state_cycles_[static_cast<std::size_t>(state_)] += 1;
  ++cycle_;
  if (clock != nullptr) {
    const std::int64_t t_end = clock();
    timing_.encode = t_end - t_supervised;
    timing_.supervisor = t_supervised - t_decoded - timing_.controller - timing_.warm_up;
    timing_.total = t_end - t_begin;
  }
}

template <class D>
void Application<D>::runCycle(Clock& clock, CycleHook* hook) {
  if (!scheduled_) {
    next_deadline_ns_ = clock.nowNs();
    scheduled_ = true;
  }
  clock.sleepUntil(next_deadline_ns_);
  const std::int64_t now = clock.nowNs();
  const std::int64_t late = std::max<std::int64_t>(0, now - next_deadline_ns_);
  const std::int64_t t0 = monotonicNs();
  cycle(now, std::max(late, missed_ns_));
  const std::int64_t compute = monotonicNs() - t0;
  next_deadline_ns_ += period_ns_;
  const std::int64_t after = clock.nowNs();
  // Did this cycle end after the deadline of the next one? (Measured on the cycle clock;
  // the realignment below would hide it from the next wake-up's lateness.)
  missed_ns_ = std::max<std::int64_t>(0, after - next_deadline_ns_);
  stats_.cycles += 1;
  stats_.compute.add(compute);
  stats_.lateness.add(late);
  stats_.worst_lateness_ns = std::max(stats_.worst_lateness_ns, late);
  stats_.worst_compute_ns = std::max(stats_.worst_compute_ns, compute);
  stats_.worst_miss_ns = std::max(stats_.worst_miss_ns, missed_ns_);
  if (late > period_ns_ || compute > period_ns_ || missed_ns_ > 0) stats_.overruns += 1;
  while (next_deadline_ns_ < after) {  // realign after an overrun: drop the missed deadlines
    next_deadline_ns_ += period_ns_;
    stats_.skipped_deadlines += 1;
  }
  if (options_.report_flag != nullptr && options_.report_flag->exchange(false, std::memory_order_relaxed)) {
    printCycleStats(stats_, stderr);
  }
  if (hook != nullptr) hook->afterCycle(cycle_ - 1);
}

template <class D>
std::uint64_t Application<D>::run(Clock& clock, std::uint64_t max_cycles, CycleHook* hook, bool stop_when_done) {
  std::uint64_t n = 0;
  while (max_cycles == 0 || n < max_cycles) {
    runCycle(clock, hook);
    ++n;
    if (state_ == SupervisorState::kStopped) break;
    if (stop_when_done && state_ == SupervisorState::kDone) break;
  }
  return n;
}

template <class D>
void Application<D>::makeSelfFilter() {
  const config::SelfFilterDescription& f = task_->description.self_filter;
  SelfFilterSettings st;
  st.robot_margin = f.robot_margin;
  st.object_margin = f.object_margin;
  st.max_joint_lag_ns = std::llround(f.max_joint_lag * 1e9);
  st.object = f.object && config::objectSolid(task_->description, st.object_solid);
  std::vector<SelfFilterPart> parts;
  // The robot's points go only with a link hull: with the tool hull alone the arm's points
  // would stay and the filter would remove a part of the robot, not the robot.
  if (f.robot && !task_->config.link_hull.empty()) {
    if (!f.robot_model.empty()) {
      // The arm's surface model (self_filter.hpp: the link hull's room to spare would hide
      // an obstacle pressed into it); its errors carry the capsule file's line.
      for (const config::ArmCapsule& c : config::loadArmCapsules(f.robot_model, task_->chain.description)) {
        parts.push_back({c.body, c.a, c.b, c.radius});
      }
    } else {
      for (const collision::LinkSphere& ls : task_->config.link_hull) {
        parts.push_back(SelfFilterPart::sphere(ls.body, ls.centre, ls.radius));
      }
      for (const config::LinkSphereDescription& s : task_->description.filter_spheres) {
        const int link = findLink(task_->chain, s.link);
        if (link < 0) {
          throw config::ConfigError(s.file, s.line, "filter_only sphere on '" + s.link + "', which is not a link of the chain");
        }
        const LinkDescription& ld = task_->chain.description.links[static_cast<std::size_t>(link)];
        parts.push_back(SelfFilterPart::sphere(ld.body, ld.offset * s.centre, s.radius));
      }
    }
    for (int i = 0; i < task_->config.tool_hull.count; ++i) {
      const collision::HullSphere& hs = task_->config.tool_hull.spheres[static_cast<std::size_t>(i)];
      parts.push_back(SelfFilterPart::sphere(-1, hs.centre, hs.radius));
    }
  }
  if (parts.empty() && !st.object) return;
  self_filter_ = std::make_unique<SelfFilter<kJ>>(task_->chain, std::move(parts), st, D::kCloudCapacity);
  perception_->setFilter(self_filter_.get());
}

template class Application<SuctionDims>;
template class Application<GripperDims>;
#if RAMO_HAS_SUCTION7  // the 7-joint deployment, where ramo::core compiles it (core/CMakeLists.txt)
template class Application<Suction7Dims>;
#endif
#if RAMO_HAS_GRIPPER7
template class Application<Gripper7Dims>;
#endif

}  // namespace ramo::firmware
