// Fuzz target: the candump -l parser (every line), the formatter round trip, and
// CandumpReplayBus over the whole input.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "ramo/hal/candump.hpp"
#include "ramo/hal/candump_replay_bus.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ramo::hal;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    CandumpRecord r;
    if (parseCandumpLine(text.substr(pos, end - pos), r) == CandumpParseResult::kOk) {
      if (!isValid(r.frame)) std::abort();  // the parser only produces valid frames
      char buf[kCandumpMaxLine];
      const std::size_t n = formatCandumpLine(r, buf);
      if (n == 0) std::abort();
      CandumpRecord back;
      if (parseCandumpLine(std::string_view(buf, n), back) != CandumpParseResult::kOk) std::abort();
      if (!(back.frame == r.frame) || back.time_us != r.time_us || back.ifaceName() != r.ifaceName() ||
          back.direction != r.direction) {
        std::abort();
      }
    }
    pos = end + 1;
  }
  CandumpReplayBus bus(text);
  CanFrame f;
  std::size_t got = 0;
  for (std::int64_t t = 0; t < 4'000'000 && !bus.finished(); t += 1000) {
    bus.advanceTo(t);
    while (bus.receive(f) == ReceiveResult::kOk) ++got;
  }
  bus.advanceTo(INT64_MAX);
  while (bus.receive(f) == ReceiveResult::kOk) ++got;
  if (got > bus.size()) std::abort();
  return 0;
}
