/// Exact restart (issue 16 item 1): a run continued with `floesph run CASE --resume SNAP` ends
/// bit for bit where the uninterrupted run ends, on the same or another thread count: every
/// dataset of the last
/// snapshot (the particle sets and the restart_* state) is equal, and probes.csv is the same
/// byte for byte after the snapshot's time. Fluid mode (the small dam break, from an output
/// snapshot and from the snapshot an interrupted run wrote between output times) and solid
/// mode (a small cantilever under a ramped point load) and coupled mode (a moored floe under a
/// point load; a gate with each of the five interface schemes).

#include "ChildRun.hpp"
#include "FloesphRunner.hpp"
#include "TempDir.hpp"

#include "apps/io/SnapshotReader.hpp"
#include "apps/io/SnapshotWriter.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <csignal>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using floe::test::readText;
using floe::test::runFloesph;
using floe::test::writeCase;

namespace {

using Datasets = std::map<std::string, std::vector<double>>;

/// Every dataset of an HDF5 file by path, read as float64.
Datasets allDatasets(const fs::path& file) {
    Datasets out;
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    EXPECT_GE(f, 0) << file;
    if (f < 0) return out;
    auto visit = [](hid_t g, const char* name, const H5O_info_t* info, void* data) -> herr_t {
        if (info->type != H5O_TYPE_DATASET) return 0;
        const hid_t d = H5Dopen2(g, name, H5P_DEFAULT);
        const hid_t space = H5Dget_space(d);
        std::vector<double> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
        if (!v.empty()) H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
        H5Sclose(space);
        H5Dclose(d);
        (*static_cast<Datasets*>(data))[name] = std::move(v);
        return 0;
    };
    H5Ovisit(f, H5_INDEX_NAME, H5_ITER_INC, visit, &out);
    H5Fclose(f);
    return out;
}

/// Both snapshots hold the same datasets with the same values, bit for bit.
void expectSameSnapshot(const fs::path& a, const fs::path& b) {
    const floe::io::SnapshotReader ra(a), rb(b);
    EXPECT_EQ(ra.time(), rb.time());
    EXPECT_EQ(ra.step(), rb.step());
    const Datasets da = allDatasets(a), db = allDatasets(b);
    EXPECT_GT(da.size(), 10u) << "the snapshot should carry the restart state";
    ASSERT_EQ(da.size(), db.size());
    for (const auto& [name, values] : da) {
        const auto other = db.find(name);
        ASSERT_NE(other, db.end()) << name;
        ASSERT_EQ(values.size(), other->second.size()) << name;
        std::size_t differ = 0;
        for (std::size_t k = 0; k < values.size(); ++k)
            differ += std::memcmp(&values[k], &other->second[k], sizeof(double)) != 0;
        EXPECT_EQ(differ, 0u) << name << ": " << differ << " of " << values.size() << " differ";
    }
}

/// The lines of probes.csv after the header whose time is later than `t`.
std::string probesAfter(const fs::path& file, double t) {
    std::istringstream in(readText(file));
    std::string line, out;
    std::getline(in, line);
    while (std::getline(in, line))
        if (std::stod(line.substr(0, line.find(','))) > t) out += line + "\n";
    return out;
}

std::string damBreak(const fs::path& out, const std::string& tEnd) {
    std::ostringstream s;
    s << "[case]\ndx = 0.01\nt_end = " << tEnd
      << "\n[fluid]\nu_max = 1.0\n[geometry]\n"
         "tank = 0 0 0.3 0.3\nfluid_block = 0 0 0.08 0.16\n[probes]\nprobe = front front 0 0\n"
         "interval = 0.001\n[output]\ndir = "
      << out.string() << "\nsnapshot_interval = 0.01\n";
    return s.str();
}

/// Run to the end; resume from `snapshot` of that run into `resumed`; compare the ends.
void expectExactResume(const fs::path& caseFile, const fs::path& full, const fs::path& snapshot,
                       const fs::path& resumed, const fs::path& lastFull,
                       const fs::path& lastResumed, int threads = 1) {
    const auto r = runFloesph("run " + caseFile.string() + " --no-progress --threads " +
                              std::to_string(threads) + " --output.dir=" + resumed.string() +
                              " --resume " + snapshot.string());
    ASSERT_EQ(r.code, 0) << r.output;
    expectSameSnapshot(lastFull, lastResumed);
    const double t = floe::io::SnapshotReader(snapshot).time();
    const std::string a = probesAfter(full / "probes.csv", t);
    EXPECT_GT(floe::test::lineCount(a), 5u);
    EXPECT_EQ(a, probesAfter(resumed / "probes.csv", t));
}

} // namespace

