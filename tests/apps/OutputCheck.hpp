#pragma once
/// \file OutputCheck.hpp
/// "Every file complete or absent": what the interruption and output-fault tests check of an
/// output folder after a run was stopped, aborted or refused the disk.

#include "TempDir.hpp"

#include "apps/io/SnapshotReader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>

namespace floe::test {

/// Lines of probes.csv: each complete (ends in a newline) with the header's number of columns.
/// Returns the number of data lines.
inline std::size_t expectWholeProbeLines(const std::filesystem::path& file) {
    const std::string text = readText(file);
    EXPECT_FALSE(text.empty()) << file;
    if (text.empty()) return 0;
    EXPECT_EQ(text.back(), '\n') << file << " ends in a partial line";
    std::istringstream in(text);
    std::string header, line;
    std::getline(in, header);
    const auto columns = std::count(header.begin(), header.end(), ',');
    std::size_t n = 0;
    while (std::getline(in, line)) {
        EXPECT_EQ(std::count(line.begin(), line.end(), ','), columns) << "line " << n + 2;
        ++n;
    }
    return n;
}

/// No temporary left, every snapshot readable to its last value, run.json and particles.xmf
/// whole when present, probes.csv of whole lines. Returns the number of snapshots.
inline std::size_t expectCompleteFiles(const std::filesystem::path& dir) {
    std::size_t snapshots = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        EXPECT_NE(e.path().extension(), ".tmp") << "temporary left behind: " << name;
        if (name.rfind("snap_", 0) == 0 && e.path().extension() == ".h5") {
            try {
                const io::SnapshotReader r(e.path());
                EXPECT_EQ(r.vector("fluid", "position").size(), r.count("fluid")) << name;
                ++snapshots;
            } catch (const std::exception& x) {
                ADD_FAILURE() << name << " unreadable: " << x.what();
            }
        }
    }
    if (std::filesystem::exists(dir / "run.json")) {
        const std::string json = readText(dir / "run.json");
        EXPECT_GE(json.size(), 3u);
        if (json.size() >= 2) {
            EXPECT_EQ(json.substr(json.size() - 2), "}\n");
        }
    }
    if (std::filesystem::exists(dir / "particles.xmf")) {
        const std::string x = readText(dir / "particles.xmf");
        EXPECT_NE(x.find("</Xdmf>\n"), std::string::npos) << "particles.xmf is torn";
    }
    if (std::filesystem::exists(dir / "probes.csv")) expectWholeProbeLines(dir / "probes.csv");
    return snapshots;
}

} // namespace floe::test
