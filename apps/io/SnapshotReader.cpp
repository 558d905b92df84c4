#include "apps/io/SnapshotReader.hpp"

#include "apps/io/Hdf5Handle.hpp"
#include "apps/io/SnapshotWriter.hpp"
#include "core/Error.hpp"

#include <hdf5.h>

#include <vector>

namespace floe::io {

namespace fs = std::filesystem;

namespace {

template <class T>
T readAttribute(hid_t owner, const char* name, hid_t memType, const std::string& where) {
    if (H5Aexists(owner, name) <= 0)
        throw InputError(where + ": not a FloeSPH snapshot (no attribute '" + name + "')");
    Hdf5Handle attr(H5Aopen(owner, name, H5P_DEFAULT), H5Aclose,
                    "attribute '" + std::string(name) + "' of " + where, "open");
    T value{};
    if (H5Aread(attr.get(), memType, &value) < 0)
        throw InputError(where + ": cannot read attribute '" + name + "'");
    return value;
}

} // namespace

SnapshotReader::SnapshotReader(fs::path file) : file_(std::move(file)) {
    const QuietHdf5 quiet;
    const std::string where = file_.string();
    std::error_code ec;
    if (!fs::is_regular_file(file_, ec)) throw InputError(where + ": snapshot file not found");
    if (H5Fis_hdf5(where.c_str()) <= 0) throw InputError(where + ": not an HDF5 file");
    id_ = H5Fopen(where.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (id_ < 0) throw InputError(where + ": cannot open the snapshot");
    try {
        time_ = readAttribute<double>(id_, "time", H5T_NATIVE_DOUBLE, where);
        step_ = readAttribute<long long>(id_, "step", H5T_NATIVE_LLONG, where);
        dimension_ = readAttribute<int>(id_, "dimension", H5T_NATIVE_INT, where);
    } catch (...) {
        H5Fclose(id_);
        id_ = -1;
        throw;
    }
}

SnapshotReader::~SnapshotReader() {
    if (id_ >= 0) H5Fclose(id_);
}

bool SnapshotReader::hasSet(const std::string& set) const {
    const QuietHdf5 quiet;
    return H5Lexists(id_, set.c_str(), H5P_DEFAULT) > 0;
}

std::size_t SnapshotReader::count(const std::string& set) const {
    const QuietHdf5 quiet;
    const std::string where = file_.string() + ":/" + set;
    if (!hasSet(set)) throw InputError(file_.string() + ": the snapshot has no set '" + set + "'");
    Hdf5Handle group(H5Gopen2(id_, set.c_str(), H5P_DEFAULT), H5Gclose, "group " + where, "open");
    const long long n = readAttribute<long long>(group.get(), "count", H5T_NATIVE_LLONG, where);
    if (n < 0) throw InputError(where + ": negative count");
    return static_cast<std::size_t>(n);
}

std::vector<double> SnapshotReader::dataset(const std::string& set, const std::string& name,
                                            std::size_t columns) const {
    const QuietHdf5 quiet;
    const std::string path = set + "/" + name;
    const std::string where = file_.string() + ":/" + path;
    const std::size_t n = count(set);
    if (H5Lexists(id_, path.c_str(), H5P_DEFAULT) <= 0)
        throw InputError(file_.string() + ": the snapshot has no dataset '/" + path + "'");
    Hdf5Handle data(H5Dopen2(id_, path.c_str(), H5P_DEFAULT), H5Dclose, "dataset " + where, "open");
    Hdf5Handle space(H5Dget_space(data.get()), H5Sclose, "the dataspace of " + where, "read");
    hsize_t dims[2] = {0, 0};
    const int rank = H5Sget_simple_extent_ndims(space.get());
    if (rank != (columns == 1 ? 1 : 2) ||
        H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0 || dims[0] != n ||
        (columns > 1 && dims[1] != columns))
        throw InputError(where + ": expected " + std::to_string(n) +
                         (columns > 1 ? "×" + std::to_string(columns) : std::string()) + " values");
    std::vector<double> values(n * columns);
    if (n > 0 &&
        H5Dread(data.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
        throw InputError(where + ": cannot read the data");
    return values;
}

bool SnapshotReader::hasRestart() const {
    return hasSet(std::string(kRestartPrefix) + "format");
}

std::vector<double> SnapshotReader::restartArray(const std::string& name) const {
    const QuietHdf5 quiet;
    const std::string path = kRestartPrefix + name;
    const std::string where = file_.string() + ":/" + path;
    if (!hasRestart() || H5Lexists(id_, path.c_str(), H5P_DEFAULT) <= 0)
        throw InputError(file_.string() + ": the snapshot has no restart array '/" + path +
                         "' (written by another version of floesph?)");
    Hdf5Handle data(H5Dopen2(id_, path.c_str(), H5P_DEFAULT), H5Dclose, "dataset " + where, "open");
    Hdf5Handle space(H5Dget_space(data.get()), H5Sclose, "the dataspace of " + where, "read");
    hsize_t n = 0;
    if (H5Sget_simple_extent_ndims(space.get()) != 1 ||
        H5Sget_simple_extent_dims(space.get(), &n, nullptr) < 0)
        throw InputError(where + ": expected a 1-D array");
    std::vector<double> values(static_cast<std::size_t>(n));
    if (n > 0 &&
        H5Dread(data.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
        throw InputError(where + ": cannot read the data");
    return values;
}

Field<Real> SnapshotReader::scalar(const std::string& set, const std::string& name) const {
    const std::vector<double> v = dataset(set, name, 1);
    return Field<Real>(v.begin(), v.end());
}

Field<Vec> SnapshotReader::vector(const std::string& set, const std::string& name) const {
    const std::vector<double> v = dataset(set, name, 3);
    Field<Vec> out(v.size() / 3);
    for (std::size_t i = 0; i < out.size(); ++i)
        for (int d = 0; d < kDim; ++d)
            out[i][d] = v[3 * i + static_cast<std::size_t>(d)];
    return out;
}

} // namespace floe::io
