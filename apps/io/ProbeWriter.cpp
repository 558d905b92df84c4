#include "apps/io/ProbeWriter.hpp"

#include "apps/io/OutputError.hpp"
#include "core/Error.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <set>
#include <stdexcept>
#include <utility>

namespace floe::io {

namespace {

void appendNumber(std::string& line, double x) {
    // Shortest round-trip form: exact, and shorter than a fixed %.17g for most values.
    char buf[32];
    const auto result = std::to_chars(buf, buf + sizeof buf, x);
    line.append(buf, result.ptr);
}

} // namespace

ProbeWriter::ProbeWriter(std::filesystem::path file, std::vector<std::string> names)
    : path_(std::move(file)), names_(std::move(names)) {
    std::set<std::string> seen{"t"};
    for (const std::string& name : names_) {
        if (name.empty() || name.find_first_of(",\"\r\n") != std::string::npos)
            throw InputError("probes: probe name '" + name +
                             "' must be non-empty and contain no comma, quote or line break");
        if (!seen.insert(name).second)
            throw InputError("probes: probe name '" + name + "' is used twice (or is 't')");
    }
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd_ < 0) throw OutputError(path_, "cannot create the probe file", errno);
    std::string header = "t";
    for (const std::string& name : names_)
        header += "," + name;
    header += '\n';
    pending_ = std::move(header);
    // The header goes out at once so that a run that dies early still leaves a readable file.
    flush();
}

ProbeWriter::ProbeWriter(ProbeWriter&& other) noexcept
    : path_(std::move(other.path_)), names_(std::move(other.names_)),
      fd_(std::exchange(other.fd_, -1)), pending_(std::move(other.pending_)),
      written_(other.written_), lastFlush_(other.lastFlush_) {}

ProbeWriter& ProbeWriter::operator=(ProbeWriter&& other) noexcept {
    if (this != &other) {
        if (fd_ >= 0) ::close(fd_);
        path_ = std::move(other.path_);
        names_ = std::move(other.names_);
        fd_ = std::exchange(other.fd_, -1);
        pending_ = std::move(other.pending_);
        written_ = other.written_;
        lastFlush_ = other.lastFlush_;
    }
    return *this;
}

ProbeWriter::~ProbeWriter() {
    if (fd_ < 0) return;
    try {
        flush();
    } catch (const OutputError&) {
        // A destructor cannot report; the file ends at its last complete line.
    }
    ::close(fd_);
}

void ProbeWriter::write(Real t, std::span<const Real> values) {
    if (fd_ < 0) throw std::logic_error("probes: write after close on " + path_.string());
    if (values.size() != names_.size())
        throw std::invalid_argument("probes: " + std::to_string(values.size()) + " values for " +
                                    std::to_string(names_.size()) + " probes");
    appendNumber(pending_, t);
    for (const Real v : values) {
        pending_ += ',';
        appendNumber(pending_, v);
    }
    pending_ += '\n';
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - lastFlush_).count() > kFlushIntervalSeconds ||
        pending_.size() > kBufferBytes)
        flush();
}

void ProbeWriter::flush() {
    if (fd_ < 0) return;
    std::size_t done = 0;
    while (done < pending_.size()) {
        const ssize_t n = ::write(fd_, pending_.data() + done, pending_.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const int error = n < 0 ? errno : ENOSPC;
            // Cut a partly written line off again, so that the file holds whole lines only.
            // The lines not written are dropped: the run stops here.
            if (::ftruncate(fd_, static_cast<off_t>(written_)) == 0)
                (void)::lseek(fd_, static_cast<off_t>(written_), SEEK_SET);
            pending_.clear();
            throw OutputError(path_, "could not write the probes", error);
        }
        done += static_cast<std::size_t>(n);
    }
    written_ += static_cast<long long>(pending_.size());
    pending_.clear();
    lastFlush_ = std::chrono::steady_clock::now();
}

void ProbeWriter::close() {
    if (fd_ < 0) return;
    flush();
    if (::close(std::exchange(fd_, -1)) != 0)
        throw OutputError(path_, "could not finish writing the probes", errno);
}

} // namespace floe::io
