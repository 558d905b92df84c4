/// `floesph run --resume`: a run continued from a snapshot follows the uninterrupted run, and a
/// snapshot that does not belong to the case is refused with one clear line and exit code 2.
/// Also the SnapshotReader against the SnapshotWriter it reads.

#include "FloesphRunner.hpp"
#include "TempDir.hpp"

#include "apps/io/SnapshotReader.hpp"
#include "apps/io/SnapshotWriter.hpp"
#include "core/Error.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using floe::Field;
using floe::Real;
using floe::Vec;
using floe::io::SnapshotReader;
using floe::test::expectInputError;
using floe::test::readText;
using floe::test::runFloesph;
using floe::test::writeCase;

namespace {

/// A small dam break (8 × 16 particles, dx = 0.01 m) with snapshots every 0.01 s.
std::string damBreak(const fs::path& out) {
    std::ostringstream s;
    s << "[case]\ndx = 0.01\nt_end = 0.04\n[fluid]\nu_max = 1.0\n[geometry]\n"
         "tank = 0 0 0.3 0.3\nfluid_block = 0 0 0.08 0.16\n[probes]\nprobe = front front 0 0\n"
         "[output]\ndir = "
      << out.string() << "\nsnapshot_interval = 0.01\n";
    return s.str();
}

/// Fluid position and velocity of a snapshot in id order.
struct State {
    Real time = 0.0;
    long long step = 0;
    Field<Vec> x, v;
};

State byId(const fs::path& file) {
    const SnapshotReader r(file);
    const Field<Real> id = r.scalar("fluid", "id");
    const Field<Vec> x = r.vector("fluid", "position"), v = r.vector("fluid", "velocity");
    State s{r.time(), r.step(), Field<Vec>(x.size()), Field<Vec>(x.size())};
    for (std::size_t k = 0; k < id.size(); ++k) {
        s.x[static_cast<std::size_t>(id[k])] = x[k];
        s.v[static_cast<std::size_t>(id[k])] = v[k];
    }
    return s;
}

/// A snapshot without the restart state, as floesph wrote them before exact restart
/// (apps/RestartState.hpp): a copy of `from` with the restart_* datasets unlinked.
fs::path withoutRestartState(const fs::path& from, const fs::path& dir) {
    fs::create_directories(dir);
    const fs::path to = dir / from.filename();
    fs::copy_file(from, to);
    const hid_t f = H5Fopen(to.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    std::vector<std::string> names;
    auto collect = [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
        if (std::string(name).rfind("restart_", 0) == 0)
            static_cast<std::vector<std::string>*>(out)->push_back(name);
        return 0;
    };
    H5Literate(f, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect, &names);
    EXPECT_GT(names.size(), 10u);
    for (const std::string& n : names)
        EXPECT_GE(H5Ldelete(f, n.c_str(), H5P_DEFAULT), 0) << n;
    H5Fclose(f);
    return to;
}

} // namespace

TEST(SnapshotReader, ReadsBackWhatTheWriterWrote) {
    floe::test::TempDir tmp;
    floe::io::SnapshotWriter w(tmp.path());
    Field<Vec> x = {Vec::Constant(0.25), Vec::Constant(-1.5)};
    Field<Vec> v = {Vec::Constant(3.0), Vec::Constant(4.0)};
    Field<Real> rho = {1000.5, 999.25};
    floe::io::ParticleSetView set;
    set.name = "fluid";
    set.position = x;
    set.scalars = {{"density", rho}};
    set.vectors = {{"velocity", v}};
    const floe::io::ParticleSetView sets[] = {set};
    w.write(0.125, 42, sets);

    const SnapshotReader r(tmp.path() / "snap_000000.h5");
    EXPECT_EQ(r.time(), 0.125);
    EXPECT_EQ(r.step(), 42);
    EXPECT_EQ(r.dimension(), floe::kDim);
    EXPECT_TRUE(r.hasSet("fluid"));
    EXPECT_FALSE(r.hasSet("solid"));
    EXPECT_EQ(r.count("fluid"), 2u);
    EXPECT_EQ(r.vector("fluid", "position"), x);
    EXPECT_EQ(r.vector("fluid", "velocity"), v);
    EXPECT_EQ(r.scalar("fluid", "density"), rho);
    EXPECT_THROW(r.scalar("fluid", "temperature"), floe::InputError);
    EXPECT_THROW(r.scalar("fluid", "velocity"), floe::InputError); // N×3, not N
    EXPECT_THROW(r.count("solid"), floe::InputError);
}

TEST(SnapshotReader, RefusesMissingAndNonHdf5Files) {
    floe::test::TempDir tmp;
    try {
        SnapshotReader r(tmp.path() / "nope.h5");
        FAIL() << "no throw";
    } catch (const floe::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("nope.h5: snapshot file not found"), std::string::npos)
            << e.what();
    }
    std::ofstream(tmp.path() / "text.h5") << "not hdf5\n";
    EXPECT_THROW(SnapshotReader(tmp.path() / "text.h5"), floe::InputError);
}

