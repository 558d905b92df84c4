#pragma once
/// \file Interrupt.hpp
/// Clean interruption of a run (README, "Stopping and resuming a run"). While an
/// InterruptGuard lives, the first SIGINT or SIGTERM is only noted: the driver loop finishes
/// the step it is in, writes a snapshot, the probes and run.json ("status": "interrupted")
/// and exits 128 + the signal (130, 143). A second signal aborts at once with the default
/// action: the files already written are complete (each is written under a temporary name
/// and renamed, probes.csv only grows by whole lines) and the temporary being written, if
/// any, is removed by the handler.

namespace floe::app {

class InterruptGuard {
  public:
    /// Installs the handlers (and clears an earlier guard's note).
    InterruptGuard();
    /// Restores the dispositions found at construction.
    ~InterruptGuard();
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;

    /// The signal noted (SIGINT or SIGTERM), or 0.
    static int caught();
};

/// "SIGINT", "SIGTERM" or "a signal".
const char* signalName(int sig);

} // namespace floe::app
