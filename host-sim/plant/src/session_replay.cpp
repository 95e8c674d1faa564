#include "ramo/plant/session_replay.hpp"

#include <algorithm>
#include <charconv>
#include <cinttypes>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "ramo/config/error.hpp"
#include "ramo/firmware/replay.hpp"

namespace ramo::firmware {

namespace {

// The manifest's paths are relative to the session directory (as in session_record.cpp).
std::string resolve(const std::string& dir, const std::string& path) {
  const std::filesystem::path p(path);
  return p.is_absolute() ? p.lexically_normal().string()
                         : (std::filesystem::path(dir) / p).lexically_normal().string();
}

}  // namespace

// ---- command streams ------------------------------------------------------------------------

hal::SendResult CaptureBus::send(const hal::CanFrame& frame) {
  const hal::SendResult r = inner_.send(frame);
  if (!frames_.push_back(frame)) {
    ++dropped_;
    ++overflow_;
  }
  return r;
}

namespace {

void fnv(std::uint64_t& h, double v) {
  const auto bits = std::bit_cast<std::uint64_t>(v);
  for (int i = 0; i < 8; ++i) {
    h ^= (bits >> (8 * i)) & 0xFFu;
    h *= 0x100000001B3ull;
  }
}

void appendFrame(std::string& s, const std::string& iface, const hal::CanFrame& f) {
  char b[64];
  int n = std::snprintf(b, sizeof b, f.extended() ? " %s:%08" PRIX32 "#" : " %s:%03" PRIX32 "#", iface.c_str(), f.id);
  s.append(b, static_cast<std::size_t>(n));
  if (f.remote()) {
    s += 'R';
    return;
  }
  for (std::size_t i = 0; i < f.len; ++i) {
    n = std::snprintf(b, sizeof b, "%02X", f.data[i]);
    s.append(b, static_cast<std::size_t>(n));
  }
}

}  // namespace

template <class D>
std::uint64_t commandHash(const Application<D>& app) {
  std::uint64_t h = 0xCBF29CE484222325ull;
  for (int j = 0; j < D::kJoints; ++j) {
    fnv(h, app.targets()[j]);
    fnv(h, app.targetVelocity()[j]);
    fnv(h, app.controllerOutputs().qd_cmd[j]);
  }
  return h;
}

void CommandStream::addCycle(std::uint64_t cycle, const char* state, std::uint64_t hash, const std::vector<CaptureBus*>& buses,
                             const std::vector<std::string>& interfaces) {
  char b[96];
  const int n = std::snprintf(b, sizeof b, "%" PRIu64 " %s %016" PRIx64, cycle, state, hash);
  text_.append(b, static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < buses.size(); ++i) {
    for (std::size_t k = 0; k < buses[i]->size(); ++k) appendFrame(text_, interfaces[i], buses[i]->frame(k));
    if (buses[i]->dropped() != 0u) text_ += " " + interfaces[i] + ":dropped=" + std::to_string(buses[i]->dropped());
    buses[i]->clear();
  }
  text_ += '\n';
  ++cycles_;
}

namespace {

std::vector<std::string_view> splitLines(std::string_view t) {
  std::vector<std::string_view> out;
  while (!t.empty()) {
    const std::size_t e = t.find('\n');
    out.push_back(t.substr(0, e));
    if (e == std::string_view::npos) break;
    t.remove_prefix(e + 1);
  }
  return out;
}

std::vector<std::string_view> splitWords(std::string_view t) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < t.size()) {
    while (i < t.size() && t[i] == ' ') ++i;
    const std::size_t s = i;
    while (i < t.size() && t[i] != ' ') ++i;
    if (i > s) out.push_back(t.substr(s, i - s));
  }
  return out;
}

bool hexValue(std::string_view s, std::uint64_t& v) {
  v = 0;
  if (s.empty() || s.size() > 16) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v, 16);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

/// Frame "iface:ID#DATA": RPDO1 target difference in counts, or -1 when the frames differ
/// otherwise.
std::int64_t frameDifference(std::string_view a, std::string_view b) {
  if (a == b) return 0;
  const std::size_t ha = a.find('#'), hb = b.find('#');
  if (ha == std::string_view::npos || hb == std::string_view::npos || a.substr(0, ha) != b.substr(0, hb)) return -1;
  const std::size_t colon = a.rfind(':', ha);
  std::uint64_t id = 0;
  if (colon == std::string_view::npos || !hexValue(a.substr(colon + 1, ha - colon - 1), id)) return -1;
  const std::string_view da = a.substr(ha + 1), db = b.substr(hb + 1);
  if (id < 0x201 || id > 0x27F || da.size() != 12 || db.size() != 12 || da.substr(0, 4) != db.substr(0, 4)) return -1;
  const auto target = [](std::string_view d, std::int32_t& out) {
    std::uint64_t v = 0;
    if (!hexValue(d.substr(4), v)) return false;
    // bytes 2..5, little endian
    const auto u = static_cast<std::uint32_t>(((v >> 24) & 0xFFu) | ((v >> 8) & 0xFF00u) | ((v << 8) & 0xFF0000u) |
                                              ((v << 24) & 0xFF000000u));
    out = static_cast<std::int32_t>(u);
    return true;
  };
  std::int32_t ta = 0, tb = 0;
  if (!target(da, ta) || !target(db, tb)) return -1;
  return std::llabs(static_cast<long long>(ta) - static_cast<long long>(tb));
}

}  // namespace