// Exact restart from snapshots with the restart state: tests/apps/ExactRestartTest.cpp.
TEST(Resume, FromAnOldSnapshotFollowsTheUninterruptedRun) {
    floe::test::TempDir tmp;
    const fs::path full = tmp.path() / "full", resumed = tmp.path() / "resumed";
    const auto f = writeCase(tmp.path(), damBreak(full));
    auto r = runFloesph("run " + f.string() + " --no-progress --threads 1");
    ASSERT_EQ(r.code, 0) << r.output;
    const fs::path old = withoutRestartState(full / "snap_000002.h5", tmp.path() / "old");
    r = runFloesph("run " + f.string() + " --no-progress --threads 1 --output.dir=" +
                   resumed.string() + " --resume " + old.string());
    ASSERT_EQ(r.code, 0) << r.output;

    // The resumed folder starts with the snapshot it resumed from (t = 0.02 s) and ends at
    // t_end with the same step count as the uninterrupted run.
    const State start = byId(resumed / "snap_000000.h5"), from = byId(full / "snap_000002.h5");
    EXPECT_EQ(start.time, from.time);
    EXPECT_EQ(start.step, from.step);
    EXPECT_EQ(start.x, from.x);
    const State a = byId(full / "snap_000004.h5"), b = byId(resumed / "snap_000002.h5");
    EXPECT_EQ(b.time, a.time);
    EXPECT_EQ(b.step, a.step);
    // Only the integrator's carried rates are re-evaluated at the snapshot (Resume.hpp): the
    // state after the remaining half of the run differs from the uninterrupted one by far less
    // than a particle spacing: measured 2.1e-9 m (2e-7 dx) and 3.4e-7 m/s (2026-12-15); the
    // bounds are about 50 and 30 times that.
    Real dxMax = 0.0, dvMax = 0.0;
    for (std::size_t i = 0; i < a.x.size(); ++i) {
        dxMax = std::max(dxMax, (a.x[i] - b.x[i]).norm());
        dvMax = std::max(dvMax, (a.v[i] - b.v[i]).norm());
    }
    EXPECT_LT(dxMax, 1e-5 * 0.01) << "largest position difference " << dxMax << " m";
    EXPECT_LT(dvMax, 1e-5) << "largest velocity difference " << dvMax << " m/s";
    const std::string report = readText(resumed / "run.json");
    EXPECT_NE(report.find("\"resumed_from\""), std::string::npos);
    EXPECT_NE(report.find("old/snap_000002.h5"), std::string::npos);
    // The probes of the resumed run start at the snapshot's time.
    const std::string probes = readText(resumed / "probes.csv");
    const auto second = probes.find('\n') + 1;
    EXPECT_EQ(probes.substr(second, 5), "0.02,") << probes.substr(0, 200);
}

TEST(Resume, RefusesSnapshotsThatAreNotThisCases) {
    floe::test::TempDir tmp;
    const fs::path full = tmp.path() / "full", out = tmp.path() / "out";
    const auto f = writeCase(tmp.path(), damBreak(full));
    ASSERT_EQ(runFloesph("run " + f.string() + " --no-progress --no-plots").code, 0);
    const std::string snap = (full / "snap_000002.h5").string();
    const std::string toOut = " --no-progress --output.dir=" + out.string() + " --resume ";

    expectInputError(runFloesph("run " + f.string() + toOut + (full / "snap_9.h5").string()), out,
                     {"snap_9.h5", "snapshot file not found"});
    expectInputError(runFloesph("run " + f.string() + toOut + f.string()), out,
                     {"case.ini", "not an HDF5 file"});
    // Another spacing builds another number of particles.
    expectInputError(runFloesph("run " + f.string() + " --case.dx=0.02" + toOut + snap), out,
                     {"snap_000002.h5", "does not match this case", "fluid particles"});
    // Same particle count, walls elsewhere.
    expectInputError(
        runFloesph("run " + f.string() + " --geometry.tank=\"0 0 0.31 0.3\"" + toOut + snap), out,
        {"does not match this case", "walls"});
    expectInputError(runFloesph("run " + f.string() + " --case.t_end=0.02" + toOut + snap), out,
                     {"not before case.t_end", "nothing to resume"});
    const auto rm = runFloesph("run " + f.string() + toOut);
    EXPECT_EQ(rm.code, 2);
    EXPECT_NE(rm.output.find("--resume needs a snapshot file"), std::string::npos) << rm.output;

    // Resuming into the snapshot's own folder would clear it first: refused, folder intact.
    const auto same = runFloesph("run " + f.string() + " --no-progress --resume " + snap);
    EXPECT_EQ(same.code, 2) << same.output;
    EXPECT_NE(same.output.find("output.dir is the folder this snapshot lies in"), std::string::npos)
        << same.output;
    EXPECT_TRUE(fs::exists(full / "snap_000004.h5"));
    EXPECT_TRUE(fs::exists(full / "run.json"));
}
