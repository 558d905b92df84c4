#pragma once
/// Bit-for-bit comparison of two solid particle stores, field by field (== on doubles would
/// take −0 for +0), for the solid's thread-count and Verlet-list tests.
#include "solid/SolidParticles.hpp"

#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace floe::test {

inline std::vector<std::pair<std::string, std::string>> bytesOf(const SolidParticles& p) {
    std::vector<std::pair<std::string, std::string>> out;
    p.visitFields([&](std::string_view name, const auto& field) {
        out.emplace_back(std::string(name), std::string(reinterpret_cast<const char*>(field.data()),
                                                        field.size() * sizeof(field[0])));
    });
    return out;
}

inline void expectBitIdentical(const SolidParticles& a, const SolidParticles& b) {
    const auto fa = bytesOf(a), fb = bytesOf(b);
    ASSERT_EQ(fa.size(), fb.size());
    for (std::size_t k = 0; k < fa.size(); ++k)
        EXPECT_TRUE(fa[k].second == fb[k].second) << "field " << fa[k].first << " differs";
}

} // namespace floe::test
