// Verification: the work-energy identity dKE/dt = sum over force elements of
// (generalized force . u) holds for a holonomic tree without constraints or
// prescribed motion. Checked on the integrated trajectory, it tests the
// integrator and the force adapters together: a force applied during the
// step that differs from the one reported, or a step too coarse for a stiff
// element, shows as a mismatch. Work is integrated by the trapezoid rule on
// step ends, so the tolerance is the trapezoid error at this step size.
#include "TestUtil.h"
#include "rotorsim/Error.h"
#include "rotorsim/Model.h"
#include "rotorsim/Simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

// trapezoid-rule error on 1 ms steps of a 2-blade rotor at ~4 Hz: << 1 % of
// the energy change; 1 % of the largest single work term is the bound used
constexpr double kRelTol = 0.01;

void checkBalance(const std::string& model, double t0, double span) {
    rotorsim::ModelDesc m = rotorsim::loadModel(rt::sourcePath(model));
    rotorsim::SimulationOptions o;
    rotorsim::Simulation sim(m, o);
    sim.advanceTo(t0);
    const double ke0 = sim.calcKineticEnergy(), dt = sim.getStepSize();
    auto p0 = sim.calcPowerByForce();
    std::vector<double> W(p0.size(), 0.0);
    const long n = std::lround(span / dt);
    for (long i = 0; i < n; ++i) {
        sim.step();
        const auto p1 = sim.calcPowerByForce();
        for (size_t k = 0; k < W.size(); ++k) W[k] += 0.5 * dt * (p0[k] + p1[k]);
        p0 = p1;
    }
    double sum = 0, scale = 0;
    for (double w : W) { sum += w; scale = std::max(scale, std::fabs(w)); }
    const double dKE = sim.calcKineticEnergy() - ke0;
    std::printf("%s: dKE %.1f J, sum of work %.1f J, largest term %.1f J\n", model.c_str(), dKE, sum, scale);
    ASSERT_GT(scale, 0);
    EXPECT_NEAR(dKE, sum, kRelTol * scale);
}

TEST(PowerBalance, GovernedTeeteringRotorOnFreeFuselage) { checkBalance("models/teeter2.xml", 1.0, 1.0); }
TEST(PowerBalance, FuselageOnly) { checkBalance("models/fuselage_only.xml", 0.5, 1.0); }

// The shaft torque breakdown sums the same generalized forces per element.
TEST(PowerBalance, ShaftTorqueBreakdownCoversDrive) {
    rotorsim::ModelDesc m = rotorsim::loadModel(rt::sourcePath("models/teeter2.xml"));
    rotorsim::Simulation sim(m, rotorsim::SimulationOptions{});
    sim.advanceTo(0.5);
    const auto q = sim.calcShaftTorqueByForce(m.rotors.front().name);
    EXPECT_EQ(q.size(), sim.calcPowerByForce().size());
    double sum = 0;
    for (double x : q) sum += std::fabs(x);
    EXPECT_GT(sum, 0); // the governor drive and aerodynamic torque act on the shaft
    EXPECT_THROW(sim.calcShaftTorqueByForce("no_such_rotor"), rotorsim::UsageError);
}

} // namespace
