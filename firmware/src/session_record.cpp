#include "ramo/firmware/session_record.hpp"

#include <zlib.h>

#include <bit>
#include <charconv>
#include <cinttypes>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "ramo/config/error.hpp"
#include "ramo/config/yaml_reader.hpp"
#include <yaml-cpp/yaml.h>

namespace ramo::firmware {

static_assert(std::endian::native == std::endian::little, "the perception log is little endian");

namespace fs = std::filesystem;

// ---- compressed files ----------------------------------------------------------------------

std::string readFileMaybeGzip(const std::string& path) {
  if (!fs::is_regular_file(path)) throw config::ConfigError(path, 0, "cannot read the file (missing or not a file)");
  gzFile f = gzopen(path.c_str(), "rb");
  if (f == nullptr) throw config::ConfigError(path, 0, "cannot open the file");
  std::string out;
  std::array<char, 1 << 16> chunk{};
  for (;;) {
    const int n = gzread(f, chunk.data(), static_cast<unsigned>(chunk.size()));
    if (n < 0) {
      int err = 0;
      const std::string what = gzerror(f, &err);
      gzclose(f);
      throw config::ConfigError(path, 0, "corrupt or truncated gzip data (" + what + ")");
    }
    if (n == 0) break;
    out.append(chunk.data(), static_cast<std::size_t>(n));
  }
  // A truncated gzip stream reads as a short file without an error from gzread on some
  // zlib versions; gzclose reports it.
  if (gzclose(f) != Z_OK) throw config::ConfigError(path, 0, "corrupt or truncated gzip data");
  return out;
}

void writeGzipFile(const std::string& path, std::string_view data, int level) {
  // Written beside the target and renamed into place when complete: a failed write (a full
  // disk) leaves the previous file, never a truncated gzip under its name.
  const std::string tmp = path + ".tmp";
  const auto fail = [&](const char* what) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw config::ConfigError(path, 0, what);
  };
  const std::string mode = "wb" + std::to_string(std::clamp(level, 1, 9));
  gzFile f = gzopen(tmp.c_str(), mode.c_str());
  if (f == nullptr) fail("cannot create the file");
  std::size_t off = 0;
  while (off < data.size()) {
    const auto n = static_cast<unsigned>(std::min<std::size_t>(data.size() - off, std::size_t{1} << 24));
    if (gzwrite(f, data.data() + off, n) != static_cast<int>(n)) {
      gzclose(f);
      fail("write error");
    }
    off += n;
  }
  if (gzclose(f) != Z_OK) fail("write error on close");
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) fail("cannot rename the written file into place");
}

// ---- the manifest --------------------------------------------------------------------------

namespace {

std::string relativeTo(const std::string& dir, const std::string& path) {
  std::error_code ec;
  const fs::path rel = fs::relative(fs::absolute(path), fs::absolute(dir), ec);
  return ec || rel.empty() ? fs::absolute(path).string() : rel.generic_string();
}

std::string resolve(const std::string& dir, const std::string& path) {
  const fs::path p(path);
  return p.is_absolute() ? p.lexically_normal().string() : (fs::path(dir) / p).lexically_normal().string();
}

}  // namespace

