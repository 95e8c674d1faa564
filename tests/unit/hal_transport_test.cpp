// CanFrame, candump parse/format, error frames, CandumpReplayBus, RecordingBus, VirtualBus.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>
#include <unistd.h>

#include "ramo/hal/candump.hpp"
#include "ramo/hal/candump_replay_bus.hpp"
#include "ramo/hal/error_frame.hpp"
#include "ramo/hal/recording_bus.hpp"
#include "ramo/hal/socketcan_bus.hpp"
#include "ramo/hal/virtual_bus.hpp"

namespace ramo::hal {
namespace {

std::string format(const CandumpRecord& r) {
  char buf[kCandumpMaxLine];
  const std::size_t n = formatCandumpLine(r, buf);
  return std::string(buf, n);
}

TEST(CanFrame, Validity) {
  CanFrame f = makeFrame(0x123, {1, 2, 3});
  EXPECT_TRUE(isValid(f));
  f.id = 0x800;
  EXPECT_FALSE(isValid(f));  // 12 bits on a standard frame
  f.flags = can_flag::kExtended;
  EXPECT_TRUE(isValid(f));
  f.id = 0x20000000;
  EXPECT_FALSE(isValid(f));
  f = makeFrame(0x1, {});
  f.len = 9;
  EXPECT_FALSE(isValid(f));
  f.flags = can_flag::kFd;
  EXPECT_FALSE(isValid(f));  // 9 is not an FD length
  f.len = 12;
  EXPECT_TRUE(isValid(f));
  f.flags = can_flag::kFd | can_flag::kRemote;
  EXPECT_FALSE(isValid(f));
  f = makeFrame(0x1, {});
  f.flags = can_flag::kBitrateSwitch;
  EXPECT_FALSE(isValid(f));  // BRS on a classical frame
  f.flags = can_flag::kError;
  f.len = 8;
  f.id = can_err::kBusOff;
  EXPECT_TRUE(isValid(f));
  f.flags = 0x80;
  EXPECT_FALSE(isValid(f));
}

TEST(Candump, ParsesEveryLineKind) {
  CandumpRecord r;
  ASSERT_EQ(parseCandumpLine("(1436509052.249713) vcan0 044#2A366C2BBA", r), CandumpParseResult::kOk);
  EXPECT_EQ(r.time_us, 1436509052249713);
  EXPECT_EQ(r.ifaceName(), "vcan0");
  EXPECT_EQ(r.frame, makeFrame(0x044, {0x2A, 0x36, 0x6C, 0x2B, 0xBA}));
  EXPECT_EQ(r.direction, 0);

  ASSERT_EQ(parseCandumpLine("(0000000001.000001) can1 12345678#DEADBEEF T", r), CandumpParseResult::kOk);
  EXPECT_TRUE(r.frame.extended());
  EXPECT_EQ(r.frame.id, 0x12345678u);
  EXPECT_EQ(r.frame.len, 4);
  EXPECT_EQ(r.direction, 'T');

  ASSERT_EQ(parseCandumpLine("(1.000000) can0 123#R", r), CandumpParseResult::kOk);
  EXPECT_TRUE(r.frame.remote());
  EXPECT_EQ(r.frame.len, 0);
  ASSERT_EQ(parseCandumpLine("(1.000000) can0 123#R5 R", r), CandumpParseResult::kOk);
  EXPECT_EQ(r.frame.len, 5);
  EXPECT_EQ(r.direction, 'R');

  ASSERT_EQ(parseCandumpLine("(1.000000) can0 20000044#0004000000000000", r), CandumpParseResult::kOk);
  EXPECT_TRUE(r.frame.error());
  EXPECT_EQ(r.frame.id, can_err::kController | can_err::kBusOff);

  ASSERT_EQ(parseCandumpLine("(1.000000) can0 123##311.22.33.44.55.66.77.88.99.AA.BB.CC", r), CandumpParseResult::kOk);
  EXPECT_TRUE(r.frame.fd());
  EXPECT_NE(r.frame.flags & can_flag::kBitrateSwitch, 0);
  EXPECT_NE(r.frame.flags & can_flag::kErrorStateIndicator, 0);
  EXPECT_EQ(r.frame.len, 12);
  EXPECT_EQ(r.frame.data[11], 0xCC);

  ASSERT_EQ(parseCandumpLine("(1.000000) can0 7FF#1122334455667788_C\r\n", r), CandumpParseResult::kOk);
  EXPECT_EQ(r.frame.len, 8);
  ASSERT_EQ(parseCandumpLine("(1.000000) can0 000#", r), CandumpParseResult::kOk);
  EXPECT_EQ(r.frame.len, 0);
  EXPECT_EQ(parseCandumpLine("   ", r), CandumpParseResult::kBlank);
}

TEST(Candump, RejectsMalformedLines) {
  struct Case {
    std::string_view line;
    CandumpParseResult want;
  };
  const Case cases[] = {
      {"1.000000 can0 123#00", CandumpParseResult::kBadTimestamp},
      {"(1.00000) can0 123#00", CandumpParseResult::kBadTimestamp},
      {"(1.0000001) can0 123#00", CandumpParseResult::kBadTimestamp},
      {"(.000001) can0 123#00", CandumpParseResult::kBadTimestamp},
      {"(1.000001)can0 123#00", CandumpParseResult::kBadInterface},
      {"(1.000001) can0", CandumpParseResult::kBadInterface},
      {"(1.000001) averyveryverylongname 123#00", CandumpParseResult::kBadInterface},
      {std::string_view("(1.000001) ca\0n0 123#00", 23), CandumpParseResult::kBadInterface},
      {"(1.000001) can0 12#00", CandumpParseResult::kBadId},
      {"(1.000001) can0 1234#00", CandumpParseResult::kBadId},
      {"(1.000001) can0 123456789#00", CandumpParseResult::kBadId},
      {"(1.000001) can0 800#00", CandumpParseResult::kBadId},
      {"(1.000001) can0 G23#00", CandumpParseResult::kBadId},
      {"(1.000001) can0 123", CandumpParseResult::kBadSeparator},
      {"(1.000001) can0 123:00", CandumpParseResult::kBadSeparator},
      {"(1.000001) can0 123#0", CandumpParseResult::kBadData},
      {"(1.000001) can0 123#0G", CandumpParseResult::kBadData},
      {"(1.000001) can0 123#R9", CandumpParseResult::kBadData},
      {"(1.000001) can0 123##X00", CandumpParseResult::kBadData},
      {"(1.000001) can0 123#001122334455667788", CandumpParseResult::kBadLength},
      {"(1.000001) can0 123##0001122334455667788", CandumpParseResult::kBadLength},
      {"(1.000001) can0 20000004#00", CandumpParseResult::kBadLength},
      {"(1.000001) can0 123#00 X", CandumpParseResult::kTrailingGarbage},
      {"(1.000001) can0 123#00 R extra", CandumpParseResult::kTrailingGarbage},
  };
  for (const Case& c : cases) {
    CandumpRecord r;
    EXPECT_EQ(parseCandumpLine(c.line, r), c.want) << c.line;
  }
}

TEST(Candump, FormatRoundTrips) {
  const char* lines[] = {
      "(1700000000.000100) can0 181#3702A0860100",
      "(0000000012.345678) can3 12345678#R",
      "(0000000012.345678) can3 7FF#R8",
      "(0000000012.345678) can3 20000040#0000000000000000",
      "(0000000012.345678) can3 123##1001122334455667788990011",
      "(0000000012.345678) can3 080# T",
      "(0000000012.345678) can3 000#0101 R",
  };
  for (const char* l : lines) {
    CandumpRecord r;
    ASSERT_EQ(parseCandumpLine(l, r), CandumpParseResult::kOk) << l;
    EXPECT_EQ(format(r), l);
  }
  CandumpRecord r;
  ASSERT_EQ(parseCandumpLine(lines[0], r), CandumpParseResult::kOk);
  char small[10];
  EXPECT_EQ(formatCandumpLine(r, small), 0u);  // too short: nothing claimed written
}

TEST(ErrorFrames, DecodeIntoStateAndCounters) {
  BusState s = BusState::kErrorActive;
  BusCounters c;
  CanFrame e;
  e.flags = can_flag::kError;
  e.len = 8;
  e.id = can_err::kController | can_err::kCounters;
  e.data[1] = can_err::kCtrlRxWarning;
  e.data[6] = 97;
  e.data[7] = 12;
  applyErrorFrame(e, s, c);
  EXPECT_EQ(s, BusState::kErrorWarning);
  EXPECT_EQ(c.error_warning_events, 1u);
  EXPECT_EQ(c.tx_error_counter, 97);
  e.data[1] = can_err::kCtrlTxPassive;
  applyErrorFrame(e, s, c);
  EXPECT_EQ(s, BusState::kErrorPassive);
  e.id = can_err::kBusOff;
  e.data[1] = 0;
  applyErrorFrame(e, s, c);
  EXPECT_EQ(s, BusState::kBusOff);
  EXPECT_EQ(c.bus_off_events, 1u);
  e.id = can_err::kController;
  e.data[1] = can_err::kCtrlRxOverflow;
  applyErrorFrame(e, s, c);
  EXPECT_EQ(s, BusState::kBusOff);  // an overflow report does not end bus-off
  EXPECT_EQ(c.rx_overflow, 1u);
  e.id = can_err::kRestarted;
  applyErrorFrame(e, s, c);
  EXPECT_EQ(s, BusState::kErrorActive);
  EXPECT_EQ(c.restarts, 1u);
  e.id = can_err::kProtocol | can_err::kNoAck | can_err::kLostArbitration | can_err::kTxTimeout | can_err::kTransceiver;
  applyErrorFrame(e, s, c);
  EXPECT_EQ(c.protocol_errors, 1u);
  EXPECT_EQ(c.no_ack, 1u);
  EXPECT_EQ(c.lost_arbitration, 1u);
  EXPECT_EQ(c.tx_timeouts, 1u);
  EXPECT_EQ(c.transceiver_errors, 1u);
  EXPECT_EQ(c.error_frames, 6u);
  EXPECT_EQ(c.controller_problems, 3u);
}

TEST(CandumpReplay, DeliversFramesWhenDueAndReportsMalformedLines) {
  const std::string log =
      "(1000.000000) can0 080#\n"
      "(1000.000000) can0 181#3702A0860100\n"
      "garbage line\n"
      "\n"
      "(1000.001000) can1 181#0000\n"
      "(1000.001000) can0 123#R\n"
      "(1000.002500) can0 20000040#0000000000000000\n"
      "(1000.003000) can0 12X#00\n"
      "(1000.003000) can0 1FFFFFFF#AA T\n";
  CandumpReplayOptions o;
  o.interface = "can0";
  CandumpReplayBus bus(log, o);
  EXPECT_EQ(bus.name(), "can0");
  EXPECT_EQ(bus.size(), 5u);
  ASSERT_EQ(bus.malformedLines(), 2u);
  EXPECT_EQ(bus.issues()[0].line, 3u);
  EXPECT_EQ(bus.issues()[0].result, CandumpParseResult::kBadTimestamp);
  EXPECT_EQ(bus.issues()[1].line, 8u);
  EXPECT_EQ(bus.issues()[1].result, CandumpParseResult::kBadId);
  EXPECT_EQ(bus.linesRead(), 9u);
  EXPECT_EQ(bus.durationUs(), 3000);

  CanFrame f;
  ASSERT_EQ(bus.receive(f), ReceiveResult::kOk);
  EXPECT_EQ(f.id, 0x080u);
  ASSERT_EQ(bus.receive(f), ReceiveResult::kOk);
  EXPECT_EQ(f.id, 0x181u);
  EXPECT_EQ(bus.receive(f), ReceiveResult::kEmpty);  // t = 0: the rest is not due
  bus.advanceTo(999);
  EXPECT_EQ(bus.receive(f), ReceiveResult::kEmpty);
  bus.advanceTo(1000);
  ASSERT_EQ(bus.receive(f), ReceiveResult::kOk);
  EXPECT_TRUE(f.remote());
  bus.advanceTo(3000);
  EXPECT_EQ(bus.state(), BusState::kErrorActive);
  ASSERT_EQ(bus.receive(f), ReceiveResult::kOk);  // the error frame is consumed on the way
  EXPECT_EQ(bus.state(), BusState::kBusOff);
  EXPECT_EQ(f.id, 0x1FFFFFFFu);
  EXPECT_TRUE(bus.finished());
  EXPECT_EQ(bus.counters().rx_frames, 4u);
  EXPECT_EQ(bus.counters().error_frames, 1u);

  CandumpReplayOptions rx_only = o;
  rx_only.skip_tx_lines = true;
  EXPECT_EQ(CandumpReplayBus(log, rx_only).size(), 4u);
}

// Regression: the time base used to be the first *selected* record, so with skip_tx_lines
// (a log recorded with direction suffixes whose first lines are our own NMT commands)
// every received frame came early by the skipped lead - a boot-up before the reset.
TEST(CandumpReplay, SkipTxLinesKeepsTheLogTimeBase) {
  const std::string log =
      "(1000.000000) can0 000#8201 T\n"
      "(1000.000000) can0 080# T\n"
      "(1000.002000) can0 701#00 R\n"
      "(1000.003000) can0 601#2B17100014000000 T\n"
      "(1000.005000) can0 581#6017100000000000 R\n";
  CandumpReplayOptions rx_only;
  rx_only.skip_tx_lines = true;
  CandumpReplayBus bus(log, rx_only);
  ASSERT_EQ(bus.size(), 2u);
  EXPECT_EQ(bus.durationUs(), 5000);
  CanFrame f;
  EXPECT_EQ(bus.receive(f), ReceiveResult::kEmpty);  // t = 0: only our own frames were on the bus
  bus.advanceTo(1999);
  EXPECT_EQ(bus.receive(f), ReceiveResult::kEmpty);
  bus.advanceTo(2000);
  ASSERT_EQ(bus.receive(f), ReceiveResult::kOk);
  EXPECT_EQ(f.id, 0x701u);
  bus.advanceTo(4999);
  EXPECT_EQ(bus.receive(f), ReceiveResult::kEmpty);  // the SDO answer not before its request + 2 ms
  bus.advanceTo(5000);
  ASSERT_EQ(bus.receive(f), ReceiveResult::kOk);
  EXPECT_EQ(f.id, 0x581u);
  EXPECT_TRUE(bus.finished());

  // Every received frame is due at the same time as in the unfiltered playback.
  CandumpReplayBus all(log);
  CandumpReplayBus rx(log, rx_only);
  for (std::int64_t t = 0; t <= 6000; t += 500) {
    all.advanceTo(t);
    rx.advanceTo(t);
    std::vector<std::uint32_t> want, got;
    while (all.receive(f) == ReceiveResult::kOk) {
      if (all.lastRecord()->direction != 'T') want.push_back(f.id);
    }
    while (rx.receive(f) == ReceiveResult::kOk) got.push_back(f.id);
    EXPECT_EQ(got, want) << "t = " << t << " us";
  }
}

TEST(CandumpReplay, InterfaceFilterKeepsTheLogTimeBase) {
  const std::string log =
      "(1000.000000) can0 080#\n"
      "(1000.003000) can1 181#0000\n"
      "(1000.004000) can0 182#0000\n";
  CandumpReplayOptions o;
  o.interface = "can1";
  CandumpReplayBus bus(log, o);
  ASSERT_EQ(bus.size(), 1u);
  EXPECT_EQ(bus.durationUs(), 3000);
  CanFrame f;
  bus.advanceTo(2999);
  EXPECT_EQ(bus.receive(f), ReceiveResult::kEmpty);  // can1 is 3 ms behind can0's first frame
  bus.advanceTo(3000);
  ASSERT_EQ(bus.receive(f), ReceiveResult::kOk);
  EXPECT_EQ(f.id, 0x181u);
}

TEST(CandumpReplay, MissingFileIsReported) {
  std::string err;
  EXPECT_EQ(CandumpReplayBus::open("/nonexistent/x.log", {}, err), nullptr);
  EXPECT_NE(err.find("/nonexistent/x.log"), std::string::npos);
}

// Issue 19: what is wrong with a log is counted, with the first line, for the replay's
// diagnostics (firmware/replay.hpp): time going backwards, a last line cut short, binary.
TEST(CandumpReplay, CountsTimeGoingBackwardsATruncatedLastLineAndBinaryBytes) {
  const std::string log = "(1.000000) can0 123#00\n(0.500000) can0 123#01\n(2.000000) can0 123#02\n(0.1) can0 123#0";
  CandumpReplayBus bus(log);
  EXPECT_EQ(bus.size(), 3u);
  EXPECT_EQ(bus.timeBackwards(), 1u);
  EXPECT_EQ(bus.firstTimeBackwardsLine(), 2u);
  EXPECT_TRUE(bus.truncated());
  EXPECT_EQ(bus.malformedLines(), 1u);
  EXPECT_EQ(bus.binaryBytes(), 0u);
  const std::string bin("(1.000000) can0 123#00\n\x01\xff\xfe\n(2.000000) can0 123#01\n", 50);
  CandumpReplayBus b2(bin);
  EXPECT_EQ(b2.binaryBytes(), 3u);
  EXPECT_FALSE(b2.truncated());
  std::string err;
  EXPECT_EQ(CandumpReplayBus::open("/tmp", {}, err), nullptr);  // a directory: refused, not read
  EXPECT_NE(err.find("not a regular file"), std::string::npos) << err;
}

TEST(VirtualBus, DeliversToOtherNodesInOrder) {
  VirtualMedium m;
  VirtualBus& a = m.attach("a");
  VirtualBus& b = m.attach("b");
  VirtualBus& c = m.attach("c");
  ASSERT_EQ(a.send(makeFrame(1, {1})), SendResult::kOk);
  ASSERT_EQ(a.send(makeFrame(2, {2})), SendResult::kOk);
  CanFrame f;
  EXPECT_EQ(a.receive(f), ReceiveResult::kEmpty);  // no loopback to the sender
  for (VirtualBus* n : {&b, &c}) {
    ASSERT_EQ(n->receive(f), ReceiveResult::kOk);
    EXPECT_EQ(f.id, 1u);
    ASSERT_EQ(n->receive(f), ReceiveResult::kOk);
    EXPECT_EQ(f.id, 2u);
    EXPECT_EQ(n->receive(f), ReceiveResult::kEmpty);
  }
  CanFrame bad = makeFrame(0x900, {});
  EXPECT_EQ(a.send(bad), SendResult::kInvalidFrame);
  EXPECT_EQ(a.counters().tx_rejected, 1u);
  EXPECT_EQ(a.counters().tx_frames, 2u);
}

TEST(VirtualBus, FaultInjectionIsDeterministic) {
  auto run = [](std::uint64_t seed) {
    VirtualFaults faults;
    faults.drop_rate = 0.2;
    faults.corrupt_rate = 0.1;
    faults.seed = seed;
    VirtualMedium m(faults, 20000);
    VirtualBus& a = m.attach("a");
    VirtualBus& b = m.attach("b");
    for (int i = 0; i < 10000; ++i) {
      if (a.send(makeFrame(0x10, {static_cast<std::uint8_t>(i & 0xFF), 0})) != SendResult::kOk) std::abort();
    }
    std::string got;
    CanFrame f;
    while (b.receive(f) == ReceiveResult::kOk) got.push_back(static_cast<char>(f.data[0] ^ f.data[1]));
    return std::make_tuple(m.stats().dropped, m.stats().corrupted, got);
  };
  const auto r1 = run(7), r2 = run(7), r3 = run(8);
  EXPECT_EQ(r1, r2);
  EXPECT_NE(std::get<2>(r1), std::get<2>(r3));
  EXPECT_NEAR(static_cast<double>(std::get<0>(r1)), 2000.0, 150.0);
  EXPECT_NEAR(static_cast<double>(std::get<1>(r1)), 800.0, 100.0);  // 10 % of the 8000 delivered
  EXPECT_EQ(std::get<2>(r1).size(), 10000u - std::get<0>(r1));
}

TEST(VirtualBus, DelayBusOffAndOverflow) {
  VirtualFaults faults;
  faults.delay_cycles = 3;
  VirtualMedium m(faults, 4);
  VirtualBus& a = m.attach("a");
  VirtualBus& b = m.attach("b");
  ASSERT_EQ(a.send(makeFrame(1, {})), SendResult::kOk);
  CanFrame f;
  for (int k = 0; k < 2; ++k) {
    m.tick();
    EXPECT_EQ(b.receive(f), ReceiveResult::kEmpty) << k;
  }
  m.tick();
  EXPECT_EQ(b.receive(f), ReceiveResult::kOk);

  m.setFaults({});
  for (int i = 0; i < 6; ++i) ASSERT_EQ(a.send(makeFrame(2, {})), SendResult::kOk);
  EXPECT_EQ(b.pending(), 4u);
  EXPECT_EQ(b.counters().rx_overflow, 2u);

  a.forceState(BusState::kBusOff);
  EXPECT_EQ(a.state(), BusState::kBusOff);
  EXPECT_EQ(a.send(makeFrame(3, {})), SendResult::kBusOff);
  EXPECT_EQ(a.counters().bus_off_events, 1u);
  a.forceState(BusState::kErrorActive);
  EXPECT_EQ(a.counters().restarts, 1u);
  EXPECT_EQ(a.send(makeFrame(3, {})), SendResult::kOk);
}

// --- RecordingBus and the tools that must read its output -------------------------------

std::string tempPath(const char* name) {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir != nullptr ? dir : "/tmp") + "/ramo_hal_" + std::to_string(::getpid()) + "_" + name;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool haveTool(const char* path) { return std::ifstream(path).good(); }

std::string recordSample(const std::string& path, bool suffix) {
  VirtualMedium m;
  VirtualBus& a = m.attach("a");
  VirtualBus& b = m.attach("b");
  {
    CandumpWriter w(path);
    RecordingOptions o;
    o.interface = "can0";
    o.direction_suffix = suffix;
    RecordingBus rec(a, w, o);
    rec.advanceTo(0);
    EXPECT_EQ(rec.send(makeFrame(0x080, {})), SendResult::kOk);
    rec.advanceTo(1000);
    EXPECT_EQ(rec.send(makeFrame(0x201, {0x0F, 0, 0x10, 0x20, 0x30, 0x40})), SendResult::kOk);
    CanFrame ext = makeFrame(0x1ABCDEF0, {1, 2});
    ext.flags = can_flag::kExtended;
    EXPECT_EQ(rec.send(ext), SendResult::kOk);
    CanFrame rtr = makeFrame(0x701, {});
    rtr.flags = can_flag::kRemote;
    rtr.len = 1;
    EXPECT_EQ(rec.send(rtr), SendResult::kOk);
    EXPECT_EQ(rec.send(makeFrame(0x900, {})), SendResult::kInvalidFrame);  // not recorded
    EXPECT_EQ(b.send(makeFrame(0x181, {0x37, 0x02, 1, 0, 0, 0})), SendResult::kOk);
    rec.advanceTo(2000);
    CanFrame f;
    EXPECT_EQ(rec.receive(f), ReceiveResult::kOk);
    EXPECT_EQ(w.linesWritten(), 5u);
  }
  return slurp(path);
}

TEST(RecordingBus, WritesCandumpLines) {
  const std::string path = tempPath("rec.log");
  const std::string text = recordSample(path, false);
  EXPECT_EQ(text,
            "(1700000000.000000) can0 080#\n"
            "(1700000000.001000) can0 201#0F0010203040\n"
            "(1700000000.001000) can0 1ABCDEF0#0102\n"
            "(1700000000.001000) can0 701#R1\n"
            "(1700000000.002000) can0 181#370201000000\n");
  const std::string with_dir = recordSample(path, true);
  EXPECT_NE(with_dir.find("080# T\n"), std::string::npos);
  EXPECT_NE(with_dir.find("181#370201000000 R\n"), std::string::npos);
  CandumpReplayBus back(with_dir);
  EXPECT_EQ(back.size(), 5u);
  EXPECT_EQ(back.malformedLines(), 0u);
  std::remove(path.c_str());
}

TEST(RecordingBus, MemoryBufferFullDropsAndCounts) {
  CandumpWriter w(static_cast<std::FILE*>(nullptr), 200);
  VirtualMedium m;
  VirtualBus& a = m.attach("a");
  RecordingBus rec(a, w);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(rec.send(makeFrame(0x100, {1, 2, 3})), SendResult::kOk);
  EXPECT_GT(w.linesDropped(), 0u);
  EXPECT_EQ(w.linesWritten() + w.linesDropped(), 10u);
  EXPECT_EQ(CandumpReplayBus(w.text()).size(), w.linesWritten());
}

TEST(RecordingBus, Log2ascAcceptsTheOutput) {
  if (!haveTool("/usr/bin/log2asc")) GTEST_SKIP() << "can-utils log2asc not installed (/usr/bin/log2asc)";
  const std::string log = tempPath("l2a.log"), asc = tempPath("l2a.asc");
  static_cast<void>(recordSample(log, false));
  const std::string cmd = "/usr/bin/log2asc -I " + log + " -O " + asc + " can0 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const std::string out = slurp(asc);
  EXPECT_NE(out.find("201"), std::string::npos) << out;
  EXPECT_NE(out.find("1ABCDEF0x"), std::string::npos) << out;  // extended ids end in x
  EXPECT_NE(out.find("0F 00 10 20 30 40"), std::string::npos) << out;
  std::remove(log.c_str());
  std::remove(asc.c_str());
}

TEST(RecordingBus, CanplayerAcceptsTheOutput) {
  if (!haveTool("/usr/bin/canplayer")) GTEST_SKIP() << "can-utils canplayer not installed (/usr/bin/canplayer)";
  // canplayer opens its CAN sockets before it reads a line, so it needs AF_CAN and vcan0.
  std::string reason;
  if (!SocketCanBus::available(reason)) GTEST_SKIP() << reason;
  if (!std::ifstream("/sys/class/net/vcan0").good()) GTEST_SKIP() << "no vcan0 interface (ip link add vcan0 type vcan)";
  const std::string log = tempPath("cp.log");
  static_cast<void>(recordSample(log, true));
  const std::string cmd = "/usr/bin/canplayer -t -g 0 -I " + log + " vcan0=can0 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;  // exits 1 on "Incorrect line format"
  std::remove(log.c_str());
}

TEST(RecordingBus, PythonCanReadsTheOutput) {
  if (std::system("/usr/bin/python3 -c 'import can' > /dev/null 2>&1") != 0) {
    GTEST_SKIP() << "python-can not installed (Debian package python3-can)";
  }
  const std::string log = tempPath("py.log");
  static_cast<void>(recordSample(log, true));
  const std::string cmd = "/usr/bin/python3 -c \"import can,sys; m=list(can.CanutilsLogReader(sys.argv[1])); "
                          "assert len(m)==5, m; assert m[1].arbitration_id==0x201 and bytes(m[1].data)==bytes.fromhex('0F0010203040'); "
                          "assert m[2].is_extended_id and m[3].is_remote_frame and m[4].is_rx and not m[0].is_rx\" " + log;
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::remove(log.c_str());
}

}  // namespace
}  // namespace ramo::hal

