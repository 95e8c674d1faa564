#pragma once
/// CandumpReplayBus: a CanBus that plays a `candump -l` log back against the cycle clock.
/// The log is parsed once, at construction (the only allocation); receive() then hands
/// out the frames whose timestamp is due: (record time - time of the log's first record)
/// <= the time given to advanceTo(). The time base is the first well-formed record of the
/// whole log, before the interface and direction filters, so filtering never moves a frame
/// in time. Malformed lines are counted and kept with their line number.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "ramo/hal/can_bus.hpp"
#include "ramo/hal/candump.hpp"

namespace ramo::hal {

struct CandumpReplayOptions {
  /// Play only the lines of this interface ("" = every interface).
  std::string interface;
  /// Play only received lines: drop lines with a " T" suffix (lines without a suffix play).
  bool skip_tx_lines = false;
  /// Return error frames from receive() as well (they always update state()/counters()).
  bool deliver_error_frames = false;
};

/// A malformed line: 1-based line number and why.
struct CandumpIssue {
  std::size_t line = 0;
  CandumpParseResult result = CandumpParseResult::kOk;
};

class CandumpReplayBus final : public CanBus {
 public:
  /// Parses `log_text` (the whole file).
  explicit CandumpReplayBus(std::string_view log_text, CandumpReplayOptions options = {});
  /// Reads and parses a file; nullptr with `error` set when it cannot be read.
  [[nodiscard]] static std::unique_ptr<CandumpReplayBus> open(const std::string& path,
                                                              CandumpReplayOptions options, std::string& error);

  /// A log cannot carry frames: accepted (kOk) and counted, or kInvalidFrame (invalid or error frame).
  [[nodiscard]] SendResult send(const CanFrame& frame) override;
  /// The next frame due on the cycle clock, or kEmpty.
  [[nodiscard]] ReceiveResult receive(CanFrame& frame) override;
  [[nodiscard]] BusState state() const override { return state_; }
  [[nodiscard]] const BusCounters& counters() const override { return counters_; }
  [[nodiscard]] std::string_view name() const override { return name_; }
  /// Cycle clock, µs since the first record of the log (any interface, either direction).
  void advanceTo(std::int64_t time_us) override { now_us_ = time_us; }

  /// Records selected for playback (after the interface / direction filters).
  [[nodiscard]] std::size_t size() const { return records_.size(); }
  /// Records not yet delivered.
  [[nodiscard]] std::size_t remaining() const { return records_.size() - next_; }
  [[nodiscard]] bool finished() const { return next_ == records_.size(); }
  /// Time of the last selected record, µs since the log's first record (0 when none is selected).
  [[nodiscard]] std::int64_t durationUs() const;
  /// Record that the last successful receive() returned (its interface and timestamp).
  [[nodiscard]] const CandumpRecord* lastRecord() const { return last_; }
  /// Malformed lines (blank lines are skipped silently).
  [[nodiscard]] std::size_t malformedLines() const { return issues_.size(); }
  [[nodiscard]] const std::vector<CandumpIssue>& issues() const { return issues_; }
  /// Lines read (including blank and malformed ones).
  [[nodiscard]] std::size_t linesRead() const { return lines_; }
  /// Well-formed records (any interface) whose time is earlier than the record before them,
  /// and the 1-based line of the first (0 when none): a log spliced or reordered.
  [[nodiscard]] std::size_t timeBackwards() const { return backwards_; }
  [[nodiscard]] std::size_t firstTimeBackwardsLine() const { return first_backwards_line_; }
  /// Well-formed records, then a malformed last (non-blank) line: the log was cut mid-line
  /// (a recorder killed, a disk full).
  [[nodiscard]] bool truncated() const { return truncated_; }
  /// Bytes that are neither printable ASCII nor whitespace (a binary file given as a log).
  [[nodiscard]] std::size_t binaryBytes() const { return binary_bytes_; }

 private:
  std::vector<CandumpRecord> records_;
  std::vector<CandumpIssue> issues_;
  std::size_t next_ = 0;
  std::size_t lines_ = 0;
  std::size_t backwards_ = 0;
  std::size_t first_backwards_line_ = 0;
  std::size_t binary_bytes_ = 0;
  bool truncated_ = false;
  std::int64_t first_us_ = 0;
  std::int64_t now_us_ = 0;
  const CandumpRecord* last_ = nullptr;
  bool deliver_errors_ = false;
  std::string name_;
  BusState state_ = BusState::kErrorActive;
  BusCounters counters_;
};

}  // namespace ramo::hal
