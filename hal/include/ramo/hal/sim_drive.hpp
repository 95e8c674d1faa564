#pragma once
/// SimulatedCia402Drive: the drive side of CiA 402 CSP for host-sim and tests. It answers
/// NMT, expedited SDO writes (the objects Cia402Drive configures; others are aborted with
/// 0x06020000), runs the power state machine on the controlword of its RPDO1 at each
/// SYNC, sends TPDO1 (and TPDO2 when mapped) after each SYNC while operational, produces
/// heartbeats, and injects faults (EMCY + Fault state, following error, silence).
/// Allocation-free after construction.

#include <cstdint>

#include "ramo/hal/cia402.hpp"

namespace ramo::hal {

struct SimDriveConfig {
  std::uint8_t node_id = 1;
  std::uint32_t cycle_period_us = 1000;   ///< one tick() per cycle of this length
  std::int32_t initial_counts = 0;        ///< position at power-on
  /// Counts the position moves towards the target per SYNC at most (0 = jumps to it).
  std::int32_t max_step_counts = 0;
  /// First-order following lag: each SYNC the position moves this fraction of the way to
  /// the target (at least one count), i.e. dt / tau for a time constant tau. 0 or >= 1: no lag.
  double lag_fraction = 0.0;
};

class SimulatedCia402Drive {
 public:
  explicit SimulatedCia402Drive(const SimDriveConfig& config);

  /// Power-on: sends the boot-up heartbeat, enters pre-operational.
  void powerOn(TxBatch& out);
  /// Handles one frame seen on the bus; answers go to `out`.
  void onFrame(const CanFrame& f, TxBatch& out);
  /// One cycle of time (heartbeat production).
  void tick(TxBatch& out);

  // fault injection
  /// EMCY with `code`, error register bit 0, then Fault reaction active -> Fault.
  void injectFault(std::uint16_t code, TxBatch& out);
  void setFollowingError(bool on) { following_error_ = on; }
  /// Stops every transmission (heartbeat, TPDO, SDO answers): a dead or unplugged drive.
  void setSilent(bool on) { silent_ = on; }
  /// Stops only the heartbeat.
  void setHeartbeat(bool on) { heartbeat_on_ = on; }
  /// Answers the next SDO write to `index` with an abort.
  void abortSdoOn(std::uint16_t index, std::uint32_t code) { abort_index_ = index; abort_code_ = code; }

  [[nodiscard]] DriveState state() const { return state_; }
  [[nodiscard]] canopen::NmtState nmt() const { return nmt_; }
  [[nodiscard]] std::int32_t positionCounts() const { return position_; }
  [[nodiscard]] std::uint16_t statusword() const;
  [[nodiscard]] std::int8_t modeOfOperation() const { return mode_; }
  [[nodiscard]] std::uint16_t heartbeatMs() const { return heartbeat_ms_; }
  [[nodiscard]] bool tpdo1Mapped() const { return tpdo1_valid_ && tpdo1_entries_ == 2; }
  [[nodiscard]] std::uint64_t sdoWrites() const { return sdo_writes_; }

 private:
  void applyControlword(std::uint16_t cw);
  void onSync(TxBatch& out);
  void onSdo(const CanFrame& f, TxBatch& out);
  void push(TxBatch& out, const CanFrame& f) const {
    if (!silent_) out.push(f);
  }
  SimDriveConfig config_;
  DriveState state_ = DriveState::kNotReadyToSwitchOn;
  canopen::NmtState nmt_ = canopen::NmtState::kUnknown;
  std::int32_t position_ = 0;
  std::int32_t target_ = 0;
  std::uint16_t controlword_ = 0;
  std::uint16_t last_cw_ = 0;
  bool rpdo_pending_ = false;
  bool following_error_ = false;
  bool silent_ = false;
  bool heartbeat_on_ = true;
  std::uint16_t heartbeat_ms_ = 0;
  std::uint32_t heartbeat_elapsed_us_ = 0;
  std::int8_t mode_ = 0;
  bool rpdo1_valid_ = true, tpdo1_valid_ = true, tpdo2_valid_ = false;
  std::uint8_t tpdo1_entries_ = 0, tpdo2_entries_ = 0, rpdo1_entries_ = 0;
  std::uint16_t abort_index_ = 0;
  std::uint32_t abort_code_ = 0;
  std::uint64_t sdo_writes_ = 0;
};

}  // namespace ramo::hal
