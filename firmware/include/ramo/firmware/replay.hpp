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

#include "ramo/config/error.hpp"
#include "ramo/config/file_check.hpp"
#include "ramo/hal/candump_replay_bus.hpp"

namespace ramo::firmware {

/// Replay options of the firmware for interface `iface`.
inline hal::CandumpReplayOptions replayOptions(const std::string& iface) {
  hal::CandumpReplayOptions o;
  o.interface = iface;
  o.skip_tx_lines = true;
  return o;
}

/// What is wrong with a replay log, in one line ("" when nothing): malformed lines (count,
/// the first line and why), a last line cut short, binary bytes, time going backwards.
inline std::string replayDiagnostics(const std::string& path, const hal::CandumpReplayBus& bus) {
  std::string out;
  const auto add = [&out](const std::string& s) { out += (out.empty() ? "" : "; ") + s; };
  if (!bus.issues().empty()) {
    const hal::CandumpIssue& first = bus.issues().front();
    add(std::to_string(bus.malformedLines()) + " of " + std::to_string(bus.linesRead()) +
        " lines malformed, the first at " + path + ":" + std::to_string(first.line) + " (" +
        hal::toString(first.result) + ")");
  }
  if (bus.truncated()) add("the last line is malformed after well-formed frames (the log is truncated)");
  if (bus.binaryBytes() != 0) add(std::to_string(bus.binaryBytes()) + " non-text bytes (a binary file?)");
  if (bus.timeBackwards() != 0) {
    add("time goes backwards " + std::to_string(bus.timeBackwards()) + " times, first at " + path + ":" +
        std::to_string(bus.firstTimeBackwardsLine()));
  }
  return out;
}

/// Opens `path` for interface `iface`; nullptr with `error` set when it is not a readable
/// regular file (config/file_check.hpp: a directory, FIFO or device is refused without
/// being opened). The caller reports replayDiagnostics() and refuses a log with no frame
/// for any configured bus.
inline std::unique_ptr<hal::CandumpReplayBus> openReplay(const std::string& path, const std::string& iface,
                                                         std::string& error) {
  if (const std::string p = config::inputFileProblem(path); !p.empty()) {
    error = path + ": candump log " + p;
    return nullptr;
  }
  try {
    return std::make_unique<hal::CandumpReplayBus>(config::readInputFile(path, "candump log"), replayOptions(iface));
  } catch (const config::ConfigError& e) {
    error = e.what();
    return nullptr;
  }
}

}  // namespace ramo::firmware
