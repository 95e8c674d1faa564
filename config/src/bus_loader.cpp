#include "ramo/config/bus_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>

#include "ramo/config/file_check.hpp"
#include "ramo/config/yaml_reader.hpp"

namespace ramo::config {
namespace {


class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}
  [[noreturn]] void fail(const YAML::Node& n, const std::string& what) const { throw ConfigError(file_, lineOf(n), what); }

  void allowKeys(const YAML::Node& map, std::initializer_list<const char*> keys, const std::string& where) const {
    if (!map.IsMap()) fail(map, where + " must be a map");
    std::set<std::string> seen;
    for (const auto& kv : map) {
      // A key written as a list, a map or null has no name (yaml-cpp would throw on as<string>).
      if (!kv.first.IsScalar()) fail(kv.first, "a key in " + where + " must be a name, not a list, a map or null");
      const std::string k = kv.first.Scalar();
      if (!seen.insert(k).second) fail(kv.first, "key '" + k + "' given twice in " + where);
      bool ok = false;
      for (const char* a : keys) ok = ok || k == a;
      if (!ok) {
        std::string list;
        for (const char* a : keys) list += std::string(list.empty() ? "" : ", ") + a;
        fail(kv.first, "unknown key '" + k + "' in " + where + " (allowed: " + list + ")");
      }
    }
  }

  double number(const YAML::Node& n, const std::string& what) const {
    try {
      const double v = n.as<double>();
      if (!std::isfinite(v)) fail(n, what + " must be finite");
      return v;
    } catch (const YAML::Exception&) {
      fail(n, what + " must be a number");
    }
  }
  long integer(const YAML::Node& n, const std::string& what, long lo, long hi) const {
    long v = 0;
    try {
      v = n.as<long>();
    } catch (const YAML::Exception&) {
      fail(n, what + " must be an integer");
    }
    if (v < lo || v > hi) fail(n, what + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(v));
    return v;
  }
  bool boolean(const YAML::Node& n, const std::string& what) const {
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(n, what + " must be true or false");
    }
  }
  std::string text(const YAML::Node& n, const std::string& what) const {
    if (!n.IsScalar() || n.Scalar().empty()) fail(n, what + " must be a non-empty string");
    return n.Scalar();
  }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

// Plausibility limits (docs/bus-format.md, "Plausible values").
// Counts per joint revolution: a 10-bit encoder on a direct drive has 1024; a 20-bit one
// behind a 100:1 gear ~1e8. A CSP target is an int32 of counts, so +-2 turns of the joint
// must fit: at most 2^31 / (4 pi) counts per radian.
constexpr double kMinCountsPerRad = 10.0;
constexpr double kMaxCountsPerRad = 2147483648.0 / (4.0 * std::numbers::pi);
constexpr const char* kWhyCounts =
    "an encoder has 10^3 .. 10^9 counts per joint revolution, and +-2 turns must fit the int32 CSP target";
constexpr double kMaxOffsetRad = 2.0 * std::numbers::pi;
constexpr double kMaxTimeoutMs = 60000.0;

std::uint32_t msToCycles(double ms, double cycle_s) {
  return static_cast<std::uint32_t>(std::ceil(ms * 1e-3 / cycle_s - 1e-9));
}

// Looks a drive key up in the drive, then in drive_defaults; an undefined node when absent.
std::optional<YAML::Node> lookup(const YAML::Node& drive, const YAML::Node& defaults, const char* key) {
  if (drive[key]) return drive[key];
  if (defaults && defaults.IsMap() && defaults[key]) return defaults[key];
  return std::nullopt;
}

constexpr std::initializer_list<const char*> kDriveKeys = {
    "joint", "node_id", "counts_per_rad", "counts_per_rev", "direction", "offset_rad", "heartbeat_ms",
    "heartbeat_timeout_ms", "sdo_timeout_ms", "boot_timeout_ms", "pdo_timeout_cycles", "enable_timeout_ms",
    "tpdo_velocity", "reset_on_start"};

