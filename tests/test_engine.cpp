// Engines, freewheel, governor.
//  - run-up from rest reaches the governed speed (within 2 %) with no sustained oscillation;
//  - after a collective step the rotor speed recovers with the slowest time constant of the
//    linearised rotor + engine + governor loop, its coefficients finite differences of the
//    simulation's own component derivatives and drive torque at the settled state (not the
//    engine's equations), solved with Eigen (within 10 %, issue acceptance);
//  - the freewheel disengages when the rotor overspeeds the turbine.
#include "TestUtil.h"
#include "rotorsim/Model.h"
#include "rotorsim/RotorTest.h"
#include "rotorsim/Simulation.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace {

constexpr double kSpeedTol = 0.02;         // issue: governed speed within 2 %
constexpr double kTimeConstantTol = 0.10;  // issue: 10 %
// the largest speed change after the collective step, simulated against the linear loop driven by
// the stand's steady load step: that step leaves out the flap and inflow transient that follows a
// collective step (measured +9.2 % on this stand); 15 % keeps it and fails a hub torque 1.5 x the
// drive's (-18 %)
constexpr double kExcursionTol = 0.15;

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

/// The hub's generalized speed's index in getStateVector(): the speed entry (after the nq
/// coordinates) that moves the rotor-speed channel.
size_t hubSpeedIndex(rotorsim::Simulation& sim) {
    const auto y = sim.getStateVector();
    const size_t nu = size_t(sim.getNumMobilities()), nz = sim.getComponentStateNames().size(), nq = y.size() - nu - nz;
    const double w = sim.getChannel("main_omega_rad_s");
    for (size_t i = nq; i < nq + nu; ++i) {
        if (y[i] != w) continue;
        auto yp = y;
        yp[i] += 1e-3;
        sim.setStateVector(yp);
        const bool moves = std::fabs(sim.getChannel("main_omega_rad_s") - w - 1e-3) < 1e-9;
        sim.setStateVector(y);
        if (moves) return i;
    }
    ADD_FAILURE() << "no generalized speed is the rotor speed";
    return 0;
}

/// d(x)/d(rotor speed, then each state in \p z) by central differences at the current state.
Eigen::VectorXd slopes(rotorsim::Simulation& sim, size_t iu, const std::vector<std::string>& z, const std::function<double()>& x) {
    Eigen::VectorXd d(Eigen::Index(z.size() + 1));
    const auto y = sim.getStateVector();
    constexpr double hW = 1e-4; // [rad/s]: 4e-6 of the rotor speed
    for (double sgn : {1.0, -1.0}) {
        auto yp = y;
        yp[iu] += sgn * hW;
        sim.setStateVector(yp);
        d(0) += sgn * x() / (2 * hW);
    }
    sim.setStateVector(y);
    for (size_t j = 0; j < z.size(); ++j) {
        const double z0 = sim.getComponentState(z[j]), h = 1e-6 * std::max(1.0, std::fabs(z0));
        sim.setComponentState(z[j], z0 + h);
        const double hi = x();
        sim.setComponentState(z[j], z0 - h);
        d(Eigen::Index(j + 1)) = (hi - x()) / (2 * h);
        sim.setComponentState(z[j], z0);
    }
    return d;
}

/// The loop's matrix in [rotor speed, engine and governor states]: the states' rows from their
/// derivatives, the rotor speed's from (drive torque - aerodynamic torque) / shaft inertia, the
/// aerodynamic torque's speed slope measured on the test stand at constant speed (collective \p th).
Eigen::MatrixXd measuredLoopMatrix(rotorsim::Simulation& sim, const rotorsim::ModelDesc& m, double th, double W) {
    std::vector<std::string> z;
    for (const auto& n : sim.getComponentStateNames())
        if (n.rfind("engine[", 0) == 0 || n.find("governor_integral") != std::string::npos) z.push_back(n);
    const size_t iu = hubSpeedIndex(sim);
    const Eigen::Index n = Eigen::Index(z.size() + 1);
    Eigen::MatrixXd A(n, n);
    for (size_t i = 0; i < z.size(); ++i)
        A.row(Eigen::Index(i + 1)) = slopes(sim, iu, z, [&] { return sim.getComponentStateDerivative(z[i]); }).transpose();
    rotorsim::RotorTestOptions ro;
    ro.collective = th;
    ro.tolerance = 1e-7;
    ro.rotorSpeed = W * 1.01;
    const double qHi = rotorsim::runRotorTest(m, ro).torque;
    ro.rotorSpeed = W * 0.99;
    const double dQdW = (qHi - rotorsim::runRotorTest(m, ro).torque) / (0.02 * W);
    const double J = sim.getRotorShaftInertia("main");
    A.row(0) = slopes(sim, iu, z, [&] { return sim.getChannel("rotor/main/drive_torque_N_m"); }).transpose() / J;
    A(0, 0) -= dQdW / J;
    std::printf("[ measured ] %zu engine/governor states, shaft inertia %.1f kg m^2, load slope %.1f N m s/rad\n", z.size(), J, dQdW);
    return A;
}

/// The largest rotor-speed excursion |dOmega| of the linear loop \p A after a step \p dQ of the
/// load torque [N m] at t = 0 (the rotor-speed row takes -dQ / J), by RK4 over \p span s.
double linearExcursion(const Eigen::MatrixXd& A, double dQ, double J, double span) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(A.rows()), b = Eigen::VectorXd::Zero(A.rows());
    b(0) = -dQ / J;
    const auto f = [&](const Eigen::VectorXd& y) -> Eigen::VectorXd { return A * y + b; };
    constexpr double h = 1e-3; // [s]: 0.09 of the fastest pole's time constant (1/87 s)
    double droop = 0;
    for (double t = 0; t < span; t += h) {
        const Eigen::VectorXd k1 = f(x), k2 = f(x + 0.5 * h * k1), k3 = f(x + 0.5 * h * k2), k4 = f(x + h * k3);
        x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        droop = std::max(droop, std::fabs(x(0)));
    }
    return droop;
}

