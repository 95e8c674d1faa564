#pragma once
/// Linux SocketCAN error frames (<linux/can/error.h>) decoded into a BusState and
/// BusCounters. Shared by SocketCanBus and CandumpReplayBus (logs carry error frames).
/// The constants mirror the kernel's; socketcan_bus.cpp static_asserts they match.

#include <cstdint>

#include "ramo/hal/can_bus.hpp"

namespace ramo::hal {

namespace can_err {
constexpr std::uint32_t kFlag = 0x20000000u;  ///< CAN_ERR_FLAG, set in a log's/socket's can_id
// Error class, in CanFrame::id of an error frame.
constexpr std::uint32_t kTxTimeout = 0x001u;
constexpr std::uint32_t kLostArbitration = 0x002u;
constexpr std::uint32_t kController = 0x004u;  ///< details in data[1]
constexpr std::uint32_t kProtocol = 0x008u;    ///< details in data[2], data[3]
constexpr std::uint32_t kTransceiver = 0x010u;
constexpr std::uint32_t kNoAck = 0x020u;
constexpr std::uint32_t kBusOff = 0x040u;
constexpr std::uint32_t kBusError = 0x080u;
constexpr std::uint32_t kRestarted = 0x100u;
constexpr std::uint32_t kCounters = 0x200u;  ///< TEC in data[6], REC in data[7]
constexpr std::uint32_t kClassMask = 0x1FFFFFFFu;
// data[1] controller status.
constexpr std::uint8_t kCtrlRxOverflow = 0x01;
constexpr std::uint8_t kCtrlTxOverflow = 0x02;
constexpr std::uint8_t kCtrlRxWarning = 0x04;
constexpr std::uint8_t kCtrlTxWarning = 0x08;
constexpr std::uint8_t kCtrlRxPassive = 0x10;
constexpr std::uint8_t kCtrlTxPassive = 0x20;
constexpr std::uint8_t kCtrlActive = 0x40;
}  // namespace can_err

/// What one error frame says.
struct ErrorFrameInfo {
  bool tx_timeout = false, lost_arbitration = false, controller = false, protocol = false;
  bool transceiver = false, no_ack = false, bus_off = false, bus_error = false, restarted = false;
  bool rx_overflow = false, tx_overflow = false;
  bool counters_valid = false;  ///< TEC/REC present (CAN_ERR_CNT or a controller report)
  std::uint8_t tec = 0, rec = 0;
  /// State the frame reports, or the current one when it reports none.
  BusState reported_state = BusState::kErrorActive;
  bool reports_state = false;
};

/// Decodes an error frame (frame.error() must be true; otherwise returns all false).
[[nodiscard]] ErrorFrameInfo decodeErrorFrame(const CanFrame& frame);

/// Applies an error frame to a transport's state and counters (counts the frame, the
/// error classes and any state transition).
void applyErrorFrame(const CanFrame& frame, BusState& state, BusCounters& counters);

/// Sets `state` to `next`, counting an entry into warning / passive / bus-off.
void transitionBusState(BusState& state, BusState next, BusCounters& counters);

}  // namespace ramo::hal
