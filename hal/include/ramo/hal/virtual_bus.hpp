#pragma once
/// VirtualMedium / VirtualBus: an in-process CAN medium with several nodes, for host-sim
/// and tests. A frame sent by one node is delivered to every other node (like SocketCAN
/// without CAN_RAW_RECV_OWN_MSGS), in send order. Deterministic fault injection from a
/// seed: drop rate, corruption rate, a delay in cycles (medium ticks), forced bus-off.
/// Memory is allocated by the constructor and attach(); send/receive/tick never allocate.

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "ramo/hal/can_bus.hpp"

namespace ramo::hal {

struct VirtualFaults {
  double drop_rate = 0.0;            ///< probability a sent frame is lost for every receiver, [0, 1]
  double corrupt_rate = 0.0;         ///< probability one payload bit is flipped (frames with data), [0, 1]
  std::uint32_t delay_cycles = 0;    ///< frames reach the receivers this many tick()s after send
  std::uint64_t seed = 1;            ///< seed of the fault generator (std::mt19937_64)
};

struct VirtualMediumStats {
  std::uint64_t sent = 0;       ///< frames put on the medium
  std::uint64_t dropped = 0;    ///< lost by fault injection
  std::uint64_t corrupted = 0;  ///< corrupted by fault injection
  std::uint64_t delay_overflow = 0;  ///< lost because the delay line was full
};

class VirtualMedium;

/// One node's view of the medium.
class VirtualBus final : public CanBus {
 public:
  /// kBusOff while bus-off is forced, kQueueFull never (the medium has no queue limit on
  /// send), kInvalidFrame for frames failing isValid() and for error frames.
  [[nodiscard]] SendResult send(const CanFrame& frame) override;
  [[nodiscard]] ReceiveResult receive(CanFrame& frame) override;
  [[nodiscard]] BusState state() const override { return state_; }
  [[nodiscard]] const BusCounters& counters() const override { return counters_; }
  [[nodiscard]] std::string_view name() const override { return name_; }

  /// Forces this node into a fault confinement state (kBusOff: sends fail, nothing is
  /// received); kErrorActive restores it (counted as a restart after bus-off).
  void forceState(BusState s);
  /// Frames waiting in this node's receive ring.
  [[nodiscard]] std::size_t pending() const { return count_; }

 private:
  friend class VirtualMedium;
  VirtualBus(VirtualMedium& medium, std::string name, std::size_t capacity);
  void deliver(const CanFrame& f);
  VirtualMedium& medium_;
  std::string name_;
  std::vector<CanFrame> ring_;
  std::size_t head_ = 0, count_ = 0;
  BusState state_ = BusState::kErrorActive;
  BusCounters counters_;
};

class VirtualMedium {
 public:
  /// `rx_capacity`: frames each node's receive ring holds (more are counted as rx_overflow);
  /// `delay_capacity`: frames the delay line holds.
  explicit VirtualMedium(VirtualFaults faults = {}, std::size_t rx_capacity = 1024, std::size_t delay_capacity = 4096);
  VirtualMedium(const VirtualMedium&) = delete;
  VirtualMedium& operator=(const VirtualMedium&) = delete;

  /// Adds a node (start-up only: allocates). The reference stays valid as long as the medium.
  VirtualBus& attach(std::string name);
  /// One cycle: delivers the delayed frames that are now due.
  void tick();
  [[nodiscard]] std::uint64_t cycle() const { return cycle_; }
  /// Changes the fault injection (the generator is reseeded from faults.seed).
  void setFaults(const VirtualFaults& faults);
  [[nodiscard]] const VirtualFaults& faults() const { return faults_; }
  [[nodiscard]] const VirtualMediumStats& stats() const { return stats_; }

 private:
  friend class VirtualBus;
  struct Delayed {
    std::uint64_t due = 0;
    const VirtualBus* from = nullptr;
    CanFrame frame;
  };
  void transmit(const VirtualBus& from, const CanFrame& f);
  void fanOut(const VirtualBus* from, const CanFrame& f);
  [[nodiscard]] double uniform();
  VirtualFaults faults_;
  std::mt19937_64 rng_;
  std::size_t rx_capacity_;
  std::vector<std::unique_ptr<VirtualBus>> nodes_;
  std::vector<Delayed> delay_;
  std::size_t delay_head_ = 0, delay_count_ = 0;
  std::uint64_t cycle_ = 0;
  VirtualMediumStats stats_;
};

}  // namespace ramo::hal
