// Flight controls: primary mapping at the stops against the UH-60A control
// ranges (CR-166309); the SAS roll-rate loop on a linear roll plant
//   dp/dt = Lp p + Ld a,  actuator tau da/dt = kp p - a
// has the closed-loop pole the gain was designed for: with the characteristic
// polynomial s^2 + (1/tau - Lp) s + (-Lp - Ld kp)/tau, a target pole -sigma gives
//   kp = -(tau (sigma (1/tau - Lp) - sigma^2) + Lp) / Ld.
#include "TestUtil.h"
#include "systems/FlightControls.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace {

using namespace rotorsim::systems;
constexpr double kDeg = rt::kPi / 180;
constexpr double kPoleTol = 0.05; // issue acceptance: 5 %

TEST(FlightControls, PrimaryMapsToUh60aRangesAtTheStops) {
    FcsParams p = makeUh60aPrimary();
    p.sasOn = false;
    p.casOn = false;
    const FlightControls f(p);
    FcsInputs in;
    auto deg = [&](int i) { return f.calcCommand(in)[i] / kDeg; };
    in.collective = 0;   EXPECT_NEAR(deg(0), 9.9, 1e-12);
    in.collective = 1;   EXPECT_NEAR(deg(0), 25.9, 1e-12);
    in.longitudinal = -1; EXPECT_NEAR(deg(1), -12.3, 1e-12); // forward stick: disc forward
    in.longitudinal = 1;  EXPECT_NEAR(deg(1), 16.5, 1e-12);
    in.lateral = 1;       EXPECT_NEAR(deg(2), -8.0, 1e-12);  // right stick: disc right (theta1c < 0)
    in.lateral = -1;      EXPECT_NEAR(deg(2), 8.0, 1e-12);
    in.pedal = -1;        EXPECT_NEAR(deg(3), 0.1, 1e-12);   // right pedal
    in.pedal = 1;         EXPECT_NEAR(deg(3), 29.9, 1e-12);  // left pedal
    // beyond the stops: held at them; the actuator ranges are the same
    in.collective = 1.5;  EXPECT_NEAR(deg(0), 25.9, 1e-12);
    const auto c = f.clampToRange({1, 1, 1, 1});
    EXPECT_NEAR(c[0] / kDeg, 25.9, 1e-12);
    EXPECT_NEAR(c[1] / kDeg, 16.5, 1e-12);
    EXPECT_NEAR(c[2] / kDeg, 8.0, 1e-12);
    EXPECT_NEAR(c[3] / kDeg, 29.9, 1e-12);
}

TEST(FlightControls, CasCouplingAndSasSigns) {
    FcsParams p = makeUh60aPrimary();
    p.collectiveToTail = 0.5;
    p.kp = 0.1;
    p.kq = 0.1;
    p.kr = 0.2;
    const FlightControls f(p);
    FcsInputs in;
    const auto base = f.calcCommand(in);
    in.collective = 0.8; // collective up: more tail pitch against the extra torque
    EXPECT_NEAR(f.calcCommand(in)[3] - base[3], 0.5 * (f.getParams().collective.eval(0.8) - f.getParams().collective.eval(0.5)), 1e-12);
    in.collective = 0.5;
    in.p = 0.2; // rolling right: SAS commands left cyclic
    EXPECT_GT(f.calcCommand(in)[2], base[2]);
    in.p = 0;
    in.q = 0.2; // pitching up: forward cyclic
    EXPECT_LT(f.calcCommand(in)[1], base[1]);
    in.q = 0;
    in.r = 0.2; // yawing right: more tail pitch
    EXPECT_GT(f.calcCommand(in)[3], base[3]);
}

TEST(FlightControls, SasRollRatePoleMatchesDesign) {
    const double Lp = -2.5, Ld = -25.0, tau = 0.05; // roll damping [1/s], control power [1/s^2 per rad], actuator [s]
    for (double sigma : {4.0, 6.0, 8.0}) {
        const double kp = -(tau * (sigma * (1 / tau - Lp) - sigma * sigma) + Lp) / Ld;
        FcsParams prm = makeUh60aPrimary();
        prm.casOn = false;
        prm.kp = kp;
        prm.actuatorTimeConstant = tau;
        const FlightControls f(prm);
        FcsInputs in;
        in.lateral = 0;
        const double a0 = f.calcCommand(in)[2]; // trim actuator position (no rate)
        // RK4 on the plant + actuator (theta1c), starting from a roll-rate disturbance
        double p = 0.2, a = a0;
        const double h = 1e-4;
        std::vector<double> t, ps;
        auto deriv = [&](double pp, double aa, double& dp, double& da) {
            FcsInputs x = in;
            x.p = pp;
            dp = Lp * pp + Ld * (aa - a0);
            da = f.calcActuatorRates({0, 0, aa, 0}, x)[2];
        };
        for (int k = 0; k < 20000; ++k) {
            double k1p, k1a, k2p, k2a, k3p, k3a, k4p, k4a;
            deriv(p, a, k1p, k1a);
            deriv(p + h / 2 * k1p, a + h / 2 * k1a, k2p, k2a);
            deriv(p + h / 2 * k2p, a + h / 2 * k2a, k3p, k3a);
            deriv(p + h * k3p, a + h * k3a, k4p, k4a);
            p += h / 6 * (k1p + 2 * k2p + 2 * k3p + k4p);
            a += h / 6 * (k1a + 2 * k2a + 2 * k3a + k4a);
            t.push_back((k + 1) * h);
            ps.push_back(p);
        }
        // the dominant pole from the tail of the response (between 4 and 1 % of the start)
        double sx = 0, sy = 0, sxx = 0, sxy = 0;
        int n = 0;
        for (size_t i = 0; i < ps.size(); ++i) {
            const double fr = ps[i] / 0.2;
            if (fr > 0.04 || fr < 0.01) continue;
            const double y = std::log(ps[i]);
            sx += t[i]; sy += y; sxx += t[i] * t[i]; sxy += t[i] * y; ++n;
        }
        ASSERT_GT(n, 10);
        const double pole = (n * sxy - sx * sy) / (n * sxx - sx * sx);
        std::printf("[ measured ] SAS roll-rate loop: gain %.4f rad/(rad/s), pole %.4f /s vs design %.1f /s (%+.2f %%)\n", kp, pole,
                    -sigma, 100 * (pole / -sigma - 1));
        EXPECT_NEAR(pole / -sigma, 1, kPoleTol);
    }
}

} // namespace