SessionManifest loadSessionManifest(const std::string& dir) {
  const std::string file = (fs::path(dir) / "session.yaml").string();
  if (!fs::is_directory(dir)) throw config::ConfigError(dir, 0, "not a session directory");
  if (!fs::is_regular_file(file)) throw config::ConfigError(file, 0, "missing: a session directory holds session.yaml");
  const YAML::Node root = config::loadYamlFile(file);
  const config::YamlReader r(file);
  if (!root.IsMap()) r.fail(root, "expected a map of session keys");
  r.allowKeys(root,
              {"format", "name", "recorded_by", "task", "bus", "cycles", "period", "perception_max_age", "cloud_max_age", "hold_timeout",
               "watchdog", "blocked_timeout", "bus_log", "perception", "golden", "stop_cycle"},
              "session");
  SessionManifest m;
  m.dir = dir;
  const YAML::Node fmt = r.required(root, "format", "session");
  const std::string format = r.text(fmt, "format");
  if (format != "ramo-session " + std::to_string(SessionManifest::kVersion)) {
    r.fail(fmt, "format: expected 'ramo-session " + std::to_string(SessionManifest::kVersion) + "', got '" + format + "'");
  }
  m.name = r.text(r.required(root, "name", "session"), "name");
  if (root["recorded_by"]) m.recorded_by = r.text(root["recorded_by"], "recorded_by");
  const auto file_key = [&](const char* key, bool required, std::string& out) {
    const YAML::Node n = root[key];
    if (!n) {
      if (required) r.fail(root, std::string("missing key '") + key + "'");
      return;
    }
    out = resolve(dir, r.text(n, key));
    if (!fs::is_regular_file(out)) r.fail(n, std::string(key) + ": no such file: " + out);
  };
  file_key("task", true, m.task_file);
  file_key("bus", true, m.bus_file);
  // The logs and the golden are files of the session folder itself: a plain file name, never a
  // path out of it (bus_log: /etc/passwd was taken, and a moved session lost them).
  const auto own_file = [&](const char* key, std::string& out) {
    if (!root[key]) return;
    out = r.text(root[key], key);
    const fs::path p(out);
    if (out.empty() || p.has_parent_path() || p.is_absolute() || out == "." || out == "..") {
      r.fail(root[key], std::string(key) + ": expected a file name inside the session folder, got '" + out + "'");
    }
  };
  own_file("bus_log", m.bus_log);
  own_file("perception", m.perception);
  for (const auto& [key, name] : {std::pair{"bus_log", &m.bus_log}, std::pair{"perception", &m.perception}}) {
    if (!fs::is_regular_file(resolve(dir, *name))) {
      r.fail(root[key] ? root[key] : root, std::string(key) + ": no such file: " + resolve(dir, *name));
    }
  }
  if (root["golden"]) {
    own_file("golden", m.golden);
    // A missing golden file is not an error here: `--update-golden` creates it.
  }
  const YAML::Node cyc = r.required(root, "cycles", "session");
  const int cycles = r.integer(cyc, "cycles");
  if (cycles < 1) r.fail(cyc, "cycles: expected a positive count");
  m.cycles = static_cast<std::uint64_t>(cycles);
  m.period_s = r.positive(r.required(root, "period", "session"), "period");
  if (root["perception_max_age"]) m.perception_max_age_s = r.nonNegative(root["perception_max_age"], "perception_max_age");
  if (root["cloud_max_age"]) m.cloud_max_age_s = r.nonNegative(root["cloud_max_age"], "cloud_max_age");
  if (root["hold_timeout"]) m.hold_timeout_s = r.nonNegative(root["hold_timeout"], "hold_timeout");
  if (root["watchdog"]) m.watchdog_s = r.nonNegative(root["watchdog"], "watchdog");
  if (root["blocked_timeout"]) m.blocked_timeout_s = r.nonNegative(root["blocked_timeout"], "blocked_timeout");
  if (root["stop_cycle"]) {
    const int sc = r.integer(root["stop_cycle"], "stop_cycle");
    if (sc < 0 || static_cast<std::uint64_t>(sc) >= m.cycles) r.fail(root["stop_cycle"], "stop_cycle: expected 0 .. cycles - 1");
    m.stop_cycle = static_cast<std::uint64_t>(sc);
  }
  return m;
}

