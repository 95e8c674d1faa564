#pragma once
/// The can-utils `candump -l` log line format, parsed and written without allocation:
///
///     (1700000000.000100) can0 181#3702A0860100
///     (1700000000.000200) can0 12345678#R            29-bit id, remote frame, DLC 0
///     (1700000000.000300) can0 123#R4                remote frame, DLC 4
///     (1700000000.000400) can0 20000040#0000000000000000   error frame (CAN_ERR_FLAG id)
///     (1700000000.000500) can0 123##1112233          CAN FD: "##", flags nibble (BRS=1, ESI=2), data
///     (1700000000.000600) can0 181#3702A0860100 R    optional direction suffix R (rx) / T (tx)
///
/// Identifiers: exactly 3 hex digits (11-bit) or 8 (29-bit, or an error frame when
/// CAN_ERR_FLAG is set); data: hex byte pairs, optionally separated by '.'; a classical
/// frame may end in `_X` (len8_dlc 9..F, accepted and ignored). Timestamp: seconds,
/// '.', exactly 6 digits of microseconds.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "ramo/hal/can_frame.hpp"

namespace ramo::hal {

constexpr std::size_t kIfaceNameMax = 15;  ///< IFNAMSIZ - 1
/// Longest line formatCandumpLine writes (FD, 64 bytes, suffix), without the newline.
constexpr std::size_t kCandumpMaxLine = 1 + 20 + 1 + 6 + 2 + kIfaceNameMax + 1 + 8 + 3 + 128 + 2;

/// One log line.
struct CandumpRecord {
  std::int64_t time_us = 0;  ///< timestamp, µs (since the epoch in a real candump log)
  std::array<char, kIfaceNameMax + 1> iface{};  ///< interface name, NUL-terminated
  CanFrame frame;
  char direction = 0;  ///< 'R', 'T' or 0 when the line has no suffix

  [[nodiscard]] std::string_view ifaceName() const { return std::string_view(iface.data()); }
  /// Sets the interface name (truncated to kIfaceNameMax).
  void setIface(std::string_view name);
};

enum class CandumpParseResult : int {
  kOk = 0,
  kBlank = 1,             ///< empty or whitespace-only line (not an error, nothing parsed)
  kBadTimestamp = -1,     ///< missing or malformed "(sec.usec)"
  kBadInterface = -2,     ///< missing interface name, or longer than 15 characters
  kBadId = -3,            ///< identifier is not 3 or 8 hex digits, or out of range
  kBadSeparator = -4,     ///< no '#' after the identifier
  kBadData = -5,          ///< odd or non-hex data digits, bad RTR length, bad FD flags
  kBadLength = -6,        ///< too many bytes for the frame kind, or not a valid FD length
  kTrailingGarbage = -7,  ///< anything after the frame other than " R" / " T"
};

[[nodiscard]] const char* toString(CandumpParseResult r);

/// Parses one line (without or with its trailing "\n" / "\r\n"). On kOk `out` holds the
/// record; on any other result `out` is unspecified. Never allocates, never throws.
[[nodiscard]] CandumpParseResult parseCandumpLine(std::string_view line, CandumpRecord& out);

/// Writes `rec` as a candump -l line (no newline) into `out`; returns the number of
/// characters written, or 0 when `out` is shorter than the line. The direction suffix is
/// written when rec.direction is 'R' or 'T'. Uppercase hex, like candump.
[[nodiscard]] std::size_t formatCandumpLine(const CandumpRecord& rec, std::span<char> out);

}  // namespace ramo::hal
