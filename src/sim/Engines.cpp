// Turboshaft engines, freewheels, gearing and governor [seed 001 4.2.7;
// seed 000 3.3.1 engine interface]. Equations per engine (normalised Wf, Ng):
//   fuel:      tau_f dWf/dt = Wf_cmd - Wf
//   gas gen.:  tau_g(Ng) dNg/dt = Ng_ss(Wf) - Ng,  Ng_ss = Ng_i + (1 - Ng_i)(Wf - Wf_i)/(1 - Wf_i),
//              tau_g(Ng) = tau_g100 / max(Ng, 0.2)
//   torque:    Q_s = Q_r p(Ng) max(0, 2 - w_t / w_tr),  p = (max(0, Ng - 0.5) / 0.5)^2
//              lead-lag (1 + T1 s)/(1 + T2 s), T1, T2 ~ 1/Ng:  dx/dt = (Q_s - x)/T2,  Q_t = x + (T1/T2)(Q_s - x)
//   turbine:   J_t dw_t/dt = Q_t - Q_loss - Q_c,  Q_loss = k Q_r (w_t / w_tr)^2 (windage, bearings),
//              freewheel Q_c = c eps ln(1 + exp((w_t - G W)/eps)), a smooth max(0, c (w_t - G W)), eps = 0.5 rad/s:
//              a hard one-sided switch chatters between integrator stages (stiff coupling), the smooth one
//              does not; it still disengages on rotor overspeed (exactly 0 beyond ~40 eps)
//   hub:       Q_hub = G (1 - loss) sum Q_c - Q_acc tanh(W / 1 rad/s)
//   governor (flight mode): e = (W_ref - W)/W_ref, dI/dt = e (held while the command is saturated),
//              Wf_cmd = clamp(Kp e + Ki I + Kc max(0, theta0 - theta_ref), Wf_i, 1) (Kc: collective
//              anticipator, feed-forward of the rotor's collective pitch from the state);
//              ground idle: Wf_cmd = Wf_i; flight idle: the flight-idle fuel.
#include "sim/Engines.h"

#include "sim/StateSubsystem.h"

#include <algorithm>
#include <cmath>

