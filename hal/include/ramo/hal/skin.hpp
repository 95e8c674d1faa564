#pragma once
/// Skin proximity frames (docs/skin-frame.md): one classical 11-bit frame per cell,
/// COB-ID 0x100 + cell id (cell id 1..127), 6 data bytes:
///
///     byte 0     cell id (must equal COB-ID - 0x100)
///     byte 1..2  distance, mm, u16 little endian (0xFFFF = no target in range)
///     byte 3     status bits (skin_status)
///     byte 4     sequence counter, +1 per sample of this cell, wraps 255 -> 0
///     byte 5     CRC-8 (SAE J1850: poly 0x1D, init 0xFF, xor-out 0xFF) of bytes 0..4
///
/// SkinDecoder keeps the last sample of each configured cell and flags it: a stale,
/// out-of-range, faulty or never-received cell is never reported as valid.

#include <array>
#include <cstddef>
#include <cstdint>

#include "ramo/hal/can_frame.hpp"

namespace ramo::hal {

constexpr std::uint32_t kSkinCobBase = 0x100;     ///< COB-ID = kSkinCobBase + cell id
constexpr std::uint8_t kSkinFrameLen = 6;
constexpr std::uint16_t kSkinNoTarget = 0xFFFF;  ///< distance code: nothing within range

/// Bits of the status byte (sensor side).
namespace skin_status {
constexpr std::uint8_t kNoTarget = 0x01;     ///< nothing detected within the sensor's range
constexpr std::uint8_t kSensorFault = 0x02;  ///< self-test failed, reading meaningless
constexpr std::uint8_t kSaturated = 0x04;    ///< object closer than the sensor can measure
}  // namespace skin_status

/// One decoded frame.
struct SkinSample {
  std::uint8_t cell_id = 0;
  std::uint16_t distance_mm = 0;
  std::uint8_t status = 0;
  std::uint8_t sequence = 0;
};

enum class SkinDecodeResult : int {
  kOk = 0,
  kNotSkin = 1,        ///< COB-ID outside 0x101..0x17F (not a skin frame)
  kWrongKind = -1,     ///< RTR / FD / extended / error frame on a skin COB-ID
  kWrongLength = -2,   ///< not 6 data bytes
  kBadCrc = -3,        ///< CRC-8 mismatch
  kIdMismatch = -4,    ///< byte 0 differs from the COB-ID's cell id
  kUnknownCell = -5,   ///< (SkinDecoder) cell id not configured
  kDuplicate = -6,     ///< (SkinDecoder) same sequence counter as the last sample: not fresh
};
[[nodiscard]] const char* toString(SkinDecodeResult r);

/// CRC-8/SAE-J1850 of `n` bytes.
[[nodiscard]] std::uint8_t skinCrc8(const std::uint8_t* bytes, std::size_t n);
[[nodiscard]] CanFrame encodeSkinFrame(const SkinSample& s);
/// Stateless decode and check of one frame.
[[nodiscard]] SkinDecodeResult decodeSkinFrame(const CanFrame& f, SkinSample& s);

/// Sensor side (host-sim): keeps each cell's sequence counter.
class SkinEncoder {
 public:
  [[nodiscard]] CanFrame encode(std::uint8_t cell_id, std::uint16_t distance_mm, std::uint8_t status = 0);

 private:
  std::array<std::uint8_t, 128> seq_{};
};

struct SkinConfig {
  std::uint8_t first_cell_id = 1;      ///< cells first_cell_id .. first_cell_id + cells - 1
  std::uint8_t cells = 16;
  std::uint16_t min_mm = 10;           ///< readings below are out of range
  std::uint16_t max_mm = 1000;         ///< readings above are out of range
  std::uint32_t stale_cycles = 15;     ///< a cell older than this is stale
};

/// Flags of a cell reading.
namespace skin_flag {
constexpr std::uint16_t kValid = 0x01;          ///< fresh, in range, no sensor fault: distance_m usable
constexpr std::uint16_t kStale = 0x02;          ///< last sample older than stale_cycles
constexpr std::uint16_t kOutOfRange = 0x04;     ///< distance outside [min_mm, max_mm] or saturated
constexpr std::uint16_t kNoTarget = 0x08;       ///< fresh, sensor sees nothing within its range
constexpr std::uint16_t kSensorFault = 0x10;    ///< sensor reports a fault
constexpr std::uint16_t kNeverReceived = 0x20;  ///< no sample since start
constexpr std::uint16_t kSequenceGap = 0x40;    ///< samples were lost before the last one
}  // namespace skin_flag

struct SkinCellReading {
  double distance_m = 0.0;    ///< last distance, m (meaningful only with kValid)
  std::uint16_t flags = skin_flag::kNeverReceived;
  std::uint8_t sequence = 0;
  std::uint64_t age_cycles = 0;  ///< cycles since the last sample
  [[nodiscard]] bool valid() const { return flags == skin_flag::kValid || flags == (skin_flag::kValid | skin_flag::kSequenceGap); }
};

class SkinDecoder {
 public:
  static constexpr std::size_t kMaxCells = 127;
  explicit SkinDecoder(const SkinConfig& config = {});

  /// Decodes one frame received at `cycle` (kNotSkin for other COB-IDs).
  [[nodiscard]] SkinDecodeResult onFrame(const CanFrame& f, std::uint64_t cycle);
  /// Reading of configured cell `index` (0-based: cell id = first_cell_id + index) at `now`.
  [[nodiscard]] SkinCellReading cell(std::size_t index, std::uint64_t now) const;
  [[nodiscard]] std::size_t cells() const { return config_.cells; }
  [[nodiscard]] const SkinConfig& config() const { return config_; }

  std::uint64_t accepted = 0, rejected = 0, sequence_gaps = 0;

 private:
  struct Cell {
    SkinSample last;
    std::uint64_t at = 0;
    bool seen = false;
    bool gap = false;
  };
  SkinConfig config_;
  std::array<Cell, kMaxCells> cells_{};
};

}  // namespace ramo::hal
