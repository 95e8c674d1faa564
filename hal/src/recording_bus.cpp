#include "ramo/hal/recording_bus.hpp"

namespace ramo::hal {

CandumpWriter::CandumpWriter(const std::string& path, std::size_t buffer_bytes, bool flush_when_half_full)
    : file_(std::fopen(path.c_str(), "wb")), owned_(true), auto_flush_(flush_when_half_full), buf_(buffer_bytes) {}

CandumpWriter::CandumpWriter(std::FILE* stream, std::size_t buffer_bytes, bool flush_when_half_full)
    : file_(stream), owned_(false), auto_flush_(flush_when_half_full && stream != nullptr), buf_(buffer_bytes) {}

CandumpWriter::~CandumpWriter() {
  if (file_ != nullptr) {
    static_cast<void>(flush());
    if (owned_) std::fclose(file_);
  }
}

bool CandumpWriter::write(const CandumpRecord& rec) {
  if (auto_flush_ && used_ * 2 >= buf_.size()) static_cast<void>(flush());
  if (buf_.size() - used_ < kCandumpMaxLine + 1) {
    ++dropped_;
    return false;
  }
  const std::size_t n = formatCandumpLine(rec, std::span<char>(buf_.data() + used_, buf_.size() - used_ - 1));
  if (n == 0) {
    ++dropped_;
    return false;
  }
  used_ += n;
  buf_[used_++] = '\n';
  ++lines_;
  return true;
}

bool CandumpWriter::flush() {
  if (file_ == nullptr) return false;
  const std::size_t w = std::fwrite(buf_.data(), 1, used_, file_);
  const bool ok = w == used_ && std::fflush(file_) == 0;
  used_ = 0;
  return ok;
}

RecordingBus::RecordingBus(CanBus& inner, CandumpWriter& writer, RecordingOptions options)
    : inner_(inner), writer_(writer), options_(std::move(options)) {
  rec_.setIface(options_.interface.empty() ? inner_.name() : std::string_view(options_.interface));
  rec_.time_us = options_.epoch_us;
}

void RecordingBus::record(const CanFrame& f, char dir) {
  rec_.frame = f;
  rec_.direction = options_.direction_suffix ? dir : 0;
  static_cast<void>(writer_.write(rec_));
}

SendResult RecordingBus::send(const CanFrame& frame) {
  const SendResult r = inner_.send(frame);
  if (r == SendResult::kOk && options_.record_tx) record(frame, 'T');
  return r;
}

ReceiveResult RecordingBus::receive(CanFrame& frame) {
  const ReceiveResult r = inner_.receive(frame);
  if (r == ReceiveResult::kOk && options_.record_rx) record(frame, 'R');
  return r;
}

void RecordingBus::advanceTo(std::int64_t time_us) {
  rec_.time_us = options_.epoch_us + time_us;
  inner_.advanceTo(time_us);
}

}  // namespace ramo::hal
