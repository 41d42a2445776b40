// Multi-rate stepping (<simulation><slow_systems divisor="N" systems="..."/>): the slow systems'
// states advance with their derivative sampled once per slow step H = N dt and held at the
// two-step Adams-Bashforth rate over it,
//   z(t_n + k dt) = z_n + k dt (3/2 f_n - 1/2 f_(n-1)),  k = 1 .. N   (Euler, f_n alone, at the first)
// [Hairer, Norsett & Wanner, Solving Ordinary Differential Equations I, 2nd ed. 1993, III.1, eq. 1.5
// with k = 2], while every other state keeps the model's integrator and step. Checked here against
// that recursion, for its order, and for what trim and snapshots need.
#include "TestUtil.h"
#include "rotorsim/Error.h"
#include "rotorsim/Flight.h"
#include "rotorsim/Model.h"
#include "rotorsim/Simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace {

rotorsim::ModelDesc uh60a(int divisor, std::vector<std::string> groups = {"engines", "flight_controls"}) {
    auto m = rotorsim::loadModel(rt::sourcePath("models/uh60a.xml"));
    m.settings.slowDivisor = divisor;
    m.settings.slowGroups = std::move(groups);
    return m;
}

// Fuselage held on the ground, engines and governor running the rotor up, a collective step: the
// actuator at every step and every slow step's start against the recursion above, with f_n the
// model's own derivative at the slow step's start (Simulation::getComponentStateDerivative).
TEST(MultiRate, SlowStatesFollowTheAdamsBashforth2Recursion) {
    constexpr int kDivisor = 9;
    rotorsim::Simulation sim(uh60a(kDivisor));
    sim.holdFuselage();
    sim.setProperty("fcs/collective", 0.55);
    const double h = sim.getStepSize(), H = kDivisor * h;
    const char* names[] = {"fcs/actuator_theta0", "engine[1]/wf", "engine[2]/ng", "rotor/main/drive/governor_integral"};
    double worst = 0, fPrev[4] = {0, 0, 0, 0};
    for (int n = 0; n < 6; ++n) {
        double z0[4], held[4];
        for (int i = 0; i < 4; ++i) {
            z0[i] = sim.getComponentState(names[i]);
            const double f = sim.getComponentStateDerivative(names[i]);
            held[i] = n == 0 ? f : 1.5 * f - 0.5 * fPrev[i];
            fPrev[i] = f;
        }
        for (int k = 1; k <= kDivisor; ++k) {
            sim.step();
            for (int i = 0; i < 4; ++i) {
                const double expect = z0[i] + k * h * held[i];
                worst = std::max(worst, std::fabs(sim.getComponentState(names[i]) - expect) / std::max(1.0, std::fabs(expect)));
            }
        }
        EXPECT_NEAR(sim.getTime(), (n + 1) * H, 1e-12);
    }
    std::printf("[ measured ] largest difference from the recursion over 6 slow steps: %.3g (relative)\n", worst);
    // the explicit RK methods integrate a constant rate exactly: only rounding (a few ulp per step)
    EXPECT_LT(worst, 1e-13);
    // the turbine speed is not slow: it moves within a slow step other than linearly
    // (checked through its derivative: it changes between two steps of one slow step)
    const double a1 = sim.getComponentStateDerivative("engine[1]/turbine_speed");
    sim.step();
    const double a2 = sim.getComponentStateDerivative("engine[1]/turbine_speed");
    EXPECT_NE(a1, a2);
}

// Second order: the slow states' difference from the same run with every system at the model's
// step falls by 2^2 = 4 when the slow step is halved (Adams-Bashforth 2 is of order 2, its error
// constant 5/12 [Hairer et al., III.2, Table 2.1]). Fuselage held, a collective and a longitudinal
// step of the pilot's (below the actuators' rate limit: a smooth lag), 0.3 s.
TEST(MultiRate, SlowStatesConvergeAtSecondOrder) {
    auto actuatorsAt = [](int divisor) {
        rotorsim::Simulation sim(uh60a(divisor, {"flight_controls"}));
        sim.holdFuselage();
        sim.setProperty("fcs/collective", 0.55);
        sim.setProperty("fcs/longitudinal", 0.05);
        sim.advanceTo(0.3);
        return std::array<double, 2>{sim.getComponentState("fcs/actuator_theta0"), sim.getComponentState("fcs/actuator_theta1s")};
    };
    const auto ref = actuatorsAt(1);
    const auto e8 = actuatorsAt(8), e4 = actuatorsAt(4), e2 = actuatorsAt(2);
    for (int i = 0; i < 2; ++i) {
        const double d8 = std::fabs(e8[i] - ref[i]), d4 = std::fabs(e4[i] - ref[i]), d2 = std::fabs(e2[i] - ref[i]);
        std::printf("[ measured ] actuator %d: difference at divisor 8 / 4 / 2: %.3g / %.3g / %.3g rad (ratios %.2f, %.2f)\n", i, d8,
                    d4, d2, d8 / d4, d4 / d2);
        // 4 asymptotically; the band allows the next term of the error expansion at these slow steps
        EXPECT_GT(d8 / d4, 3.0);
        EXPECT_LT(d8 / d4, 5.5);
        EXPECT_GT(d4 / d2, 3.0);
        EXPECT_LT(d4 / d2, 5.5);
    }
}

