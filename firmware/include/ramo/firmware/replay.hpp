#pragma once
/// Replay of a recorded session (ramo-firmware --replay LOG): the HAL's CandumpReplayBus of
/// one interface with skip_tx_lines, so only what was received plays back; lines marked
/// " T" (our own transmissions, RecordingBus direction_suffix) are dropped. The time base
/// is the log's first line (any interface, either direction), as when it was recorded. A
/// log without suffixes (plain candump of the wire) also holds our frames; the drivers
/// ignore them (not their COB-IDs) and count them as unknown. Allocation-free after
/// construction.

#include <memory>
#include <string>

#include "ramo/hal/candump_replay_bus.hpp"

namespace ramo::firmware {

/// Replay options of the firmware for interface `iface`.
inline hal::CandumpReplayOptions replayOptions(const std::string& iface) {
  hal::CandumpReplayOptions o;
  o.interface = iface;
  o.skip_tx_lines = true;
  return o;
}

/// Opens `path` for interface `iface`; nullptr with `error` set when unreadable.
inline std::unique_ptr<hal::CandumpReplayBus> openReplay(const std::string& path, const std::string& iface,
                                                         std::string& error) {
  return hal::CandumpReplayBus::open(path, replayOptions(iface), error);
}

}  // namespace ramo::firmware
