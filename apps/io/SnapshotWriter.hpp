#pragma once
/// \file SnapshotWriter.hpp
/// Particle snapshots: one HDF5 file per snapshot plus an XDMF sidecar that ParaView opens.
///
/// Layout of `snap_NNNNNN.h5`:
///   /            attributes `time` (float64), `step` (int64), `dimension` (int32, kDim)
///   /<set>/      one group per particle set, attribute `count` (int64)
///     position   N×3 float64 (z = 0 in 2-D so that ParaView shows the points)
///     <scalar>   N   float64
///     <vector>   N×3 float64 (z = 0 in 2-D)
///   /restart_<name>   (when the run gives them) the state an exact restart needs beyond the
///                sets: 1-D float64 datasets at the root, one per item (apps/RestartState.hpp
///                says what is there); not groups, so not particle sets, and not in the sidecar
/// `particles.xmf` is an XDMF 2 temporal collection with one spatial collection per snapshot and
/// one Polyvertex grid per non-empty set.

#include "core/Types.hpp"

#include <filesystem>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace floe::io {

/// A read-only view of one particle set for output. Every field must have as many entries as
/// `position`; names must be non-empty, unique within the set, and free of '/' (HDF5 separator).
struct ParticleSetView {
    std::string name; ///< "fluid", "walls", "solid", ...
    std::span<const Vec> position;
    std::vector<std::pair<std::string, std::span<const Real>>> scalars; ///< per-particle
    std::vector<std::pair<std::string, std::span<const Vec>>> vectors;  ///< per-particle
};

/// One named array of the restart state, written as /restart_<name>: integers are stored as
/// doubles (exact below 2^53).
inline constexpr const char* kRestartPrefix = "restart_";
struct RestartArray {
    std::string name;
    std::vector<double> values;
};

/// Writes snapshots into a directory. Each snapshot file is written under a temporary name and
/// renamed, and `particles.xmf` is rewritten the same way after every snapshot, so a crash at any
/// point leaves every snapshot already written intact and readable by ParaView.
class SnapshotWriter {
  public:
    /// `dir` must exist (InputError otherwise). Snapshots are numbered from 0; files left in
    /// `dir` by an earlier run are overwritten as the numbers come round, and the sidecar lists
    /// only this writer's snapshots.
    explicit SnapshotWriter(std::filesystem::path dir);

    /// Write one snapshot of all `sets` at simulated time `t` after `step` steps. Throws
    /// std::invalid_argument for inconsistent views (size mismatch, bad or duplicate names) and
    /// OutputError when the files cannot be written (the message names the file and the
    /// operating system's reason; no half-written snapshot is left).
    void write(Real t, long long step, std::span<const ParticleSetView> sets,
               std::span<const RestartArray> restart = {});

    /// Number of snapshots written so far.
    std::size_t count() const { return count_; }

    /// The directory written into.
    const std::filesystem::path& directory() const { return dir_; }

    /// File name (no directory) of snapshot `index`: "snap_000042.h5".
    static std::string fileName(std::size_t index);

    /// Name of the XDMF sidecar inside the directory.
    static constexpr const char* kXdmfName = "particles.xmf";

  private:
    /// What the sidecar needs to know of one set in one snapshot.
    struct SetEntry {
        std::string name;
        std::size_t count = 0;
        std::vector<std::string> scalars;
        std::vector<std::string> vectors;
    };
    struct SnapshotEntry {
        Real time = 0.0;
        std::string file;
        std::vector<SetEntry> sets;
    };

    /// The snapshot as an HDF5 file image in memory (`file` names it in messages).
    std::vector<char> writeHdf5(const std::filesystem::path& file, Real t, long long step,
                                std::span<const ParticleSetView> sets,
                                std::span<const RestartArray> restart);
    void writeXdmf(const SnapshotEntry& latest);

    std::filesystem::path dir_;
    std::size_t count_ = 0;
    std::string xdmfBody_;       ///< the sidecar's per-snapshot entries so far
    std::vector<double> buffer_; ///< N×3 staging buffer, reused between datasets and snapshots
};

} // namespace floe::io
