// The CanBus contract, one typed suite run against every transport: VirtualBus,
// RecordingBus over VirtualBus, CandumpReplayBus (receive side; its send accepts and
// discards), SocketCanBus on vcan0 (skipped with the reason when there is no AF_CAN or no
// vcan0).
#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "ramo/hal/candump_replay_bus.hpp"
#include "ramo/hal/recording_bus.hpp"
#include "ramo/hal/socketcan_bus.hpp"
#include "ramo/hal/virtual_bus.hpp"

namespace ramo::hal {
namespace {

/// What a transport's harness provides to the suite.
class Harness {
 public:
  virtual ~Harness() = default;
  /// Empty when the transport can run here, else why not.
  virtual std::string skipReason() { return {}; }
  virtual CanBus& bus() = 0;
  /// Makes `frames` pending for bus().receive(), in order (called before bus() is first used).
  virtual void inject(const std::vector<CanFrame>& frames) = 0;
  /// Whether frames the bus sends can be seen on the medium.
  virtual bool observable() const { return true; }
  /// Next frame bus() sent, as seen by another node.
  virtual bool observe(CanFrame& f) = 0;
};

class VirtualHarness : public Harness {
 public:
  CanBus& bus() override { return dut_; }
  void inject(const std::vector<CanFrame>& frames) override {
    for (const CanFrame& f : frames) {
      if (peer_.send(f) != SendResult::kOk) ADD_FAILURE() << "peer send";
    }
  }
  bool observe(CanFrame& f) override { return peer_.receive(f) == ReceiveResult::kOk; }

 protected:
  VirtualMedium medium_;
  VirtualBus& dut_ = medium_.attach("vcan-dut");
  VirtualBus& peer_ = medium_.attach("vcan-peer");
};

class RecordingHarness : public VirtualHarness {
 public:
  RecordingHarness() : writer_(static_cast<std::FILE*>(nullptr), 1 << 20), rec_(dut_, writer_, {}) {}
  ~RecordingHarness() override {
    // Whatever went through the recorder must read back as the same frames.
    CandumpReplayBus back(writer_.text());
    EXPECT_EQ(back.malformedLines(), 0u);
    EXPECT_EQ(back.size(), writer_.linesWritten());
  }
  CanBus& bus() override { return rec_; }

 private:
  CandumpWriter writer_;
  RecordingBus rec_;
};

class ReplayHarness : public Harness {
 public:
  CanBus& bus() override {
    if (!bus_) bus_ = std::make_unique<CandumpReplayBus>(text_);
    return *bus_;
  }
  void inject(const std::vector<CanFrame>& frames) override {
    CandumpRecord r;
    r.setIface("can0");
    char buf[kCandumpMaxLine];
    for (const CanFrame& f : frames) {
      r.frame = f;
      text_.append(buf, formatCandumpLine(r, buf));
      text_ += '\n';
    }
  }
  bool observable() const override { return false; }
  bool observe(CanFrame&) override { return false; }

 private:
  std::string text_;
  std::unique_ptr<CandumpReplayBus> bus_;
};

class SocketCanHarness : public Harness {
 public:
  std::string skipReason() override {
    std::string reason;
    if (!SocketCanBus::available(reason)) return reason;
    if (dut_.open("vcan0") != SocketCanOpenResult::kOk || peer_.open("vcan0") != SocketCanOpenResult::kOk) {
      return "cannot open vcan0 (ip link add dev vcan0 type vcan && ip link set vcan0 up)";
    }
    return {};
  }
  CanBus& bus() override { return dut_; }
  void inject(const std::vector<CanFrame>& frames) override {
    for (const CanFrame& f : frames) {
      if (peer_.send(f) != SendResult::kOk) ADD_FAILURE() << "peer send";
    }
  }
  bool observe(CanFrame& f) override {
    for (int i = 0; i < 1000; ++i) {  // vcan delivers synchronously; a bounded retry is plenty
      if (peer_.receive(f) == ReceiveResult::kOk) return true;
    }
    return false;
  }

