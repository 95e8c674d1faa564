#include "ramo/firmware/signals.hpp"

#include <csignal>

namespace ramo::firmware {

namespace {
std::atomic<bool> g_stop{false};
std::atomic<bool> g_report{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal flags must be lock-free");

extern "C" void onStopSignal(int) { g_stop.store(true, std::memory_order_relaxed); }
extern "C" void onReportSignal(int) { g_report.store(true, std::memory_order_relaxed); }
}  // namespace

std::atomic<bool>& stopFlag() { return g_stop; }
std::atomic<bool>& reportFlag() { return g_report; }

void installSignalHandlers() {
  struct sigaction sa {};
  sigemptyset(&sa.sa_mask);
  sa.sa_handler = onStopSignal;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  sa.sa_handler = onReportSignal;
  sigaction(SIGUSR1, &sa, nullptr);
}

}  // namespace ramo::firmware
