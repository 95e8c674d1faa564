#include "ramo/firmware/cycle_stats.hpp"

#include <algorithm>
#include <cinttypes>

namespace ramo::firmware {

void CycleHistogram::add(std::int64_t ns) {
  if (ns < 0) ns = 0;
  const std::int64_t b = ns / bin_ns_;
  bins_[static_cast<std::size_t>(std::min<std::int64_t>(b, kBins))] += 1;
  if (count_ == 0) {
    min_ = max_ = ns;
  } else {
    min_ = std::min(min_, ns);
    max_ = std::max(max_, ns);
  }
  sum_ += ns;
  ++count_;
}

std::int64_t CycleHistogram::quantileNs(double q) const {
  if (count_ == 0) return 0;
  const double target = q * static_cast<double>(count_);
  std::uint64_t acc = 0;
  for (int i = 0; i < kBins; ++i) {
    acc += bins_[static_cast<std::size_t>(i)];
    if (static_cast<double>(acc) >= target && acc > 0) return (i + 1) * bin_ns_;
  }
  return max_;
}

namespace {
void printHistogram(const char* name, const CycleHistogram& h, std::FILE* out) {
  std::fprintf(out, "%s: n=%" PRIu64 " min=%.1f us mean=%.1f us p50<=%.0f us p99<=%.0f us max=%.1f us\n", name, h.count(),
               static_cast<double>(h.minNs()) * 1e-3, h.meanNs() * 1e-3, static_cast<double>(h.quantileNs(0.5)) * 1e-3,
               static_cast<double>(h.quantileNs(0.99)) * 1e-3, static_cast<double>(h.maxNs()) * 1e-3);
  for (int i = 0; i < CycleHistogram::kBins; ++i) {
    if (h.bin(i) == 0) continue;
    std::fprintf(out, "  [%6.0f, %6.0f) us %" PRIu64 "\n", static_cast<double>(i * h.binNs()) * 1e-3,
                 static_cast<double>((i + 1) * h.binNs()) * 1e-3, h.bin(i));
  }
  if (h.overflow() != 0) {
    std::fprintf(out, "  >= %6.0f us %" PRIu64 "\n", static_cast<double>(CycleHistogram::kBins * h.binNs()) * 1e-3, h.overflow());
  }
}
}  // namespace

void printCycleStats(const CycleStats& s, std::FILE* out) {
  std::fprintf(out, "cycles %" PRIu64 ", overruns %" PRIu64 ", skipped deadlines %" PRIu64 ", worst lateness %.1f us, worst compute %.1f us, worst deadline miss %.1f us\n",
               s.cycles, s.overruns, s.skipped_deadlines, static_cast<double>(s.worst_lateness_ns) * 1e-3,
               static_cast<double>(s.worst_compute_ns) * 1e-3, static_cast<double>(s.worst_miss_ns) * 1e-3);
  printHistogram("compute", s.compute, out);
  printHistogram("lateness", s.lateness, out);
}

}  // namespace ramo::firmware