void writeSessionManifest(const std::string& dir, const SessionManifest& m) {
  const std::string file = (fs::path(dir) / "session.yaml").string();
  const std::string tmp = file + ".tmp";  // renamed into place when complete (as writeGzipFile)
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  if (!out) throw config::ConfigError(file, 0, "cannot create the file");
  char num[64];
  const auto g = [&num](double v) {
    const auto r = std::to_chars(num, num + sizeof num, v);
    return std::string(num, r.ptr);
  };
  out << "# A recorded ramo session (docs/recording.md). Replay: ramo session replay <this directory>\n"
      << "format: ramo-session " << SessionManifest::kVersion << "\n"
      << "name: " << m.name << "\n";
  if (!m.recorded_by.empty()) out << "recorded_by: " << m.recorded_by << "\n";
  out << "task: " << relativeTo(dir, m.task_file) << "\n"
      << "bus: " << relativeTo(dir, m.bus_file) << "\n"
      << "cycles: " << m.cycles << "\n"
      << "period: " << g(m.period_s) << "\n"
      << "perception_max_age: " << g(m.perception_max_age_s) << "\n"
      << (m.cloud_max_age_s >= 0.0 ? "cloud_max_age: " + g(m.cloud_max_age_s) + "\n" : std::string())
      << "hold_timeout: " << g(m.hold_timeout_s) << "\n"
      << "watchdog: " << g(m.watchdog_s) << "\n";
  if (m.blocked_timeout_s > 0.0) out << "blocked_timeout: " << g(m.blocked_timeout_s) << "\n";
  out << "bus_log: " << m.bus_log << "\n"
      << "perception: " << m.perception << "\n";
  if (!m.golden.empty()) out << "golden: " << m.golden << "\n";
  if (m.stop_cycle) out << "stop_cycle: " << *m.stop_cycle << "\n";
  out.close();
  std::error_code ec;
  if (out) fs::rename(tmp, file, ec);
  if (!out || ec) {
    fs::remove(tmp, ec);
    throw config::ConfigError(file, 0, "write error");
  }
}

// ---- perception log -------------------------------------------------------------------------

namespace {

constexpr char kPercMagic[8] = {'R', 'A', 'M', 'O', 'P', 'E', 'R', 'C'};
constexpr std::uint32_t kPercVersion = 1;
constexpr std::size_t kRecordHeader = 4 + 4 + 8 + 8;
constexpr std::uint32_t kMaxCloudPoints = 10'000'000;

template <class T>
void put(std::string& b, T v) {
  char raw[sizeof(T)];
  std::memcpy(raw, &v, sizeof(T));
  b.append(raw, sizeof(T));
}
template <class T>
T get(const std::string& b, std::size_t& off) {
  T v;
  std::memcpy(&v, b.data() + off, sizeof(T));
  off += sizeof(T);
  return v;
}

}  // namespace

void roundToFloat(Vec3* points, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    for (int a = 0; a < 3; ++a) points[i][a] = static_cast<double>(static_cast<float>(points[i][a]));
  }
}

PerceptionLogWriter::PerceptionLogWriter(std::string path) : path_(std::move(path)) {
  buf_.append(kPercMagic, sizeof kPercMagic);
  put<std::uint32_t>(buf_, kPercVersion);
  put<std::uint32_t>(buf_, 0u);
}

PerceptionLogWriter::~PerceptionLogWriter() {
  try {
    close();
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "ramo: %s\n", e.what());
  }
}

void PerceptionLogWriter::object(std::uint64_t cycle, std::int64_t stamp_ns, const Pose& pose) {
  put<std::uint32_t>(buf_, static_cast<std::uint32_t>(PerceptionRecord::Kind::kObject));
  put<std::uint32_t>(buf_, 0u);
  put<std::uint64_t>(buf_, cycle);
  put<std::int64_t>(buf_, stamp_ns);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) put<double>(buf_, pose.R(r, c));
  }
  for (int a = 0; a < 3; ++a) put<double>(buf_, pose.p[a]);
  ++records_;
}