namespace ramo::hal {
namespace {

TEST(SocketCan, ClosedBusReportsClosed) {
  SocketCanBus b;
  CanFrame f = makeFrame(0x1, {});
  EXPECT_FALSE(b.isOpen());
  EXPECT_EQ(b.send(f), SendResult::kClosed);
  EXPECT_EQ(b.receive(f), ReceiveResult::kClosed);
  EXPECT_EQ(b.counters().tx_rejected, 1u);
}

TEST(SocketCan, OpenReportsWhyItCannot) {
  std::string reason;
  SocketCanBus b;
  if (!SocketCanBus::available(reason)) {
    // This is the path on a kernel without AF_CAN: open fails cleanly with the errno.
    EXPECT_EQ(b.open("vcan0"), SocketCanOpenResult::kNoAfCan);
    EXPECT_NE(b.errnoValue(), 0);
    EXPECT_FALSE(b.isOpen());
    GTEST_SKIP() << reason;
  }
  EXPECT_EQ(b.open("ramo_no_such_if"), SocketCanOpenResult::kNoInterface);
  EXPECT_EQ(b.open(""), SocketCanOpenResult::kNoInterface);
  EXPECT_EQ(b.open("a_name_longer_than_ifnamsiz"), SocketCanOpenResult::kNoInterface);
}

TEST(SocketCan, VcanRoundTripWithErrorFramesOn) {
  std::string reason;
  if (!SocketCanBus::available(reason)) GTEST_SKIP() << reason;
  SocketCanBus a, b;
  if (a.open("vcan0") != SocketCanOpenResult::kOk || b.open("vcan0") != SocketCanOpenResult::kOk) {
    GTEST_SKIP() << "no vcan0 (ip link add dev vcan0 type vcan && ip link set vcan0 up)";
  }
  ASSERT_EQ(a.send(makeFrame(0x181, {1, 2, 3})), SendResult::kOk);
  CanFrame f;
  ReceiveResult r = ReceiveResult::kEmpty;
  for (int i = 0; i < 1000 && r != ReceiveResult::kOk; ++i) r = b.receive(f);
  ASSERT_EQ(r, ReceiveResult::kOk);
  EXPECT_EQ(f, makeFrame(0x181, {1, 2, 3}));
  CanFrame fd = makeFrame(0x100, {});
  fd.flags = can_flag::kFd;
  fd.len = 12;
  EXPECT_EQ(a.send(fd), SendResult::kInvalidFrame);  // FD not enabled on this socket
}

}  // namespace
}  // namespace ramo::hal