StreamComparison compareCommandStreams(std::string_view golden, std::string_view actual, const StreamTolerance& tol) {
  StreamComparison c;
  const std::vector<std::string_view> g = splitLines(golden), a = splitLines(actual);
  const std::size_t n = std::min(g.size(), a.size());
  const auto note = [&c](std::uint64_t cycle, const std::string& what) {
    if (c.differing_lines++ == 0) {
      c.first_difference_cycle = cycle;
      c.what = what;
    }
  };
  for (std::size_t i = 0; i < n; ++i) {
    ++c.cycles_compared;
    if (g[i] == a[i]) continue;
    const std::string both = "golden: " + std::string(g[i].substr(0, 300)) + "\nactual: " + std::string(a[i].substr(0, 300));
    if (tol.exact) {
      note(i, both);
      continue;
    }
    const std::vector<std::string_view> wg = splitWords(g[i]), wa = splitWords(a[i]);
    bool same = wg.size() == wa.size() && wg.size() >= 3 && wg[0] == wa[0] && wg[1] == wa[1];
    for (std::size_t k = 3; same && k < wg.size(); ++k) {
      const std::int64_t d = frameDifference(wg[k], wa[k]);
      if (d < 0 || d > tol.rpdo_counts) {
        same = false;
      }
      if (d > 0) c.max_rpdo_difference = std::max(c.max_rpdo_difference, static_cast<std::int32_t>(std::min<std::int64_t>(d, INT32_MAX)));
    }
    if (!same) note(i, both);
  }
  if (g.size() != a.size()) {
    note(n, "golden has " + std::to_string(g.size()) + " cycles, actual " + std::to_string(a.size()));
  }
  c.equal = c.differing_lines == 0;
  return c;
}

namespace {

/// One cycle's frames, grouped by interface (stable), as " iface:ID#DATA" words.
std::string normalisedFrames(const std::vector<std::string_view>& words, std::size_t first) {
  std::vector<std::string_view> f(words.begin() + static_cast<std::ptrdiff_t>(first), words.end());
  std::stable_sort(f.begin(), f.end(), [](std::string_view a, std::string_view b) {
    return a.substr(0, a.find(':')) < b.substr(0, b.find(':'));
  });
  std::string out;
  for (std::string_view w : f) {
    out += ' ';
    out.append(w);
  }
  return out;
}

}  // namespace

std::string txStreamFromLog(std::string_view log_text, double period_s, std::uint64_t cycles) {
  std::vector<std::vector<std::string>> per_cycle(static_cast<std::size_t>(cycles));
  const std::vector<std::string_view> lines = splitLines(log_text);
  bool have_t0 = false;
  std::int64_t t0 = 0;
  const auto period_us = static_cast<std::int64_t>(std::llround(period_s * 1e6));
  for (std::string_view line : lines) {
    hal::CandumpRecord r;
    if (hal::parseCandumpLine(line, r) != hal::CandumpParseResult::kOk) continue;
    if (!have_t0) {
      t0 = r.time_us;
      have_t0 = true;
    }
    if (r.direction != 'T') continue;
    const std::int64_t k = (r.time_us - t0) / std::max<std::int64_t>(1, period_us);
    if (k < 0 || static_cast<std::uint64_t>(k) >= cycles) continue;
    std::string w;
    appendFrame(w, std::string(r.ifaceName()), r.frame);
    per_cycle[static_cast<std::size_t>(k)].push_back(w.substr(1));
  }
  std::string out;
  for (std::size_t k = 0; k < per_cycle.size(); ++k) {
    std::vector<std::string_view> words;
    for (const std::string& w : per_cycle[k]) words.push_back(w);
    out += std::to_string(k) + " - -" + normalisedFrames(words, 0) + "\n";
  }
  return out;
}

std::string framesOnly(std::string_view stream) {
  std::string out;
  for (std::string_view line : splitLines(stream)) {
    const std::vector<std::string_view> w = splitWords(line);
    if (w.empty()) continue;
    out.append(w[0]);
    out += " - -";
    out += normalisedFrames(w, std::min<std::size_t>(3, w.size()));
    out += '\n';
  }
  return out;
}

