#pragma once
/// \file ProbeWriter.hpp
/// Time series of named probes in `probes.csv`: header `t,name1,name2,...`, then one line per
/// write with every number in its shortest exactly-round-tripping form (never less precise than
/// %.17g). NaN and infinities are written as `nan`, `inf`, `-inf` (numpy reads these).
///
/// The file only ever grows by whole lines: lines are gathered in the writer's own buffer and
/// handed to the operating system in one write(2) per flush, and a write that fails (disk
/// full, file-size limit, folder gone) is cut back to the last complete line before the
/// OutputError is thrown. So a run that is killed, aborted or refused more disk leaves a
/// probes.csv of complete lines.

#include "core/Types.hpp"

#include <chrono>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace floe::io {

class ProbeWriter {
  public:
    /// Creates (truncates) `file` and writes the header. Names must be non-empty, unique, not
    /// "t", and free of commas, quotes and line breaks (InputError otherwise), so the CSV needs
    /// no quoting. OutputError when the file cannot be created or written.
    ProbeWriter(std::filesystem::path file, std::vector<std::string> names);
    ProbeWriter(const ProbeWriter&) = delete;
    ProbeWriter& operator=(const ProbeWriter&) = delete;
    ProbeWriter(ProbeWriter&& other) noexcept;
    ProbeWriter& operator=(ProbeWriter&& other) noexcept;
    /// Flushes and closes.
    ~ProbeWriter();

    /// Append one line. `values` must hold one value per probe name (std::invalid_argument).
    /// The file is flushed when more than `flushIntervalSeconds` of wall time have passed since
    /// the last flush, so a crashed or killed run loses at most that much.
    void write(Real t, std::span<const Real> values);
    /// Push buffered lines to the operating system now (OutputError on failure, the file then
    /// ending at its last complete line).
    void flush();
    /// Flush and close; later writes throw std::logic_error. OutputError on failure.
    void close();

    const std::vector<std::string>& names() const { return names_; }
    const std::filesystem::path& path() const { return path_; }

    /// Wall-time bound between flushes.
    static constexpr double kFlushIntervalSeconds = 2.0;
    /// Buffered lines beyond this many bytes are flushed at once.
    static constexpr std::size_t kBufferBytes = 1 << 14;

  private:
    std::filesystem::path path_;
    std::vector<std::string> names_;
    int fd_ = -1;
    std::string pending_;   ///< complete lines not yet written
    long long written_ = 0; ///< bytes of complete lines in the file
    std::chrono::steady_clock::time_point lastFlush_;
};

} // namespace floe::io
