#include "apps/io/ProbeWriter.hpp"
#include "apps/io/OutputError.hpp"

#include "TempDir.hpp"
#include "core/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

using namespace floe;
using namespace floe::io;

namespace {

std::vector<std::string> lines(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::vector<std::string> out;
    for (std::string line; std::getline(in, line);)
        out.push_back(line);
    return out;
}

std::vector<double> parseRow(const std::string& line) {
    std::vector<double> out;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');)
        out.push_back(std::strtod(cell.c_str(), nullptr));
    return out;
}

} // namespace

TEST(ProbeWriter, HeaderAndExactRoundTrip) {
    test::TempDir dir;
    const auto file = dir.path() / "probes.csv";
    const std::vector<std::vector<Real>> rows{
        {0.1 + 0.2, 1.0 / 3.0, -1e-300},
        {M_PI, 6.02214076e23, 0.0},
    };
    const std::vector<Real> times{0.0, 1.0 / 7.0};
    {
        ProbeWriter probes(file, {"front_x", "gauge_1", "p_max"});
        for (std::size_t k = 0; k < rows.size(); ++k)
            probes.write(times[k], rows[k]);
        const std::vector<Real> nan{std::nan(""), INFINITY, -INFINITY};
        probes.write(2.0, nan);
    } // the destructor flushes and closes
    const auto text = lines(file);
    ASSERT_EQ(text.size(), 4u);
    EXPECT_EQ(text[0], "t,front_x,gauge_1,p_max");
    for (std::size_t k = 0; k < rows.size(); ++k) {
        const auto row = parseRow(text[k + 1]);
        ASSERT_EQ(row.size(), 4u);
        EXPECT_EQ(row[0], times[k]); // bit-exact, not merely close
        for (std::size_t j = 0; j < 3; ++j)
            EXPECT_EQ(row[j + 1], rows[k][j]) << text[k + 1];
    }
    EXPECT_EQ(text[3], "2,nan,inf,-inf");
}

TEST(ProbeWriter, FlushMakesLinesVisibleBeforeClose) {
    test::TempDir dir;
    const auto file = dir.path() / "probes.csv";
    ProbeWriter probes(file, {"a"});
    EXPECT_EQ(lines(file).size(), 1u); // header is out at once
    const std::vector<Real> v{1.5};
    probes.write(0.5, v);
    probes.flush();
    const auto text = lines(file);
    ASSERT_EQ(text.size(), 2u);
    EXPECT_EQ(text[1], "0.5,1.5");
    probes.close();
    EXPECT_THROW(probes.write(1.0, v), std::logic_error);
}

TEST(ProbeWriter, RejectsBadNamesAndWrongValueCount) {
    test::TempDir dir;
    const auto file = dir.path() / "probes.csv";
    EXPECT_THROW(ProbeWriter(file, {"a,b"}), InputError);
    EXPECT_THROW(ProbeWriter(file, {"a", "a"}), InputError);
    EXPECT_THROW(ProbeWriter(file, {"t"}), InputError);
    EXPECT_THROW(ProbeWriter(file, {""}), InputError);
    EXPECT_THROW(ProbeWriter(dir.path() / "missing" / "probes.csv", {"a"}), floe::io::OutputError);
    ProbeWriter probes(file, {"a", "b"});
    const std::vector<Real> one{1.0};
    EXPECT_THROW(probes.write(0.0, one), std::invalid_argument);
}
