#include "apps/io/SnapshotWriter.hpp"

#include "TempDir.hpp"
#include "core/Error.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <fstream>
#include <map>
#include <sstream>

using namespace floe;
using namespace floe::io;
namespace fs = std::filesystem;

namespace {

double readDoubleAttribute(hid_t obj, const char* name) {
    double v = 0;
    const hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
    EXPECT_GE(a, 0) << name;
    EXPECT_GE(H5Aread(a, H5T_NATIVE_DOUBLE, &v), 0);
    H5Aclose(a);
    return v;
}

long long readInt64Attribute(hid_t obj, const char* name) {
    std::int64_t v = 0;
    const hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
    EXPECT_GE(a, 0) << name;
    EXPECT_GE(H5Aread(a, H5T_NATIVE_INT64, &v), 0);
    H5Aclose(a);
    return v;
}

/// Shape and contents of a float64 dataset; an empty shape if it does not exist.
struct Dataset {
    std::vector<hsize_t> dims;
    std::vector<double> data;
};
Dataset readDataset(hid_t file, const std::string& path) {
    Dataset out;
    if (H5Lexists(file, path.substr(0, path.rfind('/')).c_str(), H5P_DEFAULT) <= 0 ||
        H5Lexists(file, path.c_str(), H5P_DEFAULT) <= 0)
        return out;
    const hid_t d = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
    const hid_t s = H5Dget_space(d);
    const int rank = H5Sget_simple_extent_ndims(s);
    out.dims.resize(static_cast<std::size_t>(rank));
    H5Sget_simple_extent_dims(s, out.dims.data(), nullptr);
    const hid_t type = H5Dget_type(d);
    EXPECT_EQ(H5Tget_class(type), H5T_FLOAT);
    EXPECT_EQ(H5Tget_size(type), 8u);
    H5Tclose(type);
    out.data.resize(static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)));
    if (!out.data.empty()) {
        EXPECT_GE(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data.data()), 0);
    }
    H5Sclose(s);
    H5Dclose(d);
    return out;
}

/// A crude XML check: tags balance, attribute values are quoted, and the text of every element
/// is collected with its path. Good enough for the sidecar we write, which has no CDATA or
/// comments.
struct XmlElement {
    std::string name;
    std::map<std::string, std::string> attributes;
    std::string text;
};
bool parseXml(const std::string& xml, std::vector<XmlElement>& elements, std::string& error) {
    std::vector<std::size_t> open; // indices into elements
    std::size_t i = 0;
    while (i < xml.size()) {
        if (xml[i] != '<') {
            const std::size_t next = xml.find('<', i);
            const std::string text = xml.substr(i, next - i);
            if (!open.empty())
                elements[open.back()].text += text;
            else if (text.find_first_not_of(" \n\r\t") != std::string::npos) {
                error = "text outside the root: " + text;
                return false;
            }
            if (next == std::string::npos) break;
            i = next;
            continue;
        }
        const std::size_t end = xml.find('>', i);
        if (end == std::string::npos) return error = "unterminated tag", false;
        std::string tag = xml.substr(i + 1, end - i - 1);
        i = end + 1;
        if (tag.starts_with("?") || tag.starts_with("!")) continue; // declaration, DOCTYPE
        if (tag.starts_with("/")) {
            if (open.empty() || elements[open.back()].name != tag.substr(1))
                return error = "mismatched </" + tag.substr(1) + ">", false;
            open.pop_back();
            continue;
        }
        const bool selfClosing = tag.ends_with("/");
        if (selfClosing) tag.pop_back();
        std::istringstream in(tag);
        XmlElement e;
        in >> e.name;
        std::string rest;
        std::getline(in, rest, '\0');
        std::size_t p = 0;
        while ((p = rest.find_first_not_of(" \n\t", p)) != std::string::npos) {
            const std::size_t eq = rest.find('=', p);
            if (eq == std::string::npos || eq + 1 >= rest.size() || rest[eq + 1] != '"')
                return error = "unquoted attribute in <" + e.name + ">", false;
            const std::size_t close = rest.find('"', eq + 2);
            if (close == std::string::npos) return error = "unterminated attribute", false;
            e.attributes[rest.substr(p, eq - p)] = rest.substr(eq + 2, close - eq - 2);
            p = close + 1;
        }
        if (e.name.empty() || (open.empty() && !elements.empty()))
            return error = "bad or second root element", false;
        elements.push_back(e);
        if (!selfClosing) open.push_back(elements.size() - 1);
    }
    if (!open.empty()) return error = "unclosed <" + elements[open.back()].name + ">", false;
    return true;
}

