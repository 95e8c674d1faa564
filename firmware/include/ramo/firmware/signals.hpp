#pragma once
/// Process signals of ramo-firmware. The handlers only set atomics: SIGINT/SIGTERM set
/// stopFlag() (the application then safe-stops and exits cleanly), SIGUSR1 sets
/// reportFlag() (the executor prints its cycle statistics between two cycles).

#include <atomic>

namespace ramo::firmware {

[[nodiscard]] std::atomic<bool>& stopFlag();
[[nodiscard]] std::atomic<bool>& reportFlag();
/// Installs the handlers (sigaction, SA_RESTART not set). Start-up.
void installSignalHandlers();

}  // namespace ramo::firmware
