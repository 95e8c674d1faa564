#pragma once
/// Cycle accounting of the executor: wake-up lateness (overruns: count, worst lateness)
/// and a fixed-bin histogram of the compute time of a cycle. Allocation-free.

#include <array>
#include <cstdint>
#include <cstdio>

namespace ramo::firmware {

/// Histogram with kBins bins of `bin_ns` width from 0, plus one overflow bin.
class CycleHistogram {
 public:
  static constexpr int kBins = 100;
  explicit CycleHistogram(std::int64_t bin_ns = 10000) : bin_ns_(bin_ns > 0 ? bin_ns : 1) {}
  void add(std::int64_t ns);
  void reset() { *this = CycleHistogram(bin_ns_); }
  [[nodiscard]] std::uint64_t count() const { return count_; }
  [[nodiscard]] std::int64_t minNs() const { return count_ ? min_ : 0; }
  [[nodiscard]] std::int64_t maxNs() const { return count_ ? max_ : 0; }
  [[nodiscard]] double meanNs() const { return count_ ? static_cast<double>(sum_) / static_cast<double>(count_) : 0.0; }
  /// Upper edge of the bin holding the q-quantile (q in [0, 1]), ns; maxNs() when in overflow.
  [[nodiscard]] std::int64_t quantileNs(double q) const;
  [[nodiscard]] std::uint64_t bin(int i) const { return bins_[static_cast<std::size_t>(i)]; }
  [[nodiscard]] std::uint64_t overflow() const { return bins_[kBins]; }
  [[nodiscard]] std::int64_t binNs() const { return bin_ns_; }

 private:
  std::int64_t bin_ns_;
  std::array<std::uint64_t, kBins + 1> bins_{};
  std::uint64_t count_ = 0;
  std::int64_t min_ = 0, max_ = 0, sum_ = 0;
};

struct CycleStats {
  std::uint64_t cycles = 0;
  std::uint64_t overruns = 0;          ///< wake-ups later than one period after their deadline, compute > period, or a cycle that ended after the next deadline
  std::uint64_t skipped_deadlines = 0; ///< deadlines dropped to realign after an overrun
  std::int64_t worst_lateness_ns = 0;  ///< worst wake-up lateness
  std::int64_t worst_compute_ns = 0;
  std::int64_t worst_miss_ns = 0;      ///< worst end of a cycle after the next deadline, on the cycle clock (0: never)
  CycleHistogram compute{10000};       ///< compute time of a cycle, 10 µs bins to 1 ms
  CycleHistogram lateness{10000};      ///< wake-up lateness
};

/// Prints the statistics (fprintf only; call from the cycle thread between cycles or at exit).
void printCycleStats(const CycleStats& s, std::FILE* out);

}  // namespace ramo::firmware