std::string trim(const std::string& s) {
    const auto a = s.find_first_not_of(" \n\t");
    const auto b = s.find_last_not_of(" \n\t");
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

bool anyTmpFile(const fs::path& dir) {
    for (const auto& entry : fs::directory_iterator(dir))
        if (entry.path().extension() == ".tmp") return true;
    return false;
}

struct Particles {
    std::vector<Vec> position;
    std::vector<Real> pressure;
    std::vector<Vec> velocity;
};

Particles makeFluid(std::size_t n, Real shift) {
    Particles p;
    for (std::size_t i = 0; i < n; ++i) {
        Vec x = Vec::Zero();
        x[0] = 0.1 * static_cast<Real>(i) + shift;
        x[kUp] = -0.25 * static_cast<Real>(i);
        p.position.push_back(x);
        p.pressure.push_back(1000.0 + static_cast<Real>(i) + shift);
        Vec v = Vec::Constant(static_cast<Real>(i));
        v[0] = -shift;
        p.velocity.push_back(v);
    }
    return p;
}

} // namespace

TEST(SnapshotWriter, TwoSnapshotsReadBackWithValuesShapesAndAttributes) {
    test::TempDir dir;
    SnapshotWriter writer(dir.path());
    const std::vector<Vec> walls(3, Vec::Constant(-1.0));
    const std::vector<Real> times{0.0, 0.125};
    std::vector<Particles> fluids;
    for (int k = 0; k < 2; ++k) {
        fluids.push_back(makeFluid(5 + static_cast<std::size_t>(k), 10.0 * k));
        const Particles& f = fluids.back();
        const std::vector<ParticleSetView> sets{
            {"fluid", f.position, {{"pressure", f.pressure}}, {{"velocity", f.velocity}}},
            {"walls", walls, {}, {}},
            {"solid", {}, {{"stress", {}}}, {}},
        };
        writer.write(times[static_cast<std::size_t>(k)], 100 * k + 7, sets);
        EXPECT_EQ(writer.count(), static_cast<std::size_t>(k + 1));
    }
    EXPECT_FALSE(anyTmpFile(dir.path()));

    for (int k = 0; k < 2; ++k) {
        const fs::path file = dir.path() / SnapshotWriter::fileName(static_cast<std::size_t>(k));
        ASSERT_TRUE(fs::exists(file)) << file;
        const hid_t h5 = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
        ASSERT_GE(h5, 0);
        EXPECT_EQ(readDoubleAttribute(h5, "time"), times[static_cast<std::size_t>(k)]);
        EXPECT_EQ(readInt64Attribute(h5, "step"), 100 * k + 7);

        const Particles& f = fluids[static_cast<std::size_t>(k)];
        const std::size_t n = f.position.size();
        const Dataset pos = readDataset(h5, "/fluid/position");
        ASSERT_EQ(pos.dims, (std::vector<hsize_t>{n, 3}));
        const Dataset pressure = readDataset(h5, "/fluid/pressure");
        ASSERT_EQ(pressure.dims, (std::vector<hsize_t>{n}));
        const Dataset velocity = readDataset(h5, "/fluid/velocity");
        ASSERT_EQ(velocity.dims, (std::vector<hsize_t>{n, 3}));
        for (std::size_t i = 0; i < n; ++i) {
            for (int d = 0; d < 3; ++d) {
                const std::size_t j = 3 * i + static_cast<std::size_t>(d);
                EXPECT_EQ(pos.data[j], d < kDim ? f.position[i][d] : 0.0);
                EXPECT_EQ(velocity.data[j], d < kDim ? f.velocity[i][d] : 0.0);
            }
            EXPECT_EQ(pressure.data[i], f.pressure[i]);
        }
        const Dataset wallPos = readDataset(h5, "/walls/position");
        ASSERT_EQ(wallPos.dims, (std::vector<hsize_t>{3, 3}));
        EXPECT_EQ(wallPos.data[0], -1.0);
        // An empty set is still a group with zero-row datasets, so readers need no special case.
        EXPECT_EQ(readDataset(h5, "/solid/position").dims, (std::vector<hsize_t>{0, 3}));
        EXPECT_EQ(readDataset(h5, "/solid/stress").dims, (std::vector<hsize_t>{0}));
        H5Fclose(h5);
    }
}

