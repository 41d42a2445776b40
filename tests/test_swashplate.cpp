// Feathering follows the swashplate: theta = theta0 + theta1s sin psi +
// theta1c cos psi with psi each blade's azimuth from the hub's own state,
// including after the controls are changed while running.
#include "TestUtil.h"
#include "rotorsim/Error.h"
#include "rotorsim/Model.h"
#include "rotorsim/RotorTest.h"
#include "rotorsim/Simulation.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>

namespace {

constexpr double kPitchTolDeg = 1e-6; // constraint mode: projection tolerance 1e-10 rad, with margin

// Pitch-link mode: the link deflects under the centrifugal (propeller) pitching
// moment and the 1/rev inertial load. With the automatic stiffness the pitch
// mode sits at 10/rev, so the quasi-static deflection is about
// (1/10)^2 = 1 % of the pitch; allow twice that.
constexpr double kLinkRelTol = 0.02;

double linkTolDeg(const rotorsim::SwashplateControls& c) {
    return kLinkRelTol * (std::fabs(c.theta0) + std::fabs(c.theta1s) + std::fabs(c.theta1c)) * 180 / rt::kPi;
}

void checkPitch(const rotorsim::Simulation& sim, const rotorsim::SwashplateControls& c, int blades, int direction,
                double tolDeg = kPitchTolDeg) {
    const double psiHub = sim.getChannel("main_azimuth_deg") * rt::kPi / 180;
    for (int k = 0; k < blades; ++k) {
        // blade k leads blade 0 by 2 pi k / N in the direction of rotation
        const double psi = psiHub + 2 * rt::kPi * k / blades;
        const double expected = (c.theta0 + c.theta1s * std::sin(psi) + c.theta1c * std::cos(psi)) * 180 / rt::kPi;
        EXPECT_NEAR(sim.getChannel("main_b" + std::to_string(k + 1) + "_pitch_deg"), expected, tolDeg)
            << "blade " << k + 1 << " direction " << direction << " t " << sim.getTime();
    }
}

class Swashplate : public ::testing::TestWithParam<const char*> {};

TEST_P(Swashplate, ConstraintPitchFollowsAzimuthAndControlsExactly) {
    auto model = rotorsim::loadModel(rt::sourcePath(GetParam()));
    for (auto& r : model.rotors) r.feathering = rotorsim::FeatheringMode::Constraint;
    rotorsim::Simulation sim(model);
    auto c = model.rotors[0].controls;
    const int n = model.rotors[0].bladeCount, dir = model.rotors[0].direction;
    for (int i = 0; i < 5; ++i) {
        sim.advanceTo(0.037 * (i + 1));
        checkPitch(sim, c, n, dir);
    }
    c = {0.2, -0.05, 0.03};
    sim.setControl("main.theta0", c.theta0);
    sim.setControl("main.theta1s", c.theta1s);
    sim.setControl("main.theta1c", c.theta1c);
    checkPitch(sim, c, n, dir);
    for (int i = 0; i < 5; ++i) {
        sim.advanceTo(sim.getTime() + 0.041);
        checkPitch(sim, c, n, dir);
    }
    EXPECT_THROW(sim.setControl("main.nonsense", 1), rotorsim::UsageError);
}

TEST(SwashplateDirection, ClockwiseRotorAzimuthIncreases) {
    // a clockwise 3-blade rotor with separate flap and pitch hinges
    std::string xml = R"(<rotorsim name="cw" version="1"><simulation><gravity value="0"/></simulation>
      <part name="s" parent="ground"><joint type="ground"/></part>
      <rotor name="main" parent="s" blades="3" direction="cw"><location value="0 0 -1"/>
        <radius value="5"/><speed value="40"/><drive mode="prescribed"/>
        <controls><theta0 value="0.1"/><theta1s value="0.05"/><theta1c value="-0.02"/></controls>
        <hub><mass value="10"/><polar_inertia value="1"/></hub>
        <hinge type="flap"><offset value="0.2"/></hinge><hinge type="feather"><offset value="0.3"/></hinge>
        <blade><mass value="30"/><first_moment value="70"/><inertia value="230"/><torsion_inertia value="0.5"/></blade>
      </rotor></rotorsim>)";
    auto cw = rotorsim::loadModelFromString(xml, "cw.xml");
    cw.rotors[0].feathering = rotorsim::FeatheringMode::Constraint;
    rotorsim::Simulation sim(cw);
    sim.advanceTo(0.1);
    EXPECT_NEAR(sim.getChannel("main_omega_rad_s"), 40.0, 1e-9);
    EXPECT_NEAR(sim.getChannel("main_azimuth_deg"), 40.0 * 0.1 * 180 / rt::kPi, 1e-6);
    checkPitch(sim, cw.rotors[0].controls, 3, -1);
}