DriveEntry readDrive(const Reader& r, const YAML::Node& n, const YAML::Node& defaults, double cycle_s) {
  r.allowKeys(n, kDriveKeys, "a drive");
  DriveEntry e;
  e.line = lineOf(n);
  if (!n["joint"]) r.fail(n, "drive without 'joint'");
  e.joint = r.text(n["joint"], "joint");
  if (!n["node_id"]) r.fail(n, "drive " + e.joint + " without 'node_id'");
  hal::DriveConfig& d = e.drive;
  d.node_id = static_cast<std::uint8_t>(r.integer(n["node_id"], "node_id", 1, 127));
  const auto cpr = lookup(n, defaults, "counts_per_rad");
  const auto cprev = lookup(n, defaults, "counts_per_rev");
  if (n["counts_per_rad"] && n["counts_per_rev"]) {
    r.fail(n, "drive " + e.joint + ": give exactly one of counts_per_rad or counts_per_rev, not both");
  }
  if (n["counts_per_rad"] || (!n["counts_per_rev"] && cpr)) {
    const double v = r.number(*cpr, "counts_per_rad");
    if (!(v >= kMinCountsPerRad && v <= kMaxCountsPerRad)) {
      r.fail(*cpr, outOfRange("drive " + e.joint + ": counts_per_rad", v, kMinCountsPerRad, kMaxCountsPerRad, kWhyCounts));
    }
    d.scale.counts_per_rad = v;
  } else if (cprev) {
    const double v = r.number(*cprev, "counts_per_rev");
    const double lo = kMinCountsPerRad * 2.0 * std::numbers::pi, hi = kMaxCountsPerRad * 2.0 * std::numbers::pi;
    if (!(v >= lo && v <= hi)) r.fail(*cprev, outOfRange("drive " + e.joint + ": counts_per_rev", v, lo, hi, kWhyCounts));
    d.scale.counts_per_rad = v / (2.0 * std::numbers::pi);
  } else {
    r.fail(n, "drive " + e.joint + " needs counts_per_rad or counts_per_rev (here or in drive_defaults)");
  }
  if (!(d.scale.counts_per_rad > 0.0)) r.fail(n, "drive " + e.joint + ": counts per radian must be > 0");
  if (const auto v = lookup(n, defaults, "direction")) {
    const long dir = r.integer(*v, "direction", -1, 1);
    if (dir == 0) r.fail(*v, "direction must be 1 or -1");
    d.scale.direction = static_cast<int>(dir);
  }
  if (const auto v = lookup(n, defaults, "offset_rad")) {
    d.scale.offset_rad = r.number(*v, "offset_rad");
    if (!(std::abs(d.scale.offset_rad) <= kMaxOffsetRad)) {
      r.fail(*v, outOfRange("drive " + e.joint + ": offset_rad", d.scale.offset_rad, -kMaxOffsetRad, kMaxOffsetRad,
                            "an encoder offset is less than one turn; more is a unit error (degrees or counts)"));
    }
  }
  d.cycle_period_us = static_cast<std::uint32_t>(std::lround(cycle_s * 1e6));
  if (const auto v = lookup(n, defaults, "heartbeat_ms")) {
    d.heartbeat_producer_ms = static_cast<std::uint16_t>(r.integer(*v, "heartbeat_ms", 0, 65535));
  }
  double hb_timeout_ms = 2.5 * d.heartbeat_producer_ms;
  if (const auto v = lookup(n, defaults, "heartbeat_timeout_ms")) {
    hb_timeout_ms = r.number(*v, "heartbeat_timeout_ms");
    if (!(hb_timeout_ms > 0.0 && hb_timeout_ms <= kMaxTimeoutMs)) {
      r.fail(*v, outOfRange("heartbeat_timeout_ms", hb_timeout_ms, 0.0, kMaxTimeoutMs, "CANopen timeouts are ms .. 1 min"));
    }
    if (d.heartbeat_producer_ms > 0 && hb_timeout_ms <= d.heartbeat_producer_ms) {
      r.fail(*v, "heartbeat_timeout_ms (" + std::to_string(hb_timeout_ms) + ") must exceed heartbeat_ms (" +
                    std::to_string(d.heartbeat_producer_ms) + ")");
    }
  }
  d.heartbeat_timeout_cycles = d.heartbeat_producer_ms == 0 ? 0 : msToCycles(hb_timeout_ms, cycle_s);
  const auto ms = [&](const char* key, std::uint32_t& cycles) {
    if (const auto v = lookup(n, defaults, key)) {
      const double x = r.number(*v, key);
      if (x <= 0.0) r.fail(*v, std::string(key) + " must be > 0");
      if (x > kMaxTimeoutMs) r.fail(*v, outOfRange(key, x, 0.0, kMaxTimeoutMs, "CANopen timeouts are ms .. 1 min"));
      cycles = msToCycles(x, cycle_s);
    }
  };
  ms("sdo_timeout_ms", d.sdo_timeout_cycles);
  ms("boot_timeout_ms", d.boot_timeout_cycles);
  ms("enable_timeout_ms", d.enable_timeout_cycles);
  if (const auto v = lookup(n, defaults, "pdo_timeout_cycles")) {
    d.pdo_timeout_cycles = static_cast<std::uint32_t>(r.integer(*v, "pdo_timeout_cycles", 0, 1000000));
  }
  if (const auto v = lookup(n, defaults, "tpdo_velocity")) d.tpdo_velocity = r.boolean(*v, "tpdo_velocity");
  if (const auto v = lookup(n, defaults, "reset_on_start")) d.reset_on_start = r.boolean(*v, "reset_on_start");
  return e;
}

