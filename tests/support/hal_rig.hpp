#pragma once
/// Test rig for the HAL: one CAN bus (VirtualMedium) with a Cia402BusMaster on one node
/// and SimulatedCia402Drives on another, stepped one cycle at a time exactly the way the
/// firmware will (drain -> update -> encode -> send), optionally recorded to a candump log.

#include <cstdlib>
#include <memory>
#include <vector>

#include "ramo/hal/cia402.hpp"
#include "ramo/hal/recording_bus.hpp"
#include "ramo/hal/sim_drive.hpp"
#include "ramo/hal/virtual_bus.hpp"

namespace ramo::test {

class DriveRig {
 public:
  /// `initial_rad[i]`: the position drive i powers on at.
  DriveRig(const std::vector<hal::DriveConfig>& drives, const std::vector<double>& initial_rad = {},
           hal::VirtualFaults faults = {}, const char* iface = "can0")
      : medium_(faults), master_bus_(medium_.attach(iface)), drive_bus_(medium_.attach("drives")) {
    for (std::size_t i = 0; i < drives.size(); ++i) {
      const hal::DriveConfig& d = drives[i];
      if (!master_.addDrive(d)) std::abort();
      hal::SimDriveConfig s;
      s.node_id = d.node_id;
      s.cycle_period_us = d.cycle_period_us;
      s.initial_counts = d.scale.toCounts(i < initial_rad.size() ? initial_rad[i] : 0.0);
      sims_.emplace_back(s);
    }
    io_ = &master_bus_;
  }

  /// Records the master's view into `writer` (one chronological log for several rigs).
  void record(hal::CandumpWriter& writer, hal::RecordingOptions options = {}) {
    recorder_ = std::make_unique<hal::RecordingBus>(master_bus_, writer, options);
    io_ = recorder_.get();
  }

  /// Drives power on (boot-up heartbeats) — before the first cycle.
  void powerOn() {
    hal::TxBatch tx;
    for (auto& s : sims_) s.powerOn(tx);
    sendAll(drive_bus_, tx);
  }

  /// One cycle: master drains, updates, encodes (targets, or hold when empty), sends; then
  /// the drives react to what is on the bus and answer.
  void step(const std::vector<double>& targets = {}) {
    io_->advanceTo(static_cast<std::int64_t>(cycle_) * master_.drive(0).config().cycle_period_us);
    medium_.tick();
    master_.drain(*io_);
    master_.update(cycle_, io_->state());
    hal::TxBatch tx;
    master_.encode(targets.empty() ? nullptr : targets.data(), targets.size(), tx);
    master_.send(*io_, tx);
    hal::TxBatch answers;
    hal::CanFrame f;
    while (drive_bus_.receive(f) == hal::ReceiveResult::kOk) {
      for (auto& s : sims_) s.onFrame(f, answers);
    }
    for (auto& s : sims_) s.tick(answers);
    sendAll(drive_bus_, answers);
    ++cycle_;
  }

  /// Steps until every drive is Operation enabled; returns the cycles it took, or -1.
  int runUntilOperational(int max_cycles) {
    for (int k = 0; k < max_cycles; ++k) {
      if (master_.allOperational()) return k;
      step();
    }
    return master_.allOperational() ? max_cycles : -1;
  }

  void startAndEnable() {
    powerOn();
    master_.startAll();
    master_.enableAll();
  }

  hal::Cia402BusMaster& master() { return master_; }
  hal::Cia402Drive& drive(std::size_t i) { return master_.drive(i); }
  hal::SimulatedCia402Drive& sim(std::size_t i) { return sims_[i]; }
  hal::VirtualMedium& medium() { return medium_; }
  hal::VirtualBus& masterBus() { return master_bus_; }
  hal::VirtualBus& driveBus() { return drive_bus_; }
  std::uint64_t cycle() const { return cycle_; }
  /// Sends frames from the drives' side (fault injection).
  void sendFromDrives(const hal::TxBatch& tx) { sendAll(drive_bus_, tx); }

 private:
  static void sendAll(hal::CanBus& bus, const hal::TxBatch& tx) {
    for (const hal::CanFrame& f : tx) static_cast<void>(bus.send(f));
  }
  hal::VirtualMedium medium_;
  hal::VirtualBus& master_bus_;
  hal::VirtualBus& drive_bus_;
  hal::CanBus* io_ = nullptr;
  std::unique_ptr<hal::RecordingBus> recorder_;
  hal::Cia402BusMaster master_;
  std::vector<hal::SimulatedCia402Drive> sims_;
  std::uint64_t cycle_ = 0;
};

/// A drive configuration for tests: 1 kHz, 20 ms heartbeat, 50-cycle heartbeat timeout.
inline hal::DriveConfig testDrive(std::uint8_t node, double counts_per_rad = 166886.0, int direction = 1,
                                  double offset = 0.0) {
  hal::DriveConfig d;
  d.node_id = node;
  d.scale = hal::JointScale{counts_per_rad, direction, offset};
  d.cycle_period_us = 1000;
  d.heartbeat_producer_ms = 20;
  d.heartbeat_timeout_cycles = 50;
  d.sdo_timeout_cycles = 20;
  d.boot_timeout_cycles = 100;
  d.pdo_timeout_cycles = 5;
  d.enable_timeout_cycles = 50;
  return d;
}

}  // namespace ramo::test
