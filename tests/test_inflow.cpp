// Inflow models: Pitt-Peters steady hover against momentum theory and its
// collective-step time constant against its own apparent-mass and mass-flow
// terms; Mangler-Squire normalisation and hover shape; momentum solver in
// climb, forward flight and descent.
#include "TestUtil.h"
#include "aero/Inflow.h"
#include "rotorsim/Model.h"
#include "rotorsim/RotorTest.h"
#include "rotorsim/Simulation.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>

namespace {

constexpr double kMomentumTol = 0.005;   // issue: Pitt-Peters hover equals momentum theory (0.5 %, as for uniform)
constexpr double kTimeConstantTol = 0.05; // issue: 5 %
constexpr double kR = 5.0, kChord = 0.3, kOmega = 40.0, kA = 5.73;

std::string hoverRotor(const char* inflow) {
    std::ostringstream x;
    x << R"(<rotorsim name="pp" version="1"><simulation><gravity value="0"/><dt value="0.0005"/></simulation>
      <part name="f" parent="ground"><joint type="ground"/></part>
      <rotor name="main" parent="f" blades="4" direction="ccw">
        <location value="0 0 0"/><radius value=")" << kR << R"("/><speed value=")" << kOmega << R"("/>
        <drive mode="prescribed"/><controls><theta0 value="8" unit="deg"/></controls>
        <swashplate mode="constraint"/>
        <hub><mass value="20"/><polar_inertia value="2"/></hub>
        <hinge type="feather"><offset value="0"/></hinge>
        <blade><mass value="30"/><first_moment value="75"/><inertia value="250"/><torsion_inertia value="0.5"/></blade>
        <aerodynamics>
          <airfoil name="lin" form="equation"><lift_slope value=")" << kA << R"("/><cd0 value="0.01"/></airfoil>
          <chord value=")" << kChord << R"("/><stations count="40"/><inflow model=")" << inflow << R"("/>
        </aerodynamics></rotor></rotorsim>)";
    return x.str();
}

TEST(PittPeters, SteadyHoverEqualsMomentumTheory) {
    auto m = rotorsim::loadModelFromString(hoverRotor("pitt_peters"), "pp.xml");
    rotorsim::RotorTestOptions o;
    o.collective = 8 * rt::kPi / 180;
    o.tolerance = 1e-7;
    const auto r = rotorsim::runRotorTest(m, o);
    const double lm = std::sqrt(r.CT / 2);
    std::printf("[ measured ] Pitt-Peters hover lambda0 %.6f vs sqrt(CT/2) %.6f (%+.4f %%)\n", r.lambdaInduced, lm,
                100 * (r.lambdaInduced / lm - 1));
    EXPECT_TRUE(r.converged);
    EXPECT_NEAR(r.lambdaInduced / lm, 1, kMomentumTol);
}

// Forward flight: the uniform and Mangler-Squire mean inflow state, steady on the stand, satisfies
// Glauert's momentum equation lambda_i = CT / (2 sqrt(mu^2 + lambda^2)), lambda = lambda_c + lambda_i,
// with the stand's own revolution-averaged CT (shaft tilted forward 5 deg: the free stream comes
// down through the disc). Pitt-Peters is left out: its mean row carries the pitch-moment coupling.
TEST(Momentum, ForwardFlightMeanInflowIsGlauerts) {
    for (const char* model : {"uniform", "mangler_squire"})
        for (double mu : {0.1, 0.25}) {
            auto m = rotorsim::loadModelFromString(hoverRotor(model), "ff.xml");
            rotorsim::RotorTestOptions o;
            o.collective = 8 * rt::kPi / 180;
            o.shaftAngle = -5 * rt::kPi / 180;
            o.tolerance = 1e-7;
            const double OR = m.rotors[0].speed * m.rotors[0].radius;
            o.windSpeed = mu * OR / std::cos(o.shaftAngle);
            const auto r = rotorsim::runRotorTest(m, o);
            EXPECT_TRUE(r.converged);
            const double glauert = r.CT / (2 * std::sqrt(r.mu * r.mu + r.lambdaTotal * r.lambdaTotal));
            std::printf("[ measured ] %s mu %.2f: lambda_i %.6f vs Glauert %.6f (%+.4f %%)\n", model, r.mu, r.lambdaInduced,
                        glauert, 100 * (r.lambdaInduced / glauert - 1));
            EXPECT_NEAR(r.lambdaInduced / glauert, 1, kMomentumTol);
        }
}

