// The lift-off scenario (issue 4, point 9): engine start and run-up on the
// ground, lift-off, climb and a held hover, for each complete aircraft.
//
// Acceptance (the issue's own numbers): lift-off happens; in the 20 s hover
// window height within 0.5 m of the reference and each attitude within 2 deg
// (of its window mean; heading also of its held reference); main + tail rotor
// power within 15 % of momentum-theory ideal induced power / 0.7 figure of merit
// plus the tail rotor's power. Oracles not ours: momentum theory for the power,
// the aircraft's weight for the hover thrust (vertical equilibrium: rotor
// thrust = weight + fuselage download - tail-rotor cant lift, so within 5 %).
#include "rotorsim/Error.h"
#include "rotorsim/Scenario.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180;
const std::string kDir = ROTORSIM_SOURCE_DIR;

void checkLiftoff(const std::string& file) {
    const auto model = rotorsim::loadModel(kDir + "/models/" + file);
    rotorsim::SimulationOptions o;
    o.csvPath = testing::TempDir() + "/liftoff_" + model.name + ".csv";
    o.outputInterval = 0.1;
    rotorsim::Simulation sim(model, o);
    const auto r = rotorsim::runLiftoff(sim);
    sim.flush();
    std::printf("[ measured ] %s: governed %.2f s, lift-off %.2f s at collective %.3f; hover %.1f..%.1f s at %.1f m:\n"
                "             max |h - h_ref| %.3f m; attitude mean phi %.2f theta %.2f psi %.2f deg, max deviation "
                "%.2f / %.2f / %.2f deg; max ground speed %.2f m/s\n"
                "             thrust %.0f N vs weight %.0f N (%+.2f %%); main power %.0f W, tail %.0f W, ideal %.0f W; "
                "ratio %.3f (main FM %.3f)\n",
                model.name.c_str(), r.governedTime, r.liftoffTime, r.liftoffCollective, r.hoverStart, r.hoverEnd,
                r.heightRef, r.maxHeightError, r.meanPhi / kDeg, r.meanTheta / kDeg, r.meanPsi / kDeg,
                r.maxPhiDev / kDeg, r.maxThetaDev / kDeg, r.maxPsiDev / kDeg, r.maxGroundSpeed, r.mainThrust, r.weight,
                100 * (r.mainThrust / r.weight - 1), r.mainPower, r.tailPower, r.mainIdealPower, r.powerRatio,
                r.mainIdealPower / r.mainPower);
    EXPECT_GT(r.liftoffTime, r.governedTime);
    EXPECT_LE(r.maxHeightError, 0.5);          // issue: height within 0.5 m
    EXPECT_LE(r.maxPhiDev, 2 * kDeg);          // issue: attitudes within 2 deg
    EXPECT_LE(r.maxThetaDev, 2 * kDeg);
    EXPECT_LE(r.maxPsiDev, 2 * kDeg);
    EXPECT_LE(std::abs(r.meanPsi - r.psiRef) + r.maxPsiDev, 2 * kDeg); // and of the held heading
    // the power check recomputed here from momentum theory, not from the scenario's own figure:
    // ideal hover power T^1.5 / sqrt(2 rho A) [Leishman, Principles of Helicopter Aerodynamics, 2nd
    // ed. 2006, eq. 2.17], rho the ISA density at the model's altitude and temperature offset
    // (troposphere: T = 288.15 K - 0.0065 K/m h + dT, p = 101325 Pa (1 - 0.0065 h / 288.15)^5.2559,
    // rho = p / (287.053 T)), A the main rotor's disc from its radius in the model file, over the
    // figure of merit 0.7 (the low end of 0.7-0.8 for full-scale rotors, Leishman 2.8)
    const double h = model.atmosphere.altitude + r.heightRef;
    const double isaT = 288.15 - 0.0065 * h, rho = 101325 * std::pow(1 - 0.0065 * h / 288.15, 5.2559) / (287.053 * (isaT + model.atmosphere.temperatureOffset));
    double radius = 0;
    for (const auto& rot : model.rotors)
        if (rot.name == model.flightControls.rotor) radius = rot.radius;
    ASSERT_GT(radius, 0);
    const double ideal = std::pow(r.mainThrust, 1.5) / std::sqrt(2 * rho * 3.14159265358979323846 * radius * radius);
    EXPECT_NEAR(r.mainIdealPower / ideal, 1.0, 0.01) << "the scenario's ideal power is momentum theory's";
    EXPECT_NEAR((r.mainPower + r.tailPower) / (ideal / 0.7 + r.tailPower), 1.0, 0.15); // issue: within 15 % of ideal/0.7 + tail
    EXPECT_NEAR(r.mainThrust / r.weight, 1.0, 0.05);
    EXPECT_LT(r.maxGroundSpeed, 2.0);          // a hover, not a departure (our criterion)
    // the CSV carries the plotted channels, to the end of the hover
    std::ifstream in(o.csvPath);
    std::string head, line, last;
    std::getline(in, head);
    for (const char* c : {"simulation/time_s", "rotor/main/omega_rad_s", "rotor/main/drive_torque_N_m", "fuselage/height_m",
                          "fuselage/phi_deg", "fuselage/theta_deg", "fuselage/psi_deg"})
        EXPECT_NE(head.find(c), std::string::npos) << c;
    while (std::getline(in, line)) last = line;
    EXPECT_NEAR(std::stod(last.substr(0, last.find(','))), r.hoverEnd, 0.11);
}
} // namespace

TEST(Liftoff, Uh60aStartsLiftsOffAndHovers) { checkLiftoff("uh60a.xml"); }
TEST(Liftoff, Bo105StartsLiftsOffAndHovers) { checkLiftoff("bo105.xml"); }

// Too heavy to fly: the pilot gives up after 5 s at full collective with a message that names
// the thrust and the weight, instead of running forever or reporting a hover.
TEST(Liftoff, TooHeavyAircraftStopsWithAClearError) {
    auto model = rotorsim::loadModel(kDir + "/models/bo105.xml");
    model.parts[0].mass.mass *= 3;
    rotorsim::Simulation sim(model);
    try {
        rotorsim::runLiftoff(sim);
        FAIL() << "lifted off at three times the weight";
    } catch (const rotorsim::UsageError& e) {
        const std::string w = e.what();
        std::printf("[ measured ] %s\n", w.c_str());
        EXPECT_NE(w.find("no lift-off"), std::string::npos);
        EXPECT_NE(w.find("weight"), std::string::npos);
    }
}

TEST(Liftoff, ModelWithoutFlightControlsIsRefused) {
    const auto model = rotorsim::loadModel(kDir + "/models/uh60a_articulated.xml");
    rotorsim::Simulation sim(model);
    EXPECT_THROW(rotorsim::runLiftoff(sim), rotorsim::UsageError);
}
