#pragma once
/// Recorded sessions (issue 11): everything that enters the firmware cycle, captured so that
/// the cycle can be run again, bit for bit, without the plant. A session is a directory
/// (docs/recording.md):
///
///   session.yaml        manifest: task and bus files, firmware options, cycle count
///   bus.log.gz          every frame of every bus, candump -l with " T" / " R" suffixes (gzip)
///   perception.bin.gz   every perception update: object poses and point clouds (gzip, binary)
///   golden.txt.gz       optional: the command stream the recording run sent (the golden)
///
/// `ramo sim --record` writes all four (its golden is the live run's own output);
/// `ramo-firmware --record DIR` writes the first three. SessionReplay<D> runs the firmware
/// application on a session: CandumpReplayBus per interface (received lines only), the
/// perception updates published before the cycle that first saw them, a SimulatedClock;
/// CommandStream captures what it sends, in the golden's format, and compareCommandStreams()
/// checks two streams exactly (x86-64) or within a tolerance in position counts (aarch64).
///
/// Loading and construction allocate and throw config::ConfigError (file, line or record,
/// what was expected). SessionReplay::prepare() publishes due perception (off the cycle: it
/// builds the cloud index, as the perception thread does on the target); cycle() is the
/// firmware cycle and allocates nothing when command capture is off.

#include <array>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ramo/config/bus_loader.hpp"
#include "ramo/config/task_loader.hpp"
#include "ramo/firmware/application.hpp"
#include "ramo/hal/can_bus.hpp"
#include "ramo/hal/candump_replay_bus.hpp"
#include "ramo/hal/recording_bus.hpp"

namespace ramo::firmware {

// ---- compressed files ----------------------------------------------------------------------

/// Reads a whole file, gunzipping it when it is gzip (plain files are read as they are).
/// Throws config::ConfigError(path, 0, ...) when it cannot be read or is corrupt.
[[nodiscard]] std::string readFileMaybeGzip(const std::string& path);
/// Writes `data` gzip-compressed (`level` 1 fastest .. 9 smallest) to `path`. Throws
/// config::ConfigError on failure.
void writeGzipFile(const std::string& path, std::string_view data, int level = 6);

// ---- the manifest --------------------------------------------------------------------------

struct SessionManifest {
  static constexpr int kVersion = 1;
  std::string name;          ///< scenario or session name
  std::string recorded_by;   ///< "ramo sim", "ramo-firmware"
  std::string task_file;     ///< resolved path (relative to session.yaml in the file)
  std::string bus_file;      ///< resolved path
  std::uint64_t cycles = 0;  ///< cycles recorded
  double period_s = 0.001;
  double perception_max_age_s = 0.0;  ///< FirmwareOptions of the recording run
  double hold_timeout_s = 2.0;
  double watchdog_s = 0.0;
  std::string bus_log = "bus.log.gz";
  std::string perception = "perception.bin.gz";
  std::string golden;  ///< "" when the session has no golden stream
  /// The cycle in which a stop was requested (a signal, --cycles): an input of the cycle
  /// like any frame; the replay requests the stop before running that cycle.
  std::optional<std::uint64_t> stop_cycle;
  std::string dir;     ///< the session directory (set by loadSessionManifest)
};

/// Reads DIR/session.yaml; every key is checked (unknown keys, missing files, wrong types
/// are errors with the line). Paths in the manifest are relative to DIR.
[[nodiscard]] SessionManifest loadSessionManifest(const std::string& dir);
/// Writes DIR/session.yaml (paths written relative to DIR). Throws on I/O errors.
void writeSessionManifest(const std::string& dir, const SessionManifest& m);

// ---- perception updates --------------------------------------------------------------------

/// One perception update as the cycle received it. `cycle`: published before this cycle
/// (so this is the first cycle that can see it); `stamp_ns`: its stamp on the cycle clock.
struct PerceptionRecord {
  enum class Kind : std::uint32_t { kObject = 1, kCloud = 2 };
  Kind kind = Kind::kObject;
  std::uint64_t cycle = 0;
  std::int64_t stamp_ns = 0;
  Pose pose;               ///< kObject: object frame in the base frame (R and p stored exactly)
  std::vector<Vec3> points;  ///< kCloud: points in the base frame, stored as float32 (exact for float inputs)
};

/// Binary perception log (docs/recording.md): header "RAMOPERC" u32 version u32 0, then
/// records. Buffers in memory and writes gzip at close() (or destruction).
class PerceptionLogWriter {
 public:
  explicit PerceptionLogWriter(std::string path);
  PerceptionLogWriter(const PerceptionLogWriter&) = delete;
  PerceptionLogWriter& operator=(const PerceptionLogWriter&) = delete;
  ~PerceptionLogWriter();
  void object(std::uint64_t cycle, std::int64_t stamp_ns, const Pose& pose);
  /// Points are stored as float32; publish float-rounded points to replay bit for bit
  /// (roundToFloat). Returns false when a coordinate is not representable (not finite).
  bool cloud(std::uint64_t cycle, std::int64_t stamp_ns, const Vec3* points, int n);
  /// Writes the file; throws config::ConfigError on failure. Idempotent.
  void close();
  [[nodiscard]] std::uint64_t records() const { return records_; }