SkinEntry readSkin(const Reader& r, const YAML::Node& n, double cycle_s) {
  r.allowKeys(n, {"first_cell_id", "cells", "period_ms", "min_mm", "max_mm", "stale_ms"}, "skin");
  SkinEntry s;
  s.line = lineOf(n);
  if (n["first_cell_id"]) s.skin.first_cell_id = static_cast<std::uint8_t>(r.integer(n["first_cell_id"], "first_cell_id", 1, 127));
  if (!n["cells"]) r.fail(n, "skin without 'cells'");
  const long cells = r.integer(n["cells"], "cells", 1, 128 - s.skin.first_cell_id);
  s.skin.cells = static_cast<std::uint8_t>(cells);
  if (n["period_ms"]) {
    const double p = r.number(n["period_ms"], "period_ms");
    if (p <= 0.0) r.fail(n["period_ms"], "period_ms must be > 0");
    if (!(p >= 0.1 && p <= 1000.0)) r.fail(n["period_ms"], outOfRange("skin period_ms", p, 0.1, 1000.0, "skins report at 1 Hz .. 10 kHz"));
    s.sample_period_s = p * 1e-3;
  }
  if (n["min_mm"]) s.skin.min_mm = static_cast<std::uint16_t>(r.integer(n["min_mm"], "min_mm", 0, 65534));
  if (n["max_mm"]) s.skin.max_mm = static_cast<std::uint16_t>(r.integer(n["max_mm"], "max_mm", 1, 65534));
  if (s.skin.min_mm >= s.skin.max_mm) r.fail(n, "skin min_mm must be below max_mm");
  double stale_ms = 3.0 * s.sample_period_s * 1e3;
  if (n["stale_ms"]) {
    stale_ms = r.number(n["stale_ms"], "stale_ms");
    if (stale_ms < s.sample_period_s * 1e3) r.fail(n["stale_ms"], "stale_ms must be at least period_ms");
    if (stale_ms > kMaxTimeoutMs) r.fail(n["stale_ms"], outOfRange("stale_ms", stale_ms, 0.0, kMaxTimeoutMs, "a skin reading older than a minute is useless"));
  }
  s.skin.stale_cycles = msToCycles(stale_ms, cycle_s);
  return s;
}

}  // namespace

const BusEntry* BusConfig::findInterface(const std::string& iface) const {
  for (const BusEntry& b : buses) {
    if (b.interface == iface) return &b;
  }
  return nullptr;
}

const DriveEntry* BusConfig::findJoint(const std::string& joint) const {
  for (const BusEntry& b : buses) {
    for (const DriveEntry& d : b.drives) {
      if (d.joint == joint) return &d;
    }
  }
  return nullptr;
}