// Linearised mean-inflow equation in hover (Omega-scaled time tau):
//   M0 dl/dtau = CT(l) - 2 l^2  ->  tau_c = M0 / (4 l + sigma a / 4),  dCT/dl = -sigma a / 4
// for linear lift, uniform inflow and no tip loss [Pitt & Peters 1981; Johnson, Helicopter Theory 2.6].
TEST(PittPeters, CollectiveStepTimeConstant) {
    auto m = rotorsim::loadModelFromString(hoverRotor("pitt_peters"), "pp.xml");
    rotorsim::Simulation sim(m);
    sim.advanceTo(3.0); // steady
    const double l1 = sim.getChannel("main_lambda0_1");
    sim.setControl("main.theta0", 8.5 * rt::kPi / 180);
    const double t0 = sim.getTime();
    std::vector<double> t, l;
    while (sim.getTime() < t0 + 1.5) {
        sim.step();
        t.push_back(sim.getTime() - t0);
        l.push_back(sim.getChannel("main_lambda0_1"));
    }
    const double l2 = l.back();
    // time to 1 - 1/e of the change
    double tc = 0;
    for (size_t i = 1; i < l.size(); ++i) {
        const double f0 = (l[i - 1] - l1) / (l2 - l1), f1 = (l[i] - l1) / (l2 - l1);
        if (f0 < 1 - std::exp(-1.0) && f1 >= 1 - std::exp(-1.0)) {
            tc = t[i - 1] + (t[i] - t[i - 1]) * (1 - std::exp(-1.0) - f0) / (f1 - f0);
            break;
        }
    }
    const double sigma = 4 * kChord / (rt::kPi * kR);
    const double lm = 0.5 * (l1 + l2); // linearise about the middle of the step
    // the apparent mass of the uniform inflow state, 8 / (3 pi) [Pitt & Peters, Theoretical prediction of
    // dynamic-inflow derivatives, Vertica 5 (1981), the M matrix's first element]: written here, not
    // taken from the library's constant, so a wrong constant there fails this test
    const double m11 = 8.0 / (3.0 * rt::kPi);
    const double expected = m11 / (4 * lm + sigma * kA / 4) / kOmega;
    std::printf("[ measured ] Pitt-Peters collective step: time constant %.5f s vs %.5f s (%+.2f %%)\n", tc, expected,
                100 * (tc / expected - 1));
    EXPECT_NEAR(tc / expected, 1, kTimeConstantTol);
}

TEST(ManglerSquire, IntegratesToTheMeanAndReducesToHoverShape) {
    constexpr int nr = 400, np = 360;
    for (double alphaDeg : {90.0, 30.0, 10.0, 2.0}) {
        for (int terms : {4, 8}) {
            double sum = 0;
            for (int i = 0; i < nr; ++i) {
                const double r = (i + 0.5) / nr;
                for (int j = 0; j < np; ++j) {
                    const double psi = 2 * rt::kPi * j / np;
                    sum += rotorsim::aero::calcManglerSquireRatio(r, psi, alphaDeg * rt::kPi / 180, terms) * 2 * r / nr / np;
                }
            }
            EXPECT_NEAR(sum, 1.0, 1e-4) << "alpha " << alphaDeg << " terms " << terms;
        }
    }
    for (double r : {0.1, 0.5, 0.77, 0.95})
        for (double psi : {0.0, 1.0, 3.0})
            EXPECT_NEAR(rotorsim::aero::calcManglerSquireRatio(r, psi, rt::kPi / 2, 4),
                        3.75 * r * r * std::sqrt(1 - r * r), 1e-12);
    // in edgewise flow the distribution is not axisymmetric: more inflow at the rear of the disc
    EXPECT_GT(rotorsim::aero::calcManglerSquireRatio(0.9, 0.0, 0.05, 4),
              rotorsim::aero::calcManglerSquireRatio(0.9, rt::kPi, 0.05, 4));
}

