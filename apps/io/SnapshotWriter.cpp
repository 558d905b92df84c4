#include "apps/io/SnapshotWriter.hpp"

#include "apps/io/AtomicFile.hpp"
#include "apps/io/Hdf5Handle.hpp"
#include "apps/io/OutputError.hpp"

#include "core/Error.hpp"

#include <hdf5.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <set>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <vector>

namespace floe::io {

namespace fs = std::filesystem;

namespace {

using Handle = Hdf5Handle;

void check(herr_t status, const std::string& what) {
    if (status < 0) throw InputError("snapshot: HDF5 failed to " + what + hdf5SystemReason());
}

void writeAttribute(hid_t owner, const char* name, hid_t fileType, hid_t memType, const void* value,
                    const std::string& where) {
    Handle space(H5Screate(H5S_SCALAR), H5Sclose, "a scalar dataspace");
    Handle attr(H5Acreate2(owner, name, fileType, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                "attribute '" + std::string(name) + "' in " + where);
    check(H5Awrite(attr.get(), memType, value), "write attribute '" + std::string(name) + "'");
}

/// One float64 dataset of shape {n} (columns = 0) or {n, columns}, written from one contiguous
/// buffer in a single H5Dwrite.
void writeDataset(hid_t group, const std::string& name, std::size_t n, int columns,
                  const double* data, const std::string& where) {
    const hsize_t dims[2] = {static_cast<hsize_t>(n), static_cast<hsize_t>(columns)};
    Handle space(H5Screate_simple(columns == 0 ? 1 : 2, dims, nullptr), H5Sclose,
                 "a dataspace for " + where + "/" + name);
    Handle set(H5Dcreate2(group, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                          H5P_DEFAULT, H5P_DEFAULT),
               H5Dclose, "dataset " + where + "/" + name);
    // Zero-sized datasets are valid HDF5 but have nothing to transfer.
    if (n > 0) {
        check(H5Dwrite(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
              "write dataset " + where + "/" + name);
    }
}

/// Pad vectors to three components: XDMF's XYZ geometry and ParaView's vector glyphs want 3-D.
const double* padTo3(std::span<const Vec> v, std::vector<double>& buffer) {
    buffer.assign(3 * v.size(), 0.0);
    for (std::size_t i = 0; i < v.size(); ++i)
        for (int d = 0; d < kDim; ++d)
            buffer[3 * i + static_cast<std::size_t>(d)] = v[i][d];
    return buffer.data();
}

void checkName(const std::string& name, const std::string& what) {
    if (name.empty() || name == "." || name.find('/') != std::string::npos)
        throw std::invalid_argument("snapshot: " + what + " name '" + name +
                                    "' must be non-empty, not '.', and contain no '/'");
}

void validate(std::span<const ParticleSetView> sets) {
    std::set<std::string> setNames;
    for (const ParticleSetView& s : sets) {
        checkName(s.name, "particle set");
        if (!setNames.insert(s.name).second)
            throw std::invalid_argument("snapshot: particle set '" + s.name + "' given twice");
        std::set<std::string> fields{"position"};
        auto checkField = [&](const std::string& field, std::size_t size) {
            checkName(field, "field");
            if (!fields.insert(field).second)
                throw std::invalid_argument("snapshot: field '" + field + "' of set '" + s.name +
                                            "' given twice (or named 'position')");
            if (size != s.position.size())
                throw std::invalid_argument("snapshot: field '" + field + "' of set '" + s.name +
                                            "' has " + std::to_string(size) + " entries for " +
                                            std::to_string(s.position.size()) + " particles");
        };
        for (const auto& [field, values] : s.scalars)
            checkField(field, values.size());
        for (const auto& [field, values] : s.vectors)
            checkField(field, values.size());
    }
}

std::string xmlEscape(const std::string& s) {
    std::string out;
    out.reserve(s.size());
    for (const char c : s) {
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        case '\'':
            out += "&apos;";
            break;
        default:
            out += c;
        }
    }
    return out;
}

/// Shortest text that reads back to the same double.
std::string exact(double x) {
    char buf[32];
    const auto result = std::to_chars(buf, buf + sizeof buf, x);
    return std::string(buf, result.ptr);
}

const std::string header = "<?xml version=\"1.0\" ?>\n"
                           "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
                           "<Xdmf Version=\"2.0\">\n"
                           " <Domain>\n"
                           "  <Grid Name=\"particles\" GridType=\"Collection\" "
                           "CollectionType=\"Temporal\">\n";
const std::string footer = "  </Grid>\n"
                           " </Domain>\n"
                           "</Xdmf>\n";

} // namespace

SnapshotWriter::SnapshotWriter(fs::path dir) : dir_(std::move(dir)) {
    if (!fs::is_directory(dir_))
        throw InputError("snapshot: output directory '" + dir_.string() + "' does not exist");
}

std::string SnapshotWriter::fileName(std::size_t index) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "snap_%06zu.h5", index);
    return buf;
}

void SnapshotWriter::write(Real t, long long step, std::span<const ParticleSetView> sets,
                           std::span<const RestartArray> restart) {
    validate(sets);
    const std::string name = fileName(count_);
    const fs::path target = dir_ / name;
    // HDF5 builds the file in memory and this writer puts it on disk: every disk error is
    // then a plain write(2) error with its errno (HDF5 1.10 reports some only as "could not
    // close" and, after a failed close, crashes at exit), and the file appears whole under its
    // name or not at all (writeFileAtomically).
    std::vector<char> image;
    try {
        const QuietHdf5 quiet;
        image = writeHdf5(target, t, step, sets, restart);
    } catch (const InputError& e) {
        throw OutputError(e.what()); // the case was fine; the library refused
    }
    writeFileAtomically(target, std::string_view(image.data(), image.size()));

    SnapshotEntry entry{t, name, {}};
    entry.sets.reserve(sets.size());
    for (const ParticleSetView& s : sets) {
        SetEntry e{s.name, s.position.size(), {}, {}};
        for (const auto& field : s.scalars)
            e.scalars.push_back(field.first);
        for (const auto& field : s.vectors)
            e.vectors.push_back(field.first);
        entry.sets.push_back(std::move(e));
    }
    ++count_; // the snapshot file exists now, whatever happens to the sidecar
    writeXdmf(entry);
}

