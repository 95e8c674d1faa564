#pragma once
/// Session replay and the golden comparison (issue 11; moved out of ramo_firmware in issue
/// 20): host-side tools around a recorded session (ramo/firmware/session_record.hpp has the
/// files and the recorder the target needs). SessionReplay<D> runs the firmware application
/// on a session: CandumpReplayBus per interface (received lines only), the perception
/// updates published before the cycle that first saw them, a SimulatedClock; CommandStream
/// captures what it sends, in the golden's format, and compareCommandStreams() checks two
/// streams exactly (x86-64) or within a tolerance in position counts (aarch64).
///
/// Part of ramo::plant (host-sim/plant), built wherever the replay tests run (host and the
/// aarch64 cross build) and never linked into ramo-firmware (tests/contract/firmware_symbols).
/// The names stay in namespace ramo::firmware (they were there before the move).
///
/// Construction allocates and throws config::ConfigError. SessionReplay::prepare() publishes
/// due perception (off the cycle: it builds the cloud index, as the perception thread does
/// on the target); cycle() is the firmware cycle and allocates nothing when command capture
/// is off.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "ramo/config/bus_loader.hpp"
#include "ramo/config/deployment.hpp"
#include "ramo/core/fixed_vector.hpp"
#include "ramo/firmware/application.hpp"
#include "ramo/firmware/session_record.hpp"
#include "ramo/hal/can_bus.hpp"
#include "ramo/hal/candump_replay_bus.hpp"

namespace ramo::firmware {

// ---- command streams (the golden) ----------------------------------------------------------

/// A CanBus decorator that keeps the frames sent through it since the last take()
/// (fixed capacity, allocation-free; frames beyond it are counted in overflow() and
/// dropped(), and CommandStream writes that count into the cycle's line, so a golden
/// never silently loses frames).
class CaptureBus final : public hal::CanBus {
 public:
  static constexpr std::size_t kCapacity = 64;
  explicit CaptureBus(hal::CanBus& inner) : inner_(inner) {}
  [[nodiscard]] hal::SendResult send(const hal::CanFrame& frame) override;
  [[nodiscard]] hal::ReceiveResult receive(hal::CanFrame& frame) override { return inner_.receive(frame); }
  [[nodiscard]] hal::BusState state() const override { return inner_.state(); }
  [[nodiscard]] const hal::BusCounters& counters() const override { return inner_.counters(); }
  [[nodiscard]] std::string_view name() const override { return inner_.name(); }
  void advanceTo(std::int64_t time_us) override { inner_.advanceTo(time_us); }
  [[nodiscard]] std::size_t size() const { return frames_.size(); }
  [[nodiscard]] const hal::CanFrame& frame(std::size_t i) const { return frames_[i]; }
  void clear() {
    frames_.clear();
    dropped_ = 0;
  }
  /// Frames not kept since the last clear(), and in all.
  [[nodiscard]] std::uint64_t dropped() const { return dropped_; }
  [[nodiscard]] std::uint64_t overflow() const { return overflow_; }

 private:
  hal::CanBus& inner_;
  FixedVector<hal::CanFrame, kCapacity> frames_;
  std::uint64_t dropped_ = 0, overflow_ = 0;
};

/// FNV-1a 64 over the bits of the application's position targets, target velocities and
/// the controller's joint velocity command: two runs agree bit for bit iff the hashes do.
template <class D>
[[nodiscard]] std::uint64_t commandHash(const Application<D>& app);

/// The command stream: one text line per cycle,
///   `<cycle> <state> <hash16> <iface>:<ID>#<DATA> ...` (every frame the firmware sent;
///   `<iface>:dropped=N` when more than CaptureBus::kCapacity were sent on a bus).
class CommandStream {
 public:
  /// Appends the line of one cycle from the frames captured on `buses` (clears them).
  void addCycle(std::uint64_t cycle, const char* state, std::uint64_t hash, const std::vector<CaptureBus*>& buses,
                const std::vector<std::string>& interfaces);
  [[nodiscard]] const std::string& text() const { return text_; }
  [[nodiscard]] std::uint64_t cycles() const { return cycles_; }
  void reserve(std::size_t bytes) { text_.reserve(bytes); }

