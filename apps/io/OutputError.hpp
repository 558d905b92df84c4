#pragma once
/// \file OutputError.hpp
/// A failure of the operating system to write the run's output (folder gone or unwritable,
/// disk full, file-size limit). Not bad input: the case was fine, the machine refused, so
/// apps/ maps it to exit code 1 like a failed run, and keeps what was written before it.

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace floe::io {

class OutputError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
    /// "<path>: <what> (<strerror(osError)>)"; osError 0 leaves the reason out.
    OutputError(const std::filesystem::path& path, const std::string& what, int osError)
        : std::runtime_error(
              path.string() + ": " + what +
              (osError != 0 ? " (" + std::string(std::strerror(osError)) + ")" : std::string())) {}
};

} // namespace floe::io