TEST_P(Swashplate, PitchLinkFollowsWithinItsStaticDeflection) {
    auto model = rotorsim::loadModel(rt::sourcePath(GetParam()));
    ASSERT_EQ(model.rotors[0].feathering, rotorsim::FeatheringMode::PitchLink); // the default
    rotorsim::Simulation sim(model);
    auto c = model.rotors[0].controls;
    const int n = model.rotors[0].bladeCount, dir = model.rotors[0].direction;
    sim.advanceTo(0.1); // the link settles onto its deflected equilibrium (damping ratio 0.3)
    for (int i = 0; i < 5; ++i) {
        sim.advanceTo(sim.getTime() + 0.037);
        checkPitch(sim, c, n, dir, linkTolDeg(c));
    }
    c = {0.2, -0.05, 0.03};
    sim.setControl("main.theta0", c.theta0);
    sim.setControl("main.theta1s", c.theta1s);
    sim.setControl("main.theta1c", c.theta1c);
    sim.advanceTo(sim.getTime() + 0.1);
    for (int i = 0; i < 5; ++i) {
        sim.advanceTo(sim.getTime() + 0.041);
        checkPitch(sim, c, n, dir, linkTolDeg(c));
    }
}

INSTANTIATE_TEST_SUITE_P(Models, Swashplate,
                         ::testing::Values("models/uh60a_articulated.xml", "models/bo105_hingeless.xml"),
                         [](const auto& info) { return std::string(info.param).find("uh60") != std::string::npos ? "uh60a" : "bo105"; });

TEST(SwashplateTeeter, ExplicitTreeBladesFollow) {
    auto model = rotorsim::loadModel(rt::sourcePath("models/teeter2.xml"));
    model.rotors[0].feathering = rotorsim::FeatheringMode::Constraint;
    rotorsim::Simulation sim(model);
    const auto c = model.rotors[0].controls;
    for (int i = 0; i < 4; ++i) {
        sim.advanceTo(0.05 * (i + 1));
        const double psi = sim.getChannel("main_azimuth_deg") * rt::kPi / 180;
        for (int k = 0; k < 2; ++k) {
            const double p = psi + rt::kPi * k;
            EXPECT_NEAR(sim.getChannel(std::string("b") + char('1' + k) + "_pitch_deg"),
                        (c.theta0 + c.theta1s * std::sin(p) + c.theta1c * std::cos(p)) * 180 / rt::kPi, kPitchTolDeg);
        }
    }
}

} // namespace

namespace {

// Pitch link under the centrifugal "propeller" pitching moment of a thin blade,
// M = -Omega^2 (I_lag - I_flap) sin(theta) cos(theta) ~ -Omega^2 I_theta theta
// (I_lag - I_flap = I_theta for a thin blade; e.g. Johnson, Helicopter Theory, 9.4):
// equilibrium K (theta - theta_c) = -Omega^2 I_theta theta, so
//   theta / theta_c = K / (K + Omega^2 I_theta).
TEST(PitchLink, StaticDeflectionMatchesPropellerMoment) {
    for (double K : {0.0, 5e4}) { // 0 = automatic (pitch mode at 10/rev)
        std::ostringstream x;
        x << R"(<rotorsim name="pl" version="1"><simulation><gravity value="0"/></simulation>
          <part name="s" parent="ground"><joint type="ground"/></part>
          <rotor name="main" parent="s" blades="2" direction="ccw"><location value="0 0 0"/>
            <radius value="8.18"/><speed value="27"/><drive mode="prescribed"/>
            <controls><theta0 value="0.2"/></controls>
            <swashplate mode="pitch_link">)" << (K > 0 ? "<stiffness value=\"5e4\"/>" : "") << R"(</swashplate>
            <hub><mass value="10"/><polar_inertia value="1"/></hub>
            <hinge type="feather"><offset value="0.38"/></hinge>
            <blade><mass value="116.53"/><first_moment value="385.66"/><inertia value="2050.81"/>
              <torsion_inertia value="2.7"/></blade></rotor></rotorsim>)";
        auto m = rotorsim::loadModelFromString(x.str(), "pitchlink.xml");
        rotorsim::Simulation sim(m);
        sim.advanceTo(1.5); // decays with damping ratio 0.3
        const double It = 2.7, W = 27;
        const double Keff = K > 0 ? K : It * (10 * W) * (10 * W);
        const double sinc = 0.2; // small-angle form: check the exact sin cos form below
        // exact equilibrium: Keff (th - 0.2) + W^2 It sin(th) cos(th) = 0, solved by Newton
        double th = sinc;
        for (int i = 0; i < 50; ++i) {
            const double f = Keff * (th - 0.2) + W * W * It * std::sin(th) * std::cos(th);
            const double df = Keff + W * W * It * std::cos(2 * th);
            th -= f / df;
        }
        const double got = sim.getChannel("main_b1_pitch_deg") * rt::kPi / 180;
        std::printf("[ measured ] pitch link K=%.4g: pitch %.6f rad, closed form %.6f (command 0.2)\n", Keff, got, th);
        EXPECT_NEAR(got, th, 1e-5);
        EXPECT_GT(std::fabs(got - 0.2), 1e-4); // the link does deflect
    }
}

