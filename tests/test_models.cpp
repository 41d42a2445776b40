// Every shipped model assembles and runs from its model file alone; every
// channel names its unit; a mass change keeps time and state.
#include "TestUtil.h"
#include "rotorsim/Error.h"
#include "rotorsim/Model.h"
#include "rotorsim/Simulation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <regex>
#include <utility>

namespace {

class ShippedModel : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedModel, AssemblesAndRuns) {
    auto model = rotorsim::loadModel(rt::sourcePath(std::string("models/") + GetParam() + ".xml"));
    rotorsim::Simulation sim(model);
    sim.advanceTo(0.5);
    EXPECT_NEAR(sim.getTime(), 0.5, 1e-9);
    for (double v : sim.getChannels()) EXPECT_TRUE(std::isfinite(v));
    // every column is a property whose name ends in its unit's suffix, none for a dimensionless value
    // (the naming convention of docs/model-format.md: rotor/main/omega_rad_s, rotor/main/ct)
    for (const auto& n : sim.getChannelNames()) {
        const auto& info = sim.getPropertyInfo(n);
        const std::string suffix = rotorsim::unitSuffix(info.unit);
        if (suffix.empty()) {
            static const std::regex unitLike(R"re(.*_(s|m|m_s|deg|deg_s|rad|rad_s|rpm|N_m|N|Pa|W|kg|K)$)re");
            EXPECT_FALSE(std::regex_match(n, unitLike)) << n << " is dimensionless but its name ends in a unit";
        } else {
            EXPECT_TRUE(n.size() > suffix.size() && n.compare(n.size() - suffix.size() - 1, std::string::npos, "_" + suffix) == 0)
                << n << " does not end in its unit " << info.unit;
        }
        const std::string stem = suffix.empty() ? n : n.substr(0, n.size() - suffix.size() - 1);
        static const std::regex lower(R"re([a-z0-9_]+(\[[0-9]+\])?(/[a-z0-9_]+(\[[0-9]+\])?)*)re");
        EXPECT_TRUE(std::regex_match(stem, lower)) << n << ": path segments are lower case, indices in brackets";
    }
    // against the model file: a rotor that starts at its rated <speed> is held there by its drive
    // (within 1 % after 0.5 s: a governed or prescribed rotor), and an aircraft that starts on its
    // gear is carried by it (it sinks at under 0.2 m/s where free fall would reach g t = 4.9 m/s)
    for (const auto& r : model.rotors) {
        const std::string omega = "rotor/" + r.name + "/omega_rad_s";
        if (!sim.hasProperty(omega)) continue;
        bool startsAtRated = false;
        for (const auto& p : model.parts)
            if (p.name == r.hubPart) startsAtRated = std::fabs(p.joint.initialRate - r.speed) < 1e-9 * r.speed;
        if (startsAtRated) EXPECT_NEAR(sim.getProperty(omega) / r.speed, 1, 0.01) << GetParam() << " " << r.name;
    }
    if (!model.parts[0].contacts.empty() && model.settings.gravity > 0)
        EXPECT_LT(std::fabs(sim.getProperty("fuselage/vd_m_s")), 0.2) << GetParam() << ": not carried by its gear";
    // free fall under gravity with nothing else acting on the aircraft as a whole
    bool aero = false;
    for (const auto& r : model.rotors) aero = aero || r.aero.enabled;
    if (!aero && model.parts[0].contacts.empty() && model.settings.gravity > 0 && model.parts[0].joint.type == rotorsim::JointType::Free) {
        const double g = model.settings.gravity;
        // the mass centre accelerates at g; the root origin nearly so
        EXPECT_NEAR(sim.getChannel("vd_m_s"), g * 0.5, 0.05 * g * 0.5) << GetParam();
    }
}

INSTANTIATE_TEST_SUITE_P(Models, ShippedModel,
                         ::testing::Values("uh60a_articulated", "bo105_hingeless", "teeter2", "fuselage_only", "uh60a",
                                           "uh60a_bladed_tail", "bo105"));