TEST(Momentum, ClimbForwardFlightAndDescent) {
    using rotorsim::aero::solveMomentumInflow;
    const double CT = 0.006, lh = std::sqrt(CT / 2);
    EXPECT_NEAR(solveMomentumInflow(CT, 0, 0), lh, 1e-12);
    // climb: lambda_i = -lc/2 + sqrt((lc/2)^2 + lh^2)
    const double lc = 0.03;
    EXPECT_NEAR(solveMomentumInflow(CT, 0, lc), -lc / 2 + std::sqrt(lc * lc / 4 + lh * lh), 1e-12);
    // high-speed Glauert: lambda_i -> CT / (2 mu)
    EXPECT_NEAR(solveMomentumInflow(CT, 0.3, 0) / (CT / 0.6), 1, 2e-3);
    // windmill brake (lc < -2 lh): lambda_i = -lc/2 - sqrt((lc/2)^2 - lh^2)
    const double ld = -3 * lh;
    EXPECT_NEAR(solveMomentumInflow(CT, 0, ld), -ld / 2 - std::sqrt(ld * ld / 4 - lh * lh), 1e-10);
    // descent slower than 2 v_h (the vortex-ring band, where momentum theory has no physical root of
    // its own): the normal working state's closed form continued from hover,
    // lambda_i = -lc/2 + sqrt((lc/2)^2 + lh^2) [Johnson, Helicopter Theory, 4.1], no jump at any rate
    for (double k = 0; k < 2.0; k += 0.05) {
        const double lcd = -k * lh;
        EXPECT_NEAR(solveMomentumInflow(CT, 0.0, lcd), -lcd / 2 + std::sqrt(lcd * lcd / 4 + lh * lh), 1e-10) << k;
    }
}