// Prescribed pitch (the test stand's mode): the hub azimuth and every blade's pitch are motions of
// time, so the pitch is the command to round-off (kPrescribedTolDeg: a few ulps of angles ~1 rad).
constexpr double kPrescribedTolDeg = 1e-9;

TEST(SwashplatePrescribed, PitchIsTheCommandOfTheTimeAzimuth) {
    auto model = rotorsim::loadModel(rt::sourcePath("models/uh60a_articulated.xml"));
    auto& r = model.rotors[0];
    r.drive.mode = rotorsim::DriveMode::PrescribedSpeed;
    r.feathering = rotorsim::FeatheringMode::Prescribed;
    rotorsim::Simulation sim(model);
    auto c = r.controls;
    for (int i = 0; i < 5; ++i) {
        sim.advanceTo(0.037 * (i + 1));
        checkPitch(sim, c, r.bladeCount, r.direction, kPrescribedTolDeg);
        // the hub turns at the rated speed exactly: psi = Omega t (initial angle 0)
        EXPECT_NEAR(std::remainder(sim.getChannel("main_azimuth_deg") * rt::kPi / 180 - r.speed * sim.getTime(), 2 * rt::kPi), 0, 1e-12);
    }
    c = {0.2, -0.05, 0.03};
    sim.setControl("main.theta0", c.theta0);
    sim.setControl("main.theta1s", c.theta1s);
    sim.setControl("main.theta1c", c.theta1c);
    for (int i = 0; i < 3; ++i) {
        sim.advanceTo(sim.getTime() + 0.041);
        checkPitch(sim, c, r.bladeCount, r.direction, kPrescribedTolDeg);
    }
}

TEST(SwashplatePrescribed, NeedsAPrescribedSpeedHub) {
    auto model = rotorsim::loadModel(rt::sourcePath("models/uh60a_articulated.xml"));
    model.rotors[0].feathering = rotorsim::FeatheringMode::Prescribed; // its drive is a governor
    EXPECT_THROW(rotorsim::Simulation sim(model), rotorsim::ModelError);
}

// The rotor stand built two ways: pitch prescribed as motions of time (the default) and held by
// the constraint. The same rotor, the same pitch: the revolution-averaged results agree to the
// constraint's projection tolerance (1e-10 rad, src/sim/Integrators.cpp) carried through the
// run: kStandRelTol relative on loads, kStandFlapTol on flapping. Measured: 2e-8 relative.
constexpr double kStandRelTol = 1e-6;
constexpr double kStandFlapTol = 1e-8; // [rad]

void expectSameStand(const rotorsim::RotorTestOptions& base) {
    const auto model = rotorsim::loadModel(rt::sourcePath("models/uh60a_articulated.xml"));
    rotorsim::RotorTestOptions o = base;
    o.feathering = rotorsim::FeatheringMode::Constraint;
    const auto c = rotorsim::runRotorTest(model, o);
    o.feathering = rotorsim::FeatheringMode::Prescribed;
    const auto p = rotorsim::runRotorTest(model, o);
    std::printf("[ measured ] stand mu %.3f: CT %.12g / %.12g, CQ %.12g / %.12g, hub pitch %.9g / %.9g N m, %d / %d rev\n",
                p.mu, c.CT, p.CT, c.CQ, p.CQ, c.hubPitch, p.hubPitch, c.revolutions, p.revolutions);
    ASSERT_TRUE(c.converged && p.converged);
    EXPECT_EQ(c.revolutions, p.revolutions);
    EXPECT_NEAR(p.CT, c.CT, kStandRelTol * std::fabs(c.CT));
    EXPECT_NEAR(p.CQ, c.CQ, kStandRelTol * std::fabs(c.CQ));
    EXPECT_NEAR(p.CH, c.CH, kStandRelTol * std::fabs(c.CT));
    EXPECT_NEAR(p.CY, c.CY, kStandRelTol * std::fabs(c.CT));
    EXPECT_NEAR(p.beta0, c.beta0, kStandFlapTol);
    EXPECT_NEAR(p.beta1c, c.beta1c, kStandFlapTol);
    EXPECT_NEAR(p.beta1s, c.beta1s, kStandFlapTol);
    // hub moments: relative to the thrust's moment arm at the radius (hover moments are ~1e-13 N m)
    const double Mref = kStandRelTol * std::fabs(c.thrust) * 8.18;
    EXPECT_NEAR(p.hubRoll, c.hubRoll, Mref);
    EXPECT_NEAR(p.hubPitch, c.hubPitch, Mref);
    EXPECT_NEAR(p.lambdaInduced, c.lambdaInduced, kStandRelTol * std::fabs(c.lambdaInduced));
}

