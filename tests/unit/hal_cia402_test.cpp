// CiA 402: statusword/controlword, PDO/SDO/EMCY/heartbeat codecs, the driver's start-up
// sequence, enable sequence, faults (with their deadlines in cycles), the simulated drive.
#include <gtest/gtest.h>

#include <cstring>

#include "hal_rig.hpp"
#include "ramo/hal/canopen.hpp"
#include "ramo/hal/cia402.hpp"

namespace ramo::hal {
namespace {

using test::DriveRig;
using test::testDrive;

TEST(Statusword, EveryStateDecodes) {
  struct Case {
    std::uint16_t sw;
    DriveState s;
  };
  const Case cases[] = {
      {0x0000, DriveState::kNotReadyToSwitchOn}, {0x0240, DriveState::kSwitchOnDisabled},
      {0x0250, DriveState::kSwitchOnDisabled},   {0x0231, DriveState::kReadyToSwitchOn},
      {0x0233, DriveState::kSwitchedOn},         {0x0237, DriveState::kOperationEnabled},
      {0x2237, DriveState::kOperationEnabled},   {0x0217, DriveState::kQuickStopActive},
      {0x021F, DriveState::kFaultReactionActive}, {0x0218, DriveState::kFault},
      {0x0208, DriveState::kFault},              {0x0001, DriveState::kUnknown},
  };
  for (const Case& c : cases) EXPECT_EQ(decodeStatusword(c.sw), c.s) << std::hex << c.sw;
  EXPECT_STREQ(toString(decodeStatusword(0x0237)), "Operation enabled");
}

TEST(Controlword, EnableAndDisableSteps) {
  EXPECT_EQ(nextControlword(DriveState::kSwitchOnDisabled, true), 0x06);
  EXPECT_EQ(nextControlword(DriveState::kReadyToSwitchOn, true), 0x07);
  EXPECT_EQ(nextControlword(DriveState::kSwitchedOn, true), 0x0F);
  EXPECT_EQ(nextControlword(DriveState::kOperationEnabled, true), 0x0F);
  EXPECT_EQ(nextControlword(DriveState::kFault, true), 0x00);
  EXPECT_EQ(nextControlword(DriveState::kQuickStopActive, true), 0x00);
  EXPECT_EQ(nextControlword(DriveState::kOperationEnabled, false), 0x07);
  EXPECT_EQ(nextControlword(DriveState::kSwitchedOn, false), 0x06);
  EXPECT_EQ(nextControlword(DriveState::kReadyToSwitchOn, false), 0x00);
  EXPECT_STREQ(controlwordText(0x0F), "Enable operation");
  EXPECT_STREQ(controlwordText(0x80), "Fault reset");
  EXPECT_STREQ(controlwordText(0x06), "Shutdown");
}

TEST(Codecs, PdoRoundTripAndRejection) {
  const CanFrame f = encodeTpdo1(5, Tpdo1{0x0237, -123456});
  EXPECT_EQ(f.id, 0x185u);
  Tpdo1 p;
  ASSERT_EQ(decodeTpdo1(f, 5, p), canopen::DecodeResult::kOk);
  EXPECT_EQ(p.statusword, 0x0237);
  EXPECT_EQ(p.position_counts, -123456);
  EXPECT_EQ(decodeTpdo1(f, 4, p), canopen::DecodeResult::kWrongId);
  CanFrame short_f = f;
  short_f.len = 5;
  EXPECT_EQ(decodeTpdo1(short_f, 5, p), canopen::DecodeResult::kWrongLength);
  CanFrame rtr = f;
  rtr.flags = can_flag::kRemote;
  EXPECT_EQ(decodeTpdo1(rtr, 5, p), canopen::DecodeResult::kWrongKind);
  Rpdo1 r;
  ASSERT_EQ(decodeRpdo1(encodeRpdo1(2, Rpdo1{0x0F, 77}), 2, r), canopen::DecodeResult::kOk);
  EXPECT_EQ(r.target_counts, 77);
  Tpdo2 v;
  ASSERT_EQ(decodeTpdo2(encodeTpdo2(3, Tpdo2{-9}), 3, v), canopen::DecodeResult::kOk);
  EXPECT_EQ(v.velocity_counts_s, -9);
}

TEST(Codecs, CanopenObjects) {
  using namespace canopen;
  EXPECT_EQ(classifyCobId(0x000).function, CobFunction::kNmt);
  EXPECT_EQ(classifyCobId(0x080).function, CobFunction::kSync);
  EXPECT_EQ(classifyCobId(0x081).function, CobFunction::kEmcy);
  EXPECT_EQ(classifyCobId(0x181).node, 1);
  EXPECT_EQ(classifyCobId(0x5FF).function, CobFunction::kSdoTx);
  EXPECT_EQ(classifyCobId(0x77F).function, CobFunction::kHeartbeat);
  EXPECT_EQ(classifyCobId(0x780).function, CobFunction::kUnknown);
  EXPECT_EQ(classifyCobId(0x180).function, CobFunction::kUnknown);  // node 0

  NmtCommand cmd{};
  std::uint8_t node = 0;
  ASSERT_EQ(decodeNmt(encodeNmt(NmtCommand::kResetCommunication, 7), cmd, node), DecodeResult::kOk);
  EXPECT_EQ(cmd, NmtCommand::kResetCommunication);
  EXPECT_EQ(node, 7);
  EXPECT_EQ(decodeNmt(makeFrame(0, {0x03, 1}), cmd, node), DecodeResult::kBadValue);
  NmtState s{};
  ASSERT_EQ(decodeHeartbeat(encodeHeartbeat(3, NmtState::kOperational), 3, s), DecodeResult::kOk);
  EXPECT_EQ(s, NmtState::kOperational);
  EXPECT_EQ(decodeHeartbeat(makeFrame(0x703, {0x85}), 3, s), DecodeResult::kOk);  // toggle bit ignored
  EXPECT_EQ(decodeHeartbeat(makeFrame(0x703, {0x06}), 3, s), DecodeResult::kBadValue);
  EXPECT_EQ(decodeHeartbeat(makeFrame(0x703, {0x05, 0}), 3, s), DecodeResult::kWrongLength);
  std::uint8_t counter = 0;
  EXPECT_EQ(decodeSync(encodeSync(), counter), DecodeResult::kOk);
  EXPECT_EQ(decodeSync(encodeSync(5), counter), DecodeResult::kOk);
  EXPECT_EQ(counter, 5);
  EXPECT_EQ(decodeSync(makeFrame(0x80, {1, 2}), counter), DecodeResult::kWrongLength);

  Emcy e;
  e.code = 0x2310;
  e.error_register = 0x03;
  Emcy back;
  ASSERT_EQ(decodeEmcy(encodeEmcy(2, e), 2, back), DecodeResult::kOk);
  EXPECT_EQ(back.code, 0x2310);
  EXPECT_EQ(back.error_register, 0x03);
  EXPECT_EQ(decodeEmcy(makeFrame(0x82, {0x10, 0x23, 0x03}), 2, back), DecodeResult::kWrongLength);
  EXPECT_STREQ(emcyText(0x2310), "continuous over-current");
  EXPECT_STREQ(emcyText(0x8611), "following error");
  EXPECT_STREQ(emcyText(0x4321), "temperature");  // class fallback
  EXPECT_STREQ(emcyText(0xFF42), "device specific");

  SdoMessage m;
  ASSERT_EQ(decodeSdo(encodeSdoDownload(4, 0x6060, 0, 8, 1), 4, m), DecodeResult::kOk);
  EXPECT_EQ(m.kind, SdoKind::kDownloadRequest);
  EXPECT_EQ(m.index, 0x6060);
  EXPECT_EQ(m.size, 1);
  EXPECT_EQ(m.value, 8u);
  EXPECT_EQ(encodeSdoDownload(4, 0x1017, 0, 20, 2).data[0], 0x2B);
  EXPECT_EQ(encodeSdoDownload(4, 0x1400, 1, 0x204, 4).data[0], 0x23);
  ASSERT_EQ(decodeSdo(encodeSdoAbort(4, 0x6060, 0, 0x06090030, true), 4, m), DecodeResult::kOk);
  EXPECT_EQ(m.kind, SdoKind::kAbort);
  EXPECT_TRUE(m.from_server);
  EXPECT_EQ(m.abort_code, 0x06090030u);
  EXPECT_STREQ(sdoAbortText(0x06090030), "invalid value for parameter (download only)");
  EXPECT_STREQ(sdoAbortText(0x06020000), "object does not exist in the object dictionary");
  EXPECT_STREQ(sdoAbortText(0x12345678), "unknown abort code");
  ASSERT_EQ(decodeSdo(encodeSdoUploadResponse(4, 0x6041, 0, 0x0237, 2), 4, m), DecodeResult::kOk);
  EXPECT_EQ(m.kind, SdoKind::kUploadResponse);
  EXPECT_EQ(m.value, 0x0237u);
  CanFrame short_sdo = encodeSdoDownloadResponse(4, 0x6060, 0);
  short_sdo.len = 4;
  EXPECT_EQ(decodeSdo(short_sdo, 4, m), DecodeResult::kWrongLength);
}

TEST(JointScale, CountsAndRadians) {
  const JointScale s{1000.0, -1, 0.5};
  EXPECT_EQ(s.toCounts(0.5), 0);
  EXPECT_EQ(s.toCounts(1.5), -1000);
  EXPECT_DOUBLE_EQ(s.toRad(-1000), 1.5);
  EXPECT_DOUBLE_EQ(s.toRadPerS(2000), -2.0);
  EXPECT_EQ(s.toCounts(1e12), std::numeric_limits<std::int32_t>::min());
  EXPECT_EQ(s.toCounts(std::nan("")), 0);
  const JointScale t{166886.05, 1, 0.0};
  for (int c : {-3000000, -1, 0, 1, 12345, 2999999}) EXPECT_EQ(t.toCounts(t.toRad(c)), c);
}

TEST(Cia402Drive, StartupSdoSequence) {
  DriveConfig d = testDrive(3);
  d.tpdo_velocity = true;
  const Cia402Drive drive(d);
  const SdoWrite* w = nullptr;
  const std::size_t n = drive.sdoWrites(w);
  ASSERT_GE(n, 20u);
  EXPECT_EQ(w[0].index, 0x1017);
  EXPECT_EQ(w[0].value, 20u);
  EXPECT_EQ(w[1].index, 0x6060);
  EXPECT_EQ(w[1].value, 8u);
  EXPECT_EQ(w[2].index, 0x60C2);
  EXPECT_EQ(w[2].value, 1u);
  EXPECT_EQ(w[3].value, 0xFDu);  // 10^-3 s
  auto find = [&](std::uint16_t idx, std::uint8_t sub, std::uint32_t value) {
    for (std::size_t i = 0; i < n; ++i) {
      if (w[i].index == idx && w[i].subindex == sub && w[i].value == value) return true;
    }
    return false;
  };
  EXPECT_TRUE(find(0x1600, 1, 0x60400010));
  EXPECT_TRUE(find(0x1600, 2, 0x607A0020));
  EXPECT_TRUE(find(0x1A00, 1, 0x60410010));
  EXPECT_TRUE(find(0x1A00, 2, 0x60640020));
  EXPECT_TRUE(find(0x1A01, 1, 0x606C0020));
  EXPECT_TRUE(find(0x1400, 2, 1));
  EXPECT_TRUE(find(0x1800, 2, 1));
  EXPECT_TRUE(find(0x1800, 1, 0x183));
  EXPECT_TRUE(find(0x1400, 1, 0x203));
}

TEST(Cia402Drive, EnableSequenceOneStepPerCycle) {
  DriveRig rig({testDrive(1), testDrive(2)}, {0.25, -0.5});
  rig.startAndEnable();
  // Until running nothing but NMT and SDO is exchanged.
  int guard = 0;
  while (rig.drive(0).status().phase != DrivePhase::kRunning && guard++ < 200) rig.step();
  ASSERT_EQ(rig.drive(0).status().phase, DrivePhase::kRunning);
  EXPECT_EQ(rig.drive(0).status().faults, 0u);
  EXPECT_EQ(rig.sim(0).modeOfOperation(), 8);
  EXPECT_EQ(rig.sim(0).heartbeatMs(), 20);
  EXPECT_TRUE(rig.sim(0).tpdo1Mapped());
  // From the first running cycle on: 0x06, 0x07, 0x0F, one per cycle, each answered by
  // the drive at that cycle's SYNC.
  std::vector<std::uint16_t> cws = {rig.drive(0).status().controlword};
  std::vector<DriveState> states = {rig.sim(0).state()};
  for (int k = 0; k < 5; ++k) {
    rig.step();
    cws.push_back(rig.drive(0).status().controlword);
    states.push_back(rig.sim(0).state());
  }
  const std::vector<std::uint16_t> want_cw = {0x06, 0x07, 0x0F, 0x0F, 0x0F, 0x0F};
  EXPECT_EQ(cws, want_cw);
  const std::vector<DriveState> want_states = {DriveState::kReadyToSwitchOn, DriveState::kSwitchedOn,
                                               DriveState::kOperationEnabled, DriveState::kOperationEnabled,
                                               DriveState::kOperationEnabled, DriveState::kOperationEnabled};
  EXPECT_EQ(states, want_states);
  EXPECT_TRUE(rig.master().allOperational());
  EXPECT_NEAR(rig.drive(0).status().position_rad, 0.25, 1e-5);
  EXPECT_NEAR(rig.drive(1).status().position_rad, -0.5, 1e-5);
  // While enabling the target was the actual position: the drive never moved.
  EXPECT_EQ(rig.sim(0).positionCounts(), testDrive(1).scale.toCounts(0.25));
  // Now it follows.
  for (int k = 0; k < 3; ++k) rig.step({0.3, -0.4});
  EXPECT_NEAR(rig.drive(0).status().position_rad, 0.3, 1e-5);
  EXPECT_NEAR(rig.drive(1).status().position_rad, -0.4, 1e-5);
  EXPECT_EQ(rig.master().unknownFrames(), 0u);
  EXPECT_EQ(rig.master().rejectedFrames(), 0u);
}

// Every transition of the simulated drive's state machine, driven by controlwords in RPDOs.
TEST(SimulatedDrive, EveryTransition) {
  SimDriveConfig c;
  c.node_id = 9;
  SimulatedCia402Drive sim(c);
  TxBatch out;
  sim.powerOn(out);
  EXPECT_EQ(sim.state(), DriveState::kSwitchOnDisabled);  // 0 + 1
  // Configure the RPDO1 mapping the way Cia402Drive does, then go operational.
  const Cia402Drive drv(testDrive(9));
  const SdoWrite* w = nullptr;
  const std::size_t n = drv.sdoWrites(w);
  for (std::size_t i = 0; i < n; ++i) {
    out.clear();
    sim.onFrame(canopen::encodeSdoDownload(9, w[i].index, w[i].subindex, w[i].value, w[i].size), out);
    ASSERT_EQ(out.size, 1u);
    canopen::SdoMessage m;
    ASSERT_EQ(canopen::decodeSdo(out.frames[0], 9, m), canopen::DecodeResult::kOk);
    ASSERT_EQ(m.kind, canopen::SdoKind::kDownloadResponse) << std::hex << w[i].index << " " << m.abort_code;
  }
  sim.onFrame(canopen::encodeNmt(canopen::NmtCommand::kStart, 0), out);
  ASSERT_EQ(sim.nmt(), canopen::NmtState::kOperational);
  auto cmd = [&](std::uint16_t cw) {
    out.clear();
    sim.onFrame(encodeRpdo1(9, Rpdo1{cw, 0}), out);
    sim.onFrame(canopen::encodeSync(), out);
    return sim.state();
  };
  using S = DriveState;
  EXPECT_EQ(cmd(0x06), S::kReadyToSwitchOn);    // 2
  EXPECT_EQ(cmd(0x07), S::kSwitchedOn);         // 3
  EXPECT_EQ(cmd(0x0F), S::kOperationEnabled);   // 4
  EXPECT_EQ(cmd(0x07), S::kSwitchedOn);         // 5
  EXPECT_EQ(cmd(0x06), S::kReadyToSwitchOn);    // 6
  EXPECT_EQ(cmd(0x00), S::kSwitchOnDisabled);   // 7
  cmd(0x06);
  cmd(0x07);
  cmd(0x0F);
  EXPECT_EQ(cmd(0x06), S::kReadyToSwitchOn);    // 8
  cmd(0x07);
  cmd(0x0F);
  EXPECT_EQ(cmd(0x00), S::kSwitchOnDisabled);   // 9
  cmd(0x06);
  cmd(0x07);
  EXPECT_EQ(cmd(0x00), S::kSwitchOnDisabled);   // 10
  cmd(0x06);
  cmd(0x07);
  cmd(0x0F);
  EXPECT_EQ(cmd(0x02), S::kQuickStopActive);    // 11
  EXPECT_EQ(cmd(0x02), S::kQuickStopActive);
  EXPECT_EQ(cmd(0x00), S::kSwitchOnDisabled);   // 12
  cmd(0x06);
  cmd(0x07);
  cmd(0x0F);
  cmd(0x02);
  EXPECT_EQ(cmd(0x0F), S::kOperationEnabled);   // 16
  out.clear();
  sim.injectFault(0x2310, out);
  EXPECT_EQ(sim.state(), S::kFaultReactionActive);  // 13
  EXPECT_EQ(cmd(0x0F), S::kFault);                  // 14 (after one reported cycle)
  EXPECT_EQ(cmd(0x0F), S::kFault);
  EXPECT_EQ(cmd(0x80), S::kSwitchOnDisabled);       // 15 on the rising edge of bit 7
  // A level, not an edge: 0x80 held from Fault does nothing.
  cmd(0x06);
  cmd(0x07);
  cmd(0x0F);
  out.clear();
  sim.injectFault(0x3210, out);
  cmd(0x80);  // still in fault reaction: ignored, and bit 7 is now high
  EXPECT_EQ(sim.state(), S::kFault);
  EXPECT_EQ(cmd(0x80), S::kFault);  // no edge
  cmd(0x00);
  EXPECT_EQ(cmd(0x80), S::kSwitchOnDisabled);
  // Quick stop from Ready / Switched on goes to Switch on disabled (7, 10).
  cmd(0x06);
  EXPECT_EQ(cmd(0x02), S::kSwitchOnDisabled);
}

TEST(Cia402Drive, FaultResetIsARisingEdgeThenReEnables) {
  DriveRig rig({testDrive(1)});
  rig.startAndEnable();
  ASSERT_GE(rig.runUntilOperational(300), 0);
  TxBatch tx;
  rig.sim(0).injectFault(0x2310, tx);
  rig.sendFromDrives(tx);
  for (int k = 0; k < 4; ++k) rig.step();
  ASSERT_EQ(rig.drive(0).status().state, DriveState::kFault);
  EXPECT_TRUE(rig.drive(0).status().hasFault(drive_fault::kEmcy));
  EXPECT_TRUE(rig.drive(0).status().hasFault(drive_fault::kDriveFault));
  EXPECT_EQ(rig.drive(0).status().last_emcy.code, 0x2310);
  rig.drive(0).faultReset();
  std::vector<std::uint16_t> cws;
  for (int k = 0; k < 6; ++k) {
    rig.step();
    cws.push_back(rig.drive(0).status().controlword);
  }
  const std::vector<std::uint16_t> want = {0x00, 0x80, 0x06, 0x07, 0x0F, 0x0F};
  EXPECT_EQ(cws, want);
  rig.step();
  EXPECT_TRUE(rig.drive(0).status().operational());
  EXPECT_EQ(rig.drive(0).status().faults, 0u);
}

// --- faults within their deadlines ------------------------------------------------------

class DriveFaults : public ::testing::Test {
 protected:
  DriveFaults() : rig_({testDrive(1), testDrive(2)}) {
    rig_.startAndEnable();
    if (rig_.runUntilOperational(300) < 0) std::abort();
  }
  /// Steps until `bit` is raised on drive 0; returns the cycles it took (or max + 1).
  int cyclesUntil(std::uint32_t bit, int max) {
    for (int k = 1; k <= max; ++k) {
      rig_.step();
      if (rig_.drive(0).status().hasFault(bit)) return k;
    }
    return max + 1;
  }
  DriveRig rig_;
};

TEST_F(DriveFaults, MissedHeartbeats) {
  rig_.sim(0).setHeartbeat(false);
  const int k = cyclesUntil(drive_fault::kHeartbeatTimeout, 200);
  // Deadline: heartbeat_timeout_cycles (50) after the last heartbeat, which came at most
  // one producer period (20 cycles) before the drop.
  EXPECT_LE(k, 50 + 1 + 1);
  EXPECT_GE(k, 50 - 20);
  EXPECT_FALSE(rig_.drive(1).status().hasFault(drive_fault::kHeartbeatTimeout));
  EXPECT_TRUE(rig_.drive(0).status().operational());  // TPDOs still flow: only the heartbeat is gone
}

TEST_F(DriveFaults, SilentDriveRaisesPdoTimeoutFirst) {
  rig_.sim(0).setSilent(true);
  EXPECT_LE(cyclesUntil(drive_fault::kPdoTimeout, 50), 5 + 2);
}

TEST_F(DriveFaults, EmcyAndFaultBitWithinTwoCycles) {
  TxBatch tx;
  rig_.sim(0).injectFault(0x4310, tx);
  rig_.sendFromDrives(tx);
  EXPECT_EQ(cyclesUntil(drive_fault::kEmcy, 10), 1);  // EMCY is on the bus already
  rig_.step();  // the TPDO after the next SYNC reports Fault reaction active
  EXPECT_TRUE(rig_.drive(0).status().hasFault(drive_fault::kDriveFault));
  EXPECT_EQ(rig_.drive(0).status().last_emcy.code, 0x4310);
  EXPECT_STREQ(canopen::emcyText(rig_.drive(0).status().last_emcy.code), "excess temperature, drive");
  EXPECT_FALSE(rig_.drive(1).status().hasFault(drive_fault::kEmcy));
}

TEST_F(DriveFaults, FaultBitAloneWithinTwoCycles) {
  // A drive that faults without an EMCY (dropped frame): the statusword alone must do.
  rig_.medium().setFaults(VirtualFaults{1.0, 0.0, 0, 1});  // drop everything...
  TxBatch tx;
  rig_.sim(0).injectFault(0x7121, tx);
  rig_.sendFromDrives(tx);  // ...including the EMCY
  rig_.medium().setFaults({});
  EXPECT_LE(cyclesUntil(drive_fault::kDriveFault, 10), 2);
  EXPECT_FALSE(rig_.drive(0).status().hasFault(drive_fault::kEmcy));
}

TEST_F(DriveFaults, BusOffWithinOneCycle) {
  rig_.masterBus().forceState(BusState::kBusOff);
  EXPECT_EQ(cyclesUntil(drive_fault::kBusOff, 5), 1);
  EXPECT_TRUE(rig_.drive(1).status().hasFault(drive_fault::kBusOff));
  EXPECT_GT(rig_.master().sendFailures(), 0u);
}

TEST_F(DriveFaults, FollowingErrorBit) {
  rig_.sim(0).setFollowingError(true);
  EXPECT_LE(cyclesUntil(drive_fault::kFollowingError, 5), 2);
}

TEST_F(DriveFaults, UnexpectedBootAndLeftOperation) {
  TxBatch tx;
  rig_.sim(0).onFrame(canopen::encodeNmt(canopen::NmtCommand::kResetNode, 1), tx);
  rig_.sendFromDrives(tx);
  EXPECT_EQ(cyclesUntil(drive_fault::kUnexpectedBoot, 5), 1);
  EXPECT_LE(cyclesUntil(drive_fault::kPdoTimeout, 20), 7);  // TPDOs unmapped by the reset
}

TEST_F(DriveFaults, DriveDisabledBehindOurBack) {
  // Another master (or the drive's own panel) disables it: we keep asking for 0x0F.
  TxBatch tx;
  rig_.sim(0).onFrame(encodeRpdo1(1, Rpdo1{0x00, 0}), tx);
  rig_.sim(0).onFrame(canopen::encodeSync(), tx);
  EXPECT_LE(cyclesUntil(drive_fault::kLeftOperation, 5), 2);
}

TEST(Cia402Drive, SdoAbortFailsStartupWithItsCode) {
  DriveRig rig({testDrive(1)});
  rig.sim(0).abortSdoOn(0x6060, 0x06090030);
  rig.startAndEnable();
  for (int k = 0; k < 50; ++k) rig.step();
  const DriveStatus& s = rig.drive(0).status();
  EXPECT_EQ(s.phase, DrivePhase::kFailed);
  EXPECT_TRUE(s.hasFault(drive_fault::kSdoAbort));
  EXPECT_EQ(s.last_sdo_abort, 0x06090030u);
  EXPECT_EQ(s.last_sdo_index, 0x6060);
  EXPECT_STREQ(canopen::sdoAbortText(s.last_sdo_abort), "invalid value for parameter (download only)");
  // start() retries from scratch and succeeds (the abort was one-shot).
  rig.drive(0).start();
  EXPECT_GE(rig.runUntilOperational(300), 0);
}

TEST(Cia402Drive, SdoTimeoutAndBootTimeout) {
  DriveConfig d = testDrive(1);
  {
    DriveRig rig({d});
    rig.powerOn();
    rig.drive(0).start();
    rig.step();  // NMT reset -> boot-up
    rig.step();  // first SDO sent
    rig.sim(0).setSilent(true);
    int k = 0;
    while (!rig.drive(0).status().hasFault(drive_fault::kSdoTimeout) && k < 100) {
      rig.step();
      ++k;
    }
    EXPECT_LE(k, static_cast<int>(d.sdo_timeout_cycles) + 2);
    EXPECT_EQ(rig.drive(0).status().phase, DrivePhase::kFailed);
  }
  {
    DriveRig rig({d});  // never powered on: no boot-up
    rig.drive(0).start();
    int k = 0;
    while (!rig.drive(0).status().hasFault(drive_fault::kBootTimeout) && k < 300) {
      rig.step();
      ++k;
    }
    EXPECT_LE(k, static_cast<int>(d.boot_timeout_cycles) + 2);
  }
}

TEST(Cia402Drive, EnableTimeout) {
  DriveConfig d = testDrive(1);
  DriveRig rig({d});
  rig.powerOn();
  rig.drive(0).start();
  int guard = 0;
  while (rig.drive(0).status().phase != DrivePhase::kRunning && guard++ < 200) rig.step();
  TxBatch tx;
  rig.sim(0).injectFault(0x5000, tx);  // stuck in Fault: can never enable
  rig.sendFromDrives(tx);
  rig.drive(0).enable();
  int k = 0;
  while (!rig.drive(0).status().hasFault(drive_fault::kEnableTimeout) && k < 200) {
    rig.step();
    ++k;
  }
  EXPECT_LE(k, static_cast<int>(d.enable_timeout_cycles) + 2);
}

TEST(Cia402Drive, WrongLengthUnknownAndForeignFramesAreCountedAndRejected) {
  DriveRig rig({testDrive(1), testDrive(2)});
  rig.startAndEnable();
  ASSERT_GE(rig.runUntilOperational(300), 0);
  Cia402BusMaster& m = rig.master();
  const DriveStatus before = rig.drive(0).status();
  CanFrame tp = encodeTpdo1(1, Tpdo1{0x0218, 0});
  tp.len = 4;
  EXPECT_EQ(m.dispatch(tp), FrameResult::kWrongLength);
  CanFrame emcy = makeFrame(0x81, {0x10, 0x23});
  EXPECT_EQ(m.dispatch(emcy), FrameResult::kWrongLength);
  CanFrame hb = makeFrame(0x701, {});
  hb.flags = can_flag::kRemote;  // node guarding RTR: not ours to answer
  EXPECT_EQ(m.dispatch(hb), FrameResult::kWrongKind);
  EXPECT_EQ(m.dispatch(makeFrame(0x123, {1})), FrameResult::kNotMine);
  EXPECT_EQ(m.dispatch(encodeTpdo1(9, Tpdo1{0x0218, 0})), FrameResult::kNotMine);  // node 9 not on this bus
  EXPECT_EQ(m.dispatch(canopen::encodeSdoDownloadResponse(1, 0x6060, 0)), FrameResult::kUnexpected);
  EXPECT_EQ(m.dispatch(encodeTpdo2(1, Tpdo2{5})), FrameResult::kUnexpected);  // velocity not mapped
  EXPECT_EQ(m.unknownFrames(), 2u);
  EXPECT_EQ(m.rejectedFrames(), 5u);
  // None of it changed the drive's view.
  EXPECT_EQ(rig.drive(0).status().state, before.state);
  EXPECT_EQ(rig.drive(0).status().faults, 0u);
  EXPECT_EQ(rig.drive(0).status().wrong_length, before.wrong_length + 2);
}

TEST(Cia402Drive, DisableAndQuickStop) {
  DriveRig rig({testDrive(1)});
  rig.startAndEnable();
  ASSERT_GE(rig.runUntilOperational(300), 0);
  rig.drive(0).quickStop();
  rig.step();
  rig.step();
  EXPECT_EQ(rig.drive(0).status().state, DriveState::kQuickStopActive);
  EXPECT_EQ(rig.drive(0).status().faults, 0u);
  rig.drive(0).disable();
  for (int k = 0; k < 4; ++k) rig.step();
  EXPECT_EQ(rig.drive(0).status().state, DriveState::kSwitchOnDisabled);
  rig.drive(0).enable();
  for (int k = 0; k < 5; ++k) rig.step();
  EXPECT_TRUE(rig.drive(0).status().operational());
  EXPECT_EQ(rig.drive(0).status().faults, 0u);
}

TEST(Cia402Drive, RecoversFromDroppedAndDelayedFrames) {
  // 5 % of frames lost and a one-cycle delay: start-up still completes (an SDO answer lost
  // would time out, so drop only after start-up), and running tolerates the losses.
  VirtualFaults delay;
  delay.delay_cycles = 1;
  DriveRig rig({testDrive(1), testDrive(2)}, {}, delay);
  rig.startAndEnable();
  ASSERT_GE(rig.runUntilOperational(400), 0);
  VirtualFaults lossy = delay;
  lossy.drop_rate = 0.05;
  lossy.seed = 42;
  rig.medium().setFaults(lossy);
  for (int k = 0; k < 1000; ++k) rig.step();
  EXPECT_GT(rig.medium().stats().dropped, 0u);
  EXPECT_FALSE(rig.drive(0).status().hasFault(drive_fault::kPdoTimeout));
  EXPECT_FALSE(rig.drive(0).status().hasFault(drive_fault::kHeartbeatTimeout));
}

}  // namespace
}  // namespace ramo::hal
