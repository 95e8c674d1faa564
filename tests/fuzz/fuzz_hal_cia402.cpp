// Fuzz target: every CANopen / CiA 402 decoder (TPDO1/2, RPDO1, EMCY, heartbeat, SDO, NMT,
// SYNC, error frames) and the drivers' onFrame/update/encode, plus the simulated drive.
#include <cstdint>
#include <cstdlib>

#include "hal_fuzz_frames.hpp"
#include "ramo/hal/canopen.hpp"
#include "ramo/hal/cia402.hpp"
#include "ramo/hal/error_frame.hpp"
#include "ramo/hal/sim_drive.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ramo::hal;
  Cia402BusMaster master;
  DriveConfig d;
  d.node_id = 1;
  d.scale = JointScale{1000.0, -1, 0.1};
  d.tpdo_velocity = true;
  static_cast<void>(master.addDrive(d));
  d.node_id = 2;
  d.reset_on_start = false;
  d.tpdo_velocity = false;
  static_cast<void>(master.addDrive(d));
  master.startAll();
  master.enableAll();
  SimulatedCia402Drive sim(SimDriveConfig{1, 1000, 0, 0});
  TxBatch sim_out;
  sim.powerOn(sim_out);
  BusState state = BusState::kErrorActive;
  BusCounters counters;
  const std::uint8_t* p = data;
  const std::uint8_t* end = data + size;
  CanFrame f;
  std::uint64_t cycle = 0;
  while (ramo::fuzz::nextFrame(p, end, f)) {
    const std::uint8_t node = static_cast<std::uint8_t>(f.id & 0x7F);
    Tpdo1 t1;
    Tpdo2 t2;
    Rpdo1 r1;
    canopen::Emcy e;
    canopen::SdoMessage m;
    canopen::NmtState ns{};
    canopen::NmtCommand nc{};
    std::uint8_t n8 = 0;
    if (decodeTpdo1(f, node, t1) == canopen::DecodeResult::kOk) {
      if (toString(decodeStatusword(t1.statusword))[0] == 0) std::abort();
    }
    static_cast<void>(decodeTpdo2(f, node, t2));
    static_cast<void>(decodeRpdo1(f, node, r1));
    if (canopen::decodeEmcy(f, node, e) == canopen::DecodeResult::kOk && canopen::emcyText(e.code)[0] == 0) std::abort();
    if (canopen::decodeSdo(f, node, m) == canopen::DecodeResult::kOk && m.kind == canopen::SdoKind::kAbort &&
        canopen::sdoAbortText(m.abort_code)[0] == 0) {
      std::abort();
    }
    static_cast<void>(canopen::decodeHeartbeat(f, node, ns));
    static_cast<void>(canopen::decodeNmt(f, nc, n8));
    static_cast<void>(canopen::decodeSync(f, n8));
    static_cast<void>(canopen::classifyCobId(f.id));
    static_cast<void>(controlwordText(static_cast<std::uint16_t>(f.data[0] | (f.data[1] << 8))));
    if (isValid(f)) {
      applyErrorFrame(f, state, counters);
      static_cast<void>(master.dispatch(f));
      sim_out.clear();
      sim.onFrame(f, sim_out);
    }
    if ((f.data[7] & 0x3) == 0) {  // now and then a cycle
      master.update(cycle++, state);
      TxBatch tx;
      const double targets[2] = {0.5, -0.5};
      master.encode(targets, 2, tx);
      for (const CanFrame& g : tx) {
        if (!isValid(g)) std::abort();  // the driver only ever emits valid frames
        sim_out.clear();
        sim.onFrame(g, sim_out);
      }
      sim_out.clear();
      sim.tick(sim_out);
    }
  }
  return 0;
}