// The slow forces (airframe, Bailey tail rotor): sampled at each slow step's start and extrapolated
// linearly from the last two samples, so that their error too is of second order. The fuselage held
// in a steady 0.5 rad/s turn at 30 m/s with a 10 m/s wind, the rotor held at its rated 27 rad/s: the
// wind turns relative to the body and the airframe's and tail rotor's loads vary smoothly; what the
// hold supplies against them after 0.4 s. (With the rotor at rest the Bailey tail rotor's advance
// ratio is unbounded and the differences do not converge.)
TEST(MultiRate, SlowForcesConvergeAtSecondOrder) {
    auto holdForceAt = [](int divisor) {
        rotorsim::Simulation sim(uh60a(divisor, {"airframe", "tail_rotor"}));
        rotorsim::FlightState f;
        f.p_GC_G = {0, 0, -500};
        f.v_GC_B = {30, 0, 0};
        f.w_GB_B = {0, 0, 0.5};
        sim.setFlightState(f);
        sim.setWind({0, 10, 0});
        sim.holdFuselage();
        sim.holdRotorSpeed("main", 27.0);
        sim.advanceTo(0.4);
        const rotorsim::HoldLoads h = sim.getHoldLoads();
        return std::array<double, 3>{h.force_B.x, h.force_B.y, h.moment_B.z};
    };
    const auto ref = holdForceAt(1);
    const auto e8 = holdForceAt(8), e4 = holdForceAt(4), e2 = holdForceAt(2);
    for (int i = 0; i < 3; ++i) {
        const double d8 = std::fabs(e8[i] - ref[i]), d4 = std::fabs(e4[i] - ref[i]), d2 = std::fabs(e2[i] - ref[i]);
        std::printf("[ measured ] hold load %d (%.6g): difference at divisor 8 / 4 / 2: %.3g / %.3g / %.3g (ratios %.2f, %.2f)\n", i,
                    ref[i], d8, d4, d2, d8 / d4, d4 / d2);
        EXPECT_GT(d8 / d4, 3.0);
        EXPECT_LT(d8 / d4, 5.5);
        EXPECT_GT(d4 / d2, 3.0);
        EXPECT_LT(d4 / d2, 5.5);
    }
}

// What trim and linearisation read is the continuous model's derivative, not the held rate; and a
// snapshot taken inside a slow step carries the held rates, the sample history and the phase, also
// as serialized bytes.
TEST(MultiRate, QueriesSeeTheModelAndSnapshotsCarryTheSlowStep) {
    rotorsim::Simulation mr(uh60a(9)), cont(uh60a(1));
    for (int k = 0; k < 13; ++k) mr.step(); // inside the second slow step
    cont.setStateVector(mr.getStateVector());
    for (const char* n : {"fcs/actuator_theta1s", "engine[1]/wf", "rotor/main/drive/governor_integral"})
        EXPECT_EQ(mr.getComponentStateDerivative(n), cont.getComponentStateDerivative(n)) << n;
    EXPECT_EQ(mr.calcStateVectorDerivative(), cont.calcStateVectorDerivative());

    const rotorsim::Snapshot snap = mr.snapshot();
    for (int k = 0; k < 20; ++k) mr.step();
    const auto y1 = mr.getStateVector();
    mr.restore(snap);
    for (int k = 0; k < 20; ++k) mr.step();
    EXPECT_EQ(mr.getStateVector(), y1);
    rotorsim::Simulation again(uh60a(9));
    for (int k = 0; k < 33; ++k) again.step();
    EXPECT_EQ(again.getStateVector(), y1);
    // the same through the serialized bytes (the FMU's states), into another simulation
    rotorsim::Simulation other(uh60a(9));
    other.restore(other.deserializeSnapshot(mr.serializeSnapshot(snap)));
    for (int k = 0; k < 20; ++k) other.step();
    EXPECT_EQ(other.getStateVector(), y1);
}

TEST(MultiRate, BadSlowStepsAreModelErrors) {
    auto expectError = [](const rotorsim::ModelDesc& m, const std::string& text, const rotorsim::SimulationOptions& o = {}) {
        try {
            rotorsim::Simulation sim(m, o);
            ADD_FAILURE() << "no error for: " << text;
        } catch (const rotorsim::ModelError& e) {
            EXPECT_EQ(e.getElement(), "slow_systems") << e.what();
            EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("uh60a.xml"), std::string::npos) << e.what();
        }
    };
    // 30 steps of 1/540 s = 55.6 ms, longer than the engines' 50 ms fuel lag
    expectError(uh60a(30), "is not shorter than the slow systems' shortest time constant 0.05 s");
    auto m = uh60a(9);
    m.settings.slowSourceLine = 17;
    rotorsim::SimulationOptions o;
    o.useModelIntegrator = false;
    o.integrator = rotorsim::IntegratorKind::RKMerson;
    expectError(m, "needs one of rotorsim's own integrators", o);
    // a group the model has no system of
    auto stand = rotorsim::loadModel(rt::sourcePath("tests/engine_stand.xml"));
    stand.settings.slowDivisor = 4;
    stand.settings.slowGroups = {"flight_controls"};
    try {
        rotorsim::Simulation sim(stand);
        ADD_FAILURE() << "no error for a model without flight controls";
    } catch (const rotorsim::ModelError& e) {
        EXPECT_NE(std::string(e.what()).find("the model has no flight_controls"), std::string::npos) << e.what();
    }
}

} // namespace
