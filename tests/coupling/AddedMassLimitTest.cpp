/// The coupled step's added-mass limit (CoupledStepper::setAddedMassLimit): the step is the
/// fluid's unless C_c √(m_s/(ρ_f h_f)) h_f/(c_f + v_max) is shorter, and addedMassNumber gives
/// back C_c for that step.

#include "CouplingFixtures.hpp"
#include "core/Error.hpp"
#include "coupling/CoupledStepper.hpp"
#include "coupling/SchemeTable.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace floe;
using namespace floe::test;

TEST(AddedMassLimit, KeepsTheStepToTheFormulaWhenItIsShorter) {
    BlobAgainstBlock blob;
    CoupledStepper stepper(blob.fluid, blob.solid, makeScheme("zhang2019"), 1.0, false);
    stepper.initialise();
    const Real fluidStep = blob.fluid.stableTimeStep();
    EXPECT_EQ(stepper.stableTimeStep(), fluidStep) << "no limit set";
    const Real tau = blob.fluid.acousticTimeScale();
    const Real hf = blob.fluid.kernel().h();
    ASSERT_NEAR(hf, 0.015, 1e-15);

    // A light interface (1 kg/m²): the limit 0.2 √(1/15) τ = 0.052 τ is below the fluid's 0.2 τ.
    stepper.setAddedMassLimit(0.2, 1.0);
    const Real limited = stepper.stableTimeStep();
    EXPECT_NEAR(limited, 0.2 * std::sqrt(1.0 / (1000.0 * hf)) * tau, 1e-15);
    EXPECT_LT(limited, fluidStep);
    EXPECT_NEAR(stepper.addedMassNumber(limited), 0.2, 1e-12);
    EXPECT_NEAR(stepper.addedMassNumber(fluidStep), fluidStep / tau * std::sqrt(1000.0 * hf / 1.0),
                1e-12);
    // The step the stepper proposes is one it can take.
    const CoupledStepReport r = stepper.step(limited);
    EXPECT_GE(r.subSteps, 1);

    // A heavy interface (10 t/m²): the limit is far above the fluid's step, which stays.
    stepper.setAddedMassLimit(0.2, 1.0e4);
    EXPECT_EQ(stepper.stableTimeStep(), blob.fluid.stableTimeStep());
    // Factor 0: no limit, whatever the mass.
    stepper.setAddedMassLimit(0.0, 1.0);
    EXPECT_EQ(stepper.stableTimeStep(), blob.fluid.stableTimeStep());
}

TEST(AddedMassLimit, RejectsANegativeFactorOrANonPositiveMass) {
    BlobAgainstBlock blob;
    CoupledStepper stepper(blob.fluid, blob.solid, makeScheme("zhang2019"), 1.0, false);
    EXPECT_THROW(stepper.setAddedMassLimit(-0.1, 1.0), InputError);
    EXPECT_THROW(stepper.setAddedMassLimit(0.2, 0.0), InputError);
    EXPECT_THROW(stepper.setAddedMassLimit(0.2, std::nan("")), InputError);
}