// The momentum states in fast axial descent (lambda_c < -2 lambda_h). Their own equation
// M0 dl/dtau = CT - 2 V_T l, V_T = sqrt(mu^2 + (lambda_c + l)^2), is stable both at the windmill-brake
// root (flow up through the disc) and at the continuation of the normal working state, so a state
// that came down through the vortex-ring band stayed on the latter at any descent rate (found in
// session 4: the UH-60A on the stand at 30 m/s straight down kept its flow going down through the
// disc). Closed forms [Johnson, Helicopter Theory, 4.1]: windmill brake
// lambda_i = -lc/2 - sqrt(lc^2/4 - lh^2), normal working state -lc/2 + sqrt(lc^2/4 + lh^2).
double integrateMeanInflow(double l, double CT, double mu, double lc) {
    using namespace rotorsim::aero;
    auto rate = [&](double x) {
        const double V = std::sqrt(mu * mu + (lc + x) * (lc + x));
        return steerMomentumInflowRate((CT - 2 * V * x) / kPittPetersM0, x, CT, mu, lc, kPittPetersM0);
    };
    const double h = 0.05; // in tau = Omega t: 3 deg of azimuth
    for (int n = 0; n < 20000; ++n) {
        const double k1 = rate(l), k2 = rate(l + h / 2 * k1), k3 = rate(l + h / 2 * k2), k4 = rate(l + h * k3);
        l += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    return l;
}

TEST(Momentum, FastAxialDescentSettlesOnTheWindmillBrakeState) {
    using namespace rotorsim::aero;
    const double CT = 0.006, lh = std::sqrt(CT / 2);
    for (double k : {2.2, 3.0, 5.0}) {
        const double lc = -k * lh;
        const double windmill = -lc / 2 - std::sqrt(lc * lc / 4 - lh * lh);
        const double normal = -lc / 2 + std::sqrt(lc * lc / 4 + lh * lh);
        // on the normal-state continuation the state's own equation stands still (rate 0); the library
        // steers the state off it, towards the smaller windmill-brake root...
        EXPECT_LT(steerMomentumInflowRate(0.0, normal, CT, 0, lc, kPittPetersM0), 0) << "descent " << k << " lambda_h";
        // ...the integrated state leaves it, and every start ends on the windmill brake
        for (double start : {normal, 1.2 * normal, lh, 0.0}) {
            const double l = integrateMeanInflow(start, CT, 0, lc);
            EXPECT_NEAR(l, windmill, 1e-9 * lh) << "descent " << k << " lambda_h, start " << start;
            EXPECT_LT(lc + l, 0) << "flow up through the disc";
            // negative thrust: the mirrored problem
            EXPECT_NEAR(integrateMeanInflow(-start, -CT, 0, -lc), -windmill, 1e-9 * lh);
        }
        // a little edgewise speed: the root solveMomentumInflow picks
        const double mu = 0.2 * lh;
        EXPECT_NEAR(integrateMeanInflow(normal, CT, mu, lc), solveMomentumInflow(CT, mu, lc), 1e-9 * lh);
    }
    // the vortex-ring band and hover keep their only root, the normal working state
    for (double k : {0.0, 1.0, 1.9}) {
        const double lc = -k * lh;
        EXPECT_NEAR(integrateMeanInflow(0.0, CT, 0, lc), -lc / 2 + std::sqrt(lc * lc / 4 + lh * lh), 1e-9 * lh);
    }
}

// The same on the stand: straight down at 70 and 100 m/s (3.4 and 4.7 hover induced velocities of the thrust the
// stand settles at), every momentum-based inflow model, from the stand's own revolution-averaged CT.
TEST(Momentum, RotorStandInFastAxialDescentIsInTheWindmillBrakeState) {
    for (const char* inflow : {"uniform", "mangler_squire", "pitt_peters"}) {
        auto m = rotorsim::loadModelFromString(hoverRotor(inflow), "descent.xml");
        for (double speed : {70.0, 100.0}) {
            rotorsim::RotorTestOptions o;
            o.collective = 8 * rt::kPi / 180;
            o.windSpeed = -speed;
            o.shaftAngle = -rt::kPi / 2; // the tunnel blows up through the disc
            o.tolerance = 1e-7;
            const auto r = rotorsim::runRotorTest(m, o);
            const double lh = std::sqrt(r.CT / 2), lc = r.lambdaTotal - r.lambdaInduced;
            const double windmill = -lc / 2 - std::sqrt(lc * lc / 4 - lh * lh);
            std::printf("[ measured ] %s, %.0f m/s down: lambda_c %.2f lambda_h, lambda_i %.6f vs windmill brake %.6f "
                        "(%+.4f %%)\n",
                        inflow, speed, lc / lh, r.lambdaInduced, windmill, 100 * (r.lambdaInduced / windmill - 1));
            ASSERT_TRUE(r.converged);
            ASSERT_LT(lc, -2.2 * lh); // the case is in the windmill-brake range
            EXPECT_LT(r.lambdaTotal, 0);
            EXPECT_NEAR(r.lambdaInduced / windmill, 1, kMomentumTol);
        }
    }
}

} // namespace

namespace {

// Annulus momentum in hover, linear lift, untwisted, no tip loss: each annulus
// satisfies sigma a / 2 (theta r^2 - lambda r) / 2... i.e. the classical BEMT result
//   lambda(r) = (sigma a / 16) (sqrt(1 + 32 theta r / (sigma a)) - 1)   [Leishman, Principles of Helicopter Aerodynamics, 3.2]
// and CT = sum 4 lambda^2 r dr over the stations.
TEST(Annulus, HoverMatchesBladeElementMomentumTheory) {
    std::string xml = hoverRotor("annulus");
    auto m = rotorsim::loadModelFromString(xml, "annulus.xml");
    rotorsim::RotorTestOptions o;
    const double theta = 8 * rt::kPi / 180;
    o.collective = theta;
    o.tolerance = 1e-7;
    const auto r = rotorsim::runRotorTest(m, o);
    const double sa = 4 * kChord / (rt::kPi * kR) * kA;
    double CT = 0;
    const int n = 40;
    for (int i = 0; i < n; ++i) {
        const double rr = (i + 0.5) / n;
        const double l = sa / 16 * (std::sqrt(1 + 32 * theta * rr / sa) - 1);
        CT += 4 * l * l * rr / n;
    }
    std::printf("[ measured ] annulus inflow hover CT %.6f vs BEMT %.6f (%+.3f %%)\n", r.CT, CT, 100 * (r.CT / CT - 1));
    EXPECT_TRUE(r.converged);
    EXPECT_NEAR(r.CT / CT, 1, 0.005); // small-angle BEMT vs full-angle sections
}

} // namespace

