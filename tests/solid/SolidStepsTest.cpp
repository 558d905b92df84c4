// SolidSolver::steps runs many steps in one parallel region, with the next step's force
// prepared by hooks while the threads finish the current one: the particles must come out bit
// for bit as from the same steps taken one by one, on every path through the step, and a step
// the watchdog stops must stop the region with the same error.
#include "GatePlate.hpp"
#include "SolidBytes.hpp"
#include "core/Error.hpp"
#include "solid/SolidSolver.hpp"
#include "solid/SolidStepLoads.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

using namespace floe;
using floe::test::expectBitIdentical;
using floe::test::GatePlate;

namespace {

// The force of step k + 1 from the state after step k: on particle i > 0 a pull towards a
// point, proportional to its own position (the per-particle part, as the interface springs),
// and on particle 0 a pull towards the last particle, which another thread moves (as a mooring
// line whose attachment point is the mean of particles in any thread's share).
Vec ownForce(const SolidParticles& s, std::size_t i, int k) {
    return -1.0e-2 * (s.position[i] - Vec(0.1, 0.04)) + Vec(1.0e-4 * k, 0.0);
}
Vec crossForce(const SolidParticles& s) {
    return 5.0e-2 * (s.position[s.size() - 1] - s.position[0]);
}

// The hooks as SolidStepLoads asks: two buffers by parity, step k + 1's written by
// steppedChunk (each thread its own particles but 0) and stepped (particle 0 only).
class PullLoads final : public SolidStepLoads {
  public:
    PullLoads(const SolidParticles& s, int count) : s_(s), count_(count) {
        for (Field<Vec>& b : buffer_)
            b.assign(s.size(), Vec::Zero());
        for (std::size_t i = 1; i < s.size(); ++i)
            buffer_[0][i] = ownForce(s, i, 0);
        buffer_[0][0] = crossForce(s);
        chunkCalls_.assign(s.size(), 0);
    }
    std::span<const Vec> force(int k) const override { return buffer_[k & 1]; }
    void stepped(int k) override {
        order_.push_back(k);
        if (k + 1 < count_) buffer_[(k + 1) & 1][0] = crossForce(s_);
    }
    void steppedChunk(int k, std::size_t begin, std::size_t end) override {
        for (std::size_t i = begin; i < end; ++i) {
            ++chunkCalls_[i];
            if (i > 0 && k + 1 < count_) buffer_[(k + 1) & 1][i] = ownForce(s_, i, k + 1);
        }
    }
    const std::vector<int>& order() const { return order_; }
    const std::vector<int>& chunkCalls() const { return chunkCalls_; }

  private:
    const SolidParticles& s_;
    int count_;
    Field<Vec> buffer_[2];
    std::vector<int> order_;
    std::vector<int> chunkCalls_;
};

SolidSolver swayingPlate(const SolidParameters& parameters) {
    SolidParticles p = GatePlate::particles();
    for (std::size_t i = 0; i < p.size(); ++i)
        if (!p.clamped[i]) p.velocity[i][0] = 0.3 * (1.0 - p.position[i][kUp] / GatePlate::height);
    return SolidSolver(std::move(p), GatePlate::material(), GatePlate::dx, parameters);
}

// `count` steps one by one (the force computed between them from the same formulas), and in
// one call of steps(): the same particles, bit for bit, on two threads.
void expectStepsEqualSingleSteps(const SolidParameters& parameters, bool fusedLattice, int count,
                                 SolidSolver::ThreadPolicy policy) {
    const int before = omp_get_max_threads();
    omp_set_num_threads(2);
    SolidSolver one = swayingPlate(parameters), region = swayingPlate(parameters);
    one.setThreadPolicy(policy);
    region.setThreadPolicy(policy);
    EXPECT_EQ(region.fusesLatticeUpdates(), fusedLattice);
    const Real dt = one.stableTimeStep();
    const std::size_t n = one.particles().size();
    Field<Vec> force(n);
    for (int k = 0; k < count; ++k) {
        for (std::size_t i = 1; i < n; ++i)
            force[i] = ownForce(one.particles(), i, k);
        force[0] = crossForce(one.particles());
        one.step(dt, force);
    }
    PullLoads loads(region.particles(), count);
    region.steps(count, dt, loads);
    expectBitIdentical(one.particles(), region.particles());
    EXPECT_EQ(region.steps(), count);
    EXPECT_EQ(region.time(), one.time());
    // stepped once per step, in order; steppedChunk once per step for every particle
    ASSERT_EQ(loads.order().size(), static_cast<std::size_t>(count));
    for (int k = 0; k < count; ++k)
        EXPECT_EQ(loads.order()[static_cast<std::size_t>(k)], k);
    for (std::size_t i = 0; i < n; ++i)
        ASSERT_EQ(loads.chunkCalls()[i], count) << "particle " << i;
    omp_set_num_threads(before);
}

SolidParameters latticeParameters() {
    SolidParameters p;
    p.alpha = 0.1;
    p.gravity[kUp] = -9.81;
    p.pairs = SolidPairs::Reference;
    return p;
}

} // namespace

