// Skin frame codec and decoder: staleness, range, duplicates, CRC, unknown cells.
#include <gtest/gtest.h>

#include "ramo/hal/bus_load.hpp"
#include "ramo/hal/skin.hpp"

namespace ramo::hal {
namespace {

TEST(SkinFrame, RoundTripAndLayout) {
  const CanFrame f = encodeSkinFrame(SkinSample{5, 0x0123, skin_status::kSaturated, 200});
  EXPECT_EQ(f.id, 0x105u);
  ASSERT_EQ(f.len, 6);
  EXPECT_EQ(f.data[0], 5);
  EXPECT_EQ(f.data[1], 0x23);
  EXPECT_EQ(f.data[2], 0x01);
  EXPECT_EQ(f.data[3], skin_status::kSaturated);
  EXPECT_EQ(f.data[4], 200);
  SkinSample s;
  ASSERT_EQ(decodeSkinFrame(f, s), SkinDecodeResult::kOk);
  EXPECT_EQ(s.distance_mm, 0x0123);
  EXPECT_EQ(s.sequence, 200);
  // CRC-8/SAE-J1850 check value of "123456789" is 0x4B.
  const std::uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(skinCrc8(check, 9), 0x4B);
}

TEST(SkinFrame, Rejections) {
  SkinSample s;
  CanFrame f = encodeSkinFrame(SkinSample{5, 300, 0, 1});
  CanFrame bad = f;
  bad.data[2] ^= 0x01;
  EXPECT_EQ(decodeSkinFrame(bad, s), SkinDecodeResult::kBadCrc);
  bad = f;
  bad.len = 5;
  EXPECT_EQ(decodeSkinFrame(bad, s), SkinDecodeResult::kWrongLength);
  bad = f;
  bad.flags = can_flag::kRemote;
  EXPECT_EQ(decodeSkinFrame(bad, s), SkinDecodeResult::kWrongKind);
  bad = f;
  bad.id = 0x106;  // payload says cell 5
  EXPECT_EQ(decodeSkinFrame(bad, s), SkinDecodeResult::kIdMismatch);
  EXPECT_EQ(decodeSkinFrame(makeFrame(0x181, {1, 2, 3, 4, 5, 6}), s), SkinDecodeResult::kNotSkin);
  EXPECT_EQ(decodeSkinFrame(makeFrame(0x100, {1, 2, 3, 4, 5, 6}), s), SkinDecodeResult::kNotSkin);
}

TEST(SkinDecoder, FlagsStaleOutOfRangeAndNeverReceived) {
  SkinConfig c;
  c.first_cell_id = 1;
  c.cells = 4;
  c.min_mm = 20;
  c.max_mm = 800;
  c.stale_cycles = 15;
  SkinDecoder dec(c);
  SkinEncoder enc;
  EXPECT_EQ(dec.cell(0, 0).flags, skin_flag::kNeverReceived);
  EXPECT_FALSE(dec.cell(0, 0).valid());
  ASSERT_EQ(dec.onFrame(enc.encode(1, 250), 100), SkinDecodeResult::kOk);
  SkinCellReading r = dec.cell(0, 100);
  EXPECT_TRUE(r.valid());
  EXPECT_DOUBLE_EQ(r.distance_m, 0.25);
  EXPECT_TRUE(dec.cell(0, 115).valid());
  r = dec.cell(0, 116);  // 16 cycles old: stale, flagged, not valid
  EXPECT_FALSE(r.valid());
  EXPECT_NE(r.flags & skin_flag::kStale, 0);
  EXPECT_EQ(r.age_cycles, 16u);

  ASSERT_EQ(dec.onFrame(enc.encode(2, 10), 100), SkinDecodeResult::kOk);
  EXPECT_EQ(dec.cell(1, 100).flags, skin_flag::kOutOfRange);
  ASSERT_EQ(dec.onFrame(enc.encode(3, 801), 100), SkinDecodeResult::kOk);
  EXPECT_EQ(dec.cell(2, 100).flags, skin_flag::kOutOfRange);
  ASSERT_EQ(dec.onFrame(enc.encode(4, 500, skin_status::kSensorFault), 100), SkinDecodeResult::kOk);
  EXPECT_EQ(dec.cell(3, 100).flags, skin_flag::kSensorFault);
  ASSERT_EQ(dec.onFrame(enc.encode(4, kSkinNoTarget, skin_status::kNoTarget), 101), SkinDecodeResult::kOk);
  EXPECT_EQ(dec.cell(3, 101).flags, skin_flag::kNoTarget);
  EXPECT_FALSE(dec.cell(3, 101).valid());
  ASSERT_EQ(dec.onFrame(enc.encode(2, 400, skin_status::kSaturated), 102), SkinDecodeResult::kOk);
  EXPECT_EQ(dec.cell(1, 102).flags, skin_flag::kOutOfRange);
  EXPECT_EQ(dec.onFrame(enc.encode(5, 100), 100), SkinDecodeResult::kUnknownCell);
  EXPECT_EQ(dec.cell(9, 100).flags, skin_flag::kNeverReceived);  // index outside the configuration
}

TEST(SkinDecoder, DuplicatesDoNotRefreshAndGapsAreFlagged) {
  SkinConfig c;
  c.cells = 1;
  c.stale_cycles = 10;
  SkinDecoder dec(c);
  const CanFrame f0 = encodeSkinFrame(SkinSample{1, 300, 0, 7});
  ASSERT_EQ(dec.onFrame(f0, 0), SkinDecodeResult::kOk);
  EXPECT_EQ(dec.onFrame(f0, 8), SkinDecodeResult::kDuplicate);  // a stuck sensor repeating itself
  EXPECT_FALSE(dec.cell(0, 11).valid());                       // still stale by the first sample
  ASSERT_EQ(dec.onFrame(encodeSkinFrame(SkinSample{1, 310, 0, 9}), 12), SkinDecodeResult::kOk);
  const SkinCellReading r = dec.cell(0, 12);
  EXPECT_TRUE(r.valid());
  EXPECT_NE(r.flags & skin_flag::kSequenceGap, 0);
  EXPECT_EQ(dec.sequence_gaps, 1u);
  ASSERT_EQ(dec.onFrame(encodeSkinFrame(SkinSample{1, 310, 0, 10}), 13), SkinDecodeResult::kOk);
  EXPECT_EQ(dec.cell(0, 13).flags, skin_flag::kValid);
  EXPECT_EQ(dec.accepted, 3u);
  EXPECT_EQ(dec.rejected, 1u);
  // Sequence wrap 255 -> 0 is not a gap.
  SkinDecoder w(c);
  ASSERT_EQ(w.onFrame(encodeSkinFrame(SkinSample{1, 300, 0, 255}), 0), SkinDecodeResult::kOk);
  ASSERT_EQ(w.onFrame(encodeSkinFrame(SkinSample{1, 300, 0, 0}), 1), SkinDecodeResult::kOk);
  EXPECT_EQ(w.sequence_gaps, 0u);
}

TEST(BusLoad, WorstCaseFormula) {
  // Two CSP drives at 1 kHz with SYNC and 20 ms heartbeats on 1 Mbit/s.
  DriveConfig d;
  d.heartbeat_producer_ms = 20;
  PeriodicFrame frames[16];
  std::size_t n = driveFrames(d, 1e-3, std::span(frames, 4));
  n += driveFrames(d, 1e-3, std::span(frames + n, 4));
  frames[n++] = syncFrame(1e-3);
  const BusLoad l = computeBusLoad(std::span(frames, n), 1e6);
  EXPECT_DOUBLE_EQ(l.bits_per_s, 2 * (115e3 + 115e3 + 65.0 / 0.02) + 55e3);
  EXPECT_NEAR(l.load, 0.5215, 1e-9);
  d.tpdo_velocity = true;
  n = driveFrames(d, 1e-3, std::span(frames, 4));
  n += driveFrames(d, 1e-3, std::span(frames + n, 4));
  frames[n++] = syncFrame(1e-3);
  EXPECT_NEAR(computeBusLoad(std::span(frames, n), 1e6).load, 0.7115, 1e-9);
  EXPECT_EQ(worstCaseFrameBits(8, true), 160u);
}

}  // namespace
}  // namespace ramo::hal