bool PerceptionLogWriter::cloud(std::uint64_t cycle, std::int64_t stamp_ns, const Vec3* points, int n) {
  if (n < 0 || static_cast<std::uint32_t>(n) > kMaxCloudPoints) return false;
  for (int i = 0; i < n; ++i) {
    if (!points[i].allFinite()) return false;
  }
  put<std::uint32_t>(buf_, static_cast<std::uint32_t>(PerceptionRecord::Kind::kCloud));
  put<std::uint32_t>(buf_, static_cast<std::uint32_t>(n));
  put<std::uint64_t>(buf_, cycle);
  put<std::int64_t>(buf_, stamp_ns);
  buf_.reserve(buf_.size() + 12 * static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    for (int a = 0; a < 3; ++a) put<float>(buf_, static_cast<float>(points[i][a]));
  }
  ++records_;
  return true;
}

void PerceptionLogWriter::close() {
  if (closed_) return;
  closed_ = true;
  writeGzipFile(path_, buf_, 6);
  std::string().swap(buf_);
}

std::vector<PerceptionRecord> readPerceptionLog(const std::string& path) {
  const std::string b = readFileMaybeGzip(path);
  if (b.size() < 16 || std::memcmp(b.data(), kPercMagic, sizeof kPercMagic) != 0) {
    throw config::ConfigError(path, 0, "not a ramo perception log (expected the header 'RAMOPERC')");
  }
  std::size_t off = 8;
  const auto version = get<std::uint32_t>(b, off);
  if (version != kPercVersion) {
    throw config::ConfigError(path, 0, "perception log version " + std::to_string(version) + ", expected " +
                                           std::to_string(kPercVersion));
  }
  off += 4;
  std::vector<PerceptionRecord> out;
  std::uint64_t last_cycle = 0;
  while (off < b.size()) {
    const int rec = static_cast<int>(out.size()) + 1;
    const auto fail = [&](const std::string& what) {
      throw config::ConfigError(path, rec, "record " + std::to_string(rec) + " (byte " + std::to_string(off) + "): " + what);
    };
    if (b.size() - off < kRecordHeader) fail("truncated record header");
    PerceptionRecord r;
    const auto kind = get<std::uint32_t>(b, off);
    const auto count = get<std::uint32_t>(b, off);
    r.cycle = get<std::uint64_t>(b, off);
    r.stamp_ns = get<std::int64_t>(b, off);
    if (r.cycle < last_cycle) fail("cycle " + std::to_string(r.cycle) + " before the previous record's " + std::to_string(last_cycle));
    last_cycle = r.cycle;
    if (kind == static_cast<std::uint32_t>(PerceptionRecord::Kind::kObject)) {
      r.kind = PerceptionRecord::Kind::kObject;
      if (count != 0u) fail("an object record with a point count");
      if (b.size() - off < 12 * sizeof(double)) fail("truncated object pose");
      for (int i = 0; i < 3; ++i) {
        for (int c = 0; c < 3; ++c) r.pose.R(i, c) = get<double>(b, off);
      }
      for (int a = 0; a < 3; ++a) r.pose.p[a] = get<double>(b, off);
      if (!r.pose.R.allFinite() || !r.pose.p.allFinite()) fail("object pose not finite");
    } else if (kind == static_cast<std::uint32_t>(PerceptionRecord::Kind::kCloud)) {
      r.kind = PerceptionRecord::Kind::kCloud;
      if (count > kMaxCloudPoints) fail("cloud of " + std::to_string(count) + " points (at most 10 000 000)");
      if ((b.size() - off) / 12 < count) fail("truncated cloud (" + std::to_string(count) + " points announced)");
      r.points.resize(count);
      for (std::uint32_t i = 0; i < count; ++i) {
        for (int a = 0; a < 3; ++a) r.points[i][a] = static_cast<double>(get<float>(b, off));
        if (!r.points[i].allFinite()) fail("point " + std::to_string(i) + " not finite");
      }
    } else {
      fail("unknown record kind " + std::to_string(kind) + " (expected 1 object, 2 cloud)");
    }
    out.push_back(std::move(r));
  }
  return out;
}