 private:
  SocketCanBus dut_, peer_;
};

std::vector<CanFrame> sampleFrames() {
  std::vector<CanFrame> v;
  for (std::uint8_t n = 0; n <= 8; ++n) {
    CanFrame f;
    f.id = 0x100u + n;
    f.len = n;
    for (std::uint8_t i = 0; i < n; ++i) f.data[i] = static_cast<std::uint8_t>(0xA0u + i * 7u + n);
    v.push_back(f);
  }
  CanFrame ext = makeFrame(0x1ABCDE01, {0xDE, 0xAD});
  ext.flags = can_flag::kExtended;
  v.push_back(ext);
  CanFrame rtr;
  rtr.id = 0x701;
  rtr.flags = can_flag::kRemote;
  rtr.len = 1;
  v.push_back(rtr);
  v.push_back(makeFrame(0x7FF, {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF}));
  v.push_back(makeFrame(0x000, {0x01, 0x00}));
  return v;
}

template <class H>
class CanBusContract : public ::testing::Test {
 protected:
  void SetUp() override {
    h_ = std::make_unique<H>();
    const std::string reason = h_->skipReason();
    if (!reason.empty()) GTEST_SKIP() << reason;
  }
  std::unique_ptr<H> h_;
};

using Transports = ::testing::Types<VirtualHarness, RecordingHarness, ReplayHarness, SocketCanHarness>;
class TransportNames {
 public:
  template <class T>
  static std::string GetName(int) {
    if (std::is_same_v<T, VirtualHarness>) return "VirtualBus";
    if (std::is_same_v<T, RecordingHarness>) return "RecordingBusOverVirtualBus";
    if (std::is_same_v<T, ReplayHarness>) return "CandumpReplayBus";
    return "SocketCanBusOnVcan0";
  }
};
TYPED_TEST_SUITE(CanBusContract, Transports, TransportNames);

TYPED_TEST(CanBusContract, StartsErrorActiveWithZeroCountersAndAName) {
  CanBus& b = this->h_->bus();
  EXPECT_EQ(b.state(), BusState::kErrorActive);
  EXPECT_EQ(b.counters().tx_frames, 0u);
  EXPECT_EQ(b.counters().rx_frames, 0u);
  EXPECT_EQ(b.counters().error_frames, 0u);
  EXPECT_FALSE(b.name().empty());
}

TYPED_TEST(CanBusContract, EmptyReceiveReturnsEmptyAndLeavesTheFrame) {
  CanBus& b = this->h_->bus();
  CanFrame f = makeFrame(0x42, {1, 2, 3});
  const CanFrame before = f;
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(b.receive(f), ReceiveResult::kEmpty);  // never blocks
  EXPECT_EQ(f, before);
  EXPECT_EQ(b.counters().rx_frames, 0u);
}

TYPED_TEST(CanBusContract, ReceivesFramesInOrderBitExact) {
  const std::vector<CanFrame> frames = sampleFrames();
  this->h_->inject(frames);
  CanBus& b = this->h_->bus();
  b.advanceTo(0);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    CanFrame f;
    ASSERT_EQ(b.receive(f), ReceiveResult::kOk) << i;
    EXPECT_EQ(f, frames[i]) << i;
  }
  CanFrame f;
  EXPECT_EQ(b.receive(f), ReceiveResult::kEmpty);
  EXPECT_EQ(b.counters().rx_frames, frames.size());
}

TYPED_TEST(CanBusContract, SendsValidFramesAndCountsThem) {
  CanBus& b = this->h_->bus();
  const std::vector<CanFrame> frames = sampleFrames();
  for (const CanFrame& f : frames) ASSERT_EQ(b.send(f), SendResult::kOk);
  EXPECT_EQ(b.counters().tx_frames, frames.size());
  if (!this->h_->observable()) return;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    CanFrame f;
    ASSERT_TRUE(this->h_->observe(f)) << i;
    EXPECT_EQ(f, frames[i]) << i;
  }
  CanFrame f;
  EXPECT_FALSE(this->h_->observe(f));
  // A sender does not receive its own frames.
  EXPECT_EQ(b.receive(f), ReceiveResult::kEmpty);
}

TYPED_TEST(CanBusContract, RejectsInvalidAndErrorFramesWithoutSending) {
  CanBus& b = this->h_->bus();
  std::vector<CanFrame> bad;
  bad.push_back(makeFrame(0x800, {}));  // 12-bit id on a standard frame
  CanFrame longf = makeFrame(0x100, {});
  longf.len = 9;
  bad.push_back(longf);
  CanFrame rtrfd = makeFrame(0x100, {});
  rtrfd.flags = can_flag::kFd | can_flag::kRemote;
  bad.push_back(rtrfd);
  CanFrame ext = makeFrame(0x100, {});
  ext.flags = can_flag::kExtended;
  ext.id = 0x3FFFFFFF;
  bad.push_back(ext);
  CanFrame err = makeFrame(0x100, {0, 0, 0, 0, 0, 0, 0, 0});
  err.flags = can_flag::kError;
  err.id = 0x40;
  bad.push_back(err);
  for (const CanFrame& f : bad) EXPECT_EQ(b.send(f), SendResult::kInvalidFrame) << std::hex << f.id;
  EXPECT_EQ(b.counters().tx_frames, 0u);
  EXPECT_EQ(b.counters().tx_rejected, bad.size());
  CanFrame f;
  if (this->h_->observable()) {
    EXPECT_FALSE(this->h_->observe(f));
  }
}

TYPED_TEST(CanBusContract, AdvancingTheClockLosesNothing) {
  const std::vector<CanFrame> frames = sampleFrames();
  this->h_->inject(frames);
  CanBus& b = this->h_->bus();
  b.advanceTo(1'000'000);
  std::size_t n = 0;
  CanFrame f;
  while (b.receive(f) == ReceiveResult::kOk) ++n;
  EXPECT_EQ(n, frames.size());
  b.advanceTo(2'000'000);
  EXPECT_EQ(b.receive(f), ReceiveResult::kEmpty);
}

}  // namespace
}  // namespace ramo::hal
