// The isolated-rotor test stand, built on the public API only.
#include "rotorsim/RotorTest.h"

#include "aero/Atmosphere.h"
#include "rotorsim/Error.h"
#include "rotorsim/Simulation.h"
#include "sim/BaileyParams.h"
#include "rotorsim/Math.h"
#include "rotorsim/plugin/Registry.h"

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <set>

namespace rotorsim {

namespace {

/// Figure of merit |C_T|^1.5 / (sqrt(2) C_P), a hover measure (the formula is reported at any tunnel
/// speed; thrust by magnitude, so a rotor pushing the other way has the same figure of merit); NaN
/// (JSON null) where it is undefined: no thrust, or no power absorbed (C_P <= 0, windmilling).
double figureOfMerit(double CT, double CP) {
    if (CT == 0 || !(CP > 0)) return std::nan("");
    return std::pow(std::fabs(CT), 1.5) / (std::sqrt(2.0) * CP);
}

/// The analytic (Bailey-type) rotor on the stand: its closed forms are already revolution averages
/// of a periodic rotor, so no time integration. Same axes as the blade-element stand: shaft tilted
/// aft by the shaft angle, air moving aft (downwind = hub x, azimuth from downwind in the direction
/// of rotation). Installation effects (fin blockage, the main rotor's wash) are not on the stand.
RotorTestResult runBaileyStand(const ModelDesc& model, const BaileyRotorDesc& d, const RotorTestOptions& o) {
    if (o.gravity) throw UsageError("rotor '" + d.name + "' is a <bailey_rotor>: its closed forms have no blade weight (--gravity)");
    if (o.height >= 0) throw UsageError("rotor '" + d.name + "' is a <bailey_rotor>: it has no ground-effect model (--height-m)");
    if (!o.inflow.empty() && o.inflow != "uniform")
        throw UsageError("rotor '" + d.name + "' is a <bailey_rotor>: its inflow is uniform momentum (Glauert) only (--inflow uniform)");
    aero::BaileyInputs in;
    in.omega = o.rotorSpeed > 0 ? o.rotorSpeed : d.speed;
    if (!(in.omega > 0))
        throw UsageError("rotor test stand: rotor '" + d.name + "' of " + model.sourceFile + " has no rated speed; the stand needs a positive speed (--rpm)");
    in.rho = aero::calcIsa(model.atmosphere.altitude, model.atmosphere.temperatureOffset).density;
    const double OR = in.omega * d.radius;
    in.mu = o.windSpeed * std::cos(o.shaftAngle) / OR;
    in.lambdaClimb = -o.windSpeed * std::sin(o.shaftAngle) / OR; // aft tilt: air up through the disc
    in.theta0 = o.collective;
    in.theta1c = o.cyclicCosine;
    in.theta1s = o.cyclicSine;
    const auto p = baileyParams(d);
    const aero::BaileyResult b = aero::solveBailey(p, in);
    RotorTestResult r;
    const double norm = in.rho * kPi * d.radius * d.radius * OR * OR;
    r.CT = b.CT;
    r.CQ = b.CQ;
    r.CP = b.CQ;
    r.CH = b.CH;
    r.CY = b.CY;
    r.thrust = b.CT * norm;
    r.torque = b.CQ * norm * d.radius;
    r.power = r.torque * in.omega;
    r.beta0 = b.beta0;
    r.beta1c = b.beta1c;
    r.beta1s = b.beta1s;
    r.lambdaInduced = b.lambdaInduced;
    r.lambdaTotal = b.lambda;
    r.mu = in.mu;
    // centre-spring moment on the hub in wind (= shaft) axes; a clockwise rotor is the mirror image
    // (y flipped): its roll moment, an axial vector's x, changes sign
    r.hubRoll = d.direction * b.hubMomentX;
    r.hubPitch = b.hubMomentY;
    r.CMx = r.hubRoll / (norm * d.radius);
    r.CMy = r.hubPitch / (norm * d.radius);
    r.figureOfMerit = figureOfMerit(r.CT, r.CP);
    r.revolutions = 0;
    r.converged = true;
    r.closedForm = true;
    return r;
}
/// Steps per revolution of the stand: a whole number, at most 2 deg of azimuth each, and the whole
/// run (maxRevolutions of them) bounded before it starts.
int standStepsPerRevolution(const ModelDesc& model, const RotorDesc& r, const RotorTestOptions& o) {
    const double revTime = 2 * kPi / r.speed;
    if (o.dt != 0 && !(o.dt >= kMinStep && o.dt <= revTime))
        throw UsageError("rotor test stand: the step " + std::to_string(o.dt) + " s is outside [1e-6 s, one revolution (" +
                         std::to_string(revTime) + " s)]");
    const double dtMax = std::min(o.dt > 0 ? o.dt : model.settings.dt, revTime / 180);
    // the stand's whole run (maxRevolutions of stepsPerRev steps) is bounded before it starts
    const double stepsNeeded = std::ceil(revTime / dtMax - 1e-9);
    if (!(dtMax >= kMinStep) || !(stepsNeeded * std::max(o.maxRevolutions, 1) <= kMaxStepsPerRun))
        throw UsageError("rotor test stand: rotor '" + r.name + "' at " + std::to_string(r.speed) + " rad/s needs steps of " +
                         std::to_string(dtMax) + " s, " + std::to_string(stepsNeeded) +
                         " per revolution: outside the limits (a step >= 1e-6 s, at most 1e9 steps per run)");
    const int stepsPerRev = static_cast<int>(stepsNeeded);
    return stepsPerRev;
}

/// One revolution of the stand: its loads and flapping averaged over the revolution's steps.
RotorTestResult flyRevolution(Simulation& sim, const RotorDesc& r, int stepsPerRev) {
    RotorTestResult acc;
    double b0 = 0, bc = 0, bs = 0;
    int nb = 0;
    double hubRoll = 0, hubPitch = 0;
    for (int k = 0; k < stepsPerRev; ++k) {
        sim.step();
        const RotorLoads L = sim.getRotorLoads(r.name);
        acc.CT += L.CT;
        acc.CQ += L.CQ;
        acc.CH += L.CH;
        acc.CY += L.CY;
        acc.thrust += L.thrust;
        acc.torque += L.torque;
        acc.power += L.power;
        // at the blades: the inflow state times the ground-effect factor
        acc.lambdaInduced += L.groundEffect * L.lambda0;
        acc.lambdaTotal += L.lambdaClimb + L.groundEffect * L.lambda0;
        acc.mu += L.mu;
        hubRoll += L.hubRoll;
        hubPitch += L.hubPitch;
        for (size_t b = 0; b < L.tipFlap.size(); ++b) {
            b0 += L.tipFlap[b];
            bc += L.tipFlap[b] * std::cos(L.tipAzimuth[b]);
            bs += L.tipFlap[b] * std::sin(L.tipAzimuth[b]);
            ++nb;
        }
    }
    const double n = stepsPerRev;
    RotorTestResult res;
    res.CT = acc.CT / n;
    res.CQ = acc.CQ / n;
    res.CP = res.CQ;
    res.CH = acc.CH / n;
    res.CY = acc.CY / n;
    res.thrust = acc.thrust / n;
    res.torque = acc.torque / n;
    res.power = acc.power / n;
    res.lambdaInduced = acc.lambdaInduced / n;
    res.lambdaTotal = acc.lambdaTotal / n;
    res.mu = acc.mu / n;
    res.hubRoll = hubRoll / n;
    res.hubPitch = hubPitch / n;
    res.beta0 = b0 / nb;
    res.beta1c = 2 * bc / nb;
    res.beta1s = 2 * bs / nb;
    res.figureOfMerit = figureOfMerit(res.CT, res.CP);
    // hub moments as coefficients, with the thrust coefficient's density
    const double qA = res.CT != 0 ? res.thrust / res.CT : 0; // rho A (Omega R)^2
    res.CMx = qA > 0 ? res.hubRoll / (qA * r.radius) : 0;
    res.CMy = qA > 0 ? res.hubPitch / (qA * r.radius) : 0;
    return res;
}

} // namespace

/// The stand's blade coordinates that the prescribed motion leaves free: those a changed value of
/// which setStateVector keeps (the hub and feathering coordinates are overwritten by their motions).
std::vector<int> freeCoordinates(Simulation& sim, std::vector<double> y, int nq) {
    std::vector<int> free;
    for (int i = 0; i < nq; ++i) {
        const double keep = y[i];
        y[i] = keep + 1e-3;
        sim.setStateVector(y);
        if (std::fabs(sim.getStateVector()[i] - (keep + 1e-3)) < 1e-12) free.push_back(i);
        y[i] = keep;
    }
    sim.setStateVector(y);
    return free;
}

/// Start the stand at the blades' equilibrium in the rotating frame: the free blade coordinates q and
/// the component states z (the inflow) at which, with the blades at rest relative to the hub (u = 0),
/// the blade accelerations and the state rates vanish. In axisymmetric flight (hover, axial flow) that
/// is the periodic solution itself, a fixed point in the hub frame; in edgewise flow it is the pose
/// at the starting azimuth, which sets the slow mean coning, lag and inflow close to their periodic
/// values so that only the fast harmonic transient remains. Newton's method on the residual
/// (u'_free, z') with a forward-difference Jacobian (Eigen's column-pivoting QR); the cold start is
/// kept when it does not converge in kMaxIter iterations. Returns whether it converged.
bool startAtEquilibrium(Simulation& sim) {
    constexpr int kMaxIter = 8;
    constexpr double kTol = 1e-9; // residual [rad/s^2 and the states' rates]: far below the revolution test's
    // plain ints, not a structured binding: lambdas capture those only from C++20 on (clang refuses)
    const std::array<int, 3> sizes = sim.getStateVectorSizes();
    const int nq = sizes[0], nu = sizes[1], nz = sizes[2];
    if (nq != nu) return false; // a quaternion on the stand: no one-to-one q <-> u
    const std::vector<double> cold = sim.getStateVector();
    std::vector<double> y0 = cold;
    for (int i = nq; i < nq + nu; ++i) y0[i] = 0;
    const std::vector<int> free = freeCoordinates(sim, y0, nq);
    const int n = static_cast<int>(free.size()) + nz;
    auto unknowns = [&](const std::vector<double>& y) {
        Eigen::VectorXd x(n);
        for (size_t k = 0; k < free.size(); ++k) x[k] = y[free[k]];
        for (int k = 0; k < nz; ++k) x[free.size() + k] = y[nq + nu + k];
        return x;
    };
    auto residual = [&](const Eigen::VectorXd& x) {
        std::vector<double> y = y0;
        for (size_t k = 0; k < free.size(); ++k) y[free[k]] = x[k];
        for (int k = 0; k < nz; ++k) y[nq + nu + k] = x[free.size() + k];
        sim.setStateVector(y);
        const std::vector<double> yd = sim.calcStateVectorDerivative();
        Eigen::VectorXd r(n);
        for (size_t k = 0; k < free.size(); ++k) r[k] = yd[nq + free[k]];
        for (int k = 0; k < nz; ++k) r[free.size() + k] = yd[nq + nu + k];
        return r;
    };
    Eigen::VectorXd x = unknowns(y0), r = residual(x);
    for (int it = 0; it < kMaxIter && r.norm() > kTol; ++it) {
        Eigen::MatrixXd J(n, n);
        for (int j = 0; j < n; ++j) {
            Eigen::VectorXd xp = x;
            const double h = 1e-7 * std::max(1.0, std::fabs(x[j]));
            xp[j] += h;
            J.col(j) = (residual(xp) - r) / h;
        }
        x -= J.colPivHouseholderQr().solve(r);
        r = residual(x);
        if (!r.allFinite()) break;
    }
    if (r.allFinite() && r.norm() <= kTol) return true;
    sim.setStateVector(cold);
    return false;
}

namespace {

/// The stand: the hub of \p rotor and everything outboard of it on a fixed mount, the rotor at the
/// options' speed, controls and inflow (its last rotor).
ModelDesc buildStand(const ModelDesc& model, const RotorDesc* rotor, const RotorTestOptions& o) {
    ModelDesc stand;
    stand.name = model.name + "_stand";
    stand.sourceFile = model.sourceFile;
    stand.settings = model.settings;
    stand.settings.gravity = o.gravity ? model.settings.gravity : 0.0;
    stand.settings.slowDivisor = 1; // the stand has no engines or flight controls to run slow
    stand.settings.slowGroups.clear();
    stand.atmosphere = model.atmosphere;
    stand.atmosphere.wind = {-o.windSpeed, 0, 0}; // air moving aft past the stand
    stand.atmosphere.groundLevel = o.height >= 0 ? o.height : 1e9; // hub at z = 0
    PartDesc mount;
    mount.name = "test_stand";
    mount.parent = "ground";
    mount.joint.type = JointType::Ground;
    mount.sourceFile = model.sourceFile;
    stand.parts.push_back(mount);
    std::set<std::string> keep{rotor->hubPart};
    for (const auto& p : model.parts) // parents come first
        if (keep.count(p.parent)) keep.insert(p.name);
    for (const auto& p : model.parts) {
        if (!keep.count(p.name)) continue;
        PartDesc q = p;
        if (p.name == rotor->hubPart) {
            q.parent = mount.name;
            q.joint.location = {};
            q.joint.orientation = {0, kPi + o.shaftAngle, 0}; // z up the shaft, x aft, tilted aft
            q.joint.axis = {0, 0, double(rotor->direction)};
        }
        stand.parts.push_back(q);
    }
    if (o.height >= 0 && !rotor->aero.groundEffect)
        throw UsageError("rotor test stand: rotor '" + rotor->name + "' of " + model.sourceFile +
                         " has no <ground_effect> in its <aerodynamics>: a hub height (--height-m) would change nothing");
    RotorDesc r = *rotor;
    r.drive.mode = DriveMode::PrescribedSpeed;
    r.speed = o.rotorSpeed > 0 ? o.rotorSpeed : rotor->speed;
    if (!(r.speed > 0))
        throw UsageError("rotor test stand: rotor '" + rotor->name + "' of " + model.sourceFile +
                         " has no rated speed (" + std::to_string(rotor->speed) +
                         " rad/s); the stand needs a positive speed (--rpm)");
    r.controls = {o.collective, o.cyclicSine, o.cyclicCosine};
    r.feathering = o.feathering; // Prescribed, Constraint: the pitch exactly as commanded
    if (!o.inflow.empty()) {
        if (!plugin::Registry::global().findInflow(o.inflow)) {
            std::string known;
            for (const auto& k : plugin::Registry::global().listInflow()) known += (known.empty() ? "" : ", ") + k.name;
            throw UsageError("unknown inflow model '" + o.inflow + "': expected one of " + known);
        }
        r.aero.inflow = o.inflow;
    }
    stand.rotors.push_back(r);
    // the rotor's own components (a plugin's, e.g. blade damage) go on the stand with it
    for (const auto& c : model.components)
        if (c->owner == r.name || keep.count(c->owner)) stand.components.push_back(c);
    stand.plugins = model.plugins;
    for (auto& p : stand.parts)
        if (p.name == rotor->hubPart) p.joint.initialRate = r.speed;
    return stand;
}

/// Revolutions until CT and the flapping change by at most the tolerance between two (from
/// revolution \p firstTest on), or maxRevolutions.
RotorTestResult flyUntilPeriodic(Simulation& sim, const RotorDesc& r, int stepsPerRev, int firstTest, const RotorTestOptions& o) {
    RotorTestResult res, prev;
    bool havePrev = false;
    for (int rev = 1; rev <= o.maxRevolutions; ++rev) {
        res = flyRevolution(sim, r, stepsPerRev);
        res.revolutions = rev;
        if (havePrev && rev >= firstTest) {
            const double dCT = std::fabs(res.CT - prev.CT);
            const double dB = std::max({std::fabs(res.beta0 - prev.beta0), std::fabs(res.beta1c - prev.beta1c),
                                        std::fabs(res.beta1s - prev.beta1s)});
            if (dCT <= o.tolerance * std::max(std::fabs(res.CT), 1e-6) && dB <= o.tolerance) {
                res.converged = true;
                return res;
            }
        }
        prev = res;
        havePrev = true;
    }
    return res;
}

} // namespace

RotorTestResult runRotorTest(const ModelDesc& model, const RotorTestOptions& o) {
    const double numbers[] = {o.collective, o.cyclicSine, o.cyclicCosine, o.rotorSpeed, o.windSpeed, o.shaftAngle, o.height, o.dt, o.tolerance};
    for (double v : numbers)
        if (!std::isfinite(v)) throw UsageError("rotor test stand: every option must be finite");
    if (o.maxRevolutions < 1 || o.maxRevolutions > 100000) throw UsageError("rotor test stand: maxRevolutions must be in 1 .. 100000");
    // the whole aircraft is assembled once, so the stand accepts exactly the models a run accepts
    // (a reference of a component the stand leaves out, e.g. an airframe's rotor_wash, is resolved too)
    { const Simulation whole(model, SimulationOptions{}); }
    const RotorDesc* rotor = nullptr;
    for (const auto& r : model.rotors)
        if ((o.rotor.empty() && r.aero.enabled) || r.name == o.rotor) { rotor = &r; break; }
    if (!rotor && !o.rotor.empty())
        for (const auto& b : model.baileyRotors)
            if (b.name == o.rotor) return runBaileyStand(model, b, o);
    if (!rotor) throw UsageError(o.rotor.empty() ? "the model has no rotor with <aerodynamics>" : "unknown rotor '" + o.rotor + "'");
    if (!rotor->aero.enabled) throw UsageError("rotor '" + rotor->name + "' has no <aerodynamics>");

    ModelDesc stand = buildStand(model, rotor, o);
    checkModel(stand);
    const RotorDesc& r = stand.rotors.back();

    const int stepsPerRev = standStepsPerRevolution(model, r, o);
    SimulationOptions so;
    so.dt = 2 * kPi / r.speed / stepsPerRev;
    Simulation sim(stand, so);
    // from the equilibrium the revolutions are periodic at once in hover; the first comparison is then
    // revolutions 2 and 3 (a harmonic transient in edgewise flow shows as a change between them)
    const int firstTest = o.equilibriumStart && startAtEquilibrium(sim) ? 3 : 4;
    return flyUntilPeriodic(sim, r, stepsPerRev, firstTest, o);
}

} // namespace rotorsim