TEST(StandPrescribedPitch, SameAsConstraintInHover) {
    rotorsim::RotorTestOptions o;
    o.collective = 16 * rt::kPi / 180;
    expectSameStand(o);
}

TEST(StandPrescribedPitch, SameAsConstraintInForwardFlightWithCyclic) {
    rotorsim::RotorTestOptions o;
    o.collective = 12 * rt::kPi / 180;
    o.windSpeed = 40;
    o.shaftAngle = -4 * rt::kPi / 180;
    o.cyclicSine = -3 * rt::kPi / 180;
    expectSameStand(o);
}

// The stand's equilibrium start (the default) against the cold start flown to its periodic solution:
// the same rotor two ways. Cold: undeflected blades and no inflow, 60 revolutions with the revolution
// test off (tolerance 0), where the lag transient (about 7x smaller per 4-revolution period) has
// decayed below 1e-12. Hover: the equilibrium is the periodic solution, so kWarmHoverTol (1e-6
// relative, far inside the 1e-4 revolution test) and at most 3 revolutions. Edgewise flight: the
// equilibrium of the starting azimuth leaves a harmonic transient, which excites the lag mode (period
// about 4 revolutions); both starts must reach the same periodic solution (kSamePeriodicTol), and the
// default stop, which compares consecutive revolutions only, must lie within kStandCtTol of it.
constexpr double kWarmHoverTol = 1e-6;
constexpr double kSamePeriodicTol = 1e-8; // both at 45 revolutions: the transients below rounding
constexpr double kStandCtTol = 2e-3;      // the speed issue's bound on the stand's CT (0.2 %)

rotorsim::RotorTestResult coldStand(const rotorsim::ModelDesc& m, rotorsim::RotorTestOptions o, bool equilibrium = false) {
    o.equilibriumStart = equilibrium;
    o.tolerance = 0;
    o.maxRevolutions = equilibrium ? 45 : 60;
    return rotorsim::runRotorTest(m, o);
}

TEST(StandEquilibriumStart, HoverIsPeriodicAtOnce) {
    const auto model = rotorsim::loadModel(rt::sourcePath("models/uh60a_articulated.xml"));
    rotorsim::RotorTestOptions o;
    o.collective = 16 * rt::kPi / 180;
    const auto warm = rotorsim::runRotorTest(model, o);
    const auto cold = coldStand(model, o);
    std::printf("[ measured ] hover stand: equilibrium start CT %.10g in %d rev; cold start CT %.10g after %d rev\n", warm.CT,
                warm.revolutions, cold.CT, cold.revolutions);
    ASSERT_TRUE(warm.converged);
    EXPECT_LE(warm.revolutions, 3);
    EXPECT_NEAR(warm.CT, cold.CT, kWarmHoverTol * cold.CT);
    EXPECT_NEAR(warm.CQ, cold.CQ, kWarmHoverTol * cold.CQ);
    EXPECT_NEAR(warm.beta0, cold.beta0, kWarmHoverTol);
}

TEST(StandEquilibriumStart, ForwardFlightReachesTheColdPeriodicSolution) {
    const auto model = rotorsim::loadModel(rt::sourcePath("models/uh60a_articulated.xml"));
    rotorsim::RotorTestOptions o;
    o.collective = 12 * rt::kPi / 180;
    o.windSpeed = 40;
    o.shaftAngle = -4 * rt::kPi / 180;
    o.cyclicSine = -3 * rt::kPi / 180;
    const auto stop = rotorsim::runRotorTest(model, o);
    const auto warm = coldStand(model, o, true);
    const auto cold = coldStand(model, o);
    std::printf("[ measured ] 40 m/s stand: periodic CT %.10g (equilibrium start) / %.10g (cold); default stop CT %.10g "
                "after %d rev (%+.2e relative)\n",
                warm.CT, cold.CT, stop.CT, stop.revolutions, stop.CT / cold.CT - 1);
    EXPECT_NEAR(warm.CT, cold.CT, kSamePeriodicTol * cold.CT);
    EXPECT_NEAR(warm.beta1c, cold.beta1c, kSamePeriodicTol);
    EXPECT_NEAR(warm.beta1s, cold.beta1s, kSamePeriodicTol);
    ASSERT_TRUE(stop.converged);
    EXPECT_NEAR(stop.CT, cold.CT, kStandCtTol * cold.CT);
}

} // namespace
