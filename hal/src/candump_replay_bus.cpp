#include "ramo/hal/candump_replay_bus.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "ramo/hal/error_frame.hpp"

namespace ramo::hal {

CandumpReplayBus::CandumpReplayBus(std::string_view text, CandumpReplayOptions options)
    : deliver_errors_(options.deliver_error_frames), name_(options.interface) {
  std::size_t pos = 0;
  CandumpRecord rec;
  bool have_first = false;
  std::int64_t prev_us = 0;
  bool last_malformed = false;  // the last non-blank line
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if ((u < 0x20 && c != '\n' && c != '\r' && c != '\t') || u >= 0x7f) ++binary_bytes_;
  }
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++lines_;
    const CandumpParseResult r = parseCandumpLine(line, rec);
    if (r == CandumpParseResult::kBlank) continue;
    if (r != CandumpParseResult::kOk) {
      issues_.push_back({lines_, r});
      last_malformed = true;
      continue;
    }
    last_malformed = false;
    if (have_first && rec.time_us < prev_us) {
      if (backwards_++ == 0) first_backwards_line_ = lines_;
    }
    prev_us = rec.time_us;
    // The time base is the log's first record, before any filter: one log, one clock. (It
    // used to be the first *selected* record, so skip_tx_lines or an interface whose first
    // frame came later shifted every frame earlier by the skipped lead.)
    if (!have_first) {
      first_us_ = rec.time_us;
      have_first = true;
    }
    if (!options.interface.empty() && rec.ifaceName() != options.interface) continue;
    if (options.skip_tx_lines && rec.direction == 'T') continue;
    records_.push_back(rec);
  }
  // Frames, then a malformed last line: the log was cut (with or without its newline).
  truncated_ = last_malformed && have_first;
  if (!records_.empty() && name_.empty()) name_ = std::string(records_.front().ifaceName());
  if (name_.empty()) name_ = "replay";
}

std::unique_ptr<CandumpReplayBus> CandumpReplayBus::open(const std::string& path, CandumpReplayOptions options,
                                                         std::string& error) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {  // before opening: a FIFO would block the open
    error = "cannot read candump log " + path + ": not a regular file";
    return nullptr;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "cannot read candump log " + path;
    return nullptr;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return std::make_unique<CandumpReplayBus>(ss.str(), std::move(options));
}

SendResult CandumpReplayBus::send(const CanFrame& frame) {
  if (!isValid(frame) || frame.error()) {
    ++counters_.tx_rejected;
    return SendResult::kInvalidFrame;
  }
  ++counters_.tx_frames;
  return SendResult::kOk;
}

ReceiveResult CandumpReplayBus::receive(CanFrame& frame) {
  while (next_ < records_.size() && records_[next_].time_us - first_us_ <= now_us_) {
    const CandumpRecord& r = records_[next_++];
    if (r.frame.error()) {
      applyErrorFrame(r.frame, state_, counters_);
      if (!deliver_errors_) continue;
    } else {
      ++counters_.rx_frames;
    }
    frame = r.frame;
    last_ = &r;
    return ReceiveResult::kOk;
  }
  return ReceiveResult::kEmpty;
}

std::int64_t CandumpReplayBus::durationUs() const {
  return records_.empty() ? 0 : records_.back().time_us - first_us_;
}

}  // namespace ramo::hal