TEST(SnapshotWriter, XdmfIsWellFormedAndReferencesExistingDatasets) {
    test::TempDir dir;
    SnapshotWriter writer(dir.path());
    const Particles f = makeFluid(4, 0.5);
    const std::vector<Vec> walls(2, Vec::Zero());
    for (int k = 0; k < 3; ++k) {
        const std::vector<ParticleSetView> sets{
            {"fluid", f.position, {{"pressure", f.pressure}}, {{"velocity", f.velocity}}},
            {"walls", walls, {}, {}},
            {"empty", {}, {}, {}},
        };
        writer.write(0.1 * k, k, sets);
    }
    // A snapshot with no particles at all must not break the sidecar.
    const std::vector<ParticleSetView> none{{"fluid", {}, {}, {}}};
    writer.write(0.4, 4, none);
    EXPECT_EQ(writer.count(), 4u);
    EXPECT_FALSE(anyTmpFile(dir.path()));

    std::vector<XmlElement> elements;
    std::string error;
    ASSERT_TRUE(
        parseXml(floe::test::readText(dir.path() / SnapshotWriter::kXdmfName), elements, error))
        << error;
    ASSERT_FALSE(elements.empty());
    EXPECT_EQ(elements.front().name, "Xdmf");

    int times = 0, grids = 0, dataItems = 0, geometries = 0, vectors = 0;
    std::vector<std::string> timeValues;
    for (const XmlElement& e : elements) {
        if (e.name == "Time") {
            ++times;
            timeValues.push_back(e.attributes.at("Value"));
        }
        if (e.name == "Topology") {
            ++grids;
            EXPECT_EQ(e.attributes.at("TopologyType"), "Polyvertex");
        }
        if (e.name == "Geometry") {
            ++geometries;
            EXPECT_EQ(e.attributes.at("GeometryType"), "XYZ");
        }
        if (e.name == "Attribute") {
            EXPECT_EQ(e.attributes.at("Center"), "Node");
            if (e.attributes.at("AttributeType") == "Vector") ++vectors;
        }
        if (e.name != "DataItem") continue;
        ++dataItems;
        // "snap_000001.h5:/fluid/pressure" must name an existing dataset of that shape.
        const std::string ref = trim(e.text);
        const std::size_t colon = ref.find(":/");
        ASSERT_NE(colon, std::string::npos) << ref;
        const fs::path file = dir.path() / ref.substr(0, colon);
        ASSERT_TRUE(fs::exists(file)) << ref;
        const hid_t h5 = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
        ASSERT_GE(h5, 0);
        const Dataset d = readDataset(h5, ref.substr(colon + 1));
        H5Fclose(h5);
        ASSERT_FALSE(d.dims.empty()) << "missing dataset " << ref;
        std::string dims = std::to_string(d.dims[0]);
        if (d.dims.size() == 2) dims += " " + std::to_string(d.dims[1]);
        EXPECT_EQ(e.attributes.at("Dimensions"), dims) << ref;
        EXPECT_GT(d.dims[0], 0u) << "empty DataItem " << ref;
    }
    EXPECT_EQ(times, 3); // the all-empty snapshot is left out of the sidecar
    EXPECT_EQ(timeValues, (std::vector<std::string>{"0", "0.1", "0.2"}));
    EXPECT_EQ(grids, 6); // fluid and walls in each of 3 snapshots; empty sets skipped
    EXPECT_EQ(geometries, 6);
    EXPECT_EQ(vectors, 3);
    EXPECT_EQ(dataItems, 3 * (3 + 1));
}

TEST(SnapshotWriter, RejectsInconsistentViewsAndMissingDirectory) {
    test::TempDir dir;
    EXPECT_THROW(SnapshotWriter(dir.path() / "nope"), InputError);
    SnapshotWriter writer(dir.path());
    const Particles f = makeFluid(3, 0.0);
    const std::vector<Real> shortField(2, 0.0);
    const std::vector<ParticleSetView> mismatch{{"fluid", f.position, {{"p", shortField}}, {}}};
    EXPECT_THROW(writer.write(0.0, 0, mismatch), std::invalid_argument);
    const std::vector<ParticleSetView> twice{{"fluid", f.position, {}, {}},
                                             {"fluid", f.position, {}, {}}};
    EXPECT_THROW(writer.write(0.0, 0, twice), std::invalid_argument);
    const std::vector<ParticleSetView> slash{{"a/b", f.position, {}, {}}};
    EXPECT_THROW(writer.write(0.0, 0, slash), std::invalid_argument);
    const std::vector<ParticleSetView> shadow{
        {"fluid", f.position, {{"position", f.pressure}}, {}}};
    EXPECT_THROW(writer.write(0.0, 0, shadow), std::invalid_argument);
    EXPECT_EQ(writer.count(), 0u);
    EXPECT_TRUE(fs::is_empty(dir.path()));
}