TEST(ExactRestart, FluidRunResumedFromAnOutputSnapshotEndsBitForBit) {
    floe::test::TempDir tmp("exact");
    const fs::path full = tmp.path() / "full", resumed = tmp.path() / "resumed";
    const auto f = writeCase(tmp.path(), damBreak(full, "0.04"));
    const auto r = runFloesph("run " + f.string() + " --no-progress --threads 1");
    ASSERT_EQ(r.code, 0) << r.output;
    // From t = 0.02 s (step 81, between two re-sorts of the store, every 25 steps).
    expectExactResume(f, full, full / "snap_000002.h5", resumed, full / "snap_000004.h5",
                      resumed / "snap_000002.h5");
    // The snapshot the resumed run starts with is the one it resumed from.
    expectSameSnapshot(full / "snap_000002.h5", resumed / "snap_000000.h5");
}

TEST(ExactRestart, FluidRunInterruptedBetweenOutputTimesResumesBitForBit) {
    floe::test::TempDir tmp("exact");
    const fs::path full = tmp.path() / "full", stopped = tmp.path() / "stopped";
    const fs::path resumed = tmp.path() / "resumed";
    // Still water (it runs for ever, so the run is still going when the signal comes),
    // snapshots every 0.05 s to t_end = 0.5 s.
    std::string text = damBreak(full, "0.5");
    floe::test::replace(text, "fluid_block = 0 0 0.08 0.16", "fluid_block = 0 0 0.3 0.12");
    floe::test::replace(text, "snapshot_interval = 0.01", "snapshot_interval = 0.05");
    const auto f = writeCase(tmp.path(), text);
    ASSERT_EQ(runFloesph("run " + f.string() + " --no-progress --threads 1").code, 0);
    // The same run, stopped by SIGINT wherever it happens to be after its second snapshot
    // (t = 0.1 s; the signal comes a few steps later, between output times).
    floe::test::ChildRun run("run " + f.string() +
                                 " --no-progress --threads 1 --output.dir=" + stopped.string(),
                             tmp.path() / "log.txt");
    ASSERT_TRUE(floe::test::waitForFile(stopped / "snap_000002.h5", run));
    run.signal(SIGINT);
    ASSERT_TRUE(run.wait());
    ASSERT_EQ(run.exitCode(), 130) << readText(tmp.path() / "log.txt");
    std::size_t n = 0;
    while (fs::exists(stopped / floe::io::SnapshotWriter::fileName(n)))
        ++n;
    const fs::path snap = stopped / floe::io::SnapshotWriter::fileName(n - 1);
    // The resumed run lands on the uninterrupted run's output times: its last snapshot is the
    // state at t_end = 0.5 s, the full run's snap_000010.
    const auto r = runFloesph("run " + f.string() + " --no-progress --threads 1 --output.dir=" +
                              resumed.string() + " --resume " + snap.string());
    ASSERT_EQ(r.code, 0) << r.output;
    std::size_t m = 0;
    while (fs::exists(resumed / floe::io::SnapshotWriter::fileName(m)))
        ++m;
    expectSameSnapshot(full / "snap_000010.h5",
                       resumed / floe::io::SnapshotWriter::fileName(m - 1));
    const double t = floe::io::SnapshotReader(snap).time();
    const std::string a = probesAfter(full / "probes.csv", t);
    EXPECT_GT(floe::test::lineCount(a), 5u);
    EXPECT_EQ(a, probesAfter(resumed / "probes.csv", t));
}