TEST(ShippedModels, ChannelsNameEveryBladeHinge) {
    auto m = rotorsim::loadModel(rt::sourcePath("models/uh60a_articulated.xml"));
    rotorsim::Simulation sim(m);
    for (int k = 1; k <= 4; ++k)
        for (const char* h : {"pitch", "flap", "lag"})
            EXPECT_NO_THROW(sim.getChannel("main_b" + std::to_string(k) + "_" + h + "_deg"));
    for (const char* c : {"main_azimuth_deg", "main_revs", "main_omega_rad_s", "main_rpm", "phi_deg", "p_deg_s", "x_m"})
        EXPECT_NO_THROW(sim.getChannel(c)) << c;
    EXPECT_THROW(sim.getChannel("nonsense"), rotorsim::UsageError);
    auto b = rotorsim::loadModel(rt::sourcePath("models/bo105_hingeless.xml"));
    rotorsim::Simulation sb(b);
    EXPECT_NO_THROW(sb.getChannel("main_b4_s10_flap_deg"));
    EXPECT_NO_THROW(sb.getChannel("main_b4_s10_lag_deg"));
}

TEST(ShippedModels, HubReportsAzimuthAndRevolutions) {
    auto m = rotorsim::loadModel(rt::sourcePath("models/uh60a_articulated.xml"));
    for (auto& r : m.rotors) r.drive.mode = rotorsim::DriveMode::PrescribedSpeed;
    rotorsim::Simulation sim(m);
    sim.advanceTo(1.0);
    const double turns = 27.0 * 1.0 / (2 * rt::kPi);
    EXPECT_EQ(sim.getChannel("main_revs"), std::floor(turns));
    EXPECT_NEAR(sim.getChannel("main_azimuth_deg"), (turns - std::floor(turns)) * 360, 1e-6);
}

TEST(MassChange, KeepsTimeAndState) {
    auto m = rotorsim::loadModel(rt::sourcePath("models/uh60a_articulated.xml"));
    rotorsim::Simulation sim(m);
    sim.advanceTo(0.3);
    const auto before = sim.getChannels();
    auto mp = sim.getMassProperties("main_b2_pitch");
    mp.mass += 5; // ice
    sim.setMassProperties("main_b2_pitch", mp);
    const auto after = sim.getChannels();
    ASSERT_EQ(before.size(), after.size());
    for (size_t i = 0; i < before.size(); ++i)
        EXPECT_DOUBLE_EQ(before[i], after[i]) << sim.getChannelNames()[i];
    sim.advanceTo(0.6);
    EXPECT_NEAR(sim.getTime(), 0.6, 1e-9);
    EXPECT_THROW(sim.setMassProperties("nope", mp), rotorsim::UsageError);
    rotorsim::MassProperties zero;
    EXPECT_THROW(sim.setMassProperties("main_b2_pitch", zero), rotorsim::UsageError); // terminal body
}

