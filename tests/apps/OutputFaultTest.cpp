/// Output faults (issue 16 item 3): an output folder that cannot be made or vanishes during
/// the run, and a full disk (a file-size limit, RLIMIT_FSIZE, on the child floesph). Each is
/// exit code 1 with the path and the operating system's reason, and the files already written
/// stay complete (written under a temporary name and renamed; probes.csv cut back to its last
/// whole line).

#include "ChildRun.hpp"
#include "FloesphRunner.hpp"
#include "OutputCheck.hpp"
#include "TempDir.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace fs = std::filesystem;
using floe::test::ChildRun;
using floe::test::readText;
using floe::test::runFloesph;
using floe::test::waitForFile;
using floe::test::writeCase;

namespace {

/// Water at rest (30 × 12 particles), which runs for ever: the faults come long before t_end.
std::string stillWater(const fs::path& out, double snapshotInterval, double probeInterval) {
    std::ostringstream s;
    s << "[case]\ndx = 0.01\nt_end = 5\n[fluid]\nu_max = 1.0\n[geometry]\n"
         "tank = 0 0 0.3 0.3\nfluid_block = 0 0 0.3 0.12\n[probes]\nprobe = front front 0 0\n"
         "interval = "
      << probeInterval << "\n[output]\ndir = " << out.string()
      << "\nsnapshot_interval = " << snapshotInterval << "\n";
    return s.str();
}

bool contains(const std::string& text, const std::string& word) {
    return text.find(word) != std::string::npos;
}

} // namespace

TEST(OutputFault, FolderThatCannotBeMadeIsExitOneWithTheReason) {
    floe::test::TempDir tmp("outfault");
    std::ofstream(tmp.path() / "file") << "a file, not a folder\n";
    const fs::path out = tmp.path() / "file" / "out";
    const auto f = writeCase(tmp.path(), stillWater(out, 0.01, 0.002));
    const auto r = runFloesph("run " + f.string() + " --no-progress --case.t_end=0.01");
    EXPECT_EQ(r.code, 1) << r.output;
    EXPECT_TRUE(contains(r.output, out.string())) << r.output;
    EXPECT_TRUE(contains(r.output, "output.dir")) << r.output;
    EXPECT_TRUE(contains(r.output, "Not a directory")) << r.output;
}

TEST(OutputFault, FolderThatVanishesStopsTheRunWithExitOne) {
    floe::test::TempDir tmp("outfault");
    const fs::path out = tmp.path() / "out";
    const auto f = writeCase(tmp.path(), stillWater(out, 0.01, 0.002));
    ChildRun run("run " + f.string() + " --no-progress --threads 1", tmp.path() / "log.txt");
    ASSERT_TRUE(waitForFile(out / "snap_000001.h5", run)) << readText(tmp.path() / "log.txt");
    // Renamed away in one step rather than removed file by file: the running child keeps
    // creating files in the folder, and remove_all racing it fails with "Directory not
    // empty" (seen in CI). The renamed folder goes with the temporary directory.
    fs::rename(out, tmp.path() / "gone");
    ASSERT_TRUE(run.wait());
    const std::string log = readText(tmp.path() / "log.txt");
    EXPECT_EQ(run.exitCode(), 1) << log;
    EXPECT_TRUE(contains(log, out.string())) << log;
    EXPECT_TRUE(contains(log, "No such file or directory")) << log;
    EXPECT_TRUE(contains(log, "the output could not be written")) << log;
}

TEST(OutputFault, FullDiskAtTheFirstSnapshotLeavesNoSnapshot) {
    floe::test::TempDir tmp("outfault");
    const fs::path out = tmp.path() / "out";
    const auto f = writeCase(tmp.path(), stillWater(out, 0.01, 0.002));
    // 4 KiB: the probe header fits, no snapshot does.
    ChildRun run("run " + f.string() + " --no-progress --threads 1", tmp.path() / "log.txt", 4096);
    ASSERT_TRUE(run.wait());
    const std::string log = readText(tmp.path() / "log.txt");
    EXPECT_EQ(run.exitCode(), 1) << log;
    EXPECT_TRUE(contains(log, (out / "snap_000000.h5.tmp").string())) << log;
    EXPECT_TRUE(contains(log, "File too large")) << log;
    EXPECT_EQ(floe::test::expectCompleteFiles(out), 0u);
    EXPECT_FALSE(fs::exists(out / "snap_000000.h5"));
}

TEST(OutputFault, FullDiskInTheProbesKeepsWholeLines) {
    floe::test::TempDir tmp("outfault");
    const fs::path out = tmp.path() / "out", probe = tmp.path() / "probe";
    // The size of one snapshot of this case, from a run without a limit.
    const auto f = writeCase(tmp.path(), stillWater(out, 1.0, 0.0));
    ASSERT_EQ(runFloesph("run " + f.string() +
                         " --no-progress --case.t_end=0.001 "
                         "--output.dir=" +
                         probe.string())
                  .code,
              0);
    const long snapshotBytes = static_cast<long>(fs::file_size(probe / "snap_000000.h5"));
    // Snapshots (all of one size, one a second of simulated time) and particles.xmf fit;
    // probes.csv, a line every step, outgrows the limit.
    const long limit = snapshotBytes + 4096;
    ChildRun run("run " + f.string() + " --no-progress --threads 1", tmp.path() / "log.txt", limit);
    ASSERT_TRUE(run.wait());
    const std::string log = readText(tmp.path() / "log.txt");
    EXPECT_EQ(run.exitCode(), 1) << log;
    EXPECT_TRUE(contains(log, (out / "probes.csv").string())) << log;
    EXPECT_TRUE(contains(log, "File too large")) << log;
    EXPECT_GE(floe::test::expectCompleteFiles(out), 1u);
    const auto lines = floe::test::expectWholeProbeLines(out / "probes.csv");
    EXPECT_GT(lines, 10u);
    EXPECT_LE(static_cast<long>(fs::file_size(out / "probes.csv")), limit);
    // run.json is written whole (it is smaller than the limit) and says why the run stopped.
    const std::string json = readText(out / "run.json");
    EXPECT_TRUE(contains(json, "\"status\": \"failed: output: ")) << json;
}