// ---- replay ---------------------------------------------------------------------------------

config::Deployment sessionDeployment(const SessionManifest& m) {
  return config::deploymentOf(config::loadTaskDescription(m.task_file));
}

template <class D>
SessionReplay<D>::SessionReplay(const SessionManifest& manifest, const SessionReplayOptions& options)
    : manifest_(manifest), capture_on_(options.capture) {
  auto task = config::loadTask<D>(manifest_.task_file);
  task->config.clock_ns = options.clock_ns;
  bus_ = config::loadAndCheckBusConfig(manifest_.bus_file);
  if (std::abs(bus_.cycle_period_s - manifest_.period_s) > 1e-12) {
    throw config::ConfigError(manifest_.dir + "/session.yaml", 0,
                              "period " + std::to_string(manifest_.period_s) + " s differs from the bus file's " +
                                  std::to_string(bus_.cycle_period_s) + " s");
  }
  const std::string log_path = resolve(manifest_.dir, manifest_.bus_log);
  log_text_ = readFileMaybeGzip(log_path);
  std::vector<hal::CanBus*> buses;
  for (const config::BusEntry& e : bus_.buses) {
    replay_.push_back(std::make_unique<hal::CandumpReplayBus>(log_text_, replayOptions(e.interface)));
    if (!replay_.back()->issues().empty()) {
      const hal::CandumpIssue& is = replay_.back()->issues().front();
      throw config::ConfigError(log_path, static_cast<int>(is.line), std::string("malformed candump line: ") + hal::toString(is.result));
    }
    interfaces_.push_back(e.interface);
    if (capture_on_) {
      capture_.push_back(std::make_unique<CaptureBus>(*replay_.back()));
      capture_ptrs_.push_back(capture_.back().get());
      buses.push_back(capture_.back().get());
    } else {
      buses.push_back(replay_.back().get());
    }
  }
  perception_ = readPerceptionLog(resolve(manifest_.dir, manifest_.perception));
  FirmwareOptions fo;
  fo.perception_max_age_s = manifest_.perception_max_age_s;
  fo.cloud_max_age_s = manifest_.cloud_max_age_s;
  fo.hold_timeout_s = manifest_.hold_timeout_s;
  fo.watchdog_s = manifest_.watchdog_s;
  fo.blocked_timeout_s = manifest_.blocked_timeout_s;
  app_ = std::make_unique<App>(std::move(task), bus_, buses, fo);
  max_cycles_ = options.max_cycles == 0 ? manifest_.cycles : std::min(options.max_cycles, manifest_.cycles);
  if (capture_on_) stream_.reserve(static_cast<std::size_t>(max_cycles_) * 200);
}

template <class D>
SessionReplay<D>::~SessionReplay() = default;

template <class D>
void SessionReplay<D>::prepare() {
  while (next_record_ < perception_.size() && perception_[next_record_].cycle <= cycle_) {
    const PerceptionRecord& r = perception_[next_record_++];
    if (r.kind == PerceptionRecord::Kind::kObject) {
      app_->perception().publishObject(r.pose, r.stamp_ns);
    } else {
      static_cast<void>(app_->perception().publishCloud(r.points.data(), static_cast<int>(r.points.size()), r.stamp_ns));
    }
  }
}

template <class D>
void SessionReplay<D>::cycle() {
  const std::uint64_t steps = app_->controllerSteps();
  if (manifest_.stop_cycle && *manifest_.stop_cycle == cycle_) app_->requestStop();
  app_->runCycle(clock_);
  if (app_->controllerSteps() != steps) {
    const int it = app_->controllerOutputs().qp_iterations;
    qp_iterations_total_ += static_cast<std::uint64_t>(it);
    qp_iterations_max_ = std::max(qp_iterations_max_, it);
  }
  if (capture_on_) stream_.addCycle(cycle_, toString(app_->state()), commandHash(*app_), capture_ptrs_, interfaces_);
  ++cycle_;
}

template <class D>
std::uint64_t SessionReplay<D>::run() {
  while (more()) {
    prepare();
    cycle();
  }
  return cycle_;
}

template class SessionReplay<SuctionDims>;
template class SessionReplay<GripperDims>;
template std::uint64_t commandHash<SuctionDims>(const Application<SuctionDims>&);
template std::uint64_t commandHash<GripperDims>(const Application<GripperDims>&);
#if RAMO_HAS_SUCTION7
template class SessionReplay<Suction7Dims>;
template std::uint64_t commandHash<Suction7Dims>(const Application<Suction7Dims>&);
#endif
#if RAMO_HAS_GRIPPER7
template class SessionReplay<Gripper7Dims>;
template std::uint64_t commandHash<Gripper7Dims>(const Application<Gripper7Dims>&);
#endif

}  // namespace ramo::firmware
