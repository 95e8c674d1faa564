#pragma once
/// SocketCanBus: Linux raw CAN socket (AF_CAN, CAN_RAW), non-blocking. Error frames are
/// switched on (CAN_RAW_ERR_FILTER = every class) and decoded into state() and
/// counters(); receive-queue overflow is counted from SO_RXQ_OVFL; a full transmit
/// queue (ENOBUFS / EAGAIN) is reported as SendResult::kQueueFull and never retried.

#include <string>
#include <string_view>

#include "ramo/hal/can_bus.hpp"

namespace ramo::hal {

struct SocketCanOptions {
  bool fd_frames = false;             ///< CAN_RAW_FD_FRAMES: send and receive CAN FD frames
  bool receive_own = false;           ///< CAN_RAW_RECV_OWN_MSGS
  bool deliver_error_frames = false;  ///< also return error frames from receive()
  /// Frames read per receive() call at most (error frames are consumed in the same call).
  int max_reads_per_receive = 64;
};

enum class SocketCanOpenResult : int {
  kOk = 0,
  kNoAfCan = -1,        ///< socket(AF_CAN, SOCK_RAW, CAN_RAW) failed (no CAN in this kernel)
  kNoInterface = -2,    ///< no such interface (if_nametoindex failed) or name too long
  kSocketOption = -3,   ///< a setsockopt failed
  kBindFailed = -4,     ///< bind failed
};

class SocketCanBus final : public CanBus {
 public:
  SocketCanBus() = default;
  ~SocketCanBus() override;

  /// Opens and binds the socket (start-up; may allocate). errnoValue() says why it failed.
  [[nodiscard]] SocketCanOpenResult open(std::string_view interface, const SocketCanOptions& options = {});
  void close();
  [[nodiscard]] bool isOpen() const { return fd_ >= 0; }
  [[nodiscard]] int errnoValue() const { return errno_; }

  [[nodiscard]] SendResult send(const CanFrame& frame) override;
  [[nodiscard]] ReceiveResult receive(CanFrame& frame) override;
  [[nodiscard]] BusState state() const override { return state_; }
  [[nodiscard]] const BusCounters& counters() const override { return counters_; }
  [[nodiscard]] std::string_view name() const override { return name_; }

  /// Whether this kernel has AF_CAN; `reason` says why not (for test skips).
  [[nodiscard]] static bool available(std::string& reason);

 private:
  int fd_ = -1;
  int errno_ = 0;
  std::uint32_t last_drops_ = 0;
  SocketCanOptions options_;
  std::string name_;
  BusState state_ = BusState::kErrorActive;
  BusCounters counters_;
};

[[nodiscard]] const char* toString(SocketCanOpenResult r);

}  // namespace ramo::hal
