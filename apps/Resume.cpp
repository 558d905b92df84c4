#include "apps/Resume.hpp"

#include "apps/io/SnapshotReader.hpp"
#include "core/Error.hpp"

#include <cmath>
#include <sstream>

namespace fs = std::filesystem;

namespace floe::app {

namespace {

std::string mismatch(const fs::path& f, const std::string& what) {
    return f.string() + ": the snapshot does not match this case (" + what +
           "); resume with the case file and overrides of the run that wrote it";
}

} // namespace

namespace {

/// What every resume checks: not into the snapshot's own folder, this build's dimension, a
/// time before t_end.
void checkCommon(const io::SnapshotReader& snap, Real tEnd, const fs::path& outDir) {
    const fs::path& f = snap.file();
    std::error_code ec;
    if (fs::exists(outDir, ec) && fs::equivalent(outDir, fs::absolute(f).parent_path(), ec))
        throw InputError(f.string() +
                         ": output.dir is the folder this snapshot lies in, and a run clears its "
                         "output folder first; give another --output.dir");
    if (snap.dimension() != kDim)
        throw InputError(mismatch(f, "it is " + std::to_string(snap.dimension()) +
                                         "-D, this build is " + std::to_string(kDim) + "-D"));
    if (!(snap.time() < tEnd)) {
        std::ostringstream m;
        m << f.string() << ": the snapshot's time " << snap.time()
          << " s is not before case.t_end = " << tEnd << " s: nothing to resume";
        throw InputError(m.str());
    }
}

} // namespace

ResumePoint checkSolidSnapshot(const fs::path& snapshot, const SolidParticles& solid, Real tEnd,
                               const fs::path& outDir) {
    const io::SnapshotReader snap(snapshot);
    checkCommon(snap, tEnd, outDir);
    const fs::path& f = snap.file();
    if (!snap.hasSet("solid") || snap.count("solid") != solid.size())
        throw InputError(
            mismatch(f, "the case builds " + std::to_string(solid.size()) + " solid particles"));
    if (!snap.hasRestart())
        throw InputError(f.string() + ": the snapshot carries no restart state (written by an "
                                      "older floesph); solid and coupled runs resume only "
                                      "from snapshots that do");
    // Positions are not compared (the solid moved); the reference positions must agree.
    const std::vector<double> x0 = snap.restartArray("solid_initialPosition");
    if (x0.size() != kDim * solid.size())
        throw InputError(mismatch(f, "its solid reference positions are of another size"));
    for (std::size_t i = 0; i < solid.size(); ++i)
        for (int d = 0; d < kDim; ++d)
            if (std::abs(x0[kDim * i + static_cast<std::size_t>(d)] - solid.initialPosition[i][d]) >
                1e-9 * (1.0 + solid.initialPosition[i].norm()))
                throw InputError(
                    mismatch(f, "solid particle " + std::to_string(i) + " started elsewhere"));
    return ResumePoint{f, snap.time(), snap.step()};
}

ResumePoint loadResumeSnapshot(const fs::path& snapshot, FluidSetup& setup, Real tEnd,
                               const fs::path& outDir) {
    const io::SnapshotReader snap(snapshot);
    checkCommon(snap, tEnd, outDir);
    const fs::path& f = snap.file();
    FluidParticles& p = setup.fluid;
    const std::size_t n = p.size();
    if (snap.count("fluid") != n)
        throw InputError(mismatch(f, std::to_string(snap.count("fluid")) +
                                         " fluid particles, the case builds " + std::to_string(n)));
    for (const BoundaryParticles& b : setup.boundaries) {
        if (!snap.hasSet(b.name) || snap.count(b.name) != b.size())
            throw InputError(mismatch(f, "boundary set '" + b.name + "' has " +
                                             std::to_string(b.size()) + " particles in the case"));
        if (b.motion || b.moving) continue;
        // Static walls are built identically from the same input: any difference means a
        // different geometry or spacing.
        const Field<Vec> x = snap.vector(b.name, "position");
        for (std::size_t k = 0; k < x.size(); ++k)
            if ((x[k] - b.position[k]).norm() > 1e-9 * (1.0 + b.position[k].norm()))
                throw InputError(mismatch(f, "boundary set '" + b.name + "' lies elsewhere"));
    }

    const Field<Real> id = snap.scalar("fluid", "id");
    const Field<Vec> x = snap.vector("fluid", "position");
    const Field<Vec> v = snap.vector("fluid", "velocity");
    const Field<Real> rho = snap.scalar("fluid", "density");
    std::vector<char> seen(n, 0);
    for (std::size_t k = 0; k < n; ++k) {
        const Real r = id[k];
        if (!(r >= 0.0 && r < static_cast<Real>(n) && r == std::floor(r)) ||
            seen[static_cast<std::size_t>(r)])
            throw InputError(f.string() + ": fluid ids are not a permutation of 0.." +
                             std::to_string(n - 1) + " (entry " + std::to_string(k) + ")");
        const auto i = static_cast<std::size_t>(r);
        seen[i] = 1;
        if (!(rho[k] > 0.0) || !x[k].allFinite() || !v[k].allFinite())
            throw InputError(f.string() + ": fluid particle " + std::to_string(i) +
                             " has a non-finite state or a non-positive density");
        p.position[i] = x[k];
        p.velocity[i] = v[k];
        p.density[i] = rho[k];
    }
    return ResumePoint{f, snap.time(), snap.step()};
}

} // namespace floe::app