/// The recovery is a damped oscillation; its envelope decays as exp(Re(lambda) t) of the slowest
/// pole: the time constant of a fit of log |e| at the successive extrema after the first one
/// (0 when there are fewer than 4).
double recoveryTimeConstant(const std::vector<double>& t, const std::vector<double>& e) {
    std::vector<double> tp, ep;
    for (size_t i = 1; i + 1 < e.size(); ++i)
        if ((std::fabs(e[i]) > std::fabs(e[i - 1]) && std::fabs(e[i]) >= std::fabs(e[i + 1])) && std::fabs(e[i]) > 1e-6) {
            if (!tp.empty() && t[i] - tp.back() < 0.5) continue; // one extremum per half cycle
            tp.push_back(t[i]);
            ep.push_back(std::log(std::fabs(e[i])));
        }
    if (tp.size() < 4) return 0;
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    const size_t first = 1, last = std::min<size_t>(tp.size(), 6);
    const double n = double(last - first);
    for (size_t i = first; i < last; ++i) { sx += tp[i]; sy += ep[i]; sxx += tp[i] * tp[i]; sxy += tp[i] * ep[i]; }
    return -1 / ((n * sxy - sx * sy) / (n * sxx - sx * sx));
}

/// The load-torque step [N m] the collective step th1 -> th2 makes on the test stand at speed W.
double standLoadStep(const rotorsim::ModelDesc& m, double th1, double th2, double W) {
    rotorsim::RotorTestOptions ro;
    ro.tolerance = 1e-7;
    ro.rotorSpeed = W;
    ro.collective = th1;
    const double q1 = rotorsim::runRotorTest(m, ro).torque;
    ro.collective = th2;
    return rotorsim::runRotorTest(m, ro).torque - q1;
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
    double minW = 1e9, maxDev = 0;
    while (sim.getTime() < t0 + 60) { // the slowest pair has a period of ~10-20 s
        sim.step();
        const double w = sim.getChannel("main_omega_rad_s");
        minW = std::min(minW, w);
        maxDev = std::max(maxDev, std::fabs(w - 27.0));
        t.push_back(sim.getTime() - t0);
        e.push_back(27.0 - w);
    }
    // --- the linearised loop about the new equilibrium, measured from the library ---
    // Oracle: the loop's linear coefficients are finite differences of what the simulation's own
    // components evaluate at the settled state (getComponentStateDerivative of every engine and
    // governor state, the drive's hub torque, the rotor's shaft inertia, the load slope on the test
    // stand), not the engine's equations: the test checks that the closed loop the simulation
    // integrates (engine states, freewheels, gearing, governor and rotor together) recovers from
    // the step with the slowest pole of the linear analysis of those measured slopes. It fails
    // when the torque the hub receives is not the drive torque the engine states produce, when a
    // state's derivative is not the one integrated, or when the loop is not the linear one near
    // its equilibrium (checked by breaking it locally: a hub torque 1.5 x the reported drive torque
    // in TurboshaftDrive::calcForce gives a largest speed change 18 % below the linear one, failing
    // kExcursionTol; the time constant moves by 6 %, within its 10 %).
    const double W = 27.0;
    const Eigen::MatrixXd A = measuredLoopMatrix(sim, m, th2, W);
    const Eigen::EigenSolver<Eigen::MatrixXd> eig(A);
    double slowest = -1e9; // real part of the slowest pole
    std::printf("[ computed ] linearised loop poles:");
    for (Eigen::Index i = 0; i < A.rows(); ++i) {
        const auto l = eig.eigenvalues()[i];
        std::printf(" (%.3f%+.3fi)", l.real(), l.imag());
        slowest = std::max(slowest, l.real());
    }
    std::printf("\n");
    ASSERT_LT(slowest, 0) << "the linearised loop must be stable";
    const double tauLin = -1 / slowest;
    const double tauMeasured = recoveryTimeConstant(t, e);
    ASSERT_GT(tauMeasured, 0);
    std::printf("[ measured ] collective step %.0f -> %.0f deg: droop %.3f rad/s (%.2f %%), recovery time constant %.3f s vs "
                "linearised %.3f s (%+.1f %%)\n", th1 * 180 / rt::kPi, th2 * 180 / rt::kPi, 27 - minW, 100 * (27 - minW) / 27,
                tauMeasured, tauLin, 100 * (tauMeasured / tauLin - 1));
    EXPECT_GT(27 - minW, 0.01); // it does droop
    // the excursion itself: the linear loop's response to the step of the load torque the
    // collective step makes on the test stand at the governed speed (this rotor's torque falls from
    // 8 to 10 deg: the rotor first overspeeds). A loop gain wrong by a factor shows here before it
    // shows in the slowest pole.
    const double dQ = standLoadStep(m, th1, th2, W);
    const double devLin = linearExcursion(A, dQ, sim.getRotorShaftInertia("main"), 60);
    std::printf("[ computed ] load step %.1f N m: largest |speed change| linear %.4f rad/s vs simulated %.4f rad/s (%+.1f %%)\n", dQ, devLin,
                maxDev, 100 * (maxDev / devLin - 1));
    EXPECT_NEAR(maxDev / devLin, 1, kExcursionTol);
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
