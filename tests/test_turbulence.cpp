// Dryden turbulence: the generated gusts have the specified rms and the
// Dryden autocorrelations, R_u(tau) = s^2 exp(-V tau / L_u) and
// R_v(tau) = s^2 (1 - V tau / (2 L)) exp(-V tau / L)  [MIL-F-8785C];
// the same seed gives the same gusts.
#include "TestUtil.h"
#include "aero/Turbulence.h"
#include "rotorsim/Model.h"
#include "rotorsim/Simulation.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace {

using rotorsim::aero::DrydenParams;
using rotorsim::aero::DrydenTurbulence;

// statistical tolerances: ~2e6 samples over ~1e4 correlation times -> 3 sigma
constexpr double kVarTol = 0.08, kCorrTol = 0.05;

TEST(Dryden, VarianceAndAutocorrelation) {
    DrydenParams p;
    p.sigma = {2.0, 1.5, 1.0};
    p.length = {200, 150, 60};
    p.seed = 42;
    DrydenTurbulence t(p);
    const double V = 50, dt = 0.02;
    const int n = 2000000;
    std::vector<std::array<double, 3>> g(n);
    for (int i = 0; i < n; ++i) g[i] = t.step(dt, V);
    for (int k = 0; k < 3; ++k) {
        double m = 0, v = 0;
        for (const auto& x : g) m += x[k];
        m /= n;
        for (const auto& x : g) v += (x[k] - m) * (x[k] - m);
        v /= n;
        const int lag = static_cast<int>(std::lround(p.length[k] / V / dt)); // tau = L / V
        double r = 0;
        for (int i = 0; i + lag < n; ++i) r += (g[i][k] - m) * (g[i + lag][k] - m);
        r /= (n - lag) * v;
        const double expected = k == 0 ? std::exp(-1.0) : 0.5 * std::exp(-1.0);
        std::printf("[ measured ] component %d: rms %.4f vs %.4f, correlation at L/V %.4f vs %.4f\n", k, std::sqrt(v),
                    p.sigma[k], r, expected);
        EXPECT_NEAR(v / (p.sigma[k] * p.sigma[k]), 1, kVarTol);
        EXPECT_NEAR(r, expected, kCorrTol);
    }
}

TEST(Dryden, SeededAndReproducibleInTheSimulation) {
    const char* xml = R"(<rotorsim name="t" version="1"><simulation><gravity value="0"/></simulation>
      <atmosphere><wind value="-30 0 0"/><turbulence model="dryden" seed="%d">
        <sigma value="1.5 1.5 1.0"/><length value="200 200 50"/></turbulence></atmosphere>
      <part name="b" parent="ground"><joint type="ground"/><mass value="1"/><inertia value="1 1 1"/></part></rotorsim>)";
    auto run = [&](int seed) {
        char buf[1024];
        std::snprintf(buf, sizeof buf, xml, seed);
        auto m = rotorsim::loadModelFromString(buf, "turb.xml");
        rotorsim::Simulation sim(m);
        std::vector<double> w;
        for (int i = 0; i < 200; ++i) { sim.step(); w.push_back(sim.getChannel("gust_d_m_s")); }
        return w;
    };
    const auto a = run(7), b = run(7), c = run(8);
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
}

} // namespace
