// Feathering follows the swashplate: theta = theta0 + theta1s sin psi +
// theta1c cos psi with psi each blade's azimuth from the hub's own state,
// including after the controls are changed while running.
#include "TestUtil.h"
#include "rotorsim/Error.h"
#include "rotorsim/Model.h"
#include "rotorsim/Simulation.h"

#include <gtest/gtest.h>

namespace {

constexpr double kPitchTolDeg = 1e-6; // projection tolerance 1e-10 rad, with margin

void checkPitch(const rotorsim::Simulation& sim, const rotorsim::SwashplateControls& c, int blades, int direction) {
    const double psiHub = sim.getChannel("main_azimuth_deg") * rt::kPi / 180;
    for (int k = 0; k < blades; ++k) {
        // blade k leads blade 0 by 2 pi k / N in the direction of rotation
        const double psi = psiHub + 2 * rt::kPi * k / blades;
        const double expected = (c.theta0 + c.theta1s * std::sin(psi) + c.theta1c * std::cos(psi)) * 180 / rt::kPi;
        EXPECT_NEAR(sim.getChannel("main_b" + std::to_string(k + 1) + "_pitch_deg"), expected, kPitchTolDeg)
            << "blade " << k + 1 << " direction " << direction << " t " << sim.getTime();
    }
}

class Swashplate : public ::testing::TestWithParam<const char*> {};

TEST_P(Swashplate, PitchFollowsAzimuthAndControls) {
    auto model = rotorsim::loadModel(rt::sourcePath(GetParam()));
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
    rotorsim::Simulation sim(cw);
    sim.advanceTo(0.1);
    EXPECT_NEAR(sim.getChannel("main_omega_rad_s"), 40.0, 1e-9);
    EXPECT_NEAR(sim.getChannel("main_azimuth_deg"), 40.0 * 0.1 * 180 / rt::kPi, 1e-6);
    checkPitch(sim, cw.rotors[0].controls, 3, -1);
}

INSTANTIATE_TEST_SUITE_P(Models, Swashplate,
                         ::testing::Values("models/uh60a_articulated.xml", "models/bo105_hingeless.xml"),
                         [](const auto& info) { return std::string(info.param).find("uh60") != std::string::npos ? "uh60a" : "bo105"; });

TEST(SwashplateTeeter, ExplicitTreeBladesFollow) {
    auto model = rotorsim::loadModel(rt::sourcePath("models/teeter2.xml"));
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
