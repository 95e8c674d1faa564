#include "ramo/firmware/rt_setup.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

namespace ramo::firmware {

namespace {
// Touches `bytes` of stack below the caller's frame (kept out of line so it is real).
__attribute__((noinline)) void prefaultStack(std::size_t bytes) {
  constexpr std::size_t kChunk = 16 * 1024;
  unsigned char buf[kChunk];
  std::memset(buf, 0, kChunk);
  __asm__ __volatile__("" : : "r"(buf) : "memory");  // keep the writes
  if (bytes > kChunk) prefaultStack(bytes - kChunk);
}
}  // namespace

RtReport setUpRealTime(const RtOptions& o) {
  RtReport r;
  if (o.lock_memory) {
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
      r.memory_locked = true;
    } else {
      r.warnings.push_back(std::string("mlockall failed (") + std::strerror(errno) +
                           "): memory is not locked, page faults may delay cycles (raise RLIMIT_MEMLOCK / LimitMEMLOCK=infinity)");
    }
  }
  if (o.prefault_stack_bytes > 0) prefaultStack(o.prefault_stack_bytes);
  if (o.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(static_cast<std::size_t>(o.cpu), &set);
    const int e = pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
    if (e == 0) {
      r.pinned = true;
    } else {
      r.warnings.push_back("CPU affinity to CPU " + std::to_string(o.cpu) + " failed (" + std::strerror(e) + ")");
    }
  }
  if (o.priority > 0) {
    sched_param p{};
    p.sched_priority = o.priority;
    const int e = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p);
    if (e == 0) {
      r.realtime = true;
    } else {
      r.warnings.push_back("SCHED_FIFO priority " + std::to_string(o.priority) + " refused (" + std::strerror(e) +
                           "): this is a NON-REAL-TIME run (grant CAP_SYS_NICE or an rtprio limit, see docs/firmware.md)");
    }
  }
  return r;
}

}  // namespace ramo::firmware