 private:
  std::string path_, buf_;
  std::uint64_t records_ = 0;
  bool closed_ = false;
};

/// Reads a whole perception log (plain or gzip). Throws config::ConfigError(path, record
/// number, what) on a bad header, a truncated or unknown record, or records out of order.
[[nodiscard]] std::vector<PerceptionRecord> readPerceptionLog(const std::string& path);

/// Rounds each coordinate to the nearest float32 (what the perception log and the UDP
/// feed carry).
void roundToFloat(Vec3* points, std::size_t n);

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
  [[nodiscard]] std::size_t size() const { return n_; }
  [[nodiscard]] const hal::CanFrame& frame(std::size_t i) const { return frames_[i]; }
  void clear() {
    n_ = 0;
    dropped_ = 0;
  }
  /// Frames not kept since the last clear(), and in all.
  [[nodiscard]] std::uint64_t dropped() const { return dropped_; }
  [[nodiscard]] std::uint64_t overflow() const { return overflow_; }

 private:
  hal::CanBus& inner_;
  std::array<hal::CanFrame, kCapacity> frames_{};
  std::size_t n_ = 0;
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

// ---- recording on the target (ramo-firmware --record) ---------------------------------------

/// A CanBus decorator that hands the inner bus the cycle's nominal time instead of the
/// wake-up time: origin + whole periods (the origin is the first advanceTo). Put between the
/// application and a RecordingBus, so that every frame received in a cycle is stamped with
/// that cycle's time even when the wake-up was late, and a replay on the simulated clock
/// delivers it in the same cycle. Allocation-free.
class CycleTimeBus final : public hal::CanBus {
 public:
  CycleTimeBus(hal::CanBus& inner, std::int64_t period_us) : inner_(inner), period_us_(period_us > 0 ? period_us : 1) {}
  [[nodiscard]] hal::SendResult send(const hal::CanFrame& frame) override { return inner_.send(frame); }
  [[nodiscard]] hal::ReceiveResult receive(hal::CanFrame& frame) override { return inner_.receive(frame); }
  [[nodiscard]] hal::BusState state() const override { return inner_.state(); }
  [[nodiscard]] const hal::BusCounters& counters() const override { return inner_.counters(); }
  [[nodiscard]] std::string_view name() const override { return inner_.name(); }
  void advanceTo(std::int64_t time_us) override;

 private:
  hal::CanBus& inner_;
  std::int64_t period_us_;
  std::int64_t origin_us_ = 0;
  bool have_origin_ = false;
};

/// Records a firmware run as a session (docs/recording.md): every bus through CycleTimeBus
/// and RecordingBus into one in-memory candump buffer (`buffer_bytes`; the cycle only
/// formats into it — no I/O, no allocation; lines beyond it are dropped and the session
/// ends at the last complete cycle), every perception update with the cycle that first
/// sees it. finish() writes the files, off the cycle.
class SessionRecorder {
 public:
  SessionRecorder(std::string dir, const std::vector<hal::CanBus*>& inner, const config::BusConfig& bus,
                  std::size_t buffer_bytes);
  SessionRecorder(const SessionRecorder&) = delete;
  SessionRecorder& operator=(const SessionRecorder&) = delete;
  ~SessionRecorder();
  /// The decorated buses, to give to the Application.
  [[nodiscard]] std::vector<hal::CanBus*> buses() const;
  /// The cycle clock's time of cycle 0 (stamps are stored relative to it). Before it is
  /// set, updates belong to cycle 0.
  void setStart(std::int64_t start_ns) { start_ns_.store(start_ns, std::memory_order_release); started_.store(true); }
  /// Perception (the producer thread, or start-up): published to the cycle by the caller.
  void object(const Pose& pose, std::int64_t stamp_ns);
  void cloud(const Vec3* points, int n, std::int64_t stamp_ns);
  /// The cycle thread, after each cycle: `cycles_done` cycles are complete; `faults` the
  /// application's (a stop signal taken in this cycle is recorded). Allocation-free.
  void afterCycle(std::uint64_t cycles_done, std::uint32_t faults);
  /// Writes bus.log.gz, perception.bin.gz and session.yaml; returns the cycles recorded.
  std::uint64_t finish(const std::string& name, const std::string& task_file, const std::string& bus_file,
                       const FirmwareOptions& options, double period_s);
  [[nodiscard]] std::uint64_t linesDropped() const;

 private:
  [[nodiscard]] std::uint64_t cycleOf(std::int64_t stamp_ns) const;
  std::string dir_;
  std::int64_t period_ns_;
  std::unique_ptr<hal::CandumpWriter> writer_;
  std::vector<std::unique_ptr<CycleTimeBus>> timed_;
  std::vector<std::unique_ptr<hal::RecordingBus>> recorders_;
  std::unique_ptr<PerceptionLogWriter> perception_;
  std::mutex perception_mutex_;
  std::atomic<std::int64_t> start_ns_{0};
  std::atomic<bool> started_{false};
  std::uint64_t complete_cycles_ = 0;
  std::optional<std::uint64_t> stop_cycle_;
  bool truncated_ = false;
};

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

/// The tool DOF count of the session's task (1: SuctionDims, 3: GripperDims) to pick D.
[[nodiscard]] std::size_t sessionToolDofs(const SessionManifest& m);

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

}  // namespace ramo::firmware
