#include "ramo/hal/sim_drive.hpp"

#include <cmath>

namespace ramo::hal {
namespace {
constexpr std::uint32_t kAbortNoObject = 0x06020000u;
constexpr std::uint32_t kAbortNoSubindex = 0x06090011u;
constexpr std::uint32_t kAbortLength = 0x06070010u;
constexpr std::uint32_t kAbortValue = 0x06090030u;
constexpr std::uint32_t kAbortState = 0x08000022u;
constexpr std::uint32_t kAbortNotMappable = 0x06040041u;
constexpr std::uint32_t kAbortCommand = 0x05040001u;

bool mappable(std::uint32_t entry) {
  return entry == 0x60400010u || entry == 0x607A0020u || entry == 0x60410010u || entry == 0x60640020u ||
         entry == 0x606C0020u;
}
}  // namespace

SimulatedCia402Drive::SimulatedCia402Drive(const SimDriveConfig& config)
    : config_(config), position_(config.initial_counts), target_(config.initial_counts) {}

std::uint16_t SimulatedCia402Drive::statusword() const {
  std::uint16_t sw = 0;
  switch (state_) {
    case DriveState::kNotReadyToSwitchOn: sw = 0x0000; break;
    case DriveState::kSwitchOnDisabled: sw = 0x0250; break;
    case DriveState::kReadyToSwitchOn: sw = 0x0231; break;
    case DriveState::kSwitchedOn: sw = 0x0233; break;
    case DriveState::kOperationEnabled: sw = 0x0237; break;
    case DriveState::kQuickStopActive: sw = 0x0217; break;
    case DriveState::kFaultReactionActive: sw = 0x021F; break;
    case DriveState::kFault:
    case DriveState::kUnknown: sw = 0x0218; break;
  }
  if (following_error_ && state_ == DriveState::kOperationEnabled) sw |= statusword::kFollowingError;
  return sw;
}

void SimulatedCia402Drive::powerOn(TxBatch& out) {
  state_ = DriveState::kSwitchOnDisabled;  // transitions 0 and 1 are automatic
  nmt_ = canopen::NmtState::kPreOperational;
  push(out, canopen::encodeHeartbeat(config_.node_id, canopen::NmtState::kBootUp));
}

void SimulatedCia402Drive::onFrame(const CanFrame& f, TxBatch& out) {
  if (!f.plainStandard() || nmt_ == canopen::NmtState::kUnknown) return;
  const std::uint8_t node = config_.node_id;
  if (f.id == canopen::cob::kNmt) {
    canopen::NmtCommand cmd{};
    std::uint8_t target = 0;
    if (canopen::decodeNmt(f, cmd, target) != canopen::DecodeResult::kOk || (target != 0 && target != node)) return;
    switch (cmd) {
      case canopen::NmtCommand::kStart: nmt_ = canopen::NmtState::kOperational; break;
      case canopen::NmtCommand::kStop: nmt_ = canopen::NmtState::kStopped; break;
      case canopen::NmtCommand::kEnterPreOperational: nmt_ = canopen::NmtState::kPreOperational; break;
      case canopen::NmtCommand::kResetNode:
        state_ = DriveState::kSwitchOnDisabled;
        mode_ = 0;
        [[fallthrough]];
      case canopen::NmtCommand::kResetCommunication:
        heartbeat_ms_ = 0;
        heartbeat_elapsed_us_ = 0;
        tpdo1_entries_ = tpdo2_entries_ = rpdo1_entries_ = 0;
        rpdo1_valid_ = tpdo1_valid_ = true;
        tpdo2_valid_ = false;
        nmt_ = canopen::NmtState::kPreOperational;
        push(out, canopen::encodeHeartbeat(node, canopen::NmtState::kBootUp));
        break;
    }
    return;
  }
  if (f.id == canopen::cob::kSync) {
    if (nmt_ == canopen::NmtState::kOperational) onSync(out);
    return;
  }
  if (f.id == canopen::cob::kSdoRx + node) {
    if (nmt_ != canopen::NmtState::kStopped) onSdo(f, out);
    return;
  }
  if (f.id == canopen::cob::kRpdo1 + node && nmt_ == canopen::NmtState::kOperational && rpdo1_valid_ &&
      rpdo1_entries_ == 2) {
    Rpdo1 p;
    if (decodeRpdo1(f, node, p) == canopen::DecodeResult::kOk) {
      controlword_ = p.controlword;
      target_ = p.target_counts;
      rpdo_pending_ = true;
    }
  }
}

void SimulatedCia402Drive::applyControlword(std::uint16_t cw) {
  const bool rising_reset = (cw & 0x80u) != 0 && (last_cw_ & 0x80u) == 0;
  last_cw_ = cw;
  if (state_ == DriveState::kFault) {
    if (rising_reset) state_ = DriveState::kSwitchOnDisabled;  // transition 15
    return;
  }
  if (state_ == DriveState::kFaultReactionActive || (cw & 0x80u) != 0) return;
  const bool disable_voltage = (cw & 0x02u) == 0;
  const bool quick_stop = (cw & 0x06u) == 0x02u;
  const bool shutdown = (cw & 0x07u) == 0x06u;
  const bool switch_on = (cw & 0x0Fu) == 0x07u;
  const bool enable_op = (cw & 0x0Fu) == 0x0Fu;
  switch (state_) {
    case DriveState::kSwitchOnDisabled:
      if (shutdown) state_ = DriveState::kReadyToSwitchOn;  // 2
      break;
    case DriveState::kReadyToSwitchOn:
      if (switch_on || enable_op) state_ = DriveState::kSwitchedOn;  // 3
      else if (disable_voltage || quick_stop) state_ = DriveState::kSwitchOnDisabled;  // 7
      break;
    case DriveState::kSwitchedOn:
      if (enable_op) state_ = DriveState::kOperationEnabled;  // 4
      else if (shutdown) state_ = DriveState::kReadyToSwitchOn;  // 6
      else if (disable_voltage || quick_stop) state_ = DriveState::kSwitchOnDisabled;  // 10
      break;
    case DriveState::kOperationEnabled:
      if (switch_on) state_ = DriveState::kSwitchedOn;  // 5
      else if (shutdown) state_ = DriveState::kReadyToSwitchOn;  // 8
      else if (disable_voltage) state_ = DriveState::kSwitchOnDisabled;  // 9
      else if (quick_stop) state_ = DriveState::kQuickStopActive;  // 11
      break;
    case DriveState::kQuickStopActive:
      if (disable_voltage) state_ = DriveState::kSwitchOnDisabled;  // 12
      else if (enable_op) state_ = DriveState::kOperationEnabled;  // 16
      break;
    default: break;
  }
}

void SimulatedCia402Drive::onSync(TxBatch& out) {
  const bool reacting = state_ == DriveState::kFaultReactionActive;
  if (rpdo_pending_) {
    rpdo_pending_ = false;
    applyControlword(controlword_);
  }
  if (state_ == DriveState::kOperationEnabled) {
    std::int64_t d = static_cast<std::int64_t>(target_) - position_;
    if (config_.lag_fraction > 0.0 && config_.lag_fraction < 1.0 && d != 0) {
      const std::int64_t lag = std::llround(static_cast<double>(d) * config_.lag_fraction);
      d = lag != 0 ? lag : (d > 0 ? 1 : -1);
    }
    if (config_.max_step_counts > 0) {
      const std::int64_t m = config_.max_step_counts;
      d = d > m ? m : (d < -m ? -m : d);
    }
    position_ = static_cast<std::int32_t>(position_ + d);
  }
  const std::uint8_t node = config_.node_id;
  if (tpdo1_valid_ && tpdo1_entries_ == 2) push(out, encodeTpdo1(node, Tpdo1{statusword(), position_}));
  if (tpdo2_valid_ && tpdo2_entries_ == 1) push(out, encodeTpdo2(node, Tpdo2{0}));
  if (reacting) state_ = DriveState::kFault;  // transition 14 after one reported cycle
}

void SimulatedCia402Drive::onSdo(const CanFrame& f, TxBatch& out) {
  canopen::SdoMessage m;
  const std::uint8_t node = config_.node_id;
  if (canopen::decodeSdo(f, node, m) != canopen::DecodeResult::kOk) return;
  const auto abort = [&](std::uint32_t code) {
    push(out, canopen::encodeSdoAbort(node, m.index, m.subindex, code, true));
  };
  if (m.kind == canopen::SdoKind::kUploadRequest) {
    if (m.index == 0x6041 && m.subindex == 0) {
      push(out, canopen::encodeSdoUploadResponse(node, m.index, 0, statusword(), 2));
    } else if (m.index == 0x6064 && m.subindex == 0) {
      push(out, canopen::encodeSdoUploadResponse(node, m.index, 0, static_cast<std::uint32_t>(position_), 4));
    } else {
      abort(kAbortNoObject);
    }
    return;
  }
  if (m.kind != canopen::SdoKind::kDownloadRequest) {
    if (m.kind != canopen::SdoKind::kAbort) abort(kAbortCommand);
    return;
  }
  if (abort_index_ != 0 && m.index == abort_index_) {
    abort_index_ = 0;
    abort(abort_code_);
    return;
  }
  const std::uint32_t v = m.value;
  const auto want = [&](std::uint8_t size) {
    if (m.size != 0 && m.size != size) {
      abort(kAbortLength);
      return false;
    }
    return true;
  };
  bool ok = false;
  switch (m.index) {
    case 0x1017:
      if (m.subindex != 0) break;
      if (!want(2)) return;
      heartbeat_ms_ = static_cast<std::uint16_t>(v);
      heartbeat_elapsed_us_ = 0;
      ok = true;
      break;
    case 0x6060:
      if (m.subindex != 0) break;
      if (!want(1)) return;
      if (v != 1 && v != 3 && v != 6 && v != 8 && v != 9 && v != 10) {
        abort(kAbortValue);
        return;
      }
      mode_ = static_cast<std::int8_t>(v);
      ok = true;
      break;
    case 0x60C2:
      if (m.subindex != 1 && m.subindex != 2) break;
      if (!want(1)) return;
      ok = true;
      break;
    case 0x1400:
    case 0x1800:
    case 0x1801:
    case 0x1802:
    case 0x1803: {
      if (m.subindex == 2) {
        if (!want(1)) return;
        ok = true;
        break;
      }
      if (m.subindex != 1) break;
      if (!want(4)) return;
      const bool valid = (v & 0x80000000u) == 0;
      if (m.index == 0x1400) rpdo1_valid_ = valid;
      if (m.index == 0x1800) tpdo1_valid_ = valid;
      if (m.index == 0x1801) tpdo2_valid_ = valid;
      ok = true;
      break;
    }
    case 0x1600:
    case 0x1A00:
    case 0x1A01: {
      const bool valid = m.index == 0x1600 ? rpdo1_valid_ : (m.index == 0x1A00 ? tpdo1_valid_ : tpdo2_valid_);
      std::uint8_t& entries = m.index == 0x1600 ? rpdo1_entries_ : (m.index == 0x1A00 ? tpdo1_entries_ : tpdo2_entries_);
      if (m.subindex > 8) break;
      if (valid) {
        abort(kAbortState);  // mapping may change only while the PDO is disabled
        return;
      }
      if (m.subindex == 0) {
        if (!want(1)) return;
        entries = static_cast<std::uint8_t>(v);
      } else {
        if (!want(4)) return;
        if (!mappable(v)) {
          abort(kAbortNotMappable);
          return;
        }
      }
      ok = true;
      break;
    }
    default:
      abort(kAbortNoObject);
      return;
  }
  if (!ok) {
    abort(kAbortNoSubindex);
    return;
  }
  ++sdo_writes_;
  push(out, canopen::encodeSdoDownloadResponse(node, m.index, m.subindex));
}

void SimulatedCia402Drive::tick(TxBatch& out) {
  if (!heartbeat_on_ || heartbeat_ms_ == 0 || nmt_ == canopen::NmtState::kUnknown) return;
  heartbeat_elapsed_us_ += config_.cycle_period_us;
  if (heartbeat_elapsed_us_ >= static_cast<std::uint32_t>(heartbeat_ms_) * 1000u) {
    heartbeat_elapsed_us_ = 0;
    push(out, canopen::encodeHeartbeat(config_.node_id, nmt_));
  }
}

void SimulatedCia402Drive::injectFault(std::uint16_t code, TxBatch& out) {
  canopen::Emcy e;
  e.code = code;
  e.error_register = 0x01;
  push(out, canopen::encodeEmcy(config_.node_id, e));
  state_ = DriveState::kFaultReactionActive;  // transition 13
}

}  // namespace ramo::hal