// ---- recording on the target ---------------------------------------------------------------

void CycleTimeBus::advanceTo(std::int64_t time_us) {
  if (!have_origin_) {
    origin_us_ = time_us;
    have_origin_ = true;
  }
  const std::int64_t since = time_us - origin_us_;
  const std::int64_t whole = since >= 0 ? since / period_us_ : -((-since + period_us_ - 1) / period_us_);
  inner_.advanceTo(origin_us_ + whole * period_us_);
}

SessionRecorder::SessionRecorder(std::string dir, const std::vector<hal::CanBus*>& inner, const config::BusConfig& bus,
                                 std::size_t buffer_bytes)
    : dir_(std::move(dir)), period_ns_(std::llround(bus.cycle_period_s * 1e9)) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_)) throw config::ConfigError(dir_, 0, "cannot create the recording directory");
  // A recording never mixes with an older one in the same folder.
  removeSessionFiles(dir_);
  writer_ = std::make_unique<hal::CandumpWriter>(static_cast<std::FILE*>(nullptr), buffer_bytes, false);
  const std::int64_t period_us = std::max<std::int64_t>(1, period_ns_ / 1000);
  for (std::size_t b = 0; b < inner.size(); ++b) {
    hal::RecordingOptions ro;
    ro.direction_suffix = true;
    ro.interface = b < bus.buses.size() ? bus.buses[b].interface : std::string();
    recorders_.push_back(std::make_unique<hal::RecordingBus>(*inner[b], *writer_, ro));
    timed_.push_back(std::make_unique<CycleTimeBus>(*recorders_.back(), period_us));
  }
  perception_ = std::make_unique<PerceptionLogWriter>((fs::path(dir_) / "perception.bin.gz").string());
}

SessionRecorder::~SessionRecorder() = default;

std::vector<hal::CanBus*> SessionRecorder::buses() const {
  std::vector<hal::CanBus*> out;
  for (const auto& t : timed_) out.push_back(t.get());
  return out;
}

std::uint64_t SessionRecorder::cycleOf(std::int64_t stamp_ns) const {
  if (!started_.load(std::memory_order_acquire)) return 0;
  const std::int64_t since = stamp_ns - start_ns_.load(std::memory_order_acquire);
  if (since <= 0) return 0;
  return static_cast<std::uint64_t>((since + period_ns_ - 1) / period_ns_);  // the first cycle at or after it
}

void SessionRecorder::object(const Pose& pose, std::int64_t stamp_ns) {
  const std::lock_guard<std::mutex> lock(perception_mutex_);
  const std::int64_t start = started_.load() ? start_ns_.load() : stamp_ns;
  perception_->object(cycleOf(stamp_ns), std::max<std::int64_t>(0, stamp_ns - start), pose);
}

void SessionRecorder::cloud(const Vec3* points, int n, std::int64_t stamp_ns) {
  const std::lock_guard<std::mutex> lock(perception_mutex_);
  const std::int64_t start = started_.load() ? start_ns_.load() : stamp_ns;
  static_cast<void>(perception_->cloud(cycleOf(stamp_ns), std::max<std::int64_t>(0, stamp_ns - start), points, n));
}

void SessionRecorder::afterCycle(std::uint64_t cycles_done, std::uint32_t faults) {
  if (truncated_) return;
  if ((faults & fw_fault::kSignal) != 0u && !stop_cycle_ && cycles_done > 0) stop_cycle_ = cycles_done - 1;
  if (writer_->linesDropped() != 0u) {
    truncated_ = true;  // the cycle that overflowed is incomplete
    return;
  }
  complete_cycles_ = cycles_done;
}

std::uint64_t SessionRecorder::linesDropped() const { return writer_->linesDropped(); }

