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

// The shaft-torque breakdown against the same torques obtained another way. Each entry of
// calcShaftTorqueByForce is Simbody's projection of one force element's body forces and mobility
// forces on the hub's coordinate (J^T F); the drive reports the torque it applies to the hub
// (rotor/main/drive_torque_N_m, its governor law evaluated by the component) and the blade-element
// rotor the aerodynamic torque it sums station by station about the shaft
// (rotor/main/aero_torque_N_m, "the torque the drive supplies": the negative of the torque the air
// puts on the hub). A sign, a lever arm or an axis wrong in either path shows as a mismatch. Also,
// for the drive, which acts on the hub coordinate alone, its power is its torque times the rotor
// speed.
TEST(PowerBalance, ShaftTorqueBreakdownMatchesTheComponentsTorques) {
    // the governed articulated UH-60A rotor (blade-element aerodynamics, governor drive), settled
    rotorsim::ModelDesc m = rotorsim::loadModel(rt::sourcePath("models/uh60a_articulated.xml"));
    rotorsim::Simulation sim(m, rotorsim::SimulationOptions{});
    sim.advanceTo(3.0);
    const std::string rotor = m.rotors.front().name;
    const auto q = sim.calcShaftTorqueByForce(rotor);
    const auto p = sim.calcPowerByForce();
    ASSERT_EQ(q.size(), p.size());
    const double drive = sim.getChannel("rotor/" + rotor + "/drive_torque_N_m");
    const double aero = sim.getChannel("rotor/" + rotor + "/aero_torque_N_m");
    const double omega = sim.getChannel("rotor/" + rotor + "/omega_rad_s");
    ASSERT_GT(std::fabs(drive), 1.0);
    ASSERT_GT(std::fabs(aero), 1.0);
    // rounding only: both paths sum the same forces in double, in a different order (relative
    // 1e-9 of the torque covers the sums over the stations' cross products)
    constexpr double kSameForces = 1e-9;
    int driveEntries = 0, aeroEntries = 0;
    for (size_t k = 0; k < q.size(); ++k) {
        std::printf("element %zu: shaft torque %.6f N m, power %.6f W\n", k, q[k], p[k]);
        if (std::fabs(q[k] - drive) <= kSameForces * std::fabs(drive)) {
            ++driveEntries;
            EXPECT_NEAR(p[k], q[k] * omega, kSameForces * std::fabs(q[k] * omega)) << "the drive acts on the hub coordinate alone";
        }
        if (std::fabs(q[k] + aero) <= kSameForces * std::fabs(aero)) ++aeroEntries;
    }
    std::printf("drive torque %.6f N m, aerodynamic torque %.6f N m, rotor speed %.4f rad/s\n", drive, aero, omega);
    EXPECT_EQ(driveEntries, 1) << "one element applies the drive's torque to the hub";
    EXPECT_EQ(aeroEntries, 1) << "one element applies minus the rotor's aerodynamic torque to the hub";
    EXPECT_THROW(sim.calcShaftTorqueByForce("no_such_rotor"), rotorsim::UsageError);
}

// simulation/force_power_W (the soak's energy bookkeeping, scripts/soak.sh) sums the forces Simbody
// accumulated over all elements, body by body (F . V); calcPowerByForce projects each element on
// the generalized speeds (J^T F . u): the same power two ways. simulation/kinetic_energy_J is
// calcKineticEnergy.
TEST(PowerBalance, ForcePowerPropertyIsTheSumOverForceElements) {
    for (const char* model : {"models/teeter2.xml", "models/uh60a.xml"}) {
        SCOPED_TRACE(model);
        rotorsim::Simulation sim(rotorsim::loadModel(rt::sourcePath(model)), rotorsim::SimulationOptions{});
        sim.advanceTo(0.5);
        double sum = 0, scale = 0;
        for (double p : sim.calcPowerByForce()) {
            sum += p;
            scale = std::max(scale, std::fabs(p));
        }
        ASSERT_GT(scale, 1.0);
        // rounding of sums in a different order: 1e-9 of the largest term
        EXPECT_NEAR(sim.getChannel("simulation/force_power_W"), sum, 1e-9 * scale);
        EXPECT_EQ(sim.getChannel("simulation/kinetic_energy_J"), sim.calcKineticEnergy());
    }
}

} // namespace
