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

namespace {

// The shipped elastic rotor's blade modes at the model's own step and integrator against RK4 at
// 0.25 ms (issue 13: within 1 %): models/bo105_hingeless.xml on a stand (airframe welded to the
// ground, hub speed prescribed at its rated 44.4 rad/s, no gravity, aerodynamics off so that the
// structural modes ring), blade 1 released from a deflected shape. Its blades are elastic in flap
// and lag only (elastic="flap lag"), so there is no torsion mode to compare; the feathering is the
// swashplate's prescribed pitch.
constexpr double kOwnStepModeTol = 0.01; // the speed issue's acceptance: 1 %
constexpr int kSegments = 10;            // the model's <blade segments>, from r = 0.3 m to R = 4.91 m

struct Modes {
    double flap1, flap2, lag1;
};

rotorsim::ModelDesc bo105OnStand() {
    auto m = rotorsim::loadModel(rt::sourcePath("models/bo105_hingeless.xml"));
    m.updPart("fuselage")->joint.type = rotorsim::JointType::Ground;
    m.settings.gravity = 0;
    for (auto& r : m.rotors) {
        r.drive.mode = rotorsim::DriveMode::PrescribedSpeed;
        r.aero.enabled = false;
    }
    // flap: the tip-load shape plus a kink at mid-span (which also rings the second flap mode);
    // lag: the tip-load shape
    const int n = kSegments;
    double prevF = 0, prevL = 0;
    for (int i = 0; i < n; ++i) {
        const double x = (i + 0.5) / n, shape = (3 * x * x - x * x * x) / 2; // tip deflection 1 at x = 1
        const double f = 0.02 * shape + (i == n / 2 ? 0.01 : 0), l = 0.01 * shape;
        m.updPart("main_b1_s" + std::to_string(i + 1) + "_flap")->joint.initialAngle = f - prevF;
        m.updPart("main_b1_s" + std::to_string(i + 1))->joint.initialAngle = l - prevL;
        prevF = f;
        prevL = l;
    }
    return m;
}

/// Tip flap and lag displacements of blade 1 over 3 s, their spectral peaks in bands of the rated
/// speed; with \p ref the peaks are searched within 10 % of the reference's.
Modes bladeModes(const rotorsim::ModelDesc& m, bool ownStep, const Modes* ref) {
    rotorsim::SimulationOptions o;
    if (!ownStep) {
        o.useModelIntegrator = false;
        o.integrator = rotorsim::IntegratorKind::RK4;
        o.dt = 2.5e-4;
    }
    rotorsim::Simulation sim(m, o);
    const double span = (4.91 - 0.3) / kSegments; // segment length [m]
    std::vector<double> t, flap, lag;
    while (sim.getTime() < 3.0) {
        sim.advanceTo(sim.getTime() + 1e-3);
        double a = 0, b = 0, wf = 0, wl = 0;
        for (int i = 1; i <= kSegments; ++i) {
            const std::string seg = "rotor/main/blade[1]/segment[" + std::to_string(i) + "]/";
            a += sim.getProperty(seg + "flap_deg") * rt::kPi / 180;
            b += sim.getProperty(seg + "lag_deg") * rt::kPi / 180;
            wf += span * std::sin(a);
            wl += span * std::sin(b);
        }
        t.push_back(sim.getTime());
        flap.push_back(wf);
        lag.push_back(wl);
    }
    const double W = m.rotors.front().speed; // rated [rad/s]
    auto peak = [&](const std::vector<double>& y, double lo, double hi, double refW) {
        return ref ? rt::refinedDftPeak(t, y, 0.9 * refW, 1.1 * refW) : rt::refinedDftPeak(t, y, lo * W, hi * W);
    };
    return {peak(flap, 0.8, 1.6, ref ? ref->flap1 : 0), peak(flap, 2.0, 5.0, ref ? ref->flap2 : 0),
            peak(lag, 0.3, 0.95, ref ? ref->lag1 : 0)};
}

TEST(BeamFrequency, ShippedElasticRotorKeepsItsModesAtItsOwnStep) {
    const auto m = bo105OnStand();
    const Modes ref = bladeModes(m, false, nullptr);
    const Modes own = bladeModes(m, true, &ref);
    const double W = m.rotors.front().speed; // rated [rad/s]
    std::printf("[ measured ] bo105_hingeless on the stand (%s, %.6g s) vs RK4 0.25 ms: flap 1 %.4f / %.4f rad/s (%.2f/rev), "
                "flap 2 %.4f / %.4f (%.2f/rev), lag 1 %.4f / %.4f (%.2f/rev)\n",
                rotorsim::toString(m.settings.integrator), m.settings.dt, own.flap1, ref.flap1, ref.flap1 / W, own.flap2, ref.flap2,
                ref.flap2 / W, own.lag1, ref.lag1, ref.lag1 / W);
    EXPECT_NEAR(own.flap1 / ref.flap1, 1.0, kOwnStepModeTol);
    EXPECT_NEAR(own.flap2 / ref.flap2, 1.0, kOwnStepModeTol);
    EXPECT_NEAR(own.lag1 / ref.lag1, 1.0, kOwnStepModeTol);
}

} // namespace
