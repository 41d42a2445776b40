// Verification: loss of one blade's tip cap (mass change while running) puts
// the rotor out of balance, so the free fuselage vibrates at 1/rev; a
// balanced rotor shows no vibration above numerical noise.
#include "TestUtil.h"
#include "rotorsim/Model.h"
#include "rotorsim/Simulation.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace {

constexpr double kFreqTol = 0.02;        // issue acceptance: dominant frequency within 2 % of rotor speed
constexpr double kNoiseVelocity = 1e-9;  // [m/s]: balanced rotor, numerical noise only

struct TipRun {
    double peakW = 0, peakAmp = 0, omega = 0;
};

TipRun fly(bool loseTipCap) {
    auto model = rotorsim::loadModel(rt::sourcePath("models/uh60a_articulated.xml"));
    model.settings.gravity = 0;
    for (auto& r : model.rotors) {
        r.drive.mode = rotorsim::DriveMode::PrescribedSpeed; // ideal governor
        r.aero.enabled = false;                              // vacuum: the imbalance alone
        r.controls = {};
    }
    for (auto& p : model.parts) p.aeroBodies.clear(); // vacuum: the structure alone
    rotorsim::Simulation sim(model);
    sim.advanceTo(0.5);
    const std::string blade = "main_b1_pitch"; // the part that carries blade 1
    const double tCap = 1.0;
    sim.advanceTo(tCap);
    const double t0 = sim.getTime();
    if (loseTipCap) {
        // remove a 2 kg tip cap at r = R (0.38 m hinge, so 7.8 m outboard of the part origin)
        rotorsim::MassProperties m = sim.getMassProperties(blade);
        const double mc = 2.0, xc = 8.18 - 0.38;
        rotorsim::MassProperties n = m;
        n.mass = m.mass - mc;
        n.com.x = (m.mass * m.com.x - mc * xc) / n.mass;
        // central inertia about the new CG: remove the cap's parallel-axis part
        const double dOld = m.com.x - n.com.x, dCap = xc - n.com.x;
        n.Iyy = m.Iyy + m.mass * dOld * dOld - mc * dCap * dCap;
        n.Izz = m.Izz + m.mass * dOld * dOld - mc * dCap * dCap;
        sim.setMassProperties(blade, n);
        EXPECT_DOUBLE_EQ(sim.getTime(), t0) << "time is kept across a mass change";
        EXPECT_NEAR(sim.getMassProperties(blade).mass, m.mass - mc, 1e-12);
    }
    std::vector<double> t;
    std::vector<std::vector<double>> y;
    sim.advanceTo(2.0); // let the step transient of the lag damper settle
    rt::record(sim, 8.0, {"ve_m_s", "vn_m_s"}, t, y);
    // decimate to 2 ms for the DFT
    std::vector<double> td, vd;
    for (size_t i = 0; i < t.size(); i += 2) { td.push_back(t[i]); vd.push_back(y[0][i]); }
    TipRun r;
    r.omega = model.rotors[0].speed;
    r.peakW = rt::dftPeak(td, vd, 0.2 * r.omega, 3.0 * r.omega, &r.peakAmp, 1400);
    return r;
}

TEST(TipCapLoss, ProducesOnePerRevHubVibration) {
    const TipRun r = fly(true);
    std::printf("[ measured ] tip-cap loss: dominant lateral fuselage velocity %.4f rad/s (rotor %.4f), amplitude %.3e m/s\n",
                r.peakW, r.omega, r.peakAmp);
    EXPECT_NEAR(r.peakW / r.omega, 1.0, kFreqTol);
    EXPECT_GT(r.peakAmp, 1e3 * kNoiseVelocity);
}

TEST(TipCapLoss, BalancedRotorShowsNone) {
    const TipRun r = fly(false);
    std::printf("[ measured ] balanced rotor: largest lateral velocity component %.3e m/s\n", r.peakAmp);
    EXPECT_LT(r.peakAmp, kNoiseVelocity);
}

} // namespace
