#pragma once
/// \file TempDir.hpp
/// A fresh temporary directory per test, removed afterwards; and reading a file back whole.
/// Shared by every test executable (tests/support is on their include path): each TempDir is a
/// new folder made by mkdtemp under the system temp directory, so tests run in parallel
/// (`ctest -j`) or from two checkouts at once never write into each other's folders.
/// FLOESPH_KEEP_TEST_DIRS=1 in the environment keeps the folders (their paths are printed) to
/// look at a failed test's output.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace floe::test {

class TempDir {
  public:
    /// A new folder TMP/floesph_<tag>_XXXXXX (tag: what the test is, for a human reading TMP).
    explicit TempDir(const std::string& tag = "test") {
        std::string pattern =
            (std::filesystem::temp_directory_path() / ("floesph_" + tag + "_XXXXXX")).string();
        if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed for " + pattern);
        path_ = pattern;
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    ~TempDir() {
        const char* keep = std::getenv("FLOESPH_KEEP_TEST_DIRS");
        if (keep && *keep && std::string(keep) != "0") {
            std::cerr << "kept " << path_.string() << "\n";
            return;
        }
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    const std::filesystem::path& path() const { return path_; }

  private:
    std::filesystem::path path_;
};

/// The whole content of `file` ("" if it cannot be read).
inline std::string readText(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace floe::test