#include "rotorsim/Error.h"
#include "rotorsim/Model.h"
#include "rotorsim/Simulation.h"

namespace {

const char* kFcsModel = R"(<rotorsim name="fcs" version="1"><simulation><gravity value="0"/><dt value="0.0005"/></simulation>
  <part name="f" parent="ground"><joint type="free"/><mass value="5000"/><inertia value="5000 20000 18000"/>
    <initial><angular_velocity value="12 0 0" unit="deg/s"/></initial></part>
  <rotor name="main" parent="f" blades="4" direction="ccw"><location value="0 0 -1.5"/><radius value="8"/><speed value="27"/>
    <drive mode="prescribed"/><swashplate mode="constraint"/>
    <hub><mass value="100"/><polar_inertia value="20"/></hub><hinge type="feather"><offset value="0.4"/></hinge>
    <blade><mass value="100"/><first_moment value="350"/><inertia value="1800"/><torsion_inertia value="2"/></blade></rotor>
  <flight_controls rotor="main" preset="uh60a">
    <sas><kp value="0.1" unit="s"/></sas>
    <actuators><time_constant value="0.05"/></actuators>
  </flight_controls></rotorsim>)";

TEST(FlightControlsInSimulation, CollectiveThroughActuatorToBlades) {
    auto m = rotorsim::loadModelFromString(kFcsModel, "fcs.xml");
    rotorsim::Simulation sim(m);
    const double th0 = (9.9 + 0.5 * 16.0);
    EXPECT_NEAR(sim.getChannel("fcs_theta0_deg"), th0, 1e-9);
    EXPECT_THROW(sim.setControl("main.theta0", 0.2), rotorsim::UsageError); // the FCS owns the swashplate
    sim.advanceTo(0.2);
    sim.setControl("fcs.collective", 0.8);
    const double t0 = sim.getTime(), th1 = 9.9 + 0.8 * 16.0;
    sim.advanceTo(t0 + 0.05); // one actuator time constant
    const double frac = (sim.getChannel("fcs_theta0_deg") - th0) / (th1 - th0);
    std::printf("[ measured ] collective actuator after one time constant: %.4f of the step (1 - 1/e = %.4f)\n", frac,
                1 - std::exp(-1.0));
    EXPECT_NEAR(frac, 1 - std::exp(-1.0), 0.01);
    sim.advanceTo(t0 + 1.0);
    // blade pitch at any azimuth: theta0 + cyclic; average over the blades = theta0
    double mean = 0;
    for (int k = 1; k <= 4; ++k) mean += sim.getChannel("main_b" + std::to_string(k) + "_pitch_deg") / 4;
    EXPECT_NEAR(mean, th1, 1e-3);
}

// With the rotor stopped (no gyroscopic coupling) a free roll about the principal
// axis keeps p constant, so after the actuator settles theta1c = kp p.
TEST(FlightControlsInSimulation, SasFollowsTheBodyRollRate) {
    auto m = rotorsim::loadModelFromString(kFcsModel, "fcs.xml");
    m.rotors[0].speed = 0;
    for (auto& p : m.parts)
        if (p.name == "main_hub") p.joint.initialRate = 0;
    rotorsim::Simulation sim(m);
    sim.advanceTo(0.5); // 10 actuator time constants
    const double p = sim.getChannel("p_deg_s") * rt::kPi / 180;
    const double got = sim.getChannel("fcs_theta1c_deg") * rt::kPi / 180;
    std::printf("[ measured ] SAS: roll rate %.4f rad/s, theta1c %.5f rad vs kp p = %.5f rad\n", p, got, 0.1 * p);
    EXPECT_NEAR(got, 0.1 * p, 0.02 * std::fabs(0.1 * p));
}

} // namespace
