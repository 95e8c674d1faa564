#pragma once
/// One CAN frame: classical CAN (0..8 data bytes) with room for CAN FD (up to 64 bytes).
/// A plain value type: no heap, trivially copyable, 72 bytes.

#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>

namespace ramo::hal {

/// Bits of CanFrame::flags.
namespace can_flag {
constexpr std::uint8_t kExtended = 0x01;             ///< EFF: 29-bit identifier
constexpr std::uint8_t kRemote = 0x02;               ///< RTR: remote transmission request (classical only)
constexpr std::uint8_t kError = 0x04;                ///< ERR: error frame; id holds the error class bits (error_frame.hpp)
constexpr std::uint8_t kFd = 0x08;                   ///< FD: CAN FD frame (payload up to 64 bytes)
constexpr std::uint8_t kBitrateSwitch = 0x10;        ///< BRS: FD data phase at the data bitrate
constexpr std::uint8_t kErrorStateIndicator = 0x20;  ///< ESI: FD sender is error passive
}  // namespace can_flag

constexpr std::uint32_t kStandardIdMask = 0x7FFu;        ///< 11-bit identifier
constexpr std::uint32_t kExtendedIdMask = 0x1FFFFFFFu;   ///< 29-bit identifier
constexpr std::size_t kClassicalMaxLen = 8;              ///< classical CAN payload, bytes
constexpr std::size_t kFdMaxLen = 64;                    ///< CAN FD payload, bytes

struct CanFrame {
  std::uint32_t id = 0;    ///< identifier without flags (11 or 29 bits; error class bits for ERR)
  std::uint8_t len = 0;    ///< payload length, bytes (for RTR: the requested DLC)
  std::uint8_t flags = 0;  ///< can_flag bits
  std::array<std::uint8_t, kFdMaxLen> data{};  ///< payload; bytes past len are zero in frames built here

  [[nodiscard]] bool extended() const { return (flags & can_flag::kExtended) != 0; }
  [[nodiscard]] bool remote() const { return (flags & can_flag::kRemote) != 0; }
  [[nodiscard]] bool error() const { return (flags & can_flag::kError) != 0; }
  [[nodiscard]] bool fd() const { return (flags & can_flag::kFd) != 0; }
  /// A classical 11-bit data frame (what CANopen and the skin use).
  [[nodiscard]] bool plainStandard() const { return flags == 0; }
};

/// True for lengths a CAN FD frame can carry (0..8, 12, 16, 20, 24, 32, 48, 64).
[[nodiscard]] constexpr bool isFdLength(std::size_t n) {
  return n <= 8 || n == 12 || n == 16 || n == 20 || n == 24 || n == 32 || n == 48 || n == 64;
}

/// True when the frame is well formed: identifier within its width, length allowed for
/// its kind, RTR only on classical frames, BRS/ESI only on FD frames, no FD error frames.
[[nodiscard]] bool isValid(const CanFrame& f);

/// Same identifier, flags, length and payload bytes [0, len) (RTR payloads are ignored).
[[nodiscard]] bool operator==(const CanFrame& a, const CanFrame& b);

/// A classical 11-bit data frame with the given bytes (at most 8 are used).
[[nodiscard]] CanFrame makeFrame(std::uint32_t id, std::initializer_list<std::uint8_t> bytes);

/// Little-endian payload access (CANopen byte order). The caller guarantees the range.
[[nodiscard]] inline std::uint16_t getU16(const CanFrame& f, std::size_t at) {
  return static_cast<std::uint16_t>(f.data[at] | (f.data[at + 1] << 8));
}
[[nodiscard]] inline std::uint32_t getU32(const CanFrame& f, std::size_t at) {
  return static_cast<std::uint32_t>(f.data[at]) | (static_cast<std::uint32_t>(f.data[at + 1]) << 8) |
         (static_cast<std::uint32_t>(f.data[at + 2]) << 16) | (static_cast<std::uint32_t>(f.data[at + 3]) << 24);
}
inline void putU16(CanFrame& f, std::size_t at, std::uint16_t v) {
  f.data[at] = static_cast<std::uint8_t>(v & 0xFFu);
  f.data[at + 1] = static_cast<std::uint8_t>(v >> 8);
}
inline void putU32(CanFrame& f, std::size_t at, std::uint32_t v) {
  for (std::size_t i = 0; i < 4; ++i) f.data[at + i] = static_cast<std::uint8_t>((v >> (8 * i)) & 0xFFu);
}

}  // namespace ramo::hal
