#pragma once
/// Replay of a recorded session (ramo-firmware --replay LOG). ReceivedOnlyBus wraps a
/// CandumpReplayBus of one interface (all its lines, so the log's time base is its first
/// line, as when it was recorded) and returns only what was received: lines marked " T"
/// (our own transmissions, RecordingBus direction_suffix) are skipped. A log without
/// suffixes (plain candump of the wire) also holds our frames; the drivers ignore them
/// (not their COB-IDs) and count them as unknown. Allocation-free after construction.

#include <memory>
#include <string>

#include "ramo/hal/candump_replay_bus.hpp"

namespace ramo::firmware {

class ReceivedOnlyBus final : public hal::CanBus {
 public:
  explicit ReceivedOnlyBus(std::unique_ptr<hal::CandumpReplayBus> inner) : inner_(std::move(inner)) {}
  [[nodiscard]] hal::SendResult send(const hal::CanFrame& frame) override { return inner_->send(frame); }
  [[nodiscard]] hal::ReceiveResult receive(hal::CanFrame& frame) override {
    for (;;) {
      const hal::ReceiveResult r = inner_->receive(frame);
      if (r != hal::ReceiveResult::kOk) return r;
      const hal::CandumpRecord* rec = inner_->lastRecord();
      if (rec == nullptr || rec->direction != 'T') return r;
    }
  }
  [[nodiscard]] hal::BusState state() const override { return inner_->state(); }
  [[nodiscard]] const hal::BusCounters& counters() const override { return inner_->counters(); }
  [[nodiscard]] std::string_view name() const override { return inner_->name(); }
  void advanceTo(std::int64_t time_us) override { inner_->advanceTo(time_us); }
  [[nodiscard]] const hal::CandumpReplayBus& log() const { return *inner_; }

 private:
  std::unique_ptr<hal::CandumpReplayBus> inner_;
};

/// Opens `path` for interface `iface`; nullptr with `error` set when unreadable.
inline std::unique_ptr<ReceivedOnlyBus> openReplay(const std::string& path, const std::string& iface, std::string& error) {
  hal::CandumpReplayOptions o;
  o.interface = iface;
  auto r = hal::CandumpReplayBus::open(path, o, error);
  if (!r) return nullptr;
  return std::make_unique<ReceivedOnlyBus>(std::move(r));
}

}  // namespace ramo::firmware
