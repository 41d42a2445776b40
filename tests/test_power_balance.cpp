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
// the shipped UH-60A models: governed articulated rotor; the complete aircraft in the
// engine run-up (freewheels engaged) and governed on the ground (geared tail rotor)
TEST(PowerBalance, Uh60aArticulated) { checkBalance("models/uh60a_articulated.xml", 3.0, 1.0); }
TEST(PowerBalance, Uh60aRunUp) { checkBalance("models/uh60a.xml", 4.0, 1.0); }
TEST(PowerBalance, Uh60aGoverned) { checkBalance("models/uh60a.xml", 12.0, 1.0); }
TEST(PowerBalance, Uh60aBladedTailRunUp) { checkBalance("models/uh60a_bladed_tail.xml", 4.0, 1.0); }
TEST(PowerBalance, Uh60aBladedTailGoverned) { checkBalance("models/uh60a_bladed_tail.xml", 12.0, 1.0); }

// A bare hub under the freewheels, lag dampers and tail shaft: the simulation
// says the step is too coarse (and the balance above would fail: measured
// 10 % to 50x off at 1 ms, docs/verification.md).
TEST(PowerBalance, WarnsWhenHubCouplingsOutrunTheStep) {
    rotorsim::ModelDesc m = rotorsim::loadModel(rt::sourcePath("models/uh60a_bladed_tail.xml"));
    {
        rotorsim::Simulation sim(m, rotorsim::SimulationOptions{});
        EXPECT_TRUE(sim.getWarnings().empty()) << sim.getWarnings().front();
    }
    for (auto& p : m.parts)
        if (p.name == m.rotors.front().hubPart) p.mass.Izz = 60;
    rotorsim::Simulation sim(m, rotorsim::SimulationOptions{});
    ASSERT_GE(sim.getWarnings().size(), 2u);
    EXPECT_NE(sim.getWarnings().front().find("hub's own inertia"), std::string::npos);
    rotorsim::SimulationOptions fine;
    fine.dt = 2e-5;
    rotorsim::Simulation sim2(m, fine);
    EXPECT_TRUE(sim2.getWarnings().empty());
}

// Smoke test of the shaft-torque breakdown API (regression-grade: no outside
// oracle): one entry per force element, non-zero on a driven rotor, unknown rotor rejected.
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
