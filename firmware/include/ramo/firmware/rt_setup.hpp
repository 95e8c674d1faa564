#pragma once
/// Real-time set-up of the cycle thread (start-up only): mlockall, stack prefault,
/// SCHED_FIFO, CPU affinity. Each step that the system refuses (no CAP_SYS_NICE / rtprio
/// limit, memlock limit) gives a clear warning in RtReport::warnings and the run goes on
/// as a non-real-time run; it is never silent.

#include <string>
#include <vector>

namespace ramo::firmware {

struct RtOptions {
  int priority = 80;        ///< SCHED_FIFO priority 1..99; 0 = stay SCHED_OTHER
  int cpu = -1;             ///< pin the calling thread to this CPU; -1 = no pinning
  bool lock_memory = true;  ///< mlockall(MCL_CURRENT | MCL_FUTURE)
  std::size_t prefault_stack_bytes = 512 * 1024;  ///< touched once so the cycle never page-faults on the stack
};

struct RtReport {
  bool memory_locked = false;
  bool realtime = false;  ///< SCHED_FIFO in effect
  bool pinned = false;
  std::vector<std::string> warnings;
};

/// Applies the options to the calling thread.
[[nodiscard]] RtReport setUpRealTime(const RtOptions& options);

}  // namespace ramo::firmware
