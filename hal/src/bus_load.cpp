#include "ramo/hal/bus_load.hpp"

namespace ramo::hal {

BusLoad computeBusLoad(std::span<const PeriodicFrame> frames, double bitrate_bps) {
  BusLoad l;
  for (const PeriodicFrame& f : frames) {
    if (f.period_s > 0.0) l.bits_per_s += static_cast<double>(worstCaseFrameBits(f.bytes, f.extended)) / f.period_s;
  }
  l.load = bitrate_bps > 0.0 ? l.bits_per_s / bitrate_bps : 0.0;
  return l;
}

std::size_t driveFrames(const DriveConfig& d, double cycle_s, std::span<PeriodicFrame> out) {
  std::size_t n = 0;
  auto add = [&](std::uint8_t bytes, double period, const char* what) {
    if (n < out.size()) out[n++] = PeriodicFrame{bytes, false, period, what};
  };
  add(6, cycle_s, "RPDO1 controlword + target position");
  add(6, cycle_s, "TPDO1 statusword + actual position");
  if (d.tpdo_velocity) add(4, cycle_s, "TPDO2 actual velocity");
  if (d.heartbeat_producer_ms > 0) add(1, d.heartbeat_producer_ms * 1e-3, "heartbeat");
  return n;
}

PeriodicFrame syncFrame(double cycle_s) { return PeriodicFrame{0, false, cycle_s, "SYNC"}; }

PeriodicFrame skinCellFrame(double sample_period_s) {
  return PeriodicFrame{kSkinFrameLen, false, sample_period_s, "skin cell"};
}

}  // namespace ramo::hal