BusConfig loadBusConfig(const std::string& path) {
  YAML::Node root;
  const std::string text = readInputFile(path, "bus file");
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path, e.mark.line >= 0 ? e.mark.line + 1 : 0, e.msg);
  }
  const Reader r(path);
  r.allowKeys(root, {"cycle_period_ms", "max_load_percent", "drive_defaults", "buses"}, "the bus file");
  BusConfig c;
  c.file = path;
  if (!root["cycle_period_ms"]) r.fail(root, "missing 'cycle_period_ms'");
  const double cycle_ms = r.number(root["cycle_period_ms"], "cycle_period_ms");
  if (cycle_ms <= 0.0 || cycle_ms > 1000.0) r.fail(root["cycle_period_ms"], "cycle_period_ms must be in (0, 1000]");
  if (cycle_ms < 0.1 || cycle_ms > 100.0) {
    r.fail(root["cycle_period_ms"], outOfRange("cycle_period_ms", cycle_ms, 0.1, 100.0,
                                               "CANopen CSP cycles are 0.1 .. 100 ms (a SYNC alone takes 55 us at 1 Mbit/s)"));
  }
  c.cycle_period_s = cycle_ms * 1e-3;
  double default_limit = 0.70;
  if (root["max_load_percent"]) {
    default_limit = r.number(root["max_load_percent"], "max_load_percent") / 100.0;
    if (default_limit <= 0.0 || default_limit > 1.0) r.fail(root["max_load_percent"], "max_load_percent must be in (0, 100]");
  }
  const YAML::Node defaults = root["drive_defaults"];
  if (defaults) {
    r.allowKeys(defaults, kDriveKeys, "drive_defaults");
    if (defaults["joint"] || defaults["node_id"]) r.fail(defaults, "drive_defaults cannot set joint or node_id");
    if (defaults["counts_per_rad"] && defaults["counts_per_rev"]) {
      r.fail(defaults, "drive_defaults: give exactly one of counts_per_rad or counts_per_rev, not both");
    }
  }
  const YAML::Node buses = root["buses"];
  if (!buses || !buses.IsSequence() || buses.size() == 0) r.fail(buses ? buses : root, "'buses' must be a non-empty list");
  std::set<std::string> names, ifaces, joints;
  for (const YAML::Node& bn : buses) {
    r.allowKeys(bn, {"name", "interface", "bitrate", "max_load_percent", "sync", "drives", "skin"}, "a bus");
    BusEntry b;
    b.line = lineOf(bn);
    if (!bn["name"]) r.fail(bn, "bus without 'name'");
    b.name = r.text(bn["name"], "bus name");
    if (!names.insert(b.name).second) r.fail(bn["name"], "duplicate bus name '" + b.name + "'");
    if (!bn["interface"]) r.fail(bn, "bus " + b.name + " without 'interface'");
    b.interface = r.text(bn["interface"], "interface");
    if (b.interface.size() > hal::kIfaceNameMax) r.fail(bn["interface"], "interface name longer than 15 characters");
    if (!ifaces.insert(b.interface).second) r.fail(bn["interface"], "interface '" + b.interface + "' used by two buses");
    if (!bn["bitrate"]) r.fail(bn, "bus " + b.name + " without 'bitrate'");
    b.bitrate_bps = r.number(bn["bitrate"], "bitrate");
    if (b.bitrate_bps < 10e3 || b.bitrate_bps > 1e6) r.fail(bn["bitrate"], "bitrate must be in [10000, 1000000] bit/s (classical CAN)");
    b.max_load = default_limit;
    if (bn["max_load_percent"]) {
      b.max_load = r.number(bn["max_load_percent"], "max_load_percent") / 100.0;
      if (b.max_load <= 0.0 || b.max_load > 1.0) r.fail(bn["max_load_percent"], "max_load_percent must be in (0, 100]");
    }
    if (bn["sync"]) b.sync = r.boolean(bn["sync"], "sync");
    if (const YAML::Node dn = bn["drives"]) {
      if (!dn.IsSequence()) r.fail(dn, "bus " + b.name + ": 'drives' must be a list");
      std::set<int> nodes;
      for (const YAML::Node& d : dn) {
        DriveEntry e = readDrive(r, d, defaults, c.cycle_period_s);
        if (!nodes.insert(e.drive.node_id).second) {
          r.fail(d["node_id"], "bus " + b.name + ": node_id " + std::to_string(e.drive.node_id) + " used twice");
        }
        if (!joints.insert(e.joint).second) r.fail(d["joint"], "joint " + e.joint + " has two drives");
        b.drives.push_back(std::move(e));
      }
      if (b.drives.size() > hal::Cia402BusMaster::kMaxDrives) {
        r.fail(dn, "bus " + b.name + " has " + std::to_string(b.drives.size()) + " drives, at most " +
                       std::to_string(hal::Cia402BusMaster::kMaxDrives) + " are supported");
      }
    }
    if (bn["skin"]) b.skin = readSkin(r, bn["skin"], c.cycle_period_s);
    if (b.drives.empty() && !b.skin) r.fail(bn, "bus " + b.name + " has neither drives nor a skin");
    c.buses.push_back(std::move(b));
  }
  return c;
}

