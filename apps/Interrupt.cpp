#include "apps/Interrupt.hpp"

#include "apps/io/AtomicFile.hpp"

#include <csignal>

namespace floe::app {

namespace {

volatile std::sig_atomic_t noted = 0;
struct sigaction previousInt, previousTerm;

extern "C" void onSignal(int sig) {
    if (noted == 0) {
        noted = sig;
        return;
    }
    // The second signal: no more waiting for the step. Remove the half-written temporary and
    // die of the signal itself (the shell then reports 130 / 143 as for any killed program).
    io::removePendingTemporary();
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    sigaction(sig, &dfl, nullptr);
    // Blocked while this handler runs: delivered, with the default action, when it returns.
    raise(sig);
}

} // namespace

InterruptGuard::InterruptGuard() {
    noted = 0;
    struct sigaction a {};
    a.sa_handler = onSignal;
    sigemptyset(&a.sa_mask);
    // Block the other one too while a handler runs, so that the two never interleave.
    sigaddset(&a.sa_mask, SIGINT);
    sigaddset(&a.sa_mask, SIGTERM);
    a.sa_flags = SA_RESTART; // the file writes in progress go on
    sigaction(SIGINT, &a, &previousInt);
    sigaction(SIGTERM, &a, &previousTerm);
}

InterruptGuard::~InterruptGuard() {
    sigaction(SIGINT, &previousInt, nullptr);
    sigaction(SIGTERM, &previousTerm, nullptr);
}

int InterruptGuard::caught() {
    return noted;
}

const char* signalName(int sig) {
    if (sig == SIGINT) return "SIGINT";
    if (sig == SIGTERM) return "SIGTERM";
    return "a signal";
}

} // namespace floe::app
