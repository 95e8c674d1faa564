#pragma once
// Turns fuzzer bytes into CAN frames: each frame is [id lo][id hi][flags][len][len bytes].
#include <cstddef>
#include <cstdint>

#include "ramo/hal/can_frame.hpp"

namespace ramo::fuzz {

/// Reads the next frame from [p, end); false when the input is exhausted.
inline bool nextFrame(const std::uint8_t*& p, const std::uint8_t* end, hal::CanFrame& f) {
  if (end - p < 4) return false;
  f = hal::CanFrame{};
  f.id = static_cast<std::uint32_t>(p[0] | ((p[1] & 0x07) << 8));
  if ((p[1] & 0x80) != 0) f.id |= static_cast<std::uint32_t>(p[1] & 0x78) << 20;  // some extended ids
  f.flags = p[2];
  const std::size_t want = p[3] % 65;
  p += 4;
  const std::size_t n = static_cast<std::size_t>(end - p) < want ? static_cast<std::size_t>(end - p) : want;
  for (std::size_t i = 0; i < n; ++i) f.data[i] = p[i];
  f.len = static_cast<std::uint8_t>(want);  // may exceed the bytes given: decoders must cope
  p += n;
  return true;
}

}  // namespace ramo::fuzz
