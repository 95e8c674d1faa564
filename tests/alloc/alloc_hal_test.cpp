// Send, receive and decode allocate nothing: every transport's send/receive, the candump
// codec, the CiA 402 driver's whole start-up and cycle, the skin decoder, error frames.
#include <gtest/gtest.h>

#include <string>

#include "alloc_guard.hpp"
#include "hal_rig.hpp"
#include "ramo/hal/candump.hpp"
#include "ramo/hal/candump_replay_bus.hpp"
#include "ramo/hal/error_frame.hpp"
#include "ramo/hal/recording_bus.hpp"
#include "ramo/hal/skin.hpp"
#include "ramo/hal/socketcan_bus.hpp"
#include "ramo/hal/virtual_bus.hpp"

namespace ramo::hal {
namespace {

TEST(AllocHal, VirtualAndRecordingBusSendReceive) {
  VirtualFaults faults;
  faults.drop_rate = 0.1;
  faults.corrupt_rate = 0.1;
  faults.delay_cycles = 2;
  VirtualMedium m(faults);
  VirtualBus& a = m.attach("a");
  VirtualBus& b = m.attach("b");
  CandumpWriter w(static_cast<std::FILE*>(nullptr), 1 << 20, false);
  RecordingBus rec(a, w);
  test::AllocGuard g;
  CanFrame f;
  std::uint64_t got = 0;
  for (int k = 0; k < 1000; ++k) {
    rec.advanceTo(k * 1000);
    static_cast<void>(rec.send(makeFrame(0x181, {1, 2, 3, 4, 5, 6})));
    static_cast<void>(b.send(makeFrame(0x201, {1, 2})));
    m.tick();
    while (b.receive(f) == ReceiveResult::kOk) ++got;
    while (rec.receive(f) == ReceiveResult::kOk) ++got;
  }
  EXPECT_EQ(g.allocations(), 0);
  EXPECT_GT(got, 1000u);
  EXPECT_GT(w.linesWritten(), 1000u);
}

TEST(AllocHal, ReplayReceiveAndCandumpCodec) {
  std::string log;
  for (int k = 0; k < 500; ++k) {
    log += "(1000." + std::string(6 - std::to_string(k * 1000 % 1000000).size(), '0') + std::to_string(k * 1000 % 1000000) +
           ") can0 181#3702A0860100\n";
  }
  CandumpReplayBus bus(log);
  const std::string line = "(1700000000.000100) can0 123##1001122334455667788990011 R";
  test::AllocGuard g;
  CanFrame f;
  std::size_t n = 0;
  for (int k = 0; k < 600; ++k) {
    bus.advanceTo(k * 1000);
    while (bus.receive(f) == ReceiveResult::kOk) ++n;
  }
  CandumpRecord r;
  char buf[kCandumpMaxLine];
  std::size_t chars = 0;
  for (int k = 0; k < 1000; ++k) {
    if (parseCandumpLine(line, r) == CandumpParseResult::kOk) chars += formatCandumpLine(r, buf);
  }
  EXPECT_EQ(g.allocations(), 0);
  EXPECT_EQ(n, 500u);
  EXPECT_EQ(chars, 1000 * line.size());
}

TEST(AllocHal, Cia402StartupAndCycle) {
  test::DriveRig rig({test::testDrive(1), test::testDrive(2)}, {0.1, 0.2});
  const std::vector<double> targets = {0.15, 0.25};
  test::AllocGuard g;
  rig.startAndEnable();
  const int k = rig.runUntilOperational(300);
  for (int i = 0; i < 1000; ++i) rig.step(targets);
  TxBatch tx;
  rig.sim(0).injectFault(0x2310, tx);
  rig.sendFromDrives(tx);
  for (int i = 0; i < 10; ++i) rig.step(targets);
  rig.drive(0).faultReset();
  for (int i = 0; i < 10; ++i) rig.step(targets);
  EXPECT_EQ(g.allocations(), 0);
  EXPECT_GE(k, 0);
  EXPECT_TRUE(rig.master().allOperational());
}

TEST(AllocHal, DecodersSkinAndErrorFrames) {
  SkinDecoder dec;
  SkinEncoder enc;
  test::AllocGuard g;
  std::uint64_t ok = 0;
  for (std::uint64_t k = 0; k < 1000; ++k) {
    const CanFrame f = enc.encode(static_cast<std::uint8_t>(1 + k % 16), static_cast<std::uint16_t>(100 + k % 500));
    if (dec.onFrame(f, k) == SkinDecodeResult::kOk) ++ok;
    ok += dec.cell(k % 16, k).valid() ? 1u : 0u;
    canopen::Emcy e;
    canopen::SdoMessage m;
    canopen::NmtState s{};
    Tpdo1 p;
    ok += decodeTpdo1(encodeTpdo1(1, Tpdo1{0x237, 5}), 1, p) == canopen::DecodeResult::kOk;
    ok += canopen::decodeEmcy(canopen::encodeEmcy(1, e), 1, e) == canopen::DecodeResult::kOk;
    ok += canopen::decodeSdo(canopen::encodeSdoAbort(1, 0x6060, 0, 0x06090030, true), 1, m) == canopen::DecodeResult::kOk;
    ok += canopen::decodeHeartbeat(canopen::encodeHeartbeat(1, canopen::NmtState::kOperational), 1, s) ==
          canopen::DecodeResult::kOk;
    ok += canopen::emcyText(e.code)[0] != 0;
    ok += canopen::sdoAbortText(m.abort_code)[0] != 0;
  }
  BusState st = BusState::kErrorActive;
  BusCounters c;
  CanFrame err;
  err.flags = can_flag::kError;
  err.len = 8;
  err.id = can_err::kBusOff;
  applyErrorFrame(err, st, c);
  SocketCanBus closed;
  CanFrame f;
  const bool closed_ok = closed.send(f) == SendResult::kClosed && closed.receive(f) == ReceiveResult::kClosed;
  EXPECT_EQ(g.allocations(), 0);
  EXPECT_TRUE(closed_ok);
  EXPECT_EQ(st, BusState::kBusOff);
  EXPECT_EQ(ok, 1000u * 8u);  // every decode ok, every just-updated cell valid
}

}  // namespace
}  // namespace ramo::hal
