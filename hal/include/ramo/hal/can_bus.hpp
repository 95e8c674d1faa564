#pragma once
/// The CAN bus interface every transport implements (SocketCanBus, CandumpReplayBus,
/// RecordingBus, VirtualBus). Every call is non-blocking, allocation-free and never
/// throws; results are [[nodiscard]] status codes whose negative values are errors.

#include <cstdint>
#include <string_view>

#include "ramo/hal/can_frame.hpp"

namespace ramo::hal {

/// CAN fault confinement state of the local controller (ISO 11898-1).
enum class BusState : std::uint8_t {
  kErrorActive = 0,   ///< normal operation (TEC and REC < 96)
  kErrorWarning = 1,  ///< TEC or REC >= 96: still error active, but degrading
  kErrorPassive = 2,  ///< TEC or REC >= 128: may send only passive error flags
  kBusOff = 3,        ///< TEC >= 256: the controller takes no part in bus traffic
};

/// Result of CanBus::send.
enum class SendResult : int {
  kOk = 0,             ///< queued for transmission (or, for a log, accepted)
  kQueueFull = -1,     ///< transmit queue full (ENOBUFS/EAGAIN): frame NOT sent; do not retry in this cycle
  kBusOff = -2,        ///< controller is bus-off: frame NOT sent
  kInvalidFrame = -3,  ///< frame fails isValid() or the transport cannot carry it (e.g. FD on a classical socket)
  kIoError = -4,       ///< OS error other than a full queue (interface down, ...): frame NOT sent
  kClosed = -5,        ///< transport not open
};

/// Result of CanBus::receive.
enum class ReceiveResult : int {
  kOk = 0,          ///< one frame written to the argument
  kEmpty = 1,       ///< nothing (due) pending; the argument is untouched
  kIoError = -1,    ///< OS error; the argument is untouched
  kClosed = -2,     ///< transport not open
};

/// Monotonic counters since the transport was opened.
struct BusCounters {
  std::uint64_t tx_frames = 0;            ///< frames accepted by send()
  std::uint64_t rx_frames = 0;            ///< data/remote frames returned by receive()
  std::uint64_t tx_queue_full = 0;        ///< sends refused with kQueueFull
  std::uint64_t tx_rejected = 0;          ///< sends refused with kInvalidFrame, kBusOff, kIoError or kClosed
  std::uint64_t rx_overflow = 0;          ///< frames lost before receive() (socket queue or ring overflow)
  std::uint64_t rx_errors = 0;            ///< receive() calls that returned kIoError
  std::uint64_t error_frames = 0;         ///< error frames seen (decoded into state and the counters below)
  std::uint64_t error_warning_events = 0; ///< entries into kErrorWarning
  std::uint64_t error_passive_events = 0; ///< entries into kErrorPassive
  std::uint64_t bus_off_events = 0;       ///< entries into kBusOff
  std::uint64_t restarts = 0;             ///< controller restarts after bus-off
  std::uint64_t controller_problems = 0;  ///< controller reports (CAN_ERR_CRTL): overflow, warning, passive, ...
  std::uint64_t protocol_errors = 0;      ///< protocol violations and bus errors (CAN_ERR_PROT, CAN_ERR_BUSERROR)
  std::uint64_t lost_arbitration = 0;     ///< CAN_ERR_LOSTARB
  std::uint64_t no_ack = 0;               ///< CAN_ERR_ACK: nobody acknowledged our frame
  std::uint64_t tx_timeouts = 0;          ///< CAN_ERR_TX_TIMEOUT
  std::uint64_t transceiver_errors = 0;   ///< CAN_ERR_TRX
  std::uint8_t tx_error_counter = 0;      ///< last reported TEC (0 when never reported)
  std::uint8_t rx_error_counter = 0;      ///< last reported REC
};

class CanBus {
 public:
  CanBus() = default;
  CanBus(const CanBus&) = delete;
  CanBus& operator=(const CanBus&) = delete;
  virtual ~CanBus() = default;

  /// Queues one frame; never blocks and never retries. See SendResult.
  [[nodiscard]] virtual SendResult send(const CanFrame& frame) = 0;
  /// Takes the oldest pending frame, if any; never blocks. Error frames are decoded into
  /// state() and counters() and are not returned (unless a transport option says so).
  [[nodiscard]] virtual ReceiveResult receive(CanFrame& frame) = 0;
  /// Fault confinement state, as last reported.
  [[nodiscard]] virtual BusState state() const = 0;
  [[nodiscard]] virtual const BusCounters& counters() const = 0;
  /// Interface name (e.g. "can0"), as used in candump logs.
  [[nodiscard]] virtual std::string_view name() const = 0;
  /// Cycle clock: the caller advances it once per cycle, µs since the run started.
  /// CandumpReplayBus delivers the frames due by then, RecordingBus stamps with it;
  /// transports with their own clock ignore it.
  virtual void advanceTo(std::int64_t time_us) { static_cast<void>(time_us); }
};

[[nodiscard]] const char* toString(BusState s);
[[nodiscard]] const char* toString(SendResult r);
[[nodiscard]] const char* toString(ReceiveResult r);

}  // namespace ramo::hal
