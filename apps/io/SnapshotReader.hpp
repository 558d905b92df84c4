#pragma once
/// \file SnapshotReader.hpp
/// Read back one `snap_NNNNNN.h5` written by SnapshotWriter (layout documented there), for
/// resuming a run. Every failure is an InputError that names the file and what is missing.

#include "core/Types.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace floe::io {

class SnapshotReader {
  public:
    /// Opens `file` and reads the root attributes; throws InputError if it is not a snapshot.
    explicit SnapshotReader(std::filesystem::path file);
    ~SnapshotReader();
    SnapshotReader(const SnapshotReader&) = delete;
    SnapshotReader& operator=(const SnapshotReader&) = delete;

    Real time() const { return time_; }
    long long step() const { return step_; }
    int dimension() const { return dimension_; }
    const std::filesystem::path& file() const { return file_; }

    bool hasSet(const std::string& set) const;
    /// The set's `count` attribute.
    std::size_t count(const std::string& set) const;
    /// An N-entry float64 dataset of `set`.
    Field<Real> scalar(const std::string& set, const std::string& name) const;
    /// An N×3 float64 dataset of `set` (the z column dropped in 2-D).
    Field<Vec> vector(const std::string& set, const std::string& name) const;

    /// Whether the snapshot carries the restart state (SnapshotWriter.hpp).
    bool hasRestart() const;
    /// The 1-D array /restart_<name> (InputError when absent).
    std::vector<double> restartArray(const std::string& name) const;

  private:
    std::vector<double> dataset(const std::string& set, const std::string& name,
                                std::size_t columns) const;

    std::filesystem::path file_;
    long long id_ = -1; ///< the open HDF5 file (hid_t)
    Real time_ = 0.0;
    long long step_ = 0;
    int dimension_ = 0;
};

} // namespace floe::io