TEST(SolidSteps, OneRegionGivesTheStepsOneByOneBitForBitOnTheLattice) {
    // The floe's and the gate's path: the lattice with the particle updates fused, three
    // barriers a step and the lattice's velocity slots alternating.
    expectStepsEqualSingleSteps(latticeParameters(), true, 40, SolidSolver::ThreadPolicy::Team);
    // The adaptive policy splits the steps into a region per run of one team size.
    expectStepsEqualSingleSteps(latticeParameters(), true, 300,
                                SolidSolver::ThreadPolicy::Adaptive);
}

TEST(SolidSteps, OneRegionGivesTheStepsOneByOneBitForBitOffTheLattice) {
    // the current-configuration lists, rebuilt every step
    SolidParameters current = latticeParameters();
    current.pairs = SolidPairs::Current;
    expectStepsEqualSingleSteps(current, false, 40, SolidSolver::ThreadPolicy::Team);
    // Verlet lists (rebuilt when a particle has moved half the skin)
    current.neighbourSkin = 0.05;
    expectStepsEqualSingleSteps(current, false, 40, SolidSolver::ThreadPolicy::Team);
    // the updated-Lagrangian form with XSPH and artificial stress
    SolidParameters z19 = current;
    z19.neighbourSkin = 0.0;
    z19.momentumForm = MomentumForm::Z19;
    z19.xsph = 0.3;
    z19.artificialStressEpsilon = 0.3;
    expectStepsEqualSingleSteps(z19, false, 40, SolidSolver::ThreadPolicy::Team);
}

TEST(SolidSteps, AStepTheWatchdogStopsEndsTheRegionWithTheSameError) {
    // From step 6 on, one particle is pushed hard enough to pass its neighbours in one step
    // (its density leaves the allowed range: on the lattice that shows first in the closing
    // kick's check, as ρ comes from F at the step's end), or a NaN force makes its position
    // NaN (the drift's check). Both ways must stop at the same step and name the same
    // particle, quantity and time.
    class PushFrom final : public SolidStepLoads {
      public:
        PushFrom(std::size_t n, int from, Real push) : from_(from) {
            good_.assign(n, Vec::Zero());
            bad_ = good_;
            bad_[700][0] = push;
        }
        std::span<const Vec> force(int k) const override { return k < from_ ? good_ : bad_; }

      private:
        int from_;
        Field<Vec> good_, bad_;
    };
    const int before = omp_get_max_threads();
    omp_set_num_threads(2);
    for (const Real push : {1.0e6, std::numeric_limits<Real>::quiet_NaN()})
        for (const bool lattice : {true, false}) {
            SolidParameters p = latticeParameters();
            if (!lattice) p.pairs = SolidPairs::Current;
            SolidSolver one = swayingPlate(p), region = swayingPlate(p);
            one.setThreadPolicy(SolidSolver::ThreadPolicy::Team);
            region.setThreadPolicy(SolidSolver::ThreadPolicy::Team);
            PushFrom loads(one.particles().size(), 6, push);
            const Real dt = one.stableTimeStep();
            std::string a, b;
            try {
                for (int k = 0; k < 20; ++k)
                    one.step(dt, loads.force(k));
            } catch (const NumericalError& e) {
                a = e.what();
            }
            try {
                region.steps(20, dt, loads);
            } catch (const NumericalError& e) {
                b = e.what();
            }
            const std::string what = std::string(lattice ? "lattice" : "pair lists") + ", push " +
                                     std::to_string(push) + ": " + a;
            EXPECT_NE(a.find("(step 7)"), std::string::npos) << what;
            EXPECT_EQ(a, b) << what;
            EXPECT_EQ(one.steps(), region.steps()) << what;
        }
    omp_set_num_threads(before);
}

TEST(SolidSteps, ZeroStepsDoNothingAndBadArgumentsAreRefused) {
    SolidSolver s = swayingPlate(latticeParameters());
    HeldForce none;
    s.steps(0, s.stableTimeStep(), none);
    EXPECT_EQ(s.steps(), 0);
    EXPECT_THROW(s.steps(-1, s.stableTimeStep(), none), InputError);
    EXPECT_THROW(s.steps(3, 0.0, none), InputError);
    Field<Vec> short_(5, Vec::Zero());
    HeldForce wrong(short_);
    EXPECT_THROW(s.steps(3, s.stableTimeStep(), wrong), InputError);
    EXPECT_EQ(s.steps(), 0);
}
