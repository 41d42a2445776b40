// Engines, freewheel, governor.
//  - run-up from rest reaches the governed speed (within 2 %) with no sustained oscillation;
//  - after a collective step the rotor speed recovers with the slowest time constant of the
//    linearised rotor + engine + governor loop, built here from the model's equations and
//    parameters and solved with Eigen (within 10 %, issue acceptance);
//  - the freewheel disengages when the rotor overspeeds the turbine.
#include "TestUtil.h"
#include "rotorsim/Model.h"
#include "rotorsim/RotorTest.h"
#include "rotorsim/Simulation.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

namespace {

constexpr double kSpeedTol = 0.02;         // issue: governed speed within 2 %
constexpr double kTimeConstantTol = 0.10;  // issue: 10 %

rotorsim::ModelDesc stand() { return rotorsim::loadModel(rt::sourcePath("tests/engine_stand.xml")); }

TEST(Engine, RunUpFromRestReachesGovernedSpeed) {
    auto m = stand();
    rotorsim::SimulationOptions o;
    o.outputInterval = 0.05;
    rotorsim::Simulation sim(m, o);
    EXPECT_EQ(sim.getChannel("main_omega_rad_s"), 0.0);
    sim.advanceTo(45.0);
    double lo = 1e9, hi = -1e9;
    while (sim.getTime() < 55.0) {
        sim.step();
        const double w = sim.getChannel("main_omega_rad_s");
        lo = std::min(lo, w);
        hi = std::max(hi, w);
    }
    std::printf("[ measured ] run-up: rotor speed %.4f .. %.4f rad/s over 45-55 s (governed 27)\n", lo, hi);
    EXPECT_NEAR(hi / 27.0, 1, kSpeedTol);
    EXPECT_LT(hi - lo, 1e-3 * 27.0); // no sustained oscillation
}

TEST(Engine, CollectiveStepRecoveryMatchesLinearisedGovernor) {
    auto m = stand();
    m.rotors[0].engines.startRunning = true;
    for (auto& p : m.parts)
        if (p.name == "main_hub") p.joint.initialRate = 27.0;
    const double th1 = 8 * rt::kPi / 180, th2 = 10 * rt::kPi / 180;
    m.rotors[0].controls.theta0 = th1;
    rotorsim::Simulation sim(m);
    sim.advanceTo(40.0); // settled
    sim.setControl("main.theta0", th2);
    const double t0 = sim.getTime();
    std::vector<double> t, e;
    double minW = 1e9;
    while (sim.getTime() < t0 + 60) { // the slowest pair has a period of ~10-20 s
        sim.step();
        const double w = sim.getChannel("main_omega_rad_s");
        minW = std::min(minW, w);
        t.push_back(sim.getTime() - t0);
        e.push_back(27.0 - w);
    }
    // --- the linearised loop about the new equilibrium, from the model's parameters ---
    const auto& es = m.rotors[0].engines;
    const auto& en = es.engines[0];
    const double G = es.gearRatio, N = double(es.engines.size()), W = 27.0;
    const double ng = sim.getChannel("main_e1_ng_1"), wt = G * W;
    // rotor polar inertia: hub + blades (lag inertia about the hinge + 2 e S + m e^2), turbines reflected
    const double e0 = 0.38, mb = 116.53, S = 385.66, Ilag = 2050.81 + 2.7;
    const double Jr = 60 + 4 * (Ilag + 2 * e0 * S + mb * e0 * e0);
    const double J = Jr + N * G * G * en.turbineInertia;
    // load slope dQ/dOmega at the new collective, measured on the test stand at constant speed
    rotorsim::RotorTestOptions ro;
    ro.collective = th2;
    ro.tolerance = 1e-7;
    ro.rotorSpeed = W * 1.01;
    const double qHi = rotorsim::runRotorTest(m, ro).torque;
    ro.rotorSpeed = W * 0.99;
    const double qLo = rotorsim::runRotorTest(m, ro).torque;
    const double dQdW = (qHi - qLo) / (0.02 * W);
    // Provenance of the derivatives below: the engine's static torque, fuel and gas-generator
    // equations [NLR, Real-time helicopter simulation using the blade element method, 4.2.7] as the
    // model implements them (Qs = Qr p^2 (2 - wt / wr) with p = (Ng - 0.5) / 0.5, the loss Qr c
    // (wt / wr)^2, time constants over Ng), linearised by hand. They are the same equations as the
    // code's, so this test does not check those equations: it checks the closed loop the simulation
    // integrates (engine states, freewheel, gearing, governor, and the rotor's load slope measured
    // on the test stand) against the linear analysis of that loop, two different computations.
    const double ngc = std::max(ng, 0.2);
    const double T2 = en.torqueLag / ngc, T1 = en.torqueLead / ngc, tg = en.ggTimeConstant / ngc;
    const double p = std::max(0.0, ng - 0.5) / 0.5;
    const double aNg = en.ratedTorque * 2 * p / 0.5 * (2 - wt / en.ratedTurbineSpeed);
    const double aW = -en.ratedTorque * p * p / en.ratedTurbineSpeed * G; // d Qs / d Omega
    const double aLoss = en.turbineLoss * en.ratedTorque * 2 * wt / (en.ratedTurbineSpeed * en.ratedTurbineSpeed) * G;
    const double kw = (1 - en.ngIdle) / (1 - en.wfIdle);
    const double gain = G * (1 - es.lossFraction) * N;
    // states [dW, dWf, dNg, dx, dI]; dQt = dx + (T1/T2)(dQs - dx), dQs = aNg dNg + aW dW, de = -dW / W
    Eigen::Matrix<double, 5, 5> A = Eigen::Matrix<double, 5, 5>::Zero();
    const double r = T1 / T2;
    A(0, 0) = (gain * (r * aW - aLoss) - dQdW) / J;
    A(0, 2) = gain * r * aNg / J;
    A(0, 3) = gain * (1 - r) / J;
    A(1, 0) = -es.governorKp / W / en.fuelLag;
    A(1, 1) = -1 / en.fuelLag;
    A(1, 4) = es.governorKi / en.fuelLag;
    A(2, 1) = kw / tg;
    A(2, 2) = -1 / tg;
    A(3, 0) = aW / T2;
    A(3, 2) = aNg / T2;
    A(3, 3) = -1 / T2;
    A(4, 0) = -1 / W;
    const Eigen::EigenSolver<Eigen::Matrix<double, 5, 5>> eig(A);
    double slowest = -1e9; // real part of the slowest pole
    std::printf("[ computed ] linearised loop poles:");
    for (int i = 0; i < 5; ++i) {
        const auto l = eig.eigenvalues()[i];
        std::printf(" (%.3f%+.3fi)", l.real(), l.imag());
        slowest = std::max(slowest, l.real());
    }
    std::printf("\n");
    ASSERT_LT(slowest, 0) << "the linearised loop must be stable";
    const double tauLin = -1 / slowest;
    // measured: the recovery is a damped oscillation; its envelope decays as exp(Re(lambda) t) of the
    // slowest pole. Fit log |e| at the successive extrema after the first one.
    std::vector<double> tp, ep;
    for (size_t i = 1; i + 1 < e.size(); ++i)
        if ((std::fabs(e[i]) > std::fabs(e[i - 1]) && std::fabs(e[i]) >= std::fabs(e[i + 1])) && std::fabs(e[i]) > 1e-6) {
            if (!tp.empty() && t[i] - tp.back() < 0.5) continue; // one extremum per half cycle
            tp.push_back(t[i]);
            ep.push_back(std::log(std::fabs(e[i])));
        }
    ASSERT_GE(tp.size(), 4u);
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    const size_t first = 1, last = std::min<size_t>(tp.size(), 6);
    const double n = double(last - first);
    for (size_t i = first; i < last; ++i) { sx += tp[i]; sy += ep[i]; sxx += tp[i] * tp[i]; sxy += tp[i] * ep[i]; }
    const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    const double tauMeasured = -1 / slope;
    std::printf("[ measured ] collective step %.0f -> %.0f deg: droop %.3f rad/s (%.2f %%), recovery time constant %.3f s vs "
                "linearised %.3f s (%+.1f %%)\n", th1 * 180 / rt::kPi, th2 * 180 / rt::kPi, 27 - minW, 100 * (27 - minW) / 27,
                tauMeasured, tauLin, 100 * (tauMeasured / tauLin - 1));
    EXPECT_GT(27 - minW, 0.01); // it does droop
    EXPECT_NEAR(tauMeasured / tauLin, 1, kTimeConstantTol);
    EXPECT_NEAR(sim.getChannel("main_omega_rad_s"), 27.0, 0.01 * 27); // and recovers
}

// Collective anticipator (above the torque minimum: this rotor's -13 deg twist puts zero thrust near
// 10 deg, so the step is 16 -> 18 deg): with fuel fed forward from the collective pitch at the gain that matches
// the steady fuel change of the step (measured from the run without it), the same step droops much
// less (the governor no longer waits for the speed error), and the PI loop still brings the rotor back
// to its reference. A wrong sign of the feed-forward would droop more.
struct StepResult { double droop, wfBefore, wfAfter; };
StepResult collectiveStep(double kc) {
    auto m = stand();
    m.rotors[0].engines.startRunning = true;
    m.rotors[0].engines.governorCollectiveGain = kc;
    m.rotors[0].engines.governorCollectiveReference = 16 * rt::kPi / 180;
    for (auto& p : m.parts)
        if (p.name == "main_hub") p.joint.initialRate = 27.0;
    m.rotors[0].controls.theta0 = 16 * rt::kPi / 180;
    rotorsim::Simulation sim(m);
    sim.advanceTo(40.0);
    StepResult r{0, sim.getChannel("main_e1_wf_1"), 0};
    sim.setControl("main.theta0", 18 * rt::kPi / 180);
    double minW = 1e9;
    const double t0 = sim.getTime();
    while (sim.getTime() < t0 + 60) {
        sim.step();
        minW = std::min(minW, sim.getChannel("main_omega_rad_s"));
    }
    EXPECT_NEAR(sim.getChannel("main_omega_rad_s"), 27.0, 0.005 * 27) << "recovers, Kc " << kc;
    r.droop = 27 - minW;
    r.wfAfter = sim.getChannel("main_e1_wf_1");
    return r;
}

TEST(Engine, CollectiveAnticipatorReducesDroop) {
    const StepResult plain = collectiveStep(0);
    const double kc = (plain.wfAfter - plain.wfBefore) / (2 * rt::kPi / 180); // fuel per radian of collective
    const StepResult ff = collectiveStep(kc);
    std::printf("[ measured ] collective step 16 -> 18 deg: droop %.4f rad/s without, %.4f rad/s with the matched "
                "anticipator (%.3f /rad)\n", plain.droop, ff.droop, kc);
    EXPECT_GT(kc, 0);
    // the feed-forward removes what the PI loop needs the speed error for; the droop that stays is the
    // engines' own lag (fuel, gas generator, torque lead-lag: ~1 s against the rotor's instant load),
    // so "much less" is taken as at least 30 % less (measured: about half)
    EXPECT_LT(ff.droop, 0.7 * plain.droop);
}

// Air driving the rotor (upflow through the disc at low pitch, as in autorotation) speeds it
// above the governed speed; the governor cuts fuel, and once the rotor, geared, runs faster
// than the turbines the freewheels carry nothing.
TEST(Engine, FreewheelDisengagesOnRotorOverspeed) {
    auto m = stand();
    m.rotors[0].engines.startRunning = true;
    for (auto& p : m.parts)
        if (p.name == "main_hub") p.joint.initialRate = 27.0;
    m.rotors[0].controls.theta0 = 2 * rt::kPi / 180;
    rotorsim::Simulation sim(m);
    sim.advanceTo(10.0);
    EXPECT_GT(sim.getChannel("main_e1_clutch_torque_N_m"), 1.0); // driving
    m.atmosphere.wind = {0, 0, -40};                             // 40 m/s up through the disc
    rotorsim::Simulation up(m);
    up.advanceTo(30.0);
    const double wt = up.getChannel("main_e1_turbine_rad_s"), wr = up.getChannel("main_omega_rad_s");
    std::printf("[ measured ] freewheel: rotor %.2f rad/s (governed 27), turbine %.1f rad/s, rotor x gear %.1f rad/s, clutch %.3f N m\n",
                wr, wt, 81.0 * wr, up.getChannel("main_e1_clutch_torque_N_m"));
    EXPECT_GT(wr, 27.0 * 1.02);                                  // overspeed
    EXPECT_LT(wt, 81.0 * wr);                                    // the rotor overruns the turbine
    EXPECT_EQ(up.getChannel("main_e1_clutch_torque_N_m"), 0.0);  // the freewheel is disengaged
    EXPECT_EQ(up.getChannel("main_e2_clutch_torque_N_m"), 0.0);
}

} // namespace
