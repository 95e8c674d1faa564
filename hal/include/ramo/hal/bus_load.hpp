#pragma once
/// Worst-case bus load of periodic CAN traffic. An 11-bit-ID classical frame with n data
/// bytes is at most 55 + 10 n bits on the wire with bit stuffing (can-utils' formula), a
/// 29-bit-ID frame 80 + 10 n. Start-up code only.

#include <cstddef>
#include <cstdint>
#include <span>

#include "ramo/hal/cia402.hpp"
#include "ramo/hal/skin.hpp"

namespace ramo::hal {

/// Worst-case bits of one classical frame with `n` data bytes (0..8).
[[nodiscard]] constexpr std::uint32_t worstCaseFrameBits(std::size_t n, bool extended = false) {
  return static_cast<std::uint32_t>((extended ? 80u : 55u) + 10u * n);
}
static_assert(worstCaseFrameBits(8) == 135 && worstCaseFrameBits(6) == 115 && worstCaseFrameBits(0) == 55);

/// A frame sent every period_s seconds.
struct PeriodicFrame {
  std::uint8_t bytes = 0;
  bool extended = false;
  double period_s = 0.001;
  const char* what = "";
};

struct BusLoad {
  double bits_per_s = 0.0;  ///< worst-case bits per second
  double load = 0.0;        ///< fraction of the bitrate, bits_per_s / bitrate
};

/// Sum of worstCaseFrameBits / period over `frames`, against `bitrate_bps`.
[[nodiscard]] BusLoad computeBusLoad(std::span<const PeriodicFrame> frames, double bitrate_bps);

/// The periodic frames of one CSP drive: RPDO1 (6 B) and TPDO1 (6 B) per cycle, TPDO2
/// (4 B) per cycle when velocity is mapped, a heartbeat (1 B) per producer period.
/// Writes at most 4 entries; returns how many.
std::size_t driveFrames(const DriveConfig& d, double cycle_s, std::span<PeriodicFrame> out);
/// SYNC (0 B) once per cycle.
[[nodiscard]] PeriodicFrame syncFrame(double cycle_s);
/// One skin cell's frame (6 B) per sample period (add one per cell).
[[nodiscard]] PeriodicFrame skinCellFrame(double sample_period_s);

}  // namespace ramo::hal