namespace rotorsim {

using namespace SimTK;

namespace {

constexpr int kPerEngine = 4;

double ngSteady(const EngineDesc& e, double wf) {
    return e.ngIdle + (1 - e.ngIdle) * (wf - e.wfIdle) / (1 - e.wfIdle);
}

double staticTorque(const EngineDesc& e, double ng, double wt) {
    const double p = std::max(0.0, ng - 0.5) / 0.5;
    return e.ratedTorque * p * p * std::max(0.0, 2 - wt / e.ratedTurbineSpeed);
}

constexpr double kClutchSmoothing = 0.5; // [rad/s] at the turbine

double clutchTorque(const EngineDesc& e, double slip) {
    const double x = slip / kClutchSmoothing;
    const double sp = x > 30 ? x : std::log1p(std::exp(x)); // softplus, exact in double far from 0
    return e.clutchDamping * kClutchSmoothing * sp;
}

/// The governor's unclamped fuel demand: PI on the speed error plus the collective anticipator.
double governorDemand(const Assembly& a, const RotorRuntime& r, const State& s, double omega, double integral) {
    const auto& d = r.engines->desc;
    const double e = (r.speedRef - omega) / std::max(r.speedRef, 1e-9);
    double u = d.governorKp * e + d.governorKi * integral;
    if (d.governorCollectiveGain > 0)
        u += d.governorCollectiveGain * std::max(0.0, calcControlsAt(a, r, s).theta0 - d.governorCollectiveReference);
    return u;
}

double wfCommand(const Assembly& a, const RotorRuntime& r, const State& s, double omega, double integral) {
    const auto& d = r.engines->desc;
    const double wfIdle = d.engines.front().wfIdle;
    switch (static_cast<int>(std::lround(r.engineMode))) {
    case 0: return wfIdle;
    case 1: return std::max(wfIdle, d.flightIdleWf);
    default: return std::clamp(governorDemand(a, r, s, omega, integral), wfIdle, 1.0);
    }
}

// Derivatives of every engine state and governor integral.
void calcEngineRates(const Assembly& a, const State& s, const Vector& z, Vector& zdot) {
    for (const auto& r : a.rotors) {
        if (!r.engines) continue;
        const auto& es = *r.engines;
        const double omega = r.hub.getU(a.matter, s);
        const int iI = es.zStart + kPerEngine * static_cast<int>(es.desc.engines.size());
        const double e = (r.speedRef - omega) / std::max(r.speedRef, 1e-9);
        const double unclamped = governorDemand(a, r, s, omega, z[iI]);
        const double wfIdle = es.desc.engines.front().wfIdle;
        // integrate unless saturated and the error pushes further into the limit
        const bool sat = (unclamped >= 1.0 && e > 0) || (unclamped <= wfIdle && e < 0);
        zdot[iI] = std::lround(r.engineMode) == 2 && !sat ? e : 0.0;
        for (size_t k = 0; k < es.desc.engines.size(); ++k) {
            const auto& en = es.desc.engines[k];
            const int i = es.zStart + kPerEngine * static_cast<int>(k);
            const double wf = z[i], ng = z[i + 1], x = z[i + 2], wt = z[i + 3];
            const double cmd = wfCommand(a, r, s, omega, z[iI]);
            const double ngc = std::max(ng, 0.2);
            const double T2 = en.torqueLag / ngc, T1 = en.torqueLead / ngc;
            const double qs = staticTorque(en, ng, wt);
            const double qt = x + (T1 / T2) * (qs - x);
            const double qc = clutchTorque(en, wt - es.desc.gearRatio * omega); // the torque the hub receives
            zdot[i] = (cmd - wf) / en.fuelLag;
            zdot[i + 1] = (ngSteady(en, wf) - ng) / (en.ggTimeConstant / ngc);
            zdot[i + 2] = (qs - x) / T2;
            const double ql = en.turbineLoss * en.ratedTorque * (wt / en.ratedTurbineSpeed) * (wt / en.ratedTurbineSpeed);
            zdot[i + 3] = (qt - ql - qc) / en.turbineInertia;
        }
    }
}

class EngineHubForce : public Force::Custom::Implementation {
public:
    explicit EngineHubForce(const Assembly* a) : m_a(a) {}
    void calcForce(const State& s, Vector_<SpatialVec>&, Vector_<SimTK::Vec3>&, Vector& mobilityForces) const override {
        for (const auto& r : m_a->rotors) {
            if (!r.engines) continue;
            const double q = calcEngineHubTorque(*m_a, r, s);
            r.engines->lastHubTorque = q;
            r.lastDriveTorque = q;
            r.hub.applyTorque(m_a->matter, s, q, mobilityForces);
        }
    }
    Real calcPotentialEnergy(const State&) const override { return 0; }

private:
    const Assembly* m_a;
};

} // namespace

EngineOutputs calcEngine(const Assembly& a, const RotorRuntime& r, int k, const State& s) {
    const auto& es = *r.engines;
    const auto& en = es.desc.engines[k];
    const Vector& z = s.getZ(a.engineSubsystem);
    const int i = es.zStart + kPerEngine * k;
    const int iI = es.zStart + kPerEngine * static_cast<int>(es.desc.engines.size());
    const double omega = r.hub.getU(a.matter, s);
    EngineOutputs o;
    o.wfCmd = wfCommand(a, r, s, omega, z[iI]);
    o.wf = z[i];
    o.ng = z[i + 1];
    o.turbineSpeed = z[i + 3];
    const double qs = staticTorque(en, o.ng, o.turbineSpeed);
    o.turbineTorque = z[i + 2] + (en.torqueLead / en.torqueLag) * (qs - z[i + 2]);
    o.clutchTorque = clutchTorque(en, o.turbineSpeed - es.desc.gearRatio * omega);
    return o;
}

double calcEngineHubTorque(const Assembly& a, const RotorRuntime& r, const State& s) {
    const auto& es = *r.engines;
    double q = 0;
    for (size_t k = 0; k < es.desc.engines.size(); ++k) q += calcEngine(a, r, static_cast<int>(k), s).clutchTorque;
    const double omega = r.hub.getU(a.matter, s);
    return es.desc.gearRatio * (1 - es.desc.lossFraction) * q - es.desc.accessoryTorque * std::tanh(omega / 1.0);
}

void initEngineStates(const Assembly& a, State& s) {
    for (const auto& r : a.rotors) {
        if (!r.engines || !r.engines->desc.startRunning) continue;
        const auto& es = *r.engines;
        Vector& z = s.updZ(a.engineSubsystem);
        const double omega = r.hub.getU(a.matter, s);
        const double wf = 0.6; // a mid-power guess; the governor trims it
        for (size_t k = 0; k < es.desc.engines.size(); ++k) {
            const auto& en = es.desc.engines[k];
            const int i = es.zStart + kPerEngine * static_cast<int>(k);
            z[i] = wf;
            z[i + 1] = ngSteady(en, wf);
            z[i + 3] = es.desc.gearRatio * omega;
            z[i + 2] = staticTorque(en, z[i + 1], z[i + 3]);
        }
        z[es.zStart + kPerEngine * static_cast<int>(es.desc.engines.size())] = wf / std::max(es.desc.governorKi, 1e-9);
    }
}

void addEngines(Assembly& a) {
    int n = 0;
    for (auto& r : a.rotors) {
        if (r.desc.drive.mode != DriveMode::Engines) continue;
        auto es = std::make_shared<EngineSystemRuntime>();
        es->desc = r.desc.engines;
        es->zStart = n;
        es->nStates = kPerEngine * static_cast<int>(es->desc.engines.size()) + 1;
        n += es->nStates;
        for (const auto& en : es->desc.engines)
            for (const char* v : {".wf", ".ng", ".torque_lag", ".turbine_speed"}) a.zNames.push_back(r.desc.name + "." + en.name + v);
        a.zNames.push_back(r.desc.name + ".governor_integral");
        r.engines = es;
        r.engineMode = es->desc.mode;
    }
    if (n == 0) return;
    const Assembly* ap = &a;
    StateSubsystem sub(a.system, "rotorsim engines",
                       {[n] { return n; }, nullptr,
                        [ap](const State& s, const Vector& z, Vector& zdot) { calcEngineRates(*ap, s, z, zdot); }});
    a.engineSubsystem = sub.getMySubsystemIndex();
    Force::Custom(a.forces, new EngineHubForce(&a));
}

} // namespace rotorsim
