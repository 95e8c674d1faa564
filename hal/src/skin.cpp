#include "ramo/hal/skin.hpp"

namespace ramo::hal {

const char* toString(SkinDecodeResult r) {
  switch (r) {
    case SkinDecodeResult::kOk: return "ok";
    case SkinDecodeResult::kNotSkin: return "not a skin frame";
    case SkinDecodeResult::kWrongKind: return "wrong frame kind";
    case SkinDecodeResult::kWrongLength: return "wrong length";
    case SkinDecodeResult::kBadCrc: return "CRC mismatch";
    case SkinDecodeResult::kIdMismatch: return "cell id differs from COB-ID";
    case SkinDecodeResult::kUnknownCell: return "cell not configured";
    case SkinDecodeResult::kDuplicate: return "repeated sequence counter";
  }
  return "?";
}

std::uint8_t skinCrc8(const std::uint8_t* bytes, std::size_t n) {
  std::uint8_t crc = 0xFF;
  for (std::size_t i = 0; i < n; ++i) {
    crc = static_cast<std::uint8_t>(crc ^ bytes[i]);
    for (int b = 0; b < 8; ++b) {
      const unsigned c = crc;
      crc = static_cast<std::uint8_t>((c & 0x80u) != 0 ? ((c << 1) ^ 0x1Du) : (c << 1));
    }
  }
  return static_cast<std::uint8_t>(crc ^ 0xFFu);
}

CanFrame encodeSkinFrame(const SkinSample& s) {
  CanFrame f;
  f.id = kSkinCobBase + (s.cell_id & 0x7Fu);
  f.len = kSkinFrameLen;
  f.data[0] = s.cell_id;
  putU16(f, 1, s.distance_mm);
  f.data[3] = s.status;
  f.data[4] = s.sequence;
  f.data[5] = skinCrc8(f.data.data(), 5);
  return f;
}

SkinDecodeResult decodeSkinFrame(const CanFrame& f, SkinSample& s) {
  if (f.extended() || f.error() || f.id <= kSkinCobBase || f.id > kSkinCobBase + 0x7Fu) return SkinDecodeResult::kNotSkin;
  if (!f.plainStandard()) return SkinDecodeResult::kWrongKind;
  if (f.len != kSkinFrameLen) return SkinDecodeResult::kWrongLength;
  if (skinCrc8(f.data.data(), 5) != f.data[5]) return SkinDecodeResult::kBadCrc;
  if (f.data[0] != f.id - kSkinCobBase) return SkinDecodeResult::kIdMismatch;
  s.cell_id = f.data[0];
  s.distance_mm = getU16(f, 1);
  s.status = f.data[3];
  s.sequence = f.data[4];
  return SkinDecodeResult::kOk;
}

CanFrame SkinEncoder::encode(std::uint8_t cell_id, std::uint16_t distance_mm, std::uint8_t status) {
  SkinSample s;
  s.cell_id = cell_id & 0x7Fu;
  s.distance_mm = distance_mm;
  s.status = status;
  s.sequence = seq_[s.cell_id]++;
  return encodeSkinFrame(s);
}

SkinDecoder::SkinDecoder(const SkinConfig& config) : config_(config) {
  if (config_.first_cell_id == 0) config_.first_cell_id = 1;
  const std::size_t max = kMaxCells + 1 - config_.first_cell_id;
  if (config_.cells > max) config_.cells = static_cast<std::uint8_t>(max);
}

SkinDecodeResult SkinDecoder::onFrame(const CanFrame& f, std::uint64_t cycle) {
  SkinSample s;
  SkinDecodeResult r = decodeSkinFrame(f, s);
  if (r == SkinDecodeResult::kNotSkin) return r;
  if (r == SkinDecodeResult::kOk) {
    if (s.cell_id < config_.first_cell_id || s.cell_id >= config_.first_cell_id + config_.cells) {
      r = SkinDecodeResult::kUnknownCell;
    } else {
      Cell& c = cells_[s.cell_id - config_.first_cell_id];
      if (c.seen && c.last.sequence == s.sequence) {
        r = SkinDecodeResult::kDuplicate;
      } else {
        c.gap = c.seen && static_cast<std::uint8_t>(c.last.sequence + 1u) != s.sequence;
        if (c.gap) ++sequence_gaps;
        c.last = s;
        c.at = cycle;
        c.seen = true;
        ++accepted;
        return r;
      }
    }
  }
  ++rejected;
  return r;
}

SkinCellReading SkinDecoder::cell(std::size_t index, std::uint64_t now) const {
  SkinCellReading out;
  if (index >= config_.cells) return out;
  const Cell& c = cells_[index];
  if (!c.seen) return out;
  out.flags = 0;
  out.sequence = c.last.sequence;
  out.age_cycles = now >= c.at ? now - c.at : 0;
  out.distance_m = c.last.distance_mm * 1e-3;
  if (out.age_cycles > config_.stale_cycles) out.flags |= skin_flag::kStale;
  if (c.gap) out.flags |= skin_flag::kSequenceGap;
  const std::uint8_t st = c.last.status;
  if ((st & skin_status::kSensorFault) != 0) out.flags |= skin_flag::kSensorFault;
  if ((st & skin_status::kNoTarget) != 0 || c.last.distance_mm == kSkinNoTarget) {
    out.flags |= skin_flag::kNoTarget;
  } else if ((st & skin_status::kSaturated) != 0 || c.last.distance_mm < config_.min_mm ||
             c.last.distance_mm > config_.max_mm) {
    out.flags |= skin_flag::kOutOfRange;
  }
  constexpr std::uint16_t kBad = skin_flag::kStale | skin_flag::kSensorFault | skin_flag::kNoTarget | skin_flag::kOutOfRange;
  if ((out.flags & kBad) == 0) out.flags |= skin_flag::kValid;
  return out;
}

}  // namespace ramo::hal