TEST(MassChange, ScheduledFromModelFileChangesDynamics) {
    // the same change applied at 0.2 s through the model's <mass_change> list
    auto m = rotorsim::loadModel(rt::sourcePath("models/uh60a_articulated.xml"));
    m.settings.gravity = 0;
    for (auto& r : m.rotors) { r.drive.mode = rotorsim::DriveMode::PrescribedSpeed; r.controls = {}; r.aero.enabled = false; }
    for (auto& p : m.parts) p.aeroBodies.clear(); // vacuum: the structure alone
    rotorsim::MassChange c;
    c.time = 0.2;
    c.part = "main_b1_pitch";
    c.mass = m.findPart("main_b1_pitch")->mass;
    c.mass.mass -= 2;
    m.massChanges.push_back(c);
    rotorsim::Simulation sim(m);
    sim.advanceTo(0.19);
    EXPECT_LT(std::fabs(sim.getChannel("ve_m_s")), 1e-12); // balanced: round-off only
    // Closed form: with no external force, the 2 kg removed at radius r takes its momentum
    // dm Omega r away, and the rotor is out of balance by dm r: the aircraft's centre of mass drifts
    // at dm Omega r / M and the hub whirls about it at the same speed, so the fuselage's horizontal
    // speed is of order U = dm Omega r / M (between 0 and 2 U plus the fuselage's own rocking).
    // r: the blade part's mass centre from the shaft; M: the aircraft's mass, both from the model.
    const auto* b1 = m.findPart("main_b1_pitch");
    double M = 0;
    for (const auto& p : m.parts) M += p.mass.mass;
    const double r = 0.38 + b1->mass.com.x; // the pitch part hangs at the hinge offset e = 0.38 m
    const double U = 2.0 * m.rotors[0].speed * r / M;
    double vmax = 0;
    while (sim.getTime() < 1.0) {
        sim.step();
        vmax = std::max(vmax, std::hypot(sim.getChannel("ve_m_s"), sim.getChannel("vn_m_s")));
    }
    std::printf("[ measured ] imbalance 2 kg at r %.2f m: max horizontal speed %.4f m/s vs dm Omega r / M = %.4f m/s\n", r, vmax, U);
    EXPECT_GT(vmax, 0.3 * U);
    EXPECT_LT(vmax, 3.0 * U);
    EXPECT_NEAR(sim.getMassProperties("main_b1_pitch").mass, c.mass.mass, 1e-12);
}

TEST(Integrators, AllKindsRunAndConverge) {
    // the same free response of the teetering rotor with each integrator
    auto m = rotorsim::loadModel(rt::sourcePath("models/teeter2.xml"));
    m.settings.gravity = 0;
    auto teeterAt = [&](int kind, double dt) {
        rotorsim::SimulationOptions o;
        o.useModelIntegrator = false;
        o.integrator = static_cast<rotorsim::IntegratorKind>(kind);
        o.dt = dt;
        rotorsim::Simulation sim(m, o);
        sim.advanceTo(0.5);
        return sim.getChannel("teeter_deg");
    };
    const double ref = teeterAt(0, 1e-4); // RK4, converged to < 1e-8 deg (checked at 2e-5)
    const double rk4 = teeterAt(0, 5e-4), rk3 = teeterAt(1, 5e-4), rkm = teeterAt(3, 5e-4);
    constexpr double kHighOrderDeg = 1e-4; // 3rd/4th-order methods at 0.5 ms on a 1/rev response
    EXPECT_NEAR(rk4, ref, kHighOrderDeg);
    EXPECT_NEAR(rk3, ref, kHighOrderDeg);
    EXPECT_NEAR(rkm, ref, kHighOrderDeg);
    // SemiExplicitEuler2 is first order (Simbody's step-doubling symplectic Euler):
    // its error must fall about in proportion to the step
    const double e1 = std::fabs(teeterAt(2, 5e-4) - ref), e2 = std::fabs(teeterAt(2, 1e-4) - ref);
    std::printf("[ measured ] teeter at 0.5 s: rk4 %.9f rk3 %.9f rkmerson %.9f; see2 error %.4f deg at 0.5 ms, %.4f at 0.1 ms\n",
                rk4, rk3, rkm, e1, e2);
    EXPECT_GT(e1 / e2, 3.0);
    EXPECT_LT(e1 / e2, 8.0);
}

