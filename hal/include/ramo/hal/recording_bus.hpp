#pragma once
/// RecordingBus: a CanBus decorator that writes every frame it sends or receives as a
/// `candump -l` line (readable by can-utils log2asc / canplayer and python-can).
/// Lines go to a CandumpWriter: a buffer sized at construction; send/receive only format
/// into it (no allocation, no I/O). The buffer is written to its file by flush(), which
/// blocks on the file and belongs outside the cycle; with `flush_when_half_full` (host
/// simulation) the writer flushes by itself. Several RecordingBus may share one writer,
/// giving one chronological log of several interfaces.

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "ramo/hal/can_bus.hpp"
#include "ramo/hal/candump.hpp"

namespace ramo::hal {

class CandumpWriter {
 public:
  /// Writes to `path` (truncated). isOpen() tells whether the file could be created.
  explicit CandumpWriter(const std::string& path, std::size_t buffer_bytes = 1u << 20,
                         bool flush_when_half_full = true);
  /// Writes to an already open stream (not closed by the writer); nullptr = memory only
  /// (lines accumulate in the buffer until it is full; see text()).
  explicit CandumpWriter(std::FILE* stream, std::size_t buffer_bytes = 1u << 20, bool flush_when_half_full = true);
  CandumpWriter(const CandumpWriter&) = delete;
  CandumpWriter& operator=(const CandumpWriter&) = delete;
  ~CandumpWriter();

  [[nodiscard]] bool isOpen() const { return file_ != nullptr; }
  /// Appends one line; false (and counted in linesDropped) when the buffer is full.
  bool write(const CandumpRecord& rec);
  /// Writes the buffer to the file (blocking); false on an I/O error.
  bool flush();
  /// Buffered, not yet flushed text.
  [[nodiscard]] std::string_view text() const { return std::string_view(buf_.data(), used_); }
  [[nodiscard]] std::uint64_t linesWritten() const { return lines_; }
  [[nodiscard]] std::uint64_t linesDropped() const { return dropped_; }

 private:
  std::FILE* file_ = nullptr;
  bool owned_ = false;
  bool auto_flush_ = true;
  std::vector<char> buf_;
  std::size_t used_ = 0;
  std::uint64_t lines_ = 0;
  std::uint64_t dropped_ = 0;
};

struct RecordingOptions {
  std::string interface;                         ///< name in the log; "" = inner.name()
  std::int64_t epoch_us = 1'700'000'000'000'000;  ///< log timestamp of cycle time 0, µs
  bool record_tx = true;                         ///< log frames we send (when accepted)
  bool record_rx = true;                         ///< log frames we receive
  bool direction_suffix = false;                 ///< append " T" / " R" (newer can-utils, python-can >= 4)
};

class RecordingBus final : public CanBus {
 public:
  RecordingBus(CanBus& inner, CandumpWriter& writer, RecordingOptions options = {});

  [[nodiscard]] SendResult send(const CanFrame& frame) override;
  [[nodiscard]] ReceiveResult receive(CanFrame& frame) override;
  [[nodiscard]] BusState state() const override { return inner_.state(); }
  [[nodiscard]] const BusCounters& counters() const override { return inner_.counters(); }
  [[nodiscard]] std::string_view name() const override { return inner_.name(); }
  /// Stamps later lines with epoch_us + time_us and forwards to the inner bus.
  void advanceTo(std::int64_t time_us) override;

 private:
  void record(const CanFrame& f, char dir);
  CanBus& inner_;
  CandumpWriter& writer_;
  RecordingOptions options_;
  CandumpRecord rec_;
};

}  // namespace ramo::hal
