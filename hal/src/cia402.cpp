#include "ramo/hal/cia402.hpp"

#include <cmath>
#include <limits>

namespace ramo::hal {

using canopen::DecodeResult;

const char* toString(DriveState s) {
  switch (s) {
    case DriveState::kNotReadyToSwitchOn: return "Not ready to switch on";
    case DriveState::kSwitchOnDisabled: return "Switch on disabled";
    case DriveState::kReadyToSwitchOn: return "Ready to switch on";
    case DriveState::kSwitchedOn: return "Switched on";
    case DriveState::kOperationEnabled: return "Operation enabled";
    case DriveState::kQuickStopActive: return "Quick stop active";
    case DriveState::kFaultReactionActive: return "Fault reaction active";
    case DriveState::kFault: return "Fault";
    case DriveState::kUnknown: return "unknown";
  }
  return "?";
}

DriveState decodeStatusword(std::uint16_t sw) {
  if ((sw & 0x4Fu) == 0x00u) return DriveState::kNotReadyToSwitchOn;
  if ((sw & 0x4Fu) == 0x40u) return DriveState::kSwitchOnDisabled;
  if ((sw & 0x6Fu) == 0x21u) return DriveState::kReadyToSwitchOn;
  if ((sw & 0x6Fu) == 0x23u) return DriveState::kSwitchedOn;
  if ((sw & 0x6Fu) == 0x27u) return DriveState::kOperationEnabled;
  if ((sw & 0x6Fu) == 0x07u) return DriveState::kQuickStopActive;
  if ((sw & 0x4Fu) == 0x0Fu) return DriveState::kFaultReactionActive;
  if ((sw & 0x4Fu) == 0x08u) return DriveState::kFault;
  return DriveState::kUnknown;  // a bit pattern the profile does not define
}

std::uint16_t nextControlword(DriveState s, bool enable) {
  using namespace controlword;
  if (enable) {
    switch (s) {
      case DriveState::kSwitchOnDisabled: return kShutdown;
      case DriveState::kReadyToSwitchOn: return kSwitchOn;
      case DriveState::kSwitchedOn:
      case DriveState::kOperationEnabled: return kEnableOperation;
      default: return kDisableVoltage;
    }
  }
  switch (s) {
    case DriveState::kOperationEnabled: return kSwitchOn;  // disable operation
    case DriveState::kSwitchedOn: return kShutdown;
    default: return kDisableVoltage;
  }
}

const char* controlwordText(std::uint16_t cw) {
  if ((cw & 0x80u) != 0) return "Fault reset";
  switch (cw & 0x0Fu) {
    case 0x0F: return "Enable operation";
    case 0x07: return "Switch on / Disable operation";
    case 0x06:
    case 0x0E: return "Shutdown";
    case 0x02:
    case 0x03:
    case 0x0A:
    case 0x0B: return "Quick stop";
    default: return (cw & 0x02u) == 0 ? "Disable voltage" : "?";
  }
}

CanFrame encodeRpdo1(std::uint8_t node, const Rpdo1& p) {
  CanFrame f;
  f.id = canopen::cob::kRpdo1 + node;
  f.len = 6;
  putU16(f, 0, p.controlword);
  putU32(f, 2, static_cast<std::uint32_t>(p.target_counts));
  return f;
}

CanFrame encodeTpdo1(std::uint8_t node, const Tpdo1& p) {
  CanFrame f;
  f.id = canopen::cob::kTpdo1 + node;
  f.len = 6;
  putU16(f, 0, p.statusword);
  putU32(f, 2, static_cast<std::uint32_t>(p.position_counts));
  return f;
}

CanFrame encodeTpdo2(std::uint8_t node, const Tpdo2& p) {
  CanFrame f;
  f.id = canopen::cob::kTpdo2 + node;
  f.len = 4;
  putU32(f, 0, static_cast<std::uint32_t>(p.velocity_counts_s));
  return f;
}

namespace {
DecodeResult check(const CanFrame& f, std::uint32_t id, std::size_t len) {
  if (f.id != id) return DecodeResult::kWrongId;
  if (!f.plainStandard()) return DecodeResult::kWrongKind;
  if (f.len != len) return DecodeResult::kWrongLength;
  return DecodeResult::kOk;
}
}  // namespace

DecodeResult decodeRpdo1(const CanFrame& f, std::uint8_t node, Rpdo1& p) {
  const DecodeResult r = check(f, canopen::cob::kRpdo1 + node, 6);
  if (r != DecodeResult::kOk) return r;
  p.controlword = getU16(f, 0);
  p.target_counts = static_cast<std::int32_t>(getU32(f, 2));
  return r;
}

DecodeResult decodeTpdo1(const CanFrame& f, std::uint8_t node, Tpdo1& p) {
  const DecodeResult r = check(f, canopen::cob::kTpdo1 + node, 6);
  if (r != DecodeResult::kOk) return r;
  p.statusword = getU16(f, 0);
  p.position_counts = static_cast<std::int32_t>(getU32(f, 2));
  return r;
}

DecodeResult decodeTpdo2(const CanFrame& f, std::uint8_t node, Tpdo2& p) {
  const DecodeResult r = check(f, canopen::cob::kTpdo2 + node, 4);
  if (r != DecodeResult::kOk) return r;
  p.velocity_counts_s = static_cast<std::int32_t>(getU32(f, 0));
  return r;
}

double JointScale::toRad(std::int32_t counts) const {
  return static_cast<double>(direction) * static_cast<double>(counts) / counts_per_rad + offset_rad;
}

double JointScale::toRadPerS(std::int32_t counts_s) const {
  return static_cast<double>(direction) * static_cast<double>(counts_s) / counts_per_rad;
}

std::int32_t JointScale::toCounts(double rad) const {
  const double c = std::nearbyint(static_cast<double>(direction) * (rad - offset_rad) * counts_per_rad);
  constexpr double kMax = static_cast<double>(std::numeric_limits<std::int32_t>::max());
  constexpr double kMin = static_cast<double>(std::numeric_limits<std::int32_t>::min());
  if (!(c == c)) return 0;  // NaN
  if (c >= kMax) return std::numeric_limits<std::int32_t>::max();
  if (c <= kMin) return std::numeric_limits<std::int32_t>::min();
  return static_cast<std::int32_t>(c);
}

const char* driveFaultText(std::uint32_t bit) {
  switch (bit) {
    case drive_fault::kHeartbeatTimeout: return "heartbeat timeout";
    case drive_fault::kEmcy: return "EMCY";
    case drive_fault::kDriveFault: return "drive fault state";
    case drive_fault::kFollowingError: return "following error";
    case drive_fault::kSdoAbort: return "SDO abort";
    case drive_fault::kSdoTimeout: return "SDO timeout";
    case drive_fault::kBootTimeout: return "boot / NMT start timeout";
    case drive_fault::kPdoTimeout: return "TPDO timeout";
    case drive_fault::kBusOff: return "bus-off";
    case drive_fault::kUnexpectedBoot: return "unexpected boot-up (drive reset)";
    case drive_fault::kNmtStateLost: return "drive left NMT operational";
    case drive_fault::kEnableTimeout: return "enable timeout";
    case drive_fault::kLeftOperation: return "left Operation enabled";
    default: return "?";
  }
}

const char* toString(DrivePhase p) {
  switch (p) {
    case DrivePhase::kIdle: return "idle";
    case DrivePhase::kBooting: return "booting";
    case DrivePhase::kConfiguring: return "configuring";
    case DrivePhase::kStarting: return "starting";
    case DrivePhase::kRunning: return "running";
    case DrivePhase::kFailed: return "failed";
  }
  return "?";
}

const char* toString(FrameResult r) {
  switch (r) {
    case FrameResult::kAccepted: return "accepted";
    case FrameResult::kNotMine: return "not mine";
    case FrameResult::kWrongLength: return "wrong length";
    case FrameResult::kWrongKind: return "wrong kind";
    case FrameResult::kUnexpected: return "unexpected";
  }
  return "?";
}

Cia402Drive::Cia402Drive(const DriveConfig& config) : config_(config) {
  const std::uint32_t id = config_.node_id;
  auto add = [this](std::uint16_t index, std::uint8_t sub, std::uint8_t size, std::uint32_t value) {
    if (sdo_count_ < kMaxSdoWrites) sdo_[sdo_count_++] = SdoWrite{index, sub, size, value};
  };
  constexpr std::uint32_t kDisabled = 0x80000000u;
  add(0x1017, 0, 2, config_.heartbeat_producer_ms);
  add(0x6060, 0, 1, 8);  // modes of operation: cyclic synchronous position
  // Interpolation time period 0x60C2: value * 10^index s.
  std::uint32_t value = config_.cycle_period_us / 1000u;
  std::uint32_t index = 0xFDu;  // -3
  if (config_.cycle_period_us % 1000u != 0 || value > 255u) {
    value = config_.cycle_period_us;
    index = 0xFAu;  // -6
    if (value > 255u) {
      value = config_.cycle_period_us / 100u;
      index = 0xFCu;  // -4
    }
  }
  add(0x60C2, 1, 1, value > 255u ? 255u : value);
  add(0x60C2, 2, 1, index);
  // RPDO1: controlword + target position, synchronous (type 1).
  add(0x1400, 1, 4, kDisabled | (0x200u + id));
  add(0x1400, 2, 1, 1);
  add(0x1600, 0, 1, 0);
  add(0x1600, 1, 4, 0x60400010u);
  add(0x1600, 2, 4, 0x607A0020u);
  add(0x1600, 0, 1, 2);
  add(0x1400, 1, 4, 0x200u + id);
  // TPDO1: statusword + position actual value, on every SYNC (type 1).
  add(0x1800, 1, 4, kDisabled | (0x180u + id));
  add(0x1800, 2, 1, 1);
  add(0x1A00, 0, 1, 0);
  add(0x1A00, 1, 4, 0x60410010u);
  add(0x1A00, 2, 4, 0x60640020u);
  add(0x1A00, 0, 1, 2);
  add(0x1800, 1, 4, 0x180u + id);
  // TPDO2: velocity actual value, or switched off (the bus load check counts only what is mapped).
  add(0x1801, 1, 4, kDisabled | (0x280u + id));
  if (config_.tpdo_velocity) {
    add(0x1801, 2, 1, 1);
    add(0x1A01, 0, 1, 0);
    add(0x1A01, 1, 4, 0x606C0020u);
    add(0x1A01, 0, 1, 1);
    add(0x1801, 1, 4, 0x280u + id);
  }
  add(0x1802, 1, 4, kDisabled | (0x380u + id));
  add(0x1803, 1, 4, kDisabled | (0x480u + id));
}

void Cia402Drive::enterPhase(DrivePhase p) {
  status_.phase = p;
  phase_since_ = cycle_;
}

void Cia402Drive::start() {
  const std::uint64_t wl = status_.wrong_length, wk = status_.wrong_kind, ux = status_.unexpected;
  status_ = DriveStatus{};
  status_.wrong_length = wl;
  status_.wrong_kind = wk;
  status_.unexpected = ux;
  sdo_step_ = 0;
  sdo_pending_ = sdo_done_ = false;
  booted_ = reset_sent_ = operational_seen_ = was_enabled_ = false;
  fault_reset_grace_ = 0;
  heartbeat_armed_ = enable_timing_ = false;
  fault_reset_step_ = 0;
  if (config_.reset_on_start) {
    nmt_cmd_ = canopen::NmtCommand::kResetCommunication;
    nmt_send_ = true;
    sdo_send_ = false;
    enterPhase(DrivePhase::kBooting);
  } else {
    nmt_send_ = false;
    sdo_send_ = true;
    enterPhase(DrivePhase::kConfiguring);
  }
}

void Cia402Drive::stop() {
  nmt_cmd_ = canopen::NmtCommand::kStop;
  nmt_send_ = true;
  want_enable_ = false;
  heartbeat_armed_ = false;
  enterPhase(DrivePhase::kIdle);
}

void Cia402Drive::faultReset() {
  status_.faults = 0;
  status_.last_sdo_abort = 0;
  enable_timing_ = false;
  if (status_.state == DriveState::kFault || status_.state == DriveState::kFaultReactionActive) {
    fault_reset_step_ = 2;
    fault_reset_grace_ = 3;
  }
}

void Cia402Drive::onTpdo1(const Tpdo1& p) {
  status_.statusword = p.statusword;
  status_.state = decodeStatusword(p.statusword);
  status_.position_counts = p.position_counts;
  status_.position_rad = config_.scale.toRad(p.position_counts);
  status_.position_valid = true;
  status_.warning = (p.statusword & statusword::kWarning) != 0;
  status_.following_error = (p.statusword & statusword::kFollowingError) != 0;
  ++status_.tpdo_count;
  last_tpdo_ = cycle_;
  operational_seen_ = true;  // TPDOs flow only in NMT operational
  const bool enabled = status_.state == DriveState::kOperationEnabled;
  if (enabled && status_.following_error) raise(drive_fault::kFollowingError);
  const bool faulted = status_.state == DriveState::kFault || status_.state == DriveState::kFaultReactionActive;
  if (!faulted) {
    fault_reset_grace_ = 0;
  } else if (fault_reset_grace_ > 0) {
    --fault_reset_grace_;  // the reset edge is on its way
  } else {
    raise(drive_fault::kDriveFault);
  }
  if (was_enabled_ && !enabled && want_enable_ && !quick_stop_) raise(drive_fault::kLeftOperation);
  was_enabled_ = enabled;
}

FrameResult Cia402Drive::onFrame(const CanFrame& f) {
  if (f.extended() || f.error()) return FrameResult::kNotMine;
  const canopen::CobId c = canopen::classifyCobId(f.id);
  if (c.node != config_.node_id) return FrameResult::kNotMine;
  using canopen::CobFunction;
  if (c.function != CobFunction::kTpdo1 && c.function != CobFunction::kTpdo2 && c.function != CobFunction::kEmcy &&
      c.function != CobFunction::kHeartbeat && c.function != CobFunction::kSdoTx) {
    return FrameResult::kNotMine;  // our own RPDO/SDO requests (replayed logs), unmapped PDOs
  }
  const std::uint8_t node = config_.node_id;
  DecodeResult r = DecodeResult::kOk;
  switch (c.function) {
    case CobFunction::kTpdo1: {
      Tpdo1 p;
      r = decodeTpdo1(f, node, p);
      if (r == DecodeResult::kOk) onTpdo1(p);
      break;
    }
    case CobFunction::kTpdo2: {
      if (!config_.tpdo_velocity) {
        ++status_.unexpected;
        return FrameResult::kUnexpected;
      }
      Tpdo2 p;
      r = decodeTpdo2(f, node, p);
      if (r == DecodeResult::kOk) status_.velocity_rad_s = config_.scale.toRadPerS(p.velocity_counts_s);
      break;
    }
    case CobFunction::kEmcy: {
      canopen::Emcy e;
      r = decodeEmcy(f, node, e);
      if (r == DecodeResult::kOk) {
        status_.last_emcy = e;
        ++status_.emcy_count;
        if (e.code != 0) raise(drive_fault::kEmcy);
      }
      break;
    }
    case CobFunction::kHeartbeat: {
      canopen::NmtState s = canopen::NmtState::kUnknown;
      r = decodeHeartbeat(f, node, s);
      if (r == DecodeResult::kBadValue) {
        ++status_.unexpected;
        return FrameResult::kUnexpected;
      }
      if (r != DecodeResult::kOk) break;
      status_.nmt = s;
      ++status_.heartbeat_count;
      last_heartbeat_ = cycle_;
      if (s == canopen::NmtState::kBootUp) {
        if (status_.phase == DrivePhase::kBooting) {
          booted_ = booted_ || reset_sent_;  // a boot-up from before our reset says nothing
        } else if (status_.phase != DrivePhase::kIdle && status_.phase != DrivePhase::kFailed) {
          raise(drive_fault::kUnexpectedBoot);
        }
      } else if (s == canopen::NmtState::kOperational) {
        operational_seen_ = true;
      } else if (status_.phase == DrivePhase::kRunning) {
        raise(drive_fault::kNmtStateLost);
      }
      break;
    }
    case CobFunction::kSdoTx: {
      canopen::SdoMessage m;
      r = decodeSdo(f, node, m);
      if (r != DecodeResult::kOk) break;
      const SdoWrite& w = sdo_[sdo_step_ < sdo_count_ ? sdo_step_ : 0];
      if (status_.phase != DrivePhase::kConfiguring || !sdo_pending_ || m.index != w.index ||
          m.subindex != w.subindex ||
          (m.kind != canopen::SdoKind::kDownloadResponse && m.kind != canopen::SdoKind::kAbort)) {
        ++status_.unexpected;
        return FrameResult::kUnexpected;
      }
      sdo_pending_ = false;
      if (m.kind == canopen::SdoKind::kAbort) {
        status_.last_sdo_abort = m.abort_code;
        raise(drive_fault::kSdoAbort);
        enterPhase(DrivePhase::kFailed);
      } else {
        sdo_done_ = true;
        if (w.index == 0x1017 && config_.heartbeat_producer_ms != 0 && config_.heartbeat_timeout_cycles != 0) {
          heartbeat_armed_ = true;
          last_heartbeat_ = cycle_;
        }
      }
      break;
    }
    default: break;
  }
  if (r == DecodeResult::kWrongLength) {
    ++status_.wrong_length;
    return FrameResult::kWrongLength;
  }
  if (r == DecodeResult::kWrongKind) {
    ++status_.wrong_kind;
    return FrameResult::kWrongKind;
  }
  return FrameResult::kAccepted;
}

const DriveStatus& Cia402Drive::update(std::uint64_t cycle, BusState bus) {
  cycle_ = cycle;
  if (bus == BusState::kBusOff) raise(drive_fault::kBusOff);
  if (heartbeat_armed_ && cycle_ - last_heartbeat_ > config_.heartbeat_timeout_cycles) {
    raise(drive_fault::kHeartbeatTimeout);
  }
  const std::uint64_t in_phase = cycle_ - phase_since_;
  switch (status_.phase) {
    case DrivePhase::kBooting:
      if (booted_) {
        sdo_step_ = 0;
        sdo_send_ = true;
        enterPhase(DrivePhase::kConfiguring);
      } else if (in_phase > config_.boot_timeout_cycles) {
        raise(drive_fault::kBootTimeout);
        enterPhase(DrivePhase::kFailed);
      }
      break;
    case DrivePhase::kConfiguring:
      if (sdo_done_) {
        sdo_done_ = false;
        if (++sdo_step_ >= sdo_count_) {
          nmt_cmd_ = canopen::NmtCommand::kStart;
          nmt_send_ = true;
          operational_seen_ = false;
          enterPhase(DrivePhase::kStarting);
        } else {
          sdo_send_ = true;
        }
      } else if (sdo_pending_ && cycle_ - sdo_since_ > config_.sdo_timeout_cycles) {
        sdo_pending_ = false;
        raise(drive_fault::kSdoTimeout);
        enterPhase(DrivePhase::kFailed);
      }
      break;
    case DrivePhase::kStarting:
      if (operational_seen_) {
        last_tpdo_ = cycle_;
        enterPhase(DrivePhase::kRunning);
      } else if (in_phase > config_.boot_timeout_cycles) {
        raise(drive_fault::kBootTimeout);
        enterPhase(DrivePhase::kFailed);
      }
      break;
    case DrivePhase::kRunning:
      if (config_.pdo_timeout_cycles != 0 && cycle_ - last_tpdo_ > config_.pdo_timeout_cycles) {
        raise(drive_fault::kPdoTimeout);
      }
      if (want_enable_ && !quick_stop_ && status_.state != DriveState::kOperationEnabled) {
        if (!enable_timing_) {
          enable_timing_ = true;
          enable_since_ = cycle_;
        } else if (cycle_ - enable_since_ > config_.enable_timeout_cycles) {
          raise(drive_fault::kEnableTimeout);
        }
      } else {
        enable_timing_ = false;
      }
      break;
    case DrivePhase::kIdle:
    case DrivePhase::kFailed: break;
  }
  return status_;
}

void Cia402Drive::encode(double target_rad, TxBatch& out) {
  const std::uint8_t node = config_.node_id;
  if (nmt_send_) {
    nmt_send_ = false;
    if (status_.phase == DrivePhase::kBooting) reset_sent_ = true;
    out.push(canopen::encodeNmt(nmt_cmd_, node));
  }
  if (status_.phase == DrivePhase::kConfiguring && sdo_send_ && sdo_step_ < sdo_count_) {
    const SdoWrite& w = sdo_[sdo_step_];
    sdo_send_ = false;
    sdo_pending_ = true;
    sdo_since_ = cycle_;
    status_.last_sdo_index = w.index;
    status_.last_sdo_subindex = w.subindex;
    out.push(canopen::encodeSdoDownload(node, w.index, w.subindex, w.value, w.size));
    return;
  }
  if (status_.phase != DrivePhase::kRunning) return;
  std::uint16_t cw = 0;
  if (fault_reset_step_ == 2) {
    cw = controlword::kDisableVoltage;  // bit 7 low first, so the next frame is a rising edge
    fault_reset_step_ = 1;
  } else if (fault_reset_step_ == 1) {
    cw = controlword::kFaultReset;
    fault_reset_step_ = 0;
  } else if (quick_stop_) {
    cw = controlword::kQuickStop;
  } else {
    cw = nextControlword(status_.state, want_enable_);
  }
  status_.controlword = cw;
  Rpdo1 p;
  p.controlword = cw;
  const bool follow = status_.state == DriveState::kOperationEnabled && cw == controlword::kEnableOperation;
  p.target_counts = follow && std::isfinite(target_rad) ? config_.scale.toCounts(target_rad) : status_.position_counts;
  out.push(encodeRpdo1(node, p));
}

bool Cia402BusMaster::addDrive(const DriveConfig& config) {
  if (count_ == kMaxDrives || config.node_id == 0 || config.node_id > 127) return false;
  for (std::size_t i = 0; i < count_; ++i) {
    if (drives_[i].config().node_id == config.node_id) return false;
  }
  drives_[count_++] = Cia402Drive(config);
  return true;
}

void Cia402BusMaster::startAll() {
  for (std::size_t i = 0; i < count_; ++i) drives_[i].start();
}

void Cia402BusMaster::enableAll() {
  for (std::size_t i = 0; i < count_; ++i) drives_[i].enable();
}

FrameResult Cia402BusMaster::dispatch(const CanFrame& f) {
  for (std::size_t i = 0; i < count_; ++i) {
    const FrameResult r = drives_[i].onFrame(f);
    if (r == FrameResult::kAccepted) return r;
    if (r != FrameResult::kNotMine) {
      ++rejected_;
      return r;
    }
  }
  ++unknown_;
  return FrameResult::kNotMine;
}

void Cia402BusMaster::drain(CanBus& bus, std::size_t max_frames) {
  CanFrame f;
  for (std::size_t n = 0; n < max_frames && bus.receive(f) == ReceiveResult::kOk; ++n) {
    static_cast<void>(dispatch(f));
  }
}

void Cia402BusMaster::update(std::uint64_t cycle, BusState bus) {
  for (std::size_t i = 0; i < count_; ++i) static_cast<void>(drives_[i].update(cycle, bus));
}

void Cia402BusMaster::encode(const double* targets, std::size_t n, TxBatch& out, bool produce_sync) {
  for (std::size_t i = 0; i < count_; ++i) {
    drives_[i].encode(i < n && targets != nullptr ? targets[i] : drives_[i].status().position_rad, out);
  }
  if (produce_sync) out.push(canopen::encodeSync());
}

void Cia402BusMaster::send(CanBus& bus, const TxBatch& batch) {
  for (const CanFrame& f : batch) {
    if (bus.send(f) != SendResult::kOk) ++send_failures_;
  }
}

bool Cia402BusMaster::allOperational() const {
  if (count_ == 0) return false;
  for (std::size_t i = 0; i < count_; ++i) {
    if (!drives_[i].status().operational()) return false;
  }
  return true;
}

}  // namespace ramo::hal
