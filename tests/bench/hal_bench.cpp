// HAL decode timing. Anchor for the candump parser: sscanf with the format can-utils'
// log2asc/canplayer use for a log line, plus their hex decode (the same work, the C way).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>

#include "hal_rig.hpp"
#include "ramo/hal/candump.hpp"
#include "ramo/hal/skin.hpp"

namespace {

using namespace ramo::hal;

const char* kLine = "(1700000000.012345) can0 181#3702A0860100";

void BM_CandumpParse(benchmark::State& st) {
  CandumpRecord r;
  for (auto _ : st) {
    benchmark::DoNotOptimize(parseCandumpLine(kLine, r));
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_CandumpParse);

int hexNibble(char c) { return c <= '9' ? c - '0' : (c | 0x20) - 'a' + 10; }

void BM_CandumpParseSscanfAnchor(benchmark::State& st) {
  for (auto _ : st) {
    unsigned long long sec = 0, usec = 0;
    char dev[32], frame[160];
    if (std::sscanf(kLine, "(%llu.%llu) %31s %159s", &sec, &usec, dev, frame) != 4) st.SkipWithError("sscanf");
    char* hash = std::strchr(frame, '#');
    unsigned id = 0;
    for (char* p = frame; p < hash; ++p) id = id * 16 + static_cast<unsigned>(hexNibble(*p));
    std::uint8_t data[8];
    std::size_t n = 0;
    for (char* p = hash + 1; p[0] != 0 && p[1] != 0 && n < 8; p += 2) {
      data[n++] = static_cast<std::uint8_t>(hexNibble(p[0]) * 16 + hexNibble(p[1]));
    }
    benchmark::DoNotOptimize(id);
    benchmark::DoNotOptimize(data);
    benchmark::DoNotOptimize(sec + usec);
  }
}
BENCHMARK(BM_CandumpParseSscanfAnchor);

void BM_CandumpFormat(benchmark::State& st) {
  CandumpRecord r;
  if (parseCandumpLine(kLine, r) != CandumpParseResult::kOk) st.SkipWithError("parse");
  char buf[kCandumpMaxLine];
  for (auto _ : st) benchmark::DoNotOptimize(formatCandumpLine(r, buf));
}
BENCHMARK(BM_CandumpFormat);

void BM_Tpdo1OnFrame(benchmark::State& st) {
  Cia402Drive d(ramo::test::testDrive(1));
  const CanFrame f = encodeTpdo1(1, Tpdo1{0x0237, 123456});
  for (auto _ : st) benchmark::DoNotOptimize(d.onFrame(f));
}
BENCHMARK(BM_Tpdo1OnFrame);

void BM_SkinOnFrame(benchmark::State& st) {
  SkinDecoder dec;
  SkinEncoder enc;
  CanFrame frames[256];
  for (int i = 0; i < 256; ++i) frames[i] = enc.encode(static_cast<std::uint8_t>(1 + i % 16), 300);
  std::uint64_t k = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(dec.onFrame(frames[k & 255], k));
    ++k;
  }
}
BENCHMARK(BM_SkinOnFrame);

/// One full cycle of one bus with two drives: drain, update, encode, send, plus the
/// simulated drives' answers (the plant side is included).
void BM_BusCycleTwoDrives(benchmark::State& st) {
  ramo::test::DriveRig rig({ramo::test::testDrive(1), ramo::test::testDrive(2)});
  rig.startAndEnable();
  if (rig.runUntilOperational(300) < 0) st.SkipWithError("not operational");
  const std::vector<double> targets = {0.1, 0.2};
  for (auto _ : st) rig.step(targets);
}
BENCHMARK(BM_BusCycleTwoDrives);

}  // namespace

BENCHMARK_MAIN();
