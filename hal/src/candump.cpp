#include "ramo/hal/candump.hpp"

#include "ramo/hal/error_frame.hpp"

namespace ramo::hal {
namespace {

int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

bool isSpace(char c) { return c == ' ' || c == '\t'; }

constexpr char kHex[] = "0123456789ABCDEF";

struct Out {
  std::span<char> buf;
  std::size_t n = 0;
  bool ok = true;
  void put(char c) {
    if (n < buf.size()) {
      buf[n++] = c;
    } else {
      ok = false;
    }
  }
  void hex(std::uint64_t v, int digits) {
    for (int i = digits - 1; i >= 0; --i) put(kHex[(v >> (4 * i)) & 0xFu]);
  }
  void dec(std::uint64_t v, int min_digits) {
    char tmp[24];
    int k = 0;
    do {
      tmp[k++] = static_cast<char>('0' + v % 10);
      v /= 10;
    } while (v != 0 && k < 24);
    for (int i = k; i < min_digits; ++i) put('0');
    while (k > 0) put(tmp[--k]);
  }
};

}  // namespace

void CandumpRecord::setIface(std::string_view name) {
  const std::size_t n = name.size() < kIfaceNameMax ? name.size() : kIfaceNameMax;
  for (std::size_t i = 0; i < n; ++i) iface[i] = name[i];
  for (std::size_t i = n; i < iface.size(); ++i) iface[i] = '\0';
}

const char* toString(CandumpParseResult r) {
  switch (r) {
    case CandumpParseResult::kOk: return "ok";
    case CandumpParseResult::kBlank: return "blank line";
    case CandumpParseResult::kBadTimestamp: return "malformed timestamp, expected (seconds.microseconds)";
    case CandumpParseResult::kBadInterface: return "missing or too long interface name";
    case CandumpParseResult::kBadId: return "identifier is not 3 or 8 hex digits";
    case CandumpParseResult::kBadSeparator: return "no '#' after the identifier";
    case CandumpParseResult::kBadData: return "malformed data (hex pairs, R<len>, FD flags)";
    case CandumpParseResult::kBadLength: return "too many data bytes for the frame kind";
    case CandumpParseResult::kTrailingGarbage: return "unexpected text after the frame";
  }
  return "?";
}

CandumpParseResult parseCandumpLine(std::string_view line, CandumpRecord& out) {
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r' || isSpace(line.back()))) line.remove_suffix(1);
  std::size_t i = 0;
  const std::size_t n = line.size();
  while (i < n && isSpace(line[i])) ++i;
  if (i == n) return CandumpParseResult::kBlank;

  // (sec.usec)
  if (line[i] != '(') return CandumpParseResult::kBadTimestamp;
  ++i;
  std::int64_t sec = 0;
  int sec_digits = 0;
  while (i < n && line[i] >= '0' && line[i] <= '9') {
    if (++sec_digits > 12) return CandumpParseResult::kBadTimestamp;
    sec = sec * 10 + (line[i] - '0');
    ++i;
  }
  if (sec_digits == 0 || i >= n || line[i] != '.') return CandumpParseResult::kBadTimestamp;
  ++i;
  std::int64_t usec = 0;
  for (int k = 0; k < 6; ++k, ++i) {
    if (i >= n || line[i] < '0' || line[i] > '9') return CandumpParseResult::kBadTimestamp;
    usec = usec * 10 + (line[i] - '0');
  }
  if (i >= n || line[i] != ')') return CandumpParseResult::kBadTimestamp;
  ++i;
  out.time_us = sec * 1'000'000 + usec;

  // interface
  if (i >= n || !isSpace(line[i])) return CandumpParseResult::kBadInterface;
  while (i < n && isSpace(line[i])) ++i;
  const std::size_t if_start = i;
  while (i < n && !isSpace(line[i])) {
    if (line[i] < '!' || line[i] > '~') return CandumpParseResult::kBadInterface;  // printable ASCII only
    ++i;
  }
  const std::size_t if_len = i - if_start;
  if (if_len == 0 || if_len > kIfaceNameMax || i >= n) return CandumpParseResult::kBadInterface;
  out.setIface(line.substr(if_start, if_len));
  while (i < n && isSpace(line[i])) ++i;

  // identifier
  CanFrame& f = out.frame;
  f = CanFrame{};
  std::uint32_t id = 0;
  std::size_t digits = 0;
  while (i < n && hexValue(line[i]) >= 0) {
    if (++digits > 8) return CandumpParseResult::kBadId;
    id = (id << 4) | static_cast<std::uint32_t>(hexValue(line[i]));
    ++i;
  }
  if (digits == 0 && i < n && line[i] != '#') return CandumpParseResult::kBadId;
  if (i >= n || line[i] != '#') {
    return digits == 3 || digits == 8 ? CandumpParseResult::kBadSeparator : CandumpParseResult::kBadId;
  }
  if (digits == 3) {
    if (id > kStandardIdMask) return CandumpParseResult::kBadId;
    f.id = id;
  } else if (digits == 8) {
    if ((id & can_err::kFlag) != 0) {
      f.flags |= can_flag::kError;
      f.id = id & can_err::kClassMask;
    } else {
      if (id > kExtendedIdMask) return CandumpParseResult::kBadId;
      f.flags |= can_flag::kExtended;
      f.id = id;
    }
  } else {
    return CandumpParseResult::kBadId;
  }
  ++i;  // '#'

  std::size_t max_len = kClassicalMaxLen;
  if (i < n && line[i] == '#') {  // CAN FD
    if (f.error()) return CandumpParseResult::kBadData;
    ++i;
    const int fl = i < n ? hexValue(line[i]) : -1;
    if (fl < 0) return CandumpParseResult::kBadData;
    f.flags |= can_flag::kFd;
    if ((fl & 0x1) != 0) f.flags |= can_flag::kBitrateSwitch;
    if ((fl & 0x2) != 0) f.flags |= can_flag::kErrorStateIndicator;
    max_len = kFdMaxLen;
    ++i;
  } else if (i < n && (line[i] == 'R' || line[i] == 'r')) {  // remote frame
    if (f.error()) return CandumpParseResult::kBadData;
    f.flags |= can_flag::kRemote;
    ++i;
    if (i < n && !isSpace(line[i])) {
      const int dlc = hexValue(line[i]);
      if (dlc < 0 || dlc > 8) return CandumpParseResult::kBadData;
      f.len = static_cast<std::uint8_t>(dlc);
      ++i;
    }
    max_len = 0;
  }

  // data bytes
  if (max_len > 0) {
    std::size_t len = 0;
    while (i < n && !isSpace(line[i]) && line[i] != '_') {
      if (line[i] == '.') {
        ++i;
        continue;
      }
      const int hi = hexValue(line[i]);
      const int lo = i + 1 < n ? hexValue(line[i + 1]) : -1;
      if (hi < 0 || lo < 0) return CandumpParseResult::kBadData;
      if (len == max_len) return CandumpParseResult::kBadLength;
      f.data[len++] = static_cast<std::uint8_t>((hi << 4) | lo);
      i += 2;
    }
    if (f.fd() && !isFdLength(len)) return CandumpParseResult::kBadLength;
    if (f.error() && len != kClassicalMaxLen) return CandumpParseResult::kBadLength;
    f.len = static_cast<std::uint8_t>(len);
    if (i < n && line[i] == '_') {  // len8_dlc of a classical 8-byte frame
      if (f.fd() || len != kClassicalMaxLen || i + 1 >= n || hexValue(line[i + 1]) < 9) {
        return CandumpParseResult::kBadData;
      }
      i += 2;
    }
  }

  // optional direction suffix
  out.direction = 0;
  if (i < n) {
    if (!isSpace(line[i])) return CandumpParseResult::kTrailingGarbage;
    while (i < n && isSpace(line[i])) ++i;
    if (i + 1 != n || (line[i] != 'R' && line[i] != 'T')) return CandumpParseResult::kTrailingGarbage;
    out.direction = line[i];
  }
  return CandumpParseResult::kOk;
}

std::size_t formatCandumpLine(const CandumpRecord& rec, std::span<char> buf) {
  Out o{buf};
  const std::int64_t t = rec.time_us < 0 ? 0 : rec.time_us;
  o.put('(');
  o.dec(static_cast<std::uint64_t>(t / 1'000'000), 10);
  o.put('.');
  o.dec(static_cast<std::uint64_t>(t % 1'000'000), 6);
  o.put(')');
  o.put(' ');
  const std::string_view name = rec.ifaceName();
  for (char c : name) o.put(c);
  if (name.empty()) o.put('?');
  o.put(' ');
  const CanFrame& f = rec.frame;
  if (f.error()) {
    o.hex((f.id & can_err::kClassMask) | can_err::kFlag, 8);
  } else if (f.extended()) {
    o.hex(f.id & kExtendedIdMask, 8);
  } else {
    o.hex(f.id & kStandardIdMask, 3);
  }
  o.put('#');
  if (f.remote() && !f.fd()) {
    o.put('R');
    if (f.len > 0 && f.len <= 8) o.put(kHex[f.len]);
  } else {
    std::size_t len = f.len;
    if (f.fd()) {
      o.put('#');
      const unsigned fl = ((f.flags & can_flag::kBitrateSwitch) != 0 ? 1u : 0u) |
                          ((f.flags & can_flag::kErrorStateIndicator) != 0 ? 2u : 0u);
      o.put(kHex[fl]);
      if (len > kFdMaxLen) len = kFdMaxLen;
    } else if (len > kClassicalMaxLen) {
      len = kClassicalMaxLen;
    }
    for (std::size_t k = 0; k < len; ++k) o.hex(f.data[k], 2);
  }
  if (rec.direction == 'R' || rec.direction == 'T') {
    o.put(' ');
    o.put(rec.direction);
  }
  return o.ok ? o.n : 0;
}

}  // namespace ramo::hal
