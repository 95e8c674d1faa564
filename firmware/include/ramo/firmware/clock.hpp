#pragma once
/// The cycle clock of the executor. The target uses MonotonicClock (absolute
/// clock_nanosleep on CLOCK_MONOTONIC, so jitter never accumulates); host-sim, tests and
/// log replay use SimulatedClock, whose sleepUntil() jumps to the deadline exactly, so a
/// run is deterministic and faster than real time. Times are ns on the clock's own axis.

#include <cstdint>

namespace ramo::firmware {

class Clock {
 public:
  Clock() = default;
  Clock(const Clock&) = delete;
  Clock& operator=(const Clock&) = delete;
  virtual ~Clock() = default;
  /// Current time, ns. Allocation-free, never blocks.
  [[nodiscard]] virtual std::int64_t nowNs() = 0;
  /// Blocks until `deadline_ns` (returns at once when it has passed).
  virtual void sleepUntil(std::int64_t deadline_ns) = 0;
};

/// CLOCK_MONOTONIC with clock_nanosleep(TIMER_ABSTIME) (EINTR is retried).
class MonotonicClock final : public Clock {
 public:
  [[nodiscard]] std::int64_t nowNs() override;
  void sleepUntil(std::int64_t deadline_ns) override;
};

/// Simulated time: starts at 0, sleepUntil(t) sets the time to t (plus a lateness
/// injected for the next wake-up, to test overrun accounting and the watchdog).
class SimulatedClock final : public Clock {
 public:
  [[nodiscard]] std::int64_t nowNs() override { return now_ns_; }
  void sleepUntil(std::int64_t deadline_ns) override {
    if (deadline_ns > now_ns_) now_ns_ = deadline_ns;
    now_ns_ += late_ns_;
    late_ns_ = 0;
  }
  /// The next wake-up happens `ns` after its deadline.
  void injectLateness(std::int64_t ns) { late_ns_ = ns; }
  /// Moves the time forward (e.g. a cycle that "took" this long).
  void advance(std::int64_t ns) { now_ns_ += ns; }

 private:
  std::int64_t now_ns_ = 0;
  std::int64_t late_ns_ = 0;
};

/// CLOCK_MONOTONIC in ns (for measuring compute time, whatever the cycle clock is).
[[nodiscard]] std::int64_t monotonicNs();

}  // namespace ramo::firmware
