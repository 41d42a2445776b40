// Verification: with no damping and no external force (gravity off, rotor
// coasting), total mechanical energy and angular momentum about the system
// mass centre are conserved. Drift below 1e-4 relative over 10 s.
#include "TestUtil.h"
#include "rotorsim/Model.h"
#include "rotorsim/Simulation.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace {

constexpr double kDriftTol = 1e-4; // issue acceptance

double norm(const rotorsim::Vec3& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }

void checkConservation(rotorsim::ModelDesc model, double duration, double dt, const char* label) {
    model.settings.gravity = 0;
    for (auto& r : model.rotors) {
        r.aero.enabled = false; // vacuum: conservation is a check on the structure
        r.drive.mode = rotorsim::DriveMode::Free;
        r.pitchLinkDamping = 0; // the pitch-link spring stays: it is conservative
    }
    for (auto& p : model.parts) {
        p.joint.spring.damping = 0;
        p.joint.spring.stopDamping = 0;
        p.joint.spring.damperForceVsRate = {};
        // disturb every hinge so that all of them move
        if (p.joint.type == rotorsim::JointType::Pin && p.role != rotorsim::HingeRole::Shaft &&
            p.role != rotorsim::HingeRole::Pitch)
            p.joint.initialAngle += 0.02 * (1 + (p.blade % 3));
    }
    for (auto& p : model.parts) p.aeroBodies.clear(); // vacuum: the structure alone
    model.initial.angularVelocity = {0.05, -0.03, 0.02};
    rotorsim::SimulationOptions opts;
    opts.dt = dt;
    // the structure's conservation, not a model's integrator: RK4 at a step that resolves the modes
    opts.useModelIntegrator = false;
    opts.integrator = rotorsim::IntegratorKind::RK4;
    rotorsim::Simulation sim(model, opts);
    const double e0 = sim.calcTotalEnergy();
    const rotorsim::Vec3 h0 = sim.calcAngularMomentum();
    double eMax = 0, hMax = 0;
    while (sim.getTime() < duration) {
        for (int i = 0; i < 50; ++i) sim.step();
        eMax = std::max(eMax, std::fabs(sim.calcTotalEnergy() - e0) / std::fabs(e0));
        const rotorsim::Vec3 h = sim.calcAngularMomentum();
        hMax = std::max(hMax, norm({h.x - h0.x, h.y - h0.y, h.z - h0.z}) / norm(h0));
    }
    std::printf("[ measured ] %s: %d bodies, energy drift %.3e, angular momentum drift %.3e over %.1f s\n", label,
                sim.getNumBodies(), eMax, hMax, duration);
    EXPECT_LT(eMax, kDriftTol) << label;
    EXPECT_LT(hMax, kDriftTol) << label;
}

TEST(Conservation, ArticulatedRotorWithFreeFuselage) {
    checkConservation(rotorsim::loadModel(rt::sourcePath("models/uh60a_articulated.xml")), 10.0, 1e-3, "uh60a articulated");
}

TEST(Conservation, ArticulatedRotorWithSwashplateConstraint) {
    auto m = rotorsim::loadModel(rt::sourcePath("models/uh60a_articulated.xml"));
    for (auto& r : m.rotors) r.feathering = rotorsim::FeatheringMode::Constraint;
    checkConservation(m, 10.0, 1e-3, "uh60a articulated, exact swashplate constraint");
}

TEST(Conservation, TeeteringRotorExplicitTree) {
    checkConservation(rotorsim::loadModel(rt::sourcePath("models/teeter2.xml")), 10.0, 1e-3, "teeter2");
}

TEST(Conservation, ElasticHingelessRotor) {
    auto m = rotorsim::loadModel(rt::sourcePath("models/bo105_hingeless.xml"));
    // at 0.25 ms RK4 damps the fastest segment modes (~8e3 rad/s) enough to drift ~9e-5 in 2 s; half
    // that step resolves them and isolates the dynamics from the integrator
    checkConservation(m, 2.0, 1.25e-4, "bo105 4x10 flap+lag segments");
}

} // namespace