 private:
  std::string text_;
  std::uint64_t cycles_ = 0;
};

struct StreamTolerance {
  bool exact = true;           ///< compare lines byte for byte (hashes included)
  /// !exact: the hash is not compared, the states and every frame must agree, except that
  /// an RPDO1 (0x201..0x27F, 6 bytes) target may differ by this many counts.
  std::int32_t rpdo_counts = 0;
};

struct StreamComparison {
  bool equal = false;
  std::uint64_t cycles_compared = 0;
  std::uint64_t first_difference_cycle = 0;  ///< when !equal
  std::string what;                          ///< the first difference, both lines
  std::int32_t max_rpdo_difference = 0;      ///< largest target difference seen (counts)
  std::uint64_t differing_lines = 0;
};

/// Compares a stream against the golden (both the text of CommandStream).
[[nodiscard]] StreamComparison compareCommandStreams(std::string_view golden, std::string_view actual,
                                                     const StreamTolerance& tolerance);

/// The frames a recording sent (its " T" lines), as a command stream without states and
/// hashes: `<cycle> - - <iface>:<ID>#<DATA> ...`, the cycle from the line's time (whole
/// periods since the log's first line). With framesOnly() both sides compare frame for frame.
[[nodiscard]] std::string txStreamFromLog(std::string_view log_text, double period_s, std::uint64_t cycles);
/// A command stream reduced to what txStreamFromLog() gives: states and hashes replaced by
/// "-", frames of each cycle grouped by interface in a stable order.
[[nodiscard]] std::string framesOnly(std::string_view stream);

// ---- replay ---------------------------------------------------------------------------------

struct SessionReplayOptions {
  bool capture = true;          ///< build the command stream (CaptureBus on every bus)
  std::uint64_t max_cycles = 0;  ///< 0: the manifest's cycle count
  /// Controller per-component timing (ControllerConfig::clock_ns) for benchmarks.
  std::int64_t (*clock_ns)() = nullptr;
};

/// The deployment of the session's task (config::deploymentOf), to pick D with
/// config::withDeployment(). Throws ConfigError when the task fits none.
[[nodiscard]] config::Deployment sessionDeployment(const SessionManifest& m);

template <class D>
class SessionReplay {
 public:
  using App = Application<D>;
  SessionReplay(const SessionManifest& manifest, const SessionReplayOptions& options = {});
  SessionReplay(const SessionReplay&) = delete;
  SessionReplay& operator=(const SessionReplay&) = delete;
  ~SessionReplay();

  /// True while cycles remain.
  [[nodiscard]] bool more() const { return cycle_ < max_cycles_; }
  /// Publishes the perception updates due before the next cycle (builds cloud indices).
  void prepare();
  /// Runs the next firmware cycle (and captures its commands when enabled).
  void cycle();
  /// prepare() + cycle() until the end; returns the cycles run.
  std::uint64_t run();

  [[nodiscard]] App& app() { return *app_; }
  [[nodiscard]] const CommandStream& commands() const { return stream_; }
  [[nodiscard]] std::uint64_t cyclesRun() const { return cycle_; }
  [[nodiscard]] const SessionManifest& manifest() const { return manifest_; }
  [[nodiscard]] std::size_t perceptionRecords() const { return perception_.size(); }
  /// QP work over the cycles run (deterministic counters for regression baselines).
  [[nodiscard]] std::uint64_t qpIterationsTotal() const { return qp_iterations_total_; }
  [[nodiscard]] int qpIterationsMax() const { return qp_iterations_max_; }
  [[nodiscard]] std::uint64_t controllerSteps() const { return app_->controllerSteps(); }
  /// The index of the next perception record (those before it are published).
  [[nodiscard]] std::size_t perceptionPublished() const { return next_record_; }

 private:
  SessionManifest manifest_;
  config::BusConfig bus_;
  std::string log_text_;
  std::vector<std::unique_ptr<hal::CandumpReplayBus>> replay_;
  std::vector<std::unique_ptr<CaptureBus>> capture_;
  std::vector<CaptureBus*> capture_ptrs_;
  std::vector<std::string> interfaces_;
  std::vector<PerceptionRecord> perception_;
  std::size_t next_record_ = 0;
  std::unique_ptr<App> app_;
  SimulatedClock clock_;
  CommandStream stream_;
  bool capture_on_ = true;
  std::uint64_t cycle_ = 0, max_cycles_ = 0;
  std::uint64_t qp_iterations_total_ = 0;
  int qp_iterations_max_ = 0;
};

extern template class SessionReplay<SuctionDims>;
extern template class SessionReplay<GripperDims>;
extern template std::uint64_t commandHash<SuctionDims>(const Application<SuctionDims>&);
extern template std::uint64_t commandHash<GripperDims>(const Application<GripperDims>&);
#if RAMO_HAS_SUCTION7
extern template class SessionReplay<Suction7Dims>;
extern template std::uint64_t commandHash<Suction7Dims>(const Application<Suction7Dims>&);
#endif
#if RAMO_HAS_GRIPPER7
extern template class SessionReplay<Gripper7Dims>;
extern template std::uint64_t commandHash<Gripper7Dims>(const Application<Gripper7Dims>&);
#endif

}  // namespace ramo::firmware