namespace {

// Ground effect, Cheeseman & Bennett: in hover the induced velocity at the
// blades is k = 1 - (R/4z)^2 times the out-of-ground-effect value, and the
// thrust at fixed pitch rises as the rotor comes down.
TEST(GroundEffect, CheesemanBennettRatioAtHeights) {
    std::string xml = hoverRotor("uniform");
    xml.insert(xml.find("</aerodynamics>"), "<ground_effect model=\"cheeseman_bennett\"/>");
    auto m = rotorsim::loadModelFromString(xml, "ge.xml");
    rotorsim::RotorTestOptions o;
    o.collective = 8 * rt::kPi / 180;
    o.tolerance = 1e-7;
    const double ctOge = rotorsim::runRotorTest(m, o).CT;
    double prevCT = ctOge;
    for (double hR : {2.0, 1.0, 0.5}) {
        o.height = hR * kR;
        const auto r = rotorsim::runRotorTest(m, o);
        const double k = 1 - std::pow(1 / (4 * hR), 2);
        // closed form: the blades see k lambda, the state lambda = sqrt(CT/2) balances the thrust:
        //   CT = (sigma a / 2)(theta/3 - k sqrt(CT/2) / 2)
        const double sa = 4 * kChord / (rt::kPi * kR) * kA, th = 8 * rt::kPi / 180;
        double CT = 0.005;
        for (int i = 0; i < 200; ++i) CT = 0.5 * sa * (th / 3 - 0.5 * k * std::sqrt(CT / 2));
        std::printf("[ measured ] h/R %.1f: CT %.6f vs closed form %.6f (%+.3f %%), OGE %.6f\n", hR, r.CT, CT,
                    100 * (r.CT / CT - 1), ctOge);
        EXPECT_TRUE(r.converged);
        EXPECT_NEAR(r.CT / CT, 1, 0.01); // as the hover closed form (1 %)
        // the reported mean induced inflow is the one at the blades, k sqrt(CT/2)
        EXPECT_NEAR(r.lambdaInduced / (k * std::sqrt(r.CT / 2)), 1, 0.005);
        EXPECT_GT(r.CT, prevCT); // more thrust closer to the ground
        prevCT = r.CT;
    }
}

TEST(GroundEffect, FactorChannelEqualsModel) {
    std::string xml = hoverRotor("uniform");
    xml.insert(xml.find("</aerodynamics>"), "<ground_effect model=\"cheeseman_bennett\"/>");
    for (double hR : {0.5, 1.0, 2.0}) {
        std::string x = xml;
        std::ostringstream gl;
        gl << "<atmosphere><ground_level value=\"" << hR * kR << "\"/></atmosphere>";
        x.insert(x.find("<part"), gl.str());
        auto m = rotorsim::loadModelFromString(x, "ge.xml");
        rotorsim::Simulation sim(m);
        sim.advanceTo(0.5);
        const double k = 1 - std::pow(1 / (4 * hR), 2); // hover: mu = 0
        std::printf("[ measured ] h/R %.1f: ground-effect factor %.6f vs 1 - (R/4z)^2 = %.6f\n", hR,
                    sim.getChannel("main_ground_effect_1"), k);
        EXPECT_NEAR(sim.getChannel("main_ground_effect_1"), k, 1e-12);
        EXPECT_NEAR(sim.getChannel("main_height_m"), hR * kR, 1e-9);
    }
}

} // namespace
