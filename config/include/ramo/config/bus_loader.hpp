#pragma once
/// Bus configuration (docs/bus-format.md): the CAN buses of a robot, the CiA 402 drives
/// on each (node id, joint, counts per radian, direction, offset, timeouts), the skin
/// bus, and the worst-case load check that refuses an overloaded bus at start-up.
/// Every problem is a ConfigError with the file and the YAML line.

#include <optional>
#include <string>
#include <vector>

#include "ramo/config/error.hpp"
#include "ramo/hal/bus_load.hpp"
#include "ramo/hal/candump.hpp"
#include "ramo/hal/cia402.hpp"
#include "ramo/hal/skin.hpp"

namespace ramo::config {

struct DriveEntry {
  std::string joint;      ///< URDF joint name
  hal::DriveConfig drive;  ///< node id, scale, timeouts in cycles
  int line = 0;
};

struct SkinEntry {
  hal::SkinConfig skin;         ///< cells, range, staleness in cycles
  double sample_period_s = 0.005;  ///< each cell sends one frame per period, s
  int line = 0;
};

struct BusEntry {
  std::string name;        ///< e.g. "arm_a"
  std::string interface;   ///< SocketCAN / candump interface name, e.g. "can0"
  double bitrate_bps = 1e6;
  double max_load = 0.70;  ///< refuse above this fraction of the bitrate
  bool sync = true;        ///< this bus gets a SYNC every cycle (when it has drives)
  std::vector<DriveEntry> drives;
  std::optional<SkinEntry> skin;
  int line = 0;
};

struct BusConfig {
  std::string file;
  double cycle_period_s = 0.001;
  std::vector<BusEntry> buses;

  /// The bus with this interface name, or nullptr.
  [[nodiscard]] const BusEntry* findInterface(const std::string& iface) const;
  /// The drive of this joint, or nullptr.
  [[nodiscard]] const DriveEntry* findJoint(const std::string& joint) const;
};

/// Parses and validates a bus file (no load check).
BusConfig loadBusConfig(const std::string& path);

struct BusLoadReport {
  std::string bus;
  std::string interface;
  double bits_per_s = 0.0;
  double load = 0.0;   ///< fraction of the bitrate
  double limit = 0.0;  ///< max_load
  std::vector<hal::PeriodicFrame> frames;
};

/// Worst-case load of every bus (periodic traffic: PDOs, SYNC, heartbeats, skin frames).
std::vector<BusLoadReport> busLoads(const BusConfig& config);
/// Throws ConfigError at the bus's line when a bus is above its max_load, giving the load.
void checkBusLoads(const BusConfig& config);
/// loadBusConfig + checkBusLoads: what start-up calls.
BusConfig loadAndCheckBusConfig(const std::string& path);
/// Throws ConfigError when a drive names a joint not in `joints` (the URDF's movable
/// joints), or when a joint of `joints` has no drive.
void checkJointNames(const BusConfig& config, const std::vector<std::string>& joints, const std::string& urdf);

}  // namespace ramo::config