TEST(Integrators, OwnExplicitMethodsHaveTheirOrder) {
    // Kutta's third-order and Heun's second-order methods: the global error of the teetering rotor's
    // free response must fall as h^p [Hairer, Norsett & Wanner, Solving ODEs I, Thm II.3.6]: halving the
    // step divides it by 2^p = 8 and 4. Reference: RK4 at 2e-5 s (its own error < 1e-10 deg there).
    auto m = rotorsim::loadModel(rt::sourcePath("models/teeter2.xml"));
    m.settings.gravity = 0;
    auto teeterAt = [&](rotorsim::IntegratorKind kind, double dt) {
        rotorsim::SimulationOptions o;
        o.useModelIntegrator = false;
        o.integrator = kind;
        o.dt = dt;
        rotorsim::Simulation sim(m, o);
        sim.advanceTo(0.5);
        return sim.getChannel("teeter_deg");
    };
    const double ref = teeterAt(rotorsim::IntegratorKind::RK4, 2e-5);
    using K = rotorsim::IntegratorKind;
    const double k1 = std::fabs(teeterAt(K::Kutta3, 1e-3) - ref), k2 = std::fabs(teeterAt(K::Kutta3, 5e-4) - ref);
    const double h1 = std::fabs(teeterAt(K::Heun2, 1e-3) - ref), h2 = std::fabs(teeterAt(K::Heun2, 5e-4) - ref);
    std::printf("[ measured ] teeter at 0.5 s, error at 1 / 0.5 ms: kutta3 %.3g / %.3g deg (ratio %.2f), heun2 %.3g / %.3g deg (ratio %.2f)\n",
                k1, k2, k1 / k2, h1, h2, h1 / h2);
    // asymptotic ratios 8 and 4; the band allows the next term of the error expansion at these steps
    EXPECT_NEAR(k1 / k2, 8.0, 2.0);
    EXPECT_NEAR(h1 / h2, 4.0, 1.0);
    EXPECT_EQ(rotorsim::integratorFromString("kutta3"), K::Kutta3);
    // rk3x: third order too (its tableau satisfies the four conditions of order 3)
    const double x1 = std::fabs(teeterAt(K::Rk3x, 1e-3) - ref), x2 = std::fabs(teeterAt(K::Rk3x, 5e-4) - ref);
    std::printf("[ measured ] teeter at 0.5 s, error at 1 / 0.5 ms: rk3x %.3g / %.3g deg (ratio %.2f)\n", x1, x2, x1 / x2);
    EXPECT_NEAR(x1 / x2, 8.0, 2.0);
    EXPECT_EQ(rotorsim::integratorFromString("rk3x"), K::Rk3x);
    EXPECT_STREQ(rotorsim::toString(K::Heun2), "heun2");
    // the Rosenbrock method ROS2 is second order [Verwer et al. 1999, sec. 2], here with its
    // Jacobian at every step (a W held over half a revolution of this two-bladed rotor drifts:
    // docs/performance.md)
    m.settings.jacobianInterval = 0;
    const double r1 = std::fabs(teeterAt(K::Ros2, 1e-3) - ref), r2 = std::fabs(teeterAt(K::Ros2, 5e-4) - ref);
    std::printf("[ measured ] teeter at 0.5 s, error at 1 / 0.5 ms: ros2 %.3g / %.3g deg (ratio %.2f)\n", r1, r2, r1 / r2);
    EXPECT_NEAR(r1 / r2, 4.0, 1.0);
    EXPECT_EQ(rotorsim::integratorFromString("ros2"), K::Ros2);
}

