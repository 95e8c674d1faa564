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
/// `ramo-firmware --record DIR` writes the first three. This header is what the target
/// needs: the file formats (gzip, manifest, perception log) and SessionRecorder. Running a
/// session again and comparing command streams (SessionReplay, CommandStream,
/// compareCommandStreams) is host-side work: ramo/plant/session_replay.hpp (ramo::plant,
/// host-sim/plant), never linked into ramo-firmware (issue 20).
///
/// Loading and construction allocate and throw config::ConfigError (file, line or record,
/// what was expected).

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
#include "ramo/hal/recording_bus.hpp"

namespace ramo::firmware {

// ---- compressed files ----------------------------------------------------------------------

/// Reads a whole file, gunzipping it when it is gzip (plain files are read as they are).
/// Throws config::ConfigError(path, 0, ...) when it cannot be read or is corrupt.
[[nodiscard]] std::string readFileMaybeGzip(const std::string& path);
/// Writes `data` gzip-compressed (`level` 1 fastest .. 9 smallest) to `path`, through
/// `path`.tmp renamed into place when complete (a failed write leaves the old file, never a
/// truncated one). Throws config::ConfigError on failure.
void writeGzipFile(const std::string& path, std::string_view data, int level = 6);

/// The files of a session folder (docs/recording.md): the manifest, the logs, the golden
/// and the copy of the configuration it was recorded with (snapshotSessionConfig).
inline constexpr const char* kSessionFiles[] = {"session.yaml",      "bus.log.gz",         "perception.bin.gz",
                                                "golden.txt.gz",     "session-task.yaml",  "session-bus.yaml",
                                                "session-robot.urdf", "session-model.yaml", "session-spheres.yaml",
                                                "session-robot.capsules.yaml"};
/// Removes kSessionFiles from `dir` (absent ones are fine).
void removeSessionFiles(const std::string& dir);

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
  double cloud_max_age_s = -1.0;      ///< < 0: not in the manifest (the same as perception_max_age_s)
  double hold_timeout_s = 2.0;
  double watchdog_s = 0.0;
  double blocked_timeout_s = 0.0;  ///< written only when > 0 (older sessions: 0)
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
/// Makes a session relocatable: copies the task file (with its URDF and model, the task's
/// references renamed in the copy) and the bus file into `dir` as session-*.yaml/urdf and
/// points `m` at the copies. A session folder then replays wherever it is moved, with the
/// configuration it was recorded with. Throws config::ConfigError.
void snapshotSessionConfig(const std::string& dir, SessionManifest& m);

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
  /// Writes bus.log.gz, perception.bin.gz and session.yaml (last); returns the cycles
  /// recorded. On failure (a full disk) the folder's session files are removed before the
  /// error propagates: it holds a complete session or none (the constructor removed an
  /// older one).
  std::uint64_t finish(const std::string& name, const std::string& task_file, const std::string& bus_file,
                       const FirmwareOptions& options, double period_s);
  [[nodiscard]] std::uint64_t linesDropped() const;

 private:
  [[nodiscard]] std::uint64_t cycleOf(std::int64_t stamp_ns) const;
  std::uint64_t writeSession(const std::string& name, const std::string& task_file, const std::string& bus_file,
                             const FirmwareOptions& options, double period_s);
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

}  // namespace ramo::firmware