std::uint64_t SessionRecorder::finish(const std::string& name, const std::string& task_file, const std::string& bus_file,
                                      const FirmwareOptions& options, double period_s) {
  try {
    return writeSession(name, task_file, bus_file, options, period_s);
  } catch (...) {
    removeSessionFiles(dir_);  // a session folder holds a complete session or nothing
    throw;
  }
}

std::uint64_t SessionRecorder::writeSession(const std::string& name, const std::string& task_file,
                                            const std::string& bus_file, const FirmwareOptions& options, double period_s) {
  writeGzipFile((fs::path(dir_) / "bus.log.gz").string(), writer_->text());
  {
    const std::lock_guard<std::mutex> lock(perception_mutex_);
    perception_->close();
  }
  SessionManifest m;
  m.name = name;
  m.recorded_by = "ramo-firmware";
  m.task_file = task_file;
  m.bus_file = bus_file;
  snapshotSessionConfig(dir_, m);
  m.cycles = std::max<std::uint64_t>(1, complete_cycles_);
  m.period_s = period_s;
  m.perception_max_age_s = options.perception_max_age_s;
  m.cloud_max_age_s = options.cloud_max_age_s;
  m.hold_timeout_s = options.hold_timeout_s;
  m.watchdog_s = options.watchdog_s;
  m.blocked_timeout_s = options.blocked_timeout_s;
  if (stop_cycle_ && *stop_cycle_ < m.cycles) m.stop_cycle = stop_cycle_;
  writeSessionManifest(dir_, m);
  return m.cycles;
}

// ---- relocatable sessions ------------------------------------------------------------------

void snapshotSessionConfig(const std::string& dir, SessionManifest& m) {
  const fs::path d(dir);
  const fs::path task_dir = fs::path(m.task_file).parent_path();
  YAML::Node task = config::loadYamlFile(m.task_file);  // the loaders have checked it already
  const auto copy = [](const fs::path& from, const fs::path& to) {
    std::error_code ec;
    fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
    if (ec) throw config::ConfigError(to.string(), 0, "cannot copy " + from.string() + " into the session: " + ec.message());
  };
  // The task's references to other files, copied beside it and renamed in the copy.
  const auto reference = [&](const char* section, const char* key, const char* as) {
    YAML::Node n = task[section];
    if (!n.IsMap() || !n[key] || !n[key].IsScalar()) return;
    copy(resolve(task_dir.string(), n[key].as<std::string>()), d / as);
    n[key] = as;
  };
  reference("robot", "urdf", "session-robot.urdf");
  reference("model", "file", "session-model.yaml");
  reference("hulls", "links", "session-spheres.yaml");  // a link hull in a file of its own
  // The self-filter's robot model, named as the simulator looks for the URDF's capsules.
  if (YAML::Node p = task["perception"]; p.IsMap()) {
    if (YAML::Node f = p["self_filter"]; f.IsMap() && f["robot_model"] && f["robot_model"].IsScalar()) {
      copy(resolve(task_dir.string(), f["robot_model"].as<std::string>()), d / "session-robot.capsules.yaml");
      f["robot_model"] = "session-robot.capsules.yaml";
    }
  }
  YAML::Emitter out;
  out << task;
  const std::string task_copy = (d / "session-task.yaml").string();
  {
    std::ofstream f(task_copy, std::ios::binary | std::ios::trunc);
    f << "# The task of this session, copied at recording from " << fs::absolute(m.task_file).string() << "\n"
      << out.c_str() << "\n";
    f.close();
    if (!f) throw config::ConfigError(task_copy, 0, "write error");
  }
  copy(m.bus_file, d / "session-bus.yaml");
  m.task_file = task_copy;
  m.bus_file = (d / "session-bus.yaml").string();
}

void removeSessionFiles(const std::string& dir) {
  for (const char* name : kSessionFiles) {
    std::error_code ec;
    fs::remove(fs::path(dir) / name, ec);
  }
}

}  // namespace ramo::firmware
