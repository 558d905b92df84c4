#include "fluid/waves/SpongeLayer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace floe;

namespace {

SpongeParams z19() {
    SpongeParams p;
    p.start = 16.0;
    p.length = 4.0;
    return p; // c_a = 0.1, n_a = 6
}

template <class F> void expectInputError(F&& f, const std::string& key) {
    try {
        f();
        ADD_FAILURE() << "no InputError thrown; expected one naming " << key;
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
}

} // namespace

TEST(SpongeLayer, FactorEndsAndMonotone) {
    const SpongeLayer s(z19());
    EXPECT_EQ(s.factor(0.0), 1.0);
    EXPECT_EQ(s.factor(16.0), 1.0);
    EXPECT_NEAR(s.factor(20.0), 0.9, 1e-15);
    EXPECT_NEAR(s.factor(20.0 - 1e-12), 0.9, 1e-11); // continuous at the far end
    EXPECT_EQ(s.factor(25.0), 0.9);
    Real prev = 1.0;
    for (int i = 1; i <= 1000; ++i) {
        const Real mu = s.factor(16.0 + 4.0 * i / 1000.0);
        EXPECT_LE(mu, prev);
        prev = mu;
    }
    // Z19 (28) at mid-layer: 1 − 0.1 (e^{1/64} − 1)/(e − 1).
    EXPECT_NEAR(s.factor(18.0), 1 - 0.1 * (std::exp(1.0 / 64) - 1) / (std::exp(1.0) - 1), 1e-15);
}

TEST(SpongeLayer, ApplyMultipliesVelocity) {
    const SpongeLayer s(z19());
    std::vector<Vec> x(3, Vec::Zero()), v(3, Vec::Ones());
    x[0][0] = 10.0;
    x[1][0] = 18.0;
    x[2][0] = 21.0;
    s.apply(x, v, 1e-4);
    EXPECT_EQ(v[0], Vec::Ones());
    EXPECT_NEAR((v[1] - s.factor(18.0) * Vec::Ones()).norm(), 0.0, 1e-15);
    EXPECT_NEAR((v[2] - 0.9 * Vec::Ones()).norm(), 0.0, 1e-15);
}

TEST(SpongeLayer, DtIndependentFormDampsTheSameOverAFixedTime) {
    auto p = z19();
    p.dtRef = 1e-4;
    const SpongeLayer s(p);
    // Over 1 ms: 10 steps of 1e-4 or 40 steps of 2.5e-5 give the same total damping.
    Real a = 1.0, b = 1.0;
    for (int i = 0; i < 10; ++i)
        a *= s.stepFactor(19.0, 1e-4);
    for (int i = 0; i < 40; ++i)
        b *= s.stepFactor(19.0, 2.5e-5);
    EXPECT_NEAR(a, b, 1e-14);
    EXPECT_NEAR(s.stepFactor(19.0, 1e-4), s.factor(19.0), 1e-15);
    // Z19's form (default) does not: the per-step factor is independent of Δt.
    const SpongeLayer plain(z19());
    EXPECT_EQ(plain.stepFactor(19.0, 2.5e-5), plain.factor(19.0));
}

TEST(SpongeLayer, BadInputNamesTheKey) {
    auto with = [](auto edit) {
        auto p = z19();
        edit(p);
        return p;
    };
    expectInputError([&] { SpongeLayer(with([](auto& p) { p.length = 0.0; })); }, "sponge.length");
    expectInputError([&] { SpongeLayer(with([](auto& p) { p.ca = 0.0; })); }, "sponge.ca");
    expectInputError([&] { SpongeLayer(with([](auto& p) { p.ca = 1.5; })); }, "sponge.ca");
    expectInputError([&] { SpongeLayer(with([](auto& p) { p.na = -2.0; })); }, "sponge.na");
    expectInputError([&] { SpongeLayer(with([](auto& p) { p.start = NAN; })); }, "sponge.start");
    expectInputError([&] { SpongeLayer(with([](auto& p) { p.dtRef = -1.0; })); }, "sponge.dt_ref");
}

// The left layer is the mirror image of the right one; between them nothing is damped.
TEST(SpongeLayer, LeftLayerMirrorsTheRightOne) {
    SpongeParams p;
    p.start = 2.2;
    p.length = 0.8;
    p.leftEnd = 0.0;
    p.leftLength = 0.8;
    const SpongeLayer s(p);
    for (Real f : {0.0, 0.1, 0.37, 0.5, 0.9, 1.0})
        EXPECT_NEAR(s.factor(0.8 - 0.8 * f), s.factor(2.2 + 0.8 * f), 1e-15) << f;
    EXPECT_NEAR(s.factor(0.0), 0.9, 1e-15);
    EXPECT_EQ(s.factor(0.8), 1.0);
    EXPECT_EQ(s.factor(1.5), 1.0);
    EXPECT_FALSE(s.inside(1.5));
    EXPECT_TRUE(s.inside(0.5));
    EXPECT_TRUE(s.inside(2.5));
    std::vector<Vec> x(2, Vec::Zero()), v(2, Vec::Ones());
    x[0][0] = 0.1;
    x[1][0] = 1.5;
    s.apply(x, v, 1e-4);
    EXPECT_NEAR(v[0][0], s.factor(0.1), 1e-15);
    EXPECT_EQ(v[1][0], 1.0);
    p.leftLength = -1.0;
    expectInputError([&] { SpongeLayer bad(p); }, "sponge.left_length");
}
