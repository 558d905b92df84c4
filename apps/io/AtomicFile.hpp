#pragma once
/// \file AtomicFile.hpp
/// Replace a small file atomically, and the temporaries that make the output layer's files
/// "complete or absent" (internal to the output layer and the run's signal handling).

#include <filesystem>
#include <string_view>

namespace floe::io {

/// Write `text` to `target` through `target` + ".tmp" in the same directory and a rename, which
/// is atomic on POSIX file systems: a reader (or a crash) sees the old file or the new one, never
/// a torn one. Throws OutputError naming the file and the operating system's reason on failure
/// and leaves no temporary behind.
void writeFileAtomically(const std::filesystem::path& target, std::string_view text);

/// Marks `path` as the temporary being written while it lives. A run aborted by a second
/// signal (apps/Interrupt.hpp) removes it from the signal handler, so that the abort leaves
/// every file complete or absent, without even a half-written ".tmp". One at a time: the
/// output is written by one thread.
class PendingTemporary {
  public:
    explicit PendingTemporary(const std::filesystem::path& path);
    ~PendingTemporary();
    PendingTemporary(const PendingTemporary&) = delete;
    PendingTemporary& operator=(const PendingTemporary&) = delete;
};

/// Remove the pending temporary, if any. Async-signal-safe (unlink only).
void removePendingTemporary() noexcept;

} // namespace floe::io
