// Hinge springs, tabulated dampers and stops, checked dynamically against
// closed forms / an independent integration, on a single pinned body with
// no gravity (a test stand).
#include "TestUtil.h"
#include "rotorsim/Model.h"
#include "rotorsim/Simulation.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

constexpr double kI = 2.0; // inertia of the body about the pin [kg m^2]

std::string pinModel(const std::string& jointExtras, double rate0) {
    std::ostringstream x;
    x.precision(17);
    x << R"(<rotorsim name="pin" version="1"><simulation><gravity value="0"/></simulation>
      <part name="stand" parent="ground"><joint type="ground"/></part>
      <part name="arm" parent="stand"><joint type="pin"><axis value="0 0 1"/>)" << jointExtras
      << "<initial_rate value=\"" << rate0 << R"("/></joint>
        <mass value="1"/><inertia value="1 1 )" << kI << R"("/></part></rotorsim>)";
    return x.str();
}

TEST(HingeForces, LinearSpringFrequency) {
    const double k = 800; // omega = sqrt(k / I) = 20 rad/s
    auto m = rotorsim::loadModelFromString(pinModel("<stiffness value=\"800\"/>", 1.0), "pin.xml");
    rotorsim::Simulation sim(m);
    std::vector<double> t;
    std::vector<std::vector<double>> y;
    rt::record(sim, 3.0, {"arm_deg"}, t, y);
    const double w = rt::zeroCrossingFrequency(t, y[0]);
    std::printf("[ measured ] spring: %.6f rad/s, sqrt(k/I) %.6f\n", w, std::sqrt(k / kI));
    EXPECT_NEAR(w / std::sqrt(k / kI), 1.0, 1e-4);
}

// Tabulated damper through a lever arm a: I wdot = -a F(a w). The same ODE
// integrated independently here with small explicit steps.
TEST(HingeForces, TabulatedDamperMatchesIndependentIntegration) {
    const std::string csv = (std::filesystem::temp_directory_path() / "rotorsim_damper.csv").string();
    {
        std::ofstream f(csv);
        f << "# stroke rate [m/s], force [N]\n0,0\n0.01,50\n0.05,120\n0.2,200\n";
    }
    const double a = 0.1, w0 = 1.5; // stroke rate at start 0.15 m/s
    auto m = rotorsim::loadModelFromString(
        pinModel("<damper file=\"" + csv + "\"><arm value=\"" + std::to_string(a) + "\"/></damper>", w0), "damper.xml");
    rotorsim::Simulation sim(m);
    sim.advanceTo(1.0);
    const double simRate = sim.getChannel("arm_deg"); // angle travelled
    // independent: tabulated F, odd, linear interpolation
    auto F = [](double v) {
        const double xs[] = {0, 0.01, 0.05, 0.2}, ys[] = {0, 50, 120, 200};
        const double av = std::fabs(v);
        double f = ys[3];
        for (int i = 1; i < 4; ++i)
            if (av <= xs[i]) { f = ys[i - 1] + (ys[i] - ys[i - 1]) * (av - xs[i - 1]) / (xs[i] - xs[i - 1]); break; }
        return v >= 0 ? f : -f;
    };
    double w = w0, q = 0;
    const double h = 1e-6;
    for (int i = 0; i < 1000000; ++i) { // 1 s, midpoint rule
        const double wm = w - 0.5 * h * a * F(a * w) / kI;
        q += h * wm;
        w -= h * a * F(a * wm) / kI;
    }
    std::printf("[ measured ] damper: angle after 1 s %.6f deg, independent %.6f deg\n", simRate, q * 180 / rt::kPi);
    EXPECT_NEAR(simRate, q * 180 / rt::kPi, 1e-3);
}

// A body coasting into a stop of stiffness ks (no damping) penetrates by
// w0 sqrt(I / ks) (energy) and comes back out at -w0.
TEST(HingeForces, StopPenetrationFromEnergy) {
    const double w0 = 2.0, ks = 2e4, upper = 0.3;
    auto m = rotorsim::loadModelFromString(
        pinModel("<stops><lower value=\"-1\"/><upper value=\"0.3\"/><stiffness value=\"2e4\"/></stops>", w0), "stop.xml");
    rotorsim::SimulationOptions o;
    o.dt = 1e-4;
    rotorsim::Simulation sim(m, o);
    double qmax = 0;
    while (sim.getTime() < 0.4) {
        sim.step();
        qmax = std::max(qmax, sim.getChannel("arm_deg") * rt::kPi / 180);
    }
    const double expected = upper + w0 * std::sqrt(kI / ks);
    std::printf("[ measured ] stop: max angle %.6f rad, energy closed form %.6f rad\n", qmax, expected);
    EXPECT_NEAR(qmax, expected, 1e-5);
    // RK4 loses order across the force-slope discontinuity at contact: 1e-5 relative
    EXPECT_NEAR(sim.calcTotalEnergy(), 0.5 * kI * w0 * w0, 1e-5 * 0.5 * kI * w0 * w0);
}

} // namespace
