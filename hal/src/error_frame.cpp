#include "ramo/hal/error_frame.hpp"

namespace ramo::hal {

ErrorFrameInfo decodeErrorFrame(const CanFrame& f) {
  ErrorFrameInfo e;
  if (!f.error()) return e;
  const std::uint32_t c = f.id;
  e.tx_timeout = (c & can_err::kTxTimeout) != 0;
  e.lost_arbitration = (c & can_err::kLostArbitration) != 0;
  e.controller = (c & can_err::kController) != 0;
  e.protocol = (c & can_err::kProtocol) != 0;
  e.transceiver = (c & can_err::kTransceiver) != 0;
  e.no_ack = (c & can_err::kNoAck) != 0;
  e.bus_off = (c & can_err::kBusOff) != 0;
  e.bus_error = (c & can_err::kBusError) != 0;
  e.restarted = (c & can_err::kRestarted) != 0;
  const std::uint8_t ctrl = f.len > 1 ? f.data[1] : 0;
  if (e.controller) {
    e.rx_overflow = (ctrl & can_err::kCtrlRxOverflow) != 0;
    e.tx_overflow = (ctrl & can_err::kCtrlTxOverflow) != 0;
    if ((ctrl & (can_err::kCtrlRxPassive | can_err::kCtrlTxPassive)) != 0) {
      e.reported_state = BusState::kErrorPassive;
      e.reports_state = true;
    } else if ((ctrl & (can_err::kCtrlRxWarning | can_err::kCtrlTxWarning)) != 0) {
      e.reported_state = BusState::kErrorWarning;
      e.reports_state = true;
    } else if ((ctrl & can_err::kCtrlActive) != 0) {
      e.reported_state = BusState::kErrorActive;
      e.reports_state = true;
    }
  }
  if (e.restarted) {
    e.reported_state = BusState::kErrorActive;
    e.reports_state = true;
  }
  if (e.bus_off) {  // bus-off wins over anything else in the same frame
    e.reported_state = BusState::kBusOff;
    e.reports_state = true;
  }
  if (((c & can_err::kCounters) != 0 || e.controller) && f.len >= 8) {
    e.counters_valid = (c & can_err::kCounters) != 0;
    e.tec = f.data[6];
    e.rec = f.data[7];
  }
  return e;
}

void transitionBusState(BusState& state, BusState next, BusCounters& c) {
  if (next == state) return;
  if (state == BusState::kBusOff && next != BusState::kBusOff) ++c.restarts;
  switch (next) {
    case BusState::kErrorWarning: ++c.error_warning_events; break;
    case BusState::kErrorPassive: ++c.error_passive_events; break;
    case BusState::kBusOff: ++c.bus_off_events; break;
    case BusState::kErrorActive: break;
  }
  state = next;
}

void applyErrorFrame(const CanFrame& f, BusState& state, BusCounters& c) {
  if (!f.error()) return;
  const ErrorFrameInfo e = decodeErrorFrame(f);
  ++c.error_frames;
  if (e.tx_timeout) ++c.tx_timeouts;
  if (e.lost_arbitration) ++c.lost_arbitration;
  if (e.controller) ++c.controller_problems;
  if (e.protocol || e.bus_error) ++c.protocol_errors;
  if (e.transceiver) ++c.transceiver_errors;
  if (e.no_ack) ++c.no_ack;
  if (e.rx_overflow) ++c.rx_overflow;
  if (e.controller || e.counters_valid) {
    c.tx_error_counter = e.tec;
    c.rx_error_counter = e.rec;
  }
  if (e.reports_state) {
    // A bus-off controller only leaves bus-off through a restart report.
    if (state != BusState::kBusOff || e.restarted || e.reported_state == BusState::kBusOff) {
      transitionBusState(state, e.reported_state, c);
    }
  }
}

}  // namespace ramo::hal