std::vector<BusLoadReport> busLoads(const BusConfig& c) {
  std::vector<BusLoadReport> out;
  for (const BusEntry& b : c.buses) {
    BusLoadReport rep;
    rep.bus = b.name;
    rep.interface = b.interface;
    rep.limit = b.max_load;
    for (const DriveEntry& d : b.drives) {
      std::array<hal::PeriodicFrame, 4> f{};
      const std::size_t n = hal::driveFrames(d.drive, c.cycle_period_s, f);
      rep.frames.insert(rep.frames.end(), f.begin(), f.begin() + static_cast<std::ptrdiff_t>(n));
    }
    if (!b.drives.empty() && b.sync) rep.frames.push_back(hal::syncFrame(c.cycle_period_s));
    if (b.skin) {
      for (int i = 0; i < b.skin->skin.cells; ++i) rep.frames.push_back(hal::skinCellFrame(b.skin->sample_period_s));
    }
    const hal::BusLoad l = hal::computeBusLoad(rep.frames, b.bitrate_bps);
    rep.bits_per_s = l.bits_per_s;
    rep.load = l.load;
    out.push_back(std::move(rep));
  }
  return out;
}

void checkBusLoads(const BusConfig& c) {
  const std::vector<BusLoadReport> loads = busLoads(c);
  for (std::size_t i = 0; i < loads.size(); ++i) {
    const BusLoadReport& l = loads[i];
    if (l.load > l.limit) {
      char msg[320];
      std::snprintf(msg, sizeof msg,
                    "bus %s (%s): worst-case load %.1f %% (%.0f bit/s of %.0f bit/s, %zu periodic frames) exceeds "
                    "the limit %.1f %%; move drives to another bus, drop TPDO2 velocity or lengthen the cycle",
                    l.bus.c_str(), l.interface.c_str(), 100.0 * l.load, l.bits_per_s, c.buses[i].bitrate_bps,
                    l.frames.size(), 100.0 * l.limit);
      throw ConfigError(c.file, c.buses[i].line, msg);
    }
  }
}

BusConfig loadAndCheckBusConfig(const std::string& path) {
  BusConfig c = loadBusConfig(path);
  checkBusLoads(c);
  return c;
}

void checkJointNames(const BusConfig& c, const std::vector<std::string>& joints, const std::string& urdf) {
  const std::set<std::string> known(joints.begin(), joints.end());
  for (const BusEntry& b : c.buses) {
    for (const DriveEntry& d : b.drives) {
      if (known.count(d.joint) == 0) {
        std::string list;
        for (const std::string& j : joints) list += (list.empty() ? "" : ", ") + j;
        throw ConfigError(c.file, d.line, "joint '" + d.joint + "' is not a movable joint of " + urdf + " (" + list + ")");
      }
    }
  }
  for (const std::string& j : joints) {
    if (c.findJoint(j) == nullptr) throw ConfigError(c.file, 0, "joint '" + j + "' of " + urdf + " has no drive");
  }
}

}  // namespace ramo::config