/// models/bo105_hingeless.xml with 20 flap+lag segments per blade (and one aerodynamic station per segment).
rotorsim::ModelDesc bo105With20Segments() {
    std::ifstream in(rt::sourcePath("models/bo105_hingeless.xml"));
    std::string x((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (const auto& [from, to] : {std::pair<std::string, std::string>{"segments=\"10\"", "segments=\"20\""},
                                   {"<stations count=\"10\"/>", "<stations count=\"20\"/>"},
                                   {"file=\"naca0012", "file=\"" + rt::sourcePath("models/naca0012")}}) {
        const auto at = x.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        if (at != std::string::npos) x.replace(at, from.size(), to);
    }
    return rotorsim::loadModelFromString(x, rt::sourcePath("models/bo105_20seg.xml"));
}

TEST(Integrators, Rk3xDoublesTheStepOnTheOverdampedSegmentModes) {
    // The 10-segment blade's step-limiting eigenvalue is real (the highest segment flap mode, overdamped:
    // -3847 1/s in the linear blade model of bench/scaling.py): RK4's interval on the negative real axis,
    // 2.785, bounds h at 0.72 ms, rk3x's, 6.0 (R(z) = 1 + z + z^2/2 + z^3/6 + z^4/54), at 1.56 ms. On
    // the model (aerodynamics, hub and airframe included): RK4 at 0.8 ms leaves the blade rates
    // growing, rk3x at 1.5 ms (past 2x RK4's bound) keeps them at their 0.625 ms values.
    const auto m = rotorsim::loadModel(rt::sourcePath("models/bo105_hingeless.xml"));
    auto largestRate = [&](rotorsim::IntegratorKind kind, double dt) {
        rotorsim::SimulationOptions o;
        o.useModelIntegrator = false;
        o.integrator = kind;
        o.dt = dt;
        o.channels = {"rotor/main/blade*/segment*/flap_rate_deg_s"};
        rotorsim::Simulation sim(m, o);
        double w = 0;
        while (sim.getTime() < 2.0) {
            sim.advanceTo(sim.getTime() + 0.01);
            for (double v : sim.getChannels()) w = std::max(w, std::fabs(v));
        }
        return w * rt::kPi / 180;
    };
    using K = rotorsim::IntegratorKind;
    const double rk4Own = largestRate(K::RK4, 6.25e-4), rk4Long = largestRate(K::RK4, 8e-4), x = largestRate(K::Rk3x, 1.5e-3);
    std::printf("[ measured ] largest segment flap rate over 2 s: RK4 0.625 ms %.3f rad/s, RK4 0.8 ms %.3f, rk3x 1.5 ms %.3f\n", rk4Own,
                rk4Long, x);
    constexpr double kBounded = 50.0; // [rad/s] the scaling section's bounded-state limit (10x a 5 deg 1/rev flap rate)
    EXPECT_LT(rk4Own, kBounded);
    EXPECT_GT(rk4Long, kBounded);
    EXPECT_LT(x, kBounded);
    EXPECT_NEAR(x, rk4Own, 0.05 * rk4Own);
}

TEST(Integrators, RosenbrockW2HoldsTheStiffSegmentModes) {
    // The 20-segment blade's highest segment flap mode, overdamped by the stiffness-proportional
    // damping, is a real eigenvalue near -1e5 1/s (docs/performance.md, scaling): RK4 diverges at the
    // 10-segment blade's 0.625 ms; the L-stable ROS2 must stay bounded there and converge at its order
    // to RK4 at 0.025 ms (inside RK4's own bound of 0.026 ms, so the reference is stable).
    const auto m = bo105With20Segments();
    auto runTo = [&](rotorsim::IntegratorKind kind, double dt, double tEnd) {
        rotorsim::SimulationOptions o;
        o.useModelIntegrator = false;
        o.integrator = kind;
        o.dt = dt;
        o.channels = {"fuselage/w_m_s", "rotor/main/blade[1]/segment[20]/flap_deg"};
        rotorsim::Simulation sim(m, o);
        sim.advanceTo(tEnd);
        return std::make_pair(sim.getChannel("fuselage/w_m_s"), sim.getChannel("rotor/main/blade[1]/segment[20]/flap_deg"));
    };
    using K = rotorsim::IntegratorKind;
    EXPECT_THROW(runTo(K::RK4, 6.25e-4, 0.1), rotorsim::DivergenceError);
    constexpr double kEnd = 0.1; // [s], 0.7 revolutions
    const auto ref = runTo(K::RK4, 2.5e-5, kEnd);
    const auto a = runTo(K::Ros2, 6.25e-4, kEnd), b = runTo(K::Ros2, 3.125e-4, kEnd);
    const double ea = std::fabs(a.first - ref.first), eb = std::fabs(b.first - ref.first);
    std::printf("[ measured ] 20 segments at %.2f s: w %.9f m/s (RK4 0.025 ms), ros2 0.625 ms %.9f, 0.3125 ms %.9f (error ratio %.2f); "
                "tip segment flap %.6f / %.6f / %.6f deg\n",
                kEnd, ref.first, a.first, b.first, ea / eb, ref.second, a.second, b.second);
    EXPECT_NEAR(ea / eb, 4.0, 1.0); // second order, no order reduction on the stiff modes
    EXPECT_NEAR(a.second, ref.second, 0.05 * std::fabs(ref.second));
}

} // namespace
