#include "ramo/hal/can_frame.hpp"

#include <cstring>

#include "ramo/hal/can_bus.hpp"

namespace ramo::hal {

bool isValid(const CanFrame& f) {
  constexpr std::uint8_t kKnown = can_flag::kExtended | can_flag::kRemote | can_flag::kError | can_flag::kFd |
                                  can_flag::kBitrateSwitch | can_flag::kErrorStateIndicator;
  if ((f.flags & ~kKnown) != 0) return false;
  const bool fd = f.fd();
  if (f.error()) {
    // Error frames are classical, carry the class bits in id, 8 data bytes (CAN_ERR_DLC).
    return !fd && !f.remote() && !f.extended() && f.len == kClassicalMaxLen && f.id <= kExtendedIdMask;
  }
  if (f.id > (f.extended() ? kExtendedIdMask : kStandardIdMask)) return false;
  if (fd) return !f.remote() && isFdLength(f.len);
  if ((f.flags & (can_flag::kBitrateSwitch | can_flag::kErrorStateIndicator)) != 0) return false;
  return f.len <= kClassicalMaxLen;
}

bool operator==(const CanFrame& a, const CanFrame& b) {
  if (a.id != b.id || a.len != b.len || a.flags != b.flags) return false;
  if (a.remote()) return true;
  const std::size_t n = a.len <= kFdMaxLen ? a.len : kFdMaxLen;
  return std::memcmp(a.data.data(), b.data.data(), n) == 0;
}

CanFrame makeFrame(std::uint32_t id, std::initializer_list<std::uint8_t> bytes) {
  CanFrame f;
  f.id = id;
  std::size_t i = 0;
  for (std::uint8_t b : bytes) {
    if (i == kClassicalMaxLen) break;
    f.data[i++] = b;
  }
  f.len = static_cast<std::uint8_t>(i);
  return f;
}

const char* toString(BusState s) {
  switch (s) {
    case BusState::kErrorActive: return "error-active";
    case BusState::kErrorWarning: return "error-warning";
    case BusState::kErrorPassive: return "error-passive";
    case BusState::kBusOff: return "bus-off";
  }
  return "?";
}

const char* toString(SendResult r) {
  switch (r) {
    case SendResult::kOk: return "ok";
    case SendResult::kQueueFull: return "transmit queue full";
    case SendResult::kBusOff: return "bus-off";
    case SendResult::kInvalidFrame: return "invalid frame";
    case SendResult::kIoError: return "I/O error";
    case SendResult::kClosed: return "closed";
  }
  return "?";
}

const char* toString(ReceiveResult r) {
  switch (r) {
    case ReceiveResult::kOk: return "ok";
    case ReceiveResult::kEmpty: return "empty";
    case ReceiveResult::kIoError: return "I/O error";
    case ReceiveResult::kClosed: return "closed";
  }
  return "?";
}

}  // namespace ramo::hal