TEST(ExactRestart, SolidRunUnderALoadResumedEndsBitForBit) {
    floe::test::TempDir tmp("exact");
    const fs::path full = tmp.path() / "full", resumed = tmp.path() / "resumed";
    std::ostringstream s;
    s << "[case]\nmode = solid\ndx = 0.005\nt_end = 0.01\n[solid]\nE = 2.0e6\nnu = 0.3975\n"
         "rho0 = 1000\nplate = -0.02 -0.01 0.1 0.01\nclamp = -0.02 -0.01 0 0.01\n"
         "[load]\npoint = 0.1 0 0 -5 0.004\n[probes]\nprobe = tip_dy tip_dy 0.1 0\n"
         "interval = 0.0002\n[output]\ndir = "
      << full.string() << "\nsnapshot_interval = 0.0025\n";
    const auto f = writeCase(tmp.path(), s.str());
    const auto r = runFloesph("run " + f.string() + " --no-progress --threads 1");
    ASSERT_EQ(r.code, 0) << r.output;
    expectExactResume(f, full, full / "snap_000001.h5", resumed, full / "snap_000004.h5",
                      resumed / "snap_000003.h5");
}

TEST(ExactRestart, CoupledFloeWithMooringAndLoadResumedEndsBitForBit) {
    floe::test::TempDir tmp("exact");
    const fs::path full = tmp.path() / "full", resumed = tmp.path() / "resumed";
    // FloeCliTest's tiny floe: carved out of the water, moored, under a ramped point load.
    std::ostringstream s;
    s << "[case]\nmode = coupled\ndx = 0.01\nt_end = 0.006\nkappa = 1.5\n[fluid]\n"
         "u_max = 1.0\n[geometry]\ntank = 0 0 0.4 0.2\nfluid_block = 0 0 0.4 0.1\n[solid]\n"
         "rho0 = 500\nE = 1e6\nnu = 0.3\ndx = 0.005\nplate = 0.15 0.08 0.25 0.11\n"
         "[mooring]\nline = 0.1525 0.0825 0.0 0.0 100 0.5\n[load]\npoint = 0.2 0.11 0 -1 0.002\n"
         "[probes]\nprobe = heave heave\nprobe = flexure_mid flexure 0.2\n"
         "probe = tension mooring_tension 1\ninterval = 0.0002\n[output]\ndir = "
      << full.string() << "\nsnapshot_interval = 0.002\n";
    const auto f = writeCase(tmp.path(), s.str());
    const auto r = runFloesph("run " + f.string() + " --no-progress --threads 1");
    ASSERT_EQ(r.code, 0) << r.output;
    expectExactResume(f, full, full / "snap_000001.h5", resumed, full / "snap_000003.h5",
                      resumed / "snap_000002.h5");
    // Resumed on another thread count (as post/floe_flexure_sweep.py --jobs may): the same bits.
    expectExactResume(f, full, full / "snap_000001.h5", tmp.path() / "resumed_2threads",
                      full / "snap_000003.h5", tmp.path() / "resumed_2threads" / "snap_000002.h5",
                      2);
}

TEST(ExactRestart, CoupledGateResumedEndsBitForBitWithEveryScheme) {
    for (const char* scheme : {"zhang2019", "antoci2007", "amini2011", "paredes2013", "he2017"}) {
        SCOPED_TRACE(scheme);
        floe::test::TempDir tmp("exact");
        const fs::path full = tmp.path() / "full", resumed = tmp.path() / "resumed";
        // CoupledCliTest's tiny gate: a water column behind a clamped rubber gate.
        std::ostringstream s;
        s << "[case]\nmode = coupled\ndx = 0.005\nt_end = 0.003\nkappa = 1.5\n[fluid]\n"
             "u_max = 1.1\n[geometry]\ntank = 0 0 0.2 0.1\nfluid_block = 0 0 0.04 0.06\n"
             "wall_block = 0.04 0.04 0.06 0.08\n[solid]\nrho0 = 1100\nE = 1e6\nnu = 0.4\n"
             "dx = 0.0025\nplate = 0.04 0 0.05 0.04\nclamp = 0.04 0.035 0.05 0.04\n"
             "[coupling]\nscheme = "
          << scheme
          << "\n[probes]\nprobe = tip_dx tip_dx 0.045 0\nprobe = tip_dy tip_dy 0.045 0\n"
             "interval = 0.0001\n[output]\ndir = "
          << full.string() << "\nsnapshot_interval = 0.001\n";
        const auto f = writeCase(tmp.path(), s.str());
        const auto r = runFloesph("run " + f.string() + " --no-progress --threads 1");
        ASSERT_EQ(r.code, 0) << r.output;
        expectExactResume(f, full, full / "snap_000001.h5", resumed, full / "snap_000003.h5",
                          resumed / "snap_000002.h5");
    }
}
