#pragma once
// The simulator's signals.csv writer (internal to ramo::sim).

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace ramo::sim {

/// Fast, locale-free, deterministic CSV writer (shortest round-trip doubles).
class CsvWriter {
 public:
  explicit CsvWriter(const std::string& path) {
    if (!path.empty()) f_ = std::fopen(path.c_str(), "wb");
    buf_.resize(1 << 20);
  }
  ~CsvWriter() {
    flush();
    if (f_ != nullptr) std::fclose(f_);
  }
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  [[nodiscard]] bool ok() const { return f_ != nullptr; }
  void num(double v) {
    sep();
    if (!std::isfinite(v)) {
      text(std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf"));
      return;
    }
    if (v == 0.0) v = 0.0;  // no "-0"
    reserve(32);
    const auto r = std::to_chars(buf_.data() + used_, buf_.data() + buf_.size(), v);
    used_ = static_cast<std::size_t>(r.ptr - buf_.data());
  }
  void integer(long long v) {
    sep();
    reserve(24);
    const auto r = std::to_chars(buf_.data() + used_, buf_.data() + buf_.size(), v);
    used_ = static_cast<std::size_t>(r.ptr - buf_.data());
  }
  void str(const char* s) {
    sep();
    text(s);
  }
  void endLine() {
    reserve(1);
    buf_[used_++] = '\n';
    first_ = true;
    if (used_ > buf_.size() / 2) flush();
  }
  void flush() {
    if (f_ != nullptr && used_ > 0) std::fwrite(buf_.data(), 1, used_, f_);
    used_ = 0;
  }

 private:
  void sep() {
    if (!first_) {
      reserve(1);
      buf_[used_++] = ',';
    }
    first_ = false;
  }
  void text(const char* s) {
    for (; *s != '\0'; ++s) {
      reserve(1);
      buf_[used_++] = *s;
    }
  }
  void reserve(std::size_t n) {
    if (used_ + n >= buf_.size()) flush();
  }
  std::FILE* f_ = nullptr;
  std::vector<char> buf_;
  std::size_t used_ = 0;
  bool first_ = true;
};

}  // namespace ramo::sim