std::vector<char> SnapshotWriter::writeHdf5(const fs::path& file, Real t, long long step,
                                            std::span<const ParticleSetView> sets,
                                            std::span<const RestartArray> restart) {
    const std::string where = file.string();
    // The core driver without a backing store: nothing touches the disk.
    Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "file access properties");
    check(H5Pset_fapl_core(access.get(), std::size_t{1} << 20, 0), "select the in-memory driver");
    Handle h5(H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()), H5Fclose,
              "file " + where);
    const double time = t;
    const std::int64_t steps = step;
    const std::int32_t dimension = kDim;
    writeAttribute(h5.get(), "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &time, where);
    writeAttribute(h5.get(), "step", H5T_STD_I64LE, H5T_NATIVE_INT64, &steps, where);
    writeAttribute(h5.get(), "dimension", H5T_STD_I32LE, H5T_NATIVE_INT32, &dimension, where);

    for (const ParticleSetView& s : sets) {
        const std::string groupPath = where + ":/" + s.name;
        Handle group(H5Gcreate2(h5.get(), s.name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                     H5Gclose, "group " + groupPath);
        const std::int64_t n = static_cast<std::int64_t>(s.position.size());
        writeAttribute(group.get(), "count", H5T_STD_I64LE, H5T_NATIVE_INT64, &n, groupPath);
        writeDataset(group.get(), "position", s.position.size(), 3, padTo3(s.position, buffer_),
                     groupPath);
        // Scalars are already contiguous doubles: written straight from the caller's memory.
        for (const auto& [field, values] : s.scalars)
            writeDataset(group.get(), field, values.size(), 0, values.data(), groupPath);
        for (const auto& [field, values] : s.vectors)
            writeDataset(group.get(), field, values.size(), 3, padTo3(values, buffer_), groupPath);
    }
    // Datasets at the root, not a group: readers that take every root group for a particle
    // set (post/floesph_post.py) see no change.
    for (const RestartArray& a : restart) {
        checkName(a.name, "restart array");
        writeDataset(h5.get(), std::string(kRestartPrefix) + a.name, a.values.size(), 0,
                     a.values.data(), where + ":");
    }
    check(H5Fflush(h5.get(), H5F_SCOPE_GLOBAL), "flush " + where);
    const ssize_t size = H5Fget_file_image(h5.get(), nullptr, 0);
    if (size <= 0) throw InputError("snapshot: HDF5 could not size the image of " + where);
    std::vector<char> image(static_cast<std::size_t>(size));
    if (H5Fget_file_image(h5.get(), image.data(), image.size()) != size)
        throw InputError("snapshot: HDF5 could not copy the image of " + where);
    h5.close("file " + where);
    return image;
}

void SnapshotWriter::writeXdmf(const SnapshotEntry& snap) {
    // Earlier snapshots' entries never change, so they are kept as text and only the newest is
    // formatted: rewriting the sidecar stays cheap for long runs.
    std::string& x = xdmfBody_;
    auto dataItem = [&x](const std::string& file, const std::string& set, const std::string& field,
                         std::size_t n, bool vector) {
        x += "      <DataItem Dimensions=\"" + std::to_string(n) + (vector ? " 3" : "") +
             "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" + xmlEscape(file) + ":/" +
             xmlEscape(set) + "/" + xmlEscape(field) + "</DataItem>\n";
    };
    {
        // Empty sets are left out: XDMF readers reject zero-sized DataItems. A snapshot whose
        // sets are all empty is left out altogether (its HDF5 file is still written).
        const bool anyParticles = std::any_of(snap.sets.begin(), snap.sets.end(),
                                              [](const SetEntry& s) { return s.count > 0; });
        if (!anyParticles) return writeFileAtomically(dir_ / kXdmfName, header + x + footer);
        x += "   <Grid Name=\"" + xmlEscape(fs::path(snap.file).stem().string()) +
             "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n";
        x += "    <Time Value=\"" + exact(snap.time) + "\" />\n";
        for (const SetEntry& s : snap.sets) {
            if (s.count == 0) continue;
            const std::string n = std::to_string(s.count);
            x += "    <Grid Name=\"" + xmlEscape(s.name) + "\" GridType=\"Uniform\">\n";
            x += "     <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" + n +
                 "\" NodesPerElement=\"1\" />\n";
            x += "     <Geometry GeometryType=\"XYZ\">\n";
            dataItem(snap.file, s.name, "position", s.count, true);
            x += "     </Geometry>\n";
            for (const std::string& field : s.scalars) {
                x += "     <Attribute Name=\"" + xmlEscape(field) +
                     "\" AttributeType=\"Scalar\" Center=\"Node\">\n";
                dataItem(snap.file, s.name, field, s.count, false);
                x += "     </Attribute>\n";
            }
            for (const std::string& field : s.vectors) {
                x += "     <Attribute Name=\"" + xmlEscape(field) +
                     "\" AttributeType=\"Vector\" Center=\"Node\">\n";
                dataItem(snap.file, s.name, field, s.count, true);
                x += "     </Attribute>\n";
            }
            x += "    </Grid>\n";
        }
        x += "   </Grid>\n";
    }
    writeFileAtomically(dir_ / kXdmfName, header + x + footer);
}

} // namespace floe::io
