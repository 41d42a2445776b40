// Verification: a uniform cantilever blade made of N rigid segments joined by
// flap springs (root spring 2EI/d, interior EI/d, d = L/N).
// Non-rotating: first bending frequency -> Euler-Bernoulli
//   omega_0 = (1.8751)^2 sqrt(EI / (m L^4))       [e.g. Meirovitch, Elements of Vibration Analysis, 7.7]
// Rotating about the clamped root (zero offset): Southwell form
//   omega^2 = omega_0^2 + K Omega^2,
// K the Rayleigh quotient of the centrifugal stiffness over the kinetic
// energy, evaluated here with the exact non-rotating mode shape
//   phi(x) = cosh bx - cos bx - s (sinh bx - sin bx), s = (cosh bL + cos bL)/(sinh bL + sin bL),
//   K = int T(x) phi'^2 dx / (Omega^2 int m phi^2 dx),  T(x) = m Omega^2 (L^2 - x^2)/2
// (Southwell 1921; this gives K = 1.193, the value tabulated for the uniform
// cantilever, e.g. Bramwell, Done & Balmford, Helicopter Dynamics, 2001).
#include "TestUtil.h"
#include "rotorsim/Model.h"
#include "rotorsim/Simulation.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>

namespace {

constexpr double kBetaL = 1.87510407; // first root of cos x cosh x = -1
constexpr double kL = 5.0, kMass = 10.0, kEI = 2.0e4; // [m], [kg/m], [N m^2]
constexpr double kStatic10SegTol = 0.02; // issue acceptance: < 2 % at 10 segments
constexpr double kSouthwellTol = 0.03;   // issue acceptance: 3 %

double southwellK() {
    const double b = kBetaL / kL;
    const double s = (std::cosh(kBetaL) + std::cos(kBetaL)) / (std::sinh(kBetaL) + std::sin(kBetaL));
    auto phi = [&](double x) { return std::cosh(b * x) - std::cos(b * x) - s * (std::sinh(b * x) - std::sin(b * x)); };
    auto dphi = [&](double x) { return b * (std::sinh(b * x) + std::sin(b * x) - s * (std::cosh(b * x) - std::cos(b * x))); };
    const int n = 20000;
    double num = 0, den = 0;
    for (int i = 0; i < n; ++i) {
        const double x = (i + 0.5) * kL / n, dx = kL / n;
        num += 0.5 * kMass * (kL * kL - x * x) * dphi(x) * dphi(x) * dx;
        den += kMass * phi(x) * phi(x) * dx;
    }
    return num / den;
}

std::string beamModel(int segments, double omega) {
    std::ostringstream x;
    x << R"(<rotorsim name="beam" version="1">
  <simulation><gravity value="0"/></simulation>
  <part name="stand" parent="ground"><joint type="ground"/></part>
  <rotor name="r" parent="stand" blades="1" direction="ccw">
    <location value="0 0 0"/><radius value=")" << kL << R"("/><speed value=")" << omega << R"("/>
    <drive mode="prescribed"/>
    <hub><mass value="10"/><polar_inertia value="1"/></hub>
    <blade segments=")" << segments << R"(" elastic="flap">
      <root value="0"/>
      <properties>
        <station r="0" mass=")" << kMass << "\" ei_flap=\"" << kEI << R"("/>
        <station r=")" << kL << "\" mass=\"" << kMass << "\" ei_flap=\"" << kEI << R"("/>
      </properties>
    </blade>
  </rotor></rotorsim>)";
    return x.str();
}

// First flap frequency [rad/s] from a free response started in the tip-load
// static shape w ~ x^2 (3L - x), which is mostly the first mode.
double firstFlapFrequency(int segments, double omega) {
    auto model = rotorsim::loadModelFromString(beamModel(segments, omega), "beam.xml");
    const double d = kL / segments;
    const double amp = 0.02; // tip slope [rad]
    auto slope = [&](double x) { return amp * (6 * kL * x - 3 * x * x) / (3 * kL * kL); };
    double prev = 0;
    std::vector<std::string> channels;
    for (int i = 0; i < segments; ++i) {
        auto* p = model.updPart("r_b1_s" + std::to_string(i + 1));
        const double mid = (i + 0.5) * d;
        p->joint.initialAngle = slope(mid) - prev;
        prev = slope(mid);
        channels.push_back("r_b1_s" + std::to_string(i + 1) + "_flap_deg");
    }
    const double w0 = kBetaL * kBetaL * std::sqrt(kEI / (kMass * std::pow(kL, 4)));
    const double wEst = std::sqrt(w0 * w0 + 1.2 * omega * omega);
    rotorsim::SimulationOptions opts;
    opts.dt = std::min(1e-3, 0.05 / (segments * segments * wEst / 10)); // resolve the stiffest segment modes
    rotorsim::Simulation sim(model, opts);
    // tip flap displacement, sampled about 100 times a period for 20 periods
    std::vector<double> t, tip;
    const double period = 2 * rt::kPi / wEst;
    const double tEnd = 20 * period;
    const int every = std::max(1, static_cast<int>(period / 100 / sim.getStepSize()));
    for (long k = 1; sim.getTime() < tEnd; ++k) {
        sim.step();
        if (k % every) continue;
        double angle = 0, w = 0;
        for (const auto& c : channels) {
            angle += sim.getChannel(c) * rt::kPi / 180;
            w += d * std::sin(angle);
        }
        t.push_back(sim.getTime());
        tip.push_back(w);
    }
    return rt::refinedDftPeak(t, tip, 0.7 * wEst, 1.3 * wEst);
}

TEST(BeamFrequency, NonRotatingConvergesToEulerBernoulli) {
    const double exact = kBetaL * kBetaL * std::sqrt(kEI / (kMass * std::pow(kL, 4)));
    double lastErr = 1e9;
    for (int n : {4, 10, 20}) {
        const double w = firstFlapFrequency(n, 0.0);
        const double err = std::fabs(w / exact - 1);
        std::printf("[ measured ] %2d segments: %.6f rad/s vs Euler-Bernoulli %.6f, error %.4f %%\n", n, w, exact, 100 * err);
        if (n == 10) EXPECT_LT(err, kStatic10SegTol);
        EXPECT_LT(err, lastErr) << "error must fall with the segment count";
        lastErr = err;
    }
}

TEST(BeamFrequency, RotatingMatchesSouthwell) {
    const double K = southwellK();
    std::printf("[ computed ] Southwell coefficient K = %.4f\n", K);
    EXPECT_NEAR(K, 1.193, 0.002); // the tabulated value
    const double w0 = kBetaL * kBetaL * std::sqrt(kEI / (kMass * std::pow(kL, 4)));
    const double unit = std::sqrt(kEI / (kMass * std::pow(kL, 4))); // Omega* = Omega / unit
    for (double omegaStar : {1.0, 2.0, 3.0}) {
        const double omega = omegaStar * unit;
        const double w = firstFlapFrequency(10, omega);
        const double expected = std::sqrt(w0 * w0 + K * omega * omega);
        std::printf("[ measured ] Omega* = %.1f: %.6f rad/s vs Southwell %.6f, error %+.4f %%\n", omegaStar, w, expected,
                    100 * (w / expected - 1));
        EXPECT_NEAR(w / expected, 1.0, kSouthwellTol);
    }
}

} // namespace
