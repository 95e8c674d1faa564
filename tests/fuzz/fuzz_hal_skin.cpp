// Fuzz target: the skin frame decoder and SkinDecoder (staleness, range, sequence).
#include <cstdint>
#include <cstdlib>

#include "hal_fuzz_frames.hpp"
#include "ramo/hal/skin.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ramo::hal;
  SkinConfig c;
  c.first_cell_id = 1;
  c.cells = 16;
  c.min_mm = 20;
  c.max_mm = 800;
  c.stale_cycles = 5;
  SkinDecoder dec(c);
  const std::uint8_t* p = data;
  const std::uint8_t* end = data + size;
  CanFrame f;
  std::uint64_t cycle = 0;
  while (ramo::fuzz::nextFrame(p, end, f)) {
    // Half the frames get a valid CRC so the decoder's later checks are reached.
    if ((f.flags & 0x40) != 0 && f.len >= 6) {
      f.flags = 0;
      f.data[5] = skinCrc8(f.data.data(), 5);
    }
    SkinSample s;
    const SkinDecodeResult r = decodeSkinFrame(f, s);
    if (r == SkinDecodeResult::kOk && (f.len != kSkinFrameLen || s.cell_id != f.id - kSkinCobBase)) std::abort();
    static_cast<void>(dec.onFrame(f, cycle));
    cycle += static_cast<std::uint64_t>(f.data[0] & 0x3u);
    for (std::size_t i = 0; i < dec.cells() + 2; ++i) {
      const SkinCellReading cell = dec.cell(i, cycle);
      if (cell.valid()) {
        // A valid cell is fresh and in range: never a flagged value used silently.
        const double mm = cell.distance_m * 1e3;
        if (cell.age_cycles > c.stale_cycles || mm < c.min_mm - 1e-9 || mm > c.max_mm + 1e-9) std::abort();
      }
    }
  }
  return 0;
}
