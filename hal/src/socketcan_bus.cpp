#include "ramo/hal/socketcan_bus.hpp"

#include <fcntl.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "ramo/hal/error_frame.hpp"

namespace ramo::hal {

static_assert(can_err::kFlag == CAN_ERR_FLAG);
static_assert(can_err::kTxTimeout == CAN_ERR_TX_TIMEOUT && can_err::kLostArbitration == CAN_ERR_LOSTARB);
static_assert(can_err::kController == CAN_ERR_CRTL && can_err::kProtocol == CAN_ERR_PROT);
static_assert(can_err::kTransceiver == CAN_ERR_TRX && can_err::kNoAck == CAN_ERR_ACK);
static_assert(can_err::kBusOff == CAN_ERR_BUSOFF && can_err::kBusError == CAN_ERR_BUSERROR);
static_assert(can_err::kRestarted == CAN_ERR_RESTARTED);
static_assert(can_err::kCtrlRxOverflow == CAN_ERR_CRTL_RX_OVERFLOW && can_err::kCtrlTxOverflow == CAN_ERR_CRTL_TX_OVERFLOW);
static_assert(can_err::kCtrlRxWarning == CAN_ERR_CRTL_RX_WARNING && can_err::kCtrlTxWarning == CAN_ERR_CRTL_TX_WARNING);
static_assert(can_err::kCtrlRxPassive == CAN_ERR_CRTL_RX_PASSIVE && can_err::kCtrlTxPassive == CAN_ERR_CRTL_TX_PASSIVE);
static_assert(can_err::kCtrlActive == CAN_ERR_CRTL_ACTIVE);
static_assert(CAN_ERR_DLC == kClassicalMaxLen);

namespace {

void toKernel(const CanFrame& f, canfd_frame& k) {
  std::memset(&k, 0, sizeof k);
  canid_t id = f.id;
  if (f.extended()) id |= CAN_EFF_FLAG;
  if (f.remote()) id |= CAN_RTR_FLAG;
  k.can_id = id;
  k.len = f.len;
  if (f.fd()) {
    if ((f.flags & can_flag::kBitrateSwitch) != 0) k.flags |= CANFD_BRS;
    if ((f.flags & can_flag::kErrorStateIndicator) != 0) k.flags |= CANFD_ESI;
  }
  if (!f.remote()) std::memcpy(k.data, f.data.data(), f.len);
}

void fromKernel(const canfd_frame& k, bool fd, CanFrame& f) {
  f = CanFrame{};
  const canid_t id = k.can_id;
  if ((id & CAN_ERR_FLAG) != 0) {
    f.flags |= can_flag::kError;
    f.id = id & CAN_ERR_MASK;
  } else if ((id & CAN_EFF_FLAG) != 0) {
    f.flags |= can_flag::kExtended;
    f.id = id & CAN_EFF_MASK;
  } else {
    f.id = id & CAN_SFF_MASK;
  }
  if ((id & CAN_RTR_FLAG) != 0 && !fd) f.flags |= can_flag::kRemote;
  if (fd) {
    f.flags |= can_flag::kFd;
    if ((k.flags & CANFD_BRS) != 0) f.flags |= can_flag::kBitrateSwitch;
    if ((k.flags & CANFD_ESI) != 0) f.flags |= can_flag::kErrorStateIndicator;
  }
  const std::size_t max = fd ? kFdMaxLen : kClassicalMaxLen;
  f.len = static_cast<std::uint8_t>(k.len > max ? max : k.len);
  if (!f.remote()) std::memcpy(f.data.data(), k.data, f.len);
}

}  // namespace

SocketCanBus::~SocketCanBus() { close(); }

void SocketCanBus::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

bool SocketCanBus::available(std::string& reason) {
  const int s = ::socket(AF_CAN, SOCK_RAW, CAN_RAW);
  if (s < 0) {
    reason = std::string("socket(AF_CAN, SOCK_RAW, CAN_RAW) failed: ") + std::strerror(errno) +
             " (this kernel has no SocketCAN)";
    return false;
  }
  ::close(s);
  return true;
}

SocketCanOpenResult SocketCanBus::open(std::string_view interface, const SocketCanOptions& options) {
  close();
  options_ = options;
  name_ = std::string(interface);
  counters_ = BusCounters{};
  state_ = BusState::kErrorActive;
  last_drops_ = 0;
  if (name_.empty() || name_.size() >= IFNAMSIZ) return SocketCanOpenResult::kNoInterface;
  const int s = ::socket(AF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (s < 0) {
    errno_ = errno;
    return SocketCanOpenResult::kNoAfCan;
  }
  const unsigned idx = ::if_nametoindex(name_.c_str());
  if (idx == 0) {
    errno_ = errno;
    ::close(s);
    return SocketCanOpenResult::kNoInterface;
  }
  const can_err_mask_t err_mask = CAN_ERR_MASK;
  const int one = 1;
  const int own = options.receive_own ? 1 : 0;
  const int fdf = options.fd_frames ? 1 : 0;
  if (::setsockopt(s, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask) != 0 ||
      ::setsockopt(s, SOL_CAN_RAW, CAN_RAW_RECV_OWN_MSGS, &own, sizeof own) != 0 ||
      (fdf != 0 && ::setsockopt(s, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &fdf, sizeof fdf) != 0) ||
      ::setsockopt(s, SOL_SOCKET, SO_RXQ_OVFL, &one, sizeof one) != 0) {
    errno_ = errno;
    ::close(s);
    return SocketCanOpenResult::kSocketOption;
  }
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(idx);
  if (::bind(s, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    errno_ = errno;
    ::close(s);
    return SocketCanOpenResult::kBindFailed;
  }
  fd_ = s;
  return SocketCanOpenResult::kOk;
}

SendResult SocketCanBus::send(const CanFrame& frame) {
  if (fd_ < 0) {
    ++counters_.tx_rejected;
    return SendResult::kClosed;
  }
  if (!isValid(frame) || frame.error() || (frame.fd() && !options_.fd_frames)) {
    ++counters_.tx_rejected;
    return SendResult::kInvalidFrame;
  }
  canfd_frame k;
  toKernel(frame, k);
  const std::size_t size = frame.fd() ? CANFD_MTU : CAN_MTU;
  const ssize_t w = ::send(fd_, &k, size, MSG_DONTWAIT);
  if (w == static_cast<ssize_t>(size)) {
    ++counters_.tx_frames;
    return SendResult::kOk;
  }
  errno_ = w < 0 ? errno : EIO;
  if (errno_ == ENOBUFS || errno_ == EAGAIN || errno_ == EWOULDBLOCK) {
    ++counters_.tx_queue_full;
    return SendResult::kQueueFull;
  }
  ++counters_.tx_rejected;
  // While bus-off the kernel refuses frames (ENETDOWN); we still try, so a restart the
  // driver does not report cannot lock us out.
  return state_ == BusState::kBusOff ? SendResult::kBusOff : SendResult::kIoError;
}

ReceiveResult SocketCanBus::receive(CanFrame& frame) {
  if (fd_ < 0) return ReceiveResult::kClosed;
  for (int reads = 0; reads < options_.max_reads_per_receive; ++reads) {
    canfd_frame k;
    iovec iov{&k, sizeof k};
    alignas(cmsghdr) char control[CMSG_SPACE(sizeof(std::uint32_t))];
    msghdr msg{};
    msg.msg_iov = &iov;
    msg.msg_iovlen = 1;
    msg.msg_control = control;
    msg.msg_controllen = sizeof control;
    const ssize_t r = ::recvmsg(fd_, &msg, MSG_DONTWAIT);
    if (r < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK) return ReceiveResult::kEmpty;
      errno_ = errno;
      ++counters_.rx_errors;
      return ReceiveResult::kIoError;
    }
    for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
      if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_RXQ_OVFL) {
        std::uint32_t drops = 0;
        std::memcpy(&drops, CMSG_DATA(c), sizeof drops);
        counters_.rx_overflow += drops - last_drops_;  // the kernel counter is cumulative, wraps
        last_drops_ = drops;
      }
    }
    if (r != static_cast<ssize_t>(CAN_MTU) && r != static_cast<ssize_t>(CANFD_MTU)) {
      ++counters_.rx_errors;
      continue;  // short read: not a CAN frame
    }
    CanFrame f;
    fromKernel(k, r == static_cast<ssize_t>(CANFD_MTU), f);
    if (f.error()) {
      applyErrorFrame(f, state_, counters_);
      if (!options_.deliver_error_frames) continue;
    } else {
      ++counters_.rx_frames;
      // Traffic received means we take part in the bus again (a restart may not be reported).
      if (state_ == BusState::kBusOff) transitionBusState(state_, BusState::kErrorActive, counters_);
    }
    frame = f;
    return ReceiveResult::kOk;
  }
  return ReceiveResult::kEmpty;
}

const char* toString(SocketCanOpenResult r) {
  switch (r) {
    case SocketCanOpenResult::kOk: return "ok";
    case SocketCanOpenResult::kNoAfCan: return "no AF_CAN socket support";
    case SocketCanOpenResult::kNoInterface: return "no such CAN interface";
    case SocketCanOpenResult::kSocketOption: return "setsockopt failed";
    case SocketCanOpenResult::kBindFailed: return "bind failed";
  }
  return "?";
}

}  // namespace ramo::hal
