/// Clean interruption (issue 16 item 2): a real SIGINT or SIGTERM sent to a real run of the
/// floesph executable. The first signal ends the run after the step in progress with a
/// snapshot, the probes, run.json ("status": "interrupted") and the command to continue, exit
/// 130 / 143; the printed command continues it. A second signal aborts at once and leaves
/// every file already written complete.

#include "ChildRun.hpp"
#include "FloesphRunner.hpp"
#include "OutputCheck.hpp"
#include "TempDir.hpp"

#include "apps/io/SnapshotReader.hpp"
#include "apps/io/SnapshotWriter.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using floe::test::ChildRun;
using floe::test::readText;
using floe::test::runFloesph;
using floe::test::waitForFile;
using floe::test::writeCase;

namespace {

/// Water at rest 0.12 m deep (30 × 12 particles), snapshots every 0.01 s; t_end comes from the
/// command line, long enough that the run is still going when the signal comes (still water
/// runs for ever; a dam break this small blows up after about half a second).
std::string stillWater(const fs::path& out) {
    std::ostringstream s;
    s << "[case]\ndx = 0.01\nt_end = 0.04\n[fluid]\nu_max = 1.0\n[geometry]\n"
         "tank = 0 0 0.3 0.3\nfluid_block = 0 0 0.3 0.12\n[probes]\nprobe = front front 0 0\n"
         "interval = 0.002\n[output]\ndir = "
      << out.string() << "\nsnapshot_interval = 0.01\n";
    return s.str();
}

/// The time of the last line of probes.csv (its first column).
std::string lastProbeTime(const fs::path& file) {
    const std::string text = readText(file);
    const auto start = text.rfind('\n', text.size() - 2) + 1;
    return text.substr(start, text.find(',', start) - start);
}

std::string after(const std::string& text, const std::string& marker) {
    const auto at = text.find(marker);
    if (at == std::string::npos) return "";
    const auto from = at + marker.size();
    return text.substr(from, text.find('\n', from) - from);
}

} // namespace

TEST(Interrupt, FirstSignalStopsAfterTheStepWithASnapshotToResumeFrom) {
    for (const int sig : {SIGINT, SIGTERM}) {
        SCOPED_TRACE(sig == SIGINT ? "SIGINT" : "SIGTERM");
        floe::test::TempDir tmp("interrupt");
        const fs::path out = tmp.path() / "out";
        const auto f = writeCase(tmp.path(), stillWater(out));
        ChildRun run("run " + f.string() + " --case.t_end=5 --no-progress --threads 1",
                     tmp.path() / "log.txt");
        ASSERT_TRUE(run.started());
        ASSERT_TRUE(waitForFile(out / "snap_000001.h5", run)) << readText(tmp.path() / "log.txt");
        run.signal(sig);
        ASSERT_TRUE(run.wait()) << "the run did not stop after " << sig;
        const std::string log = readText(tmp.path() / "log.txt");
        EXPECT_EQ(run.exitCode(), 128 + sig) << log;

        // run.json names the snapshot, which is the last one written, at the time of the last
        // probe line.
        const std::string json = readText(out / "run.json");
        EXPECT_NE(json.find("\"status\": \"interrupted\""), std::string::npos) << json;
        EXPECT_NE(json.find(sig == SIGINT ? "\"SIGINT\"" : "\"SIGTERM\""), std::string::npos);
        const std::size_t snapshots = floe::test::expectCompleteFiles(out);
        ASSERT_GE(snapshots, 2u);
        const fs::path last = out / floe::io::SnapshotWriter::fileName(snapshots - 1);
        EXPECT_NE(json.find("\"resume_from\": \"" + last.string() + "\""), std::string::npos)
            << json;
        const floe::io::SnapshotReader snap(last);
        // At 0.01 s when the signal came just after that snapshot, between two steps.
        EXPECT_GE(snap.time(), 0.01);
        EXPECT_LT(snap.time(), 5.0);
        EXPECT_EQ(std::stod(lastProbeTime(out / "probes.csv")), snap.time());

        // The printed command continues the run (here only to 0.01 s past the snapshot).
        std::string cmd = after(log, "floesph: to continue: floesph ");
        ASSERT_FALSE(cmd.empty()) << log;
        EXPECT_NE(cmd.find("--resume " + last.string()), std::string::npos) << cmd;
        EXPECT_NE(cmd.find("--threads 1"), std::string::npos) << cmd;
        EXPECT_NE(cmd.find("--output.dir=" + out.string() + "_resumed"), std::string::npos) << cmd;
        std::ostringstream end;
        end.precision(17);
        end << "--case.t_end=" << snap.time() + 0.01;
        floe::test::replace(cmd, "--case.t_end=5", end.str());
        const auto resumed = runFloesph(cmd);
        EXPECT_EQ(resumed.code, 0) << cmd << "\n" << resumed.output;
        const std::string rjson = readText(fs::path(out.string() + "_resumed") / "run.json");
        EXPECT_NE(rjson.find("\"status\": \"completed\""), std::string::npos) << rjson;
        EXPECT_NE(rjson.find("\"resumed_from\""), std::string::npos) << rjson;
    }
}

TEST(Interrupt, SecondSignalAbortsAtOnceLeavingCompleteFiles) {
    floe::test::TempDir tmp("interrupt2");
    const fs::path out = tmp.path() / "out";
    const auto f = writeCase(tmp.path(), stillWater(out));
    ChildRun run("run " + f.string() + " --case.t_end=5 --no-progress --threads 1",
                 tmp.path() / "log.txt");
    ASSERT_TRUE(waitForFile(out / "snap_000001.h5", run)) << readText(tmp.path() / "log.txt");
    // Back to back: the first is noted, the second arrives long before the step is over.
    run.signal(SIGINT);
    run.signal(SIGTERM);
    ASSERT_TRUE(run.wait());
    EXPECT_EQ(run.killedBy(), SIGTERM)
        << "exit code " << run.exitCode() << ": " << readText(tmp.path() / "log.txt");
    EXPECT_GE(floe::test::expectCompleteFiles(out), 2u);
    // Aborted, so no final report: run.json is absent (never half there).
    EXPECT_FALSE(fs::exists(out / "run.json"));
}
