// The host API's acceptance, as a host program sees it (linked against the installed package):
//  1. an external force changes the acceleration by F/m (Newton's second law: the system mass
//     centre exactly; a rigid body's reference point and its angular acceleration, I^-1 (r x F));
//  2. the wind changes the air-relative velocity by the wind, at once;
//  3. snapshot/restore and serialize/deserialize reproduce a 2 s run bit for bit;
//  4. with a 1/420 s model step, 60 frames of 1/60 s are the 420 model steps one by one, bit for bit,
//     and a frame that is not a whole number of steps keeps the host clock without drift;
//  5. two simulations in two threads give bit for bit what they give one after the other;
//  6. writes the reference outputs of 10 s of the default model at 1/60 s frames (for the FMU,
//     C and Python runs, which must equal them).
// Usage: host_api MODELS_DIR OUT_REFERENCE.csv
#include <rotorsim/Error.h>
#include <rotorsim/Simulation.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

using namespace rotorsim;

namespace {
int g_failures = 0;
void check(bool ok, const std::string& what) {
    std::printf("%s: %s\n", ok ? "PASS" : "FAIL", what.c_str());
    if (!ok) ++g_failures;
}
double rel(double a, double b) { return std::fabs(a - b) / std::max(std::fabs(b), 1e-300); }
double sq(double x) { return x * x; }
/// R_BG v for the 3-2-1 Euler angles (phi, theta, psi) of R_GB.
Vec3 groundToBody(const Vec3& e, const Vec3& v) {
    const double cph = std::cos(e.x), sph = std::sin(e.x), cth = std::cos(e.y), sth = std::sin(e.y), cps = std::cos(e.z), sps = std::sin(e.z);
    return {cth * cps * v.x + cth * sps * v.y - sth * v.z,
            (sph * sth * cps - cph * sps) * v.x + (sph * sth * sps + cph * cps) * v.y + sph * cth * v.z,
            (cph * sth * cps + sph * sps) * v.x + (cph * sth * sps - sph * cps) * v.y + cph * cth * v.z};
}
std::string fmt(double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.6g", v);
    return b;
}

/// An airborne start: 300 m up, banked, pitched and turned (so ground and body axes differ), at rest
/// relative to the ground, with the rotor as the model has it.
void airborne(Simulation& sim) {
    FlightState f;
    f.p_GC_G = {0, 0, -300};
    f.euler = {0.3, -0.2, 1.0};
    sim.setFlightState(f);
}

// 1. F/m. The UH-60A with hinged blades: the system mass centre's acceleration changes by F/m exactly
// (round-off: 1e-9 relative); its fuselage point C does not (the hinged blades lag: about m_b/4 of each
// blade's mass takes part at once), so C is checked on the rigid fuselage model, with the moment.
void testExternalForce(const std::string& models) {
    Simulation heli(loadModel(models + "/uh60a.xml"));
    airborne(heli);
    const RigidBodyState a0 = heli.getRigidBodyState();
    ExternalLoad up;
    up.force = {0, 0, -1000}; // 1000 N upward (ground z is down)
    up.p_PX_P = heli.getMassProperties("fuselage").com;
    heli.setExternalLoad("fuselage", up);
    const RigidBodyState a1 = heli.getRigidBodyState();
    const double expect = -1000 / a0.mass;
    check(rel(a1.a_GM_G.z - a0.a_GM_G.z, expect) < 1e-9,
          "UH-60A: 1000 N up at the fuselage CG changes the mass centre's acceleration by F/m (" + fmt(a1.a_GM_G.z - a0.a_GM_G.z) +
              " vs " + fmt(expect) + " m/s^2)");

    Simulation box(loadModel(models + "/fuselage_only.xml"));
    airborne(box);
    const std::string part = box.getModel().parts[0].name;
    const RigidBodyState b0 = box.getRigidBodyState();
    ExternalLoad l;
    l.force = {0, 0, -1000};
    l.p_PX_P = box.getMassProperties(part).com; // through C (the rigid body's mass centre)
    box.setExternalLoad(part, l);
    const RigidBodyState b1 = box.getRigidBodyState();
    const Vec3 want = groundToBody(b0.euler, {0, 0, -1000 / b0.mass});
    const Vec3 got = {b1.a_GC_B.x - b0.a_GC_B.x, b1.a_GC_B.y - b0.a_GC_B.y, b1.a_GC_B.z - b0.a_GC_B.z};
    const double err = std::sqrt(sq(got.x - want.x) + sq(got.y - want.y) + sq(got.z - want.z)) / (1000 / b0.mass);
    check(err < 0.005, "rigid fuselage: 1000 N up through C changes C's acceleration by F/m within 0.5 % (relative error " + fmt(err) + ")");
}

// 1b. The moment of an offset force on the rigid fuselage: I_C dω/dt changes by r x F (body axes,
// force in body axes, r from C). The angular-rate terms do not change (same state).
void testExternalMoment(const std::string& models) {
    Simulation box(loadModel(models + "/fuselage_only.xml"));
    airborne(box);
    const std::string part = box.getModel().parts[0].name;
    const RigidBodyState b0 = box.getRigidBodyState();
    const Vec3 c = box.getMassProperties(part).com;
    ExternalLoad l;
    l.partAxes = true;
    l.force = {0, 0, -500};
    l.p_PX_P = {c.x + 2.0, c.y, c.z}; // 2 m ahead of the CG: a nose-up moment of 1000 N m
    box.setExternalLoad(part, l);
    const RigidBodyState b1 = box.getRigidBodyState();
    // I_C * d(b): Ixx Iyy Izz Ixy Ixz Iyz
    const auto& I = b0.inertia;
    const Vec3 db = {b1.b_GB_B.x - b0.b_GB_B.x, b1.b_GB_B.y - b0.b_GB_B.y, b1.b_GB_B.z - b0.b_GB_B.z};
    const double My = I[3] * db.x + I[1] * db.y + I[5] * db.z;
    check(rel(My, 1000.0) < 1e-9, "rigid fuselage: 500 N at 2 m gives I dw/dt = r x F = 1000 N m (" + fmt(My) + " N m)");
}

// 2. The wind: the air-relative velocity changes by minus the wind, rotated into body axes.
void testWind(const std::string& models) {
    Simulation sim(loadModel(models + "/uh60a.xml"));
    airborne(sim);
    sim.advanceTo(0.5);
    const RigidBodyState r0 = sim.getRigidBodyState();
    sim.setWind({10, 0, 0});
    const RigidBodyState r1 = sim.getRigidBodyState();
    const Vec3 d = groundToBody(r0.euler, {-10, 0, 0});
    const double err = std::fabs(r1.v_air_B.x - r0.v_air_B.x - d.x) + std::fabs(r1.v_air_B.y - r0.v_air_B.y - d.y) +
                       std::fabs(r1.v_air_B.z - r0.v_air_B.z - d.z);
    check(err < 1e-9, "a 10 m/s north wind set mid-run changes the air-relative velocity by it (error " + fmt(err) + " m/s)");
    sim.advanceTo(1.0);
    check(std::fabs(sim.getWind().x - 10) == 0, "the wind stays set while running");
}

std::vector<double> run2s(Simulation& sim) {
    sim.advanceTo(sim.getTime() + 2.0);
    return sim.getStateVector();
}

// 3. Snapshots.
void testSnapshot(const std::string& models) {
    Simulation sim(loadModel(models + "/uh60a.xml"));
    sim.advanceTo(1.0);
    const Snapshot s = sim.snapshot();
    const std::vector<char> bytes = sim.serializeSnapshot(s);
    const std::vector<double> a = run2s(sim);
    sim.restore(s);
    const std::vector<double> b = run2s(sim);
    check(a == b, "snapshot/restore reproduces a 2 s run bit for bit (" + std::to_string(a.size()) + " state variables)");
    Simulation other(loadModel(models + "/uh60a.xml"));
    other.restore(other.deserializeSnapshot(bytes));
    const std::vector<double> c = run2s(other);
    check(a == c, "a serialized snapshot restored into another simulation reproduces the 2 s run bit for bit (" +
                      std::to_string(bytes.size()) + " bytes)");
}

// 4. Host frames.
void testFrames(const std::string& models) {
    SimulationOptions o;
    o.dt = 1.0 / 420;
    Simulation framed(loadModel(models + "/uh60a.xml"), o), stepped(loadModel(models + "/uh60a.xml"), o);
    int steps = 0;
    for (int k = 0; k < 60; ++k) steps += framed.advance(1.0 / 60);
    for (int k = 0; k < 420; ++k) stepped.step();
    check(steps == 420 && framed.getStateVector() == stepped.getStateVector(),
          "1/420 s model step: 60 frames of 1/60 s = 420 single steps, bit for bit (" + std::to_string(steps) + " steps)");
    SimulationOptions ms;
    ms.dt = 0.001;
    Simulation odd(loadModel(models + "/uh60a.xml"), ms);
    for (int k = 0; k < 60; ++k) odd.advance(1.0 / 60);
    check(odd.getStepCount() == 1000 && std::fabs(odd.getTime() - 1.0) < 0.5e-3,
          "1 ms model step, 60 frames of 1/60 s: 1000 steps, t = " + fmt(odd.getTime()) + " s (no drift)");
}

// 5. Threads.
void testThreads(const std::string& models) {
    auto work = [&](double collective, std::vector<double>* out) {
        Simulation sim(loadModel(models + "/uh60a.xml"));
        sim.setProperty("fcs/collective", collective);
        sim.advanceTo(1.0);
        *out = sim.getStateVector();
    };
    std::vector<double> s1, s2, t1, t2;
    work(0.55, &s1);
    work(0.65, &s2);
    std::thread a(work, 0.55, &t1), b(work, 0.65, &t2);
    a.join();
    b.join();
    check(s1 == t1 && s2 == t2 && s1 != s2, "two simulations in two threads = the two run one after the other, bit for bit");
}

// 6. The reference run for the FMU, C and Python hosts: 10 s at 1/60 s frames from the model's start.
void writeReference(const std::string& models, const char* path) {
    Simulation sim(loadModel(models + "/uh60a.xml"));
    std::FILE* f = std::fopen(path, "w");
    if (!f) {
        check(false, std::string("cannot write ") + path);
        return;
    }
    std::fprintf(f, "t,x,y,z,phi,theta,psi,u,v,w,p,q,r,rotor_speed\n");
    for (int k = 1; k <= 600; ++k) {
        sim.advance(1.0 / 60);
        const RigidBodyState r = sim.getRigidBodyState();
        std::fprintf(f, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", r.time, r.p_GC_G.x,
                     r.p_GC_G.y, r.p_GC_G.z, r.euler.x, r.euler.y, r.euler.z, r.v_GC_B.x, r.v_GC_B.y, r.v_GC_B.z, r.w_GB_B.x, r.w_GB_B.y,
                     r.w_GB_B.z, sim.getRotorLoads("main").omega);
    }
    std::fclose(f);
    check(true, std::string("reference run written: ") + path);
}
} // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: host_api MODELS_DIR OUT_REFERENCE.csv\n");
        return 2;
    }
    const std::string models = argv[1];
    try {
        testExternalForce(models);
        testExternalMoment(models);
        testWind(models);
        testSnapshot(models);
        testFrames(models);
        testThreads(models);
        writeReference(models, argv[2]);
    } catch (const std::exception& e) {
        check(false, std::string("exception: ") + e.what());
    }
    std::printf("host_api: %d failure(s)\n", g_failures);
    return g_failures == 0 ? 0 : 1;
}
