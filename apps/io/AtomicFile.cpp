#include "apps/io/AtomicFile.hpp"

#include "apps/io/OutputError.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <string>
#include <system_error>

namespace floe::io {

namespace fs = std::filesystem;

namespace {

// The pending temporary's path, readable from a signal handler: a fixed buffer and a flag
// (a std::string could be mid-reallocation when the signal arrives).
char pendingPath[4096];
std::atomic<bool> pendingSet{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler reads pendingSet");

} // namespace

PendingTemporary::PendingTemporary(const fs::path& path) {
    const std::string& s = path.native();
    if (s.size() >= sizeof pendingPath) return; // too long to remember: left for clearOldOutput
    std::memcpy(pendingPath, s.c_str(), s.size() + 1);
    pendingSet.store(true);
}

PendingTemporary::~PendingTemporary() {
    pendingSet.store(false);
}

void removePendingTemporary() noexcept {
    if (pendingSet.load()) ::unlink(pendingPath);
}

void writeFileAtomically(const fs::path& target, std::string_view text) {
    const fs::path tmp = fs::path(target) += ".tmp";
    const PendingTemporary pending(tmp);
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw OutputError(tmp, "cannot open for writing", errno);
    int error = 0;
    for (std::size_t done = 0; done < text.size() && error == 0;) {
        const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0)
            error = n < 0 ? errno : ENOSPC;
        else
            done += static_cast<std::size_t>(n);
    }
    if (::close(fd) != 0 && error == 0) error = errno;
    std::error_code ec;
    if (error != 0) {
        fs::remove(tmp, ec);
        throw OutputError(tmp, "could not write", error);
    }
    fs::rename(tmp, target, ec);
    if (ec) {
        const int reason = ec.value();
        fs::remove(tmp, ec);
        throw OutputError(tmp, "could not rename to " + target.string(), reason);
    }
}

} // namespace floe::io
