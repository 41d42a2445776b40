// <drive mode="engines">: turboshaft engines, freewheels, gearing and the rotor-speed governor
// [NLR, Real-time helicopter simulation using the blade element method, 4.2.7;
// engine interface: Theophanides & Spira, An object-oriented framework for blade element rotor modelling and scalable flight mechanics simulation, 3.3.1]. Per engine (normalised Wf, Ng):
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
//              Wf_cmd = clamp(Kp e + Ki I + Kc max(0, theta0 - theta_ref), Wf_i, Wf_max) (Wf_max below; Kc: collective
//              anticipator, feed-forward of the rotor's collective pitch from the state);
//              ground idle: Wf_cmd = Wf_i; flight idle: the flight-idle fuel; a failed engine: no fuel,
//              no torque, Ng runs down.
// Air: the gas generator works in the corrected parameters of dimensional analysis [H. I. H.
// Saravanamuttoo, G. F. C. Rogers, H. Cohen, Gas Turbine Theory, 4th ed., Longman 1996, sec. 4.4
// (non-dimensional quantities: the performance of a given machine is a function of N/sqrt(T01),
// m sqrt(T01)/p01, p02/p01 ...) and ch. 8 (prediction of the off-design performance of simple gas
// turbines, the free-turbine engine, in those groups); the engine and governor it feeds follow
// G. D. Padfield, Helicopter Flight Dynamics, 2nd ed., Blackwell 2007, ch. 3 (powerplant and rotorspeed
// governor); power available falling with density and temperature, R. W. Prouty, Helicopter
// Performance, Stability, and Control, Krieger 1995 (engine power available)].
// delta = p/p0, theta = T/T0 at the engine inlet (the atmosphere component's air; ISA sea level
// p0 = 101325 Pa, T0 = 288.15 K; without an atmosphere component sea level), and the engine's map is
// written for the corrected variables, the ones above being their sea-level ISA values:
//   Ng_ss = sqrt(theta) ng_ss(Wf / (delta sqrt(theta)))                corrected fuel -> corrected speed
//   Q_s   = delta Q_r p(Ng / sqrt(theta))^2 max(0, 2 - w_t / (w_tr sqrt(theta)))  corrected torque Q/delta
//   Q_loss = delta k Q_r (w_t / (w_tr sqrt(theta)))^2
// so that the shaft power P = (Q - Q_loss) w_t is P = delta sqrt(theta) F(Ng/sqrt(theta), w_t/sqrt(theta)).
// Limits (the fuel control's upper fuel flow, per engine): the gas-generator speed Ng <= max_ng
// (topping), the corrected speed Ng/sqrt(theta) <= max_corrected_ng (the aerodynamic/temperature limit,
// reached at the rating point), and optionally the shaft power P <= max_power_sea_level delta sqrt(theta)
// (a corrected power limit at the current turbine speed). The fuel command is clamped to the fuel flow
// whose steady Ng is the lowest of these: Wf_max = delta sqrt(theta) wf_ss(Ng_c,lim), wf_ss the
// inverse of ng_ss. At constant corrected speed the maximum power follows P_max = P_max,0 delta sqrt(theta)
// (the classical lapse); where max_ng binds instead (hot day), the corrected speed and so the
// corrected power fall further. Not modelled: the time constants' change with the air (held at their
// sea-level values), inlet losses and ram recovery (the inlet is at the ambient p and T).
// With the defaults (max_ng = max_corrected_ng = 1, no power limit) sea-level ISA gives exactly the
// equations above with delta = theta = 1 and Wf_max = 1.
// Engines are numbered across the aircraft: engine[1], engine[2], ...
#include "components/StepCheck.h"
#include "model/XmlElem.h"
#include "rotorsim/plugin/Component.h"

#include <algorithm>
#include <cmath>

namespace rotorsim::components {

using namespace SimTK;
using plugin::BuiltPart;

namespace {

constexpr int kPerEngine = 4;
constexpr double kClutchSmoothing = 0.5; ///< [rad/s] at the turbine
constexpr double kStartFuel = 0.6;       ///< engines declared running start at this fuel flow; the governor trims it
constexpr double kP0 = 101325.0, kT0 = 288.15; ///< ISA sea level: the corrected parameters' reference

/// The inlet air as the corrected parameters need it.
struct AirRatio {
    double delta = 1, theta = 1, sqrtTheta = 1;
};

/// Steady corrected gas-generator speed for a corrected fuel flow, and its inverse.
double ngSteadyCorrected(const EngineDesc& e, double wfc) { return e.ngIdle + (1 - e.ngIdle) * (wfc - e.wfIdle) / (1 - e.wfIdle); }
double wfForCorrectedNg(const EngineDesc& e, double ngc) { return e.wfIdle + (1 - e.wfIdle) * ((ngc - e.ngIdle) / (1 - e.ngIdle)); }

double ngSteady(const EngineDesc& e, double wf, const AirRatio& a) {
    return a.sqrtTheta * ngSteadyCorrected(e, wf / (a.delta * a.sqrtTheta));
}

double staticTorque(double ratedTorque, const EngineDesc& e, double ng, double wt, const AirRatio& a) {
    const double p = std::max(0.0, ng / a.sqrtTheta - 0.5) / 0.5;
    return a.delta * ratedTorque * p * p * std::max(0.0, 2 - wt / (e.ratedTurbineSpeed * a.sqrtTheta));
}

double turbineLossTorque(double ratedTorque, const EngineDesc& e, double wt, const AirRatio& a) {
    const double n = wt / (e.ratedTurbineSpeed * a.sqrtTheta);
    return a.delta * e.turbineLoss * ratedTorque * n * n;
}

/// The corrected gas-generator speed the fuel control allows at turbine speed \p wt.
double correctedNgLimit(double ratedTorque, const EngineDesc& e, double wt, const AirRatio& a) {
    double ngc = std::min(e.maxNg / a.sqrtTheta, e.maxCorrectedNg);
    const double ntc = wt / (e.ratedTurbineSpeed * a.sqrtTheta);
    if (e.maxPowerSeaLevel > 0 && wt > 1e-6 && ntc < 2) {
        // Q_r [p^2 (2 - ntc) - k ntc^2] w_t <= P_max,0 sqrt(theta)  (both sides divided by delta)
        const double p2 = (e.maxPowerSeaLevel * a.sqrtTheta / (ratedTorque * wt) + e.turbineLoss * ntc * ntc) / (2 - ntc);
        ngc = std::min(ngc, 0.5 + 0.5 * std::sqrt(std::max(0.0, p2)));
    }
    return ngc;
}

/// Steady shaft power at a corrected gas-generator speed and turbine speed [W].
double steadyPower(double ratedTorque, const EngineDesc& e, double ngc, double wt, const AirRatio& a) {
    return (staticTorque(ratedTorque, e, ngc * a.sqrtTheta, wt, a) - turbineLossTorque(ratedTorque, e, wt, a)) * wt;
}

double clutchTorque(double c, double slip) {
    const double x = slip / kClutchSmoothing;
    const double sp = x > 30 ? x : std::log1p(std::exp(x)); // softplus, exact in double far from 0
    return c * kClutchSmoothing * sp;
}

class TurboshaftDrive : public plugin::ForceComponent, public HubCoupling {
public:
    explicit TurboshaftDrive(const RotorDesc& r) : ForceComponent("rotor/" + r.name), m_r(r), m_d(r.engines) {}

    struct Outputs {
        double wfCmd = 0, wf = 0, ng = 0, turbineSpeed = 0, turbineTorque = 0, clutchTorque = 0;
        double correctedNg = 0, ngLimit = 0, shaftPower = 0, powerAvailable = 0;
    };

    void build(plugin::BuildContext& ctx) override {
        m_matter = &ctx.updMatter();
        m_rotor = ctx.findRotor(m_r.name);
        m_model = &ctx.getModel();
        m_first = ctx.claimIndex("engine", static_cast<int>(m_d.engines.size()));
        std::vector<std::string> names;
        for (size_t k = 0; k < m_d.engines.size(); ++k)
            for (const char* v : {"wf", "ng", "torque_lag", "turbine_speed"}) names.push_back(enginePath(k) + "/" + v);
        names.push_back(getPath() + "/drive/governor_integral");
        m_z = ctx.addStates(*this, names);
        addForce(ctx);
    }
    void connect(plugin::BuildContext& ctx) override {
        m_pitch = ctx.findInterface<plugin::PitchControlled>(getPath());
        m_atm = ctx.findInterface<plugin::AtmosphereModel>("atmosphere");
    }
    void bindProperties(plugin::PropertyBinder& b) override;

    int iIntegral() const { return kPerEngine * static_cast<int>(m_d.engines.size()); }
    std::string enginePath(size_t k) const { return "engine[" + std::to_string(m_first + k + 1) + "]"; }

    double governorDemand(const State& s, const std::vector<double>& P, double omega, double integral) const {
        const double ref = m_speedRef.in(P);
        const double e = (ref - omega) / std::max(ref, 1e-9);
        double u = m_kp.in(P) * e + m_ki.in(P) * integral;
        const double kc = m_kc.in(P);
        if (kc > 0 && m_pitch) u += kc * std::max(0.0, m_pitch->calcControls(s).theta0 - m_thetaRef.in(P));
        return u;
    }
    AirRatio calcAirRatio(const State& s) const {
        AirRatio a;
        if (!m_atm) return a;
        const plugin::AirState air = m_atm->calcAir(s);
        a.delta = air.pressure / kP0;
        a.theta = air.temperature / kT0;
        a.sqrtTheta = std::sqrt(a.theta);
        return a;
    }
    /// The fuel control's upper fuel flow of engine k at turbine speed wt (at least the idle fuel).
    double wfMax(const std::vector<double>& P, int k, double wt, const AirRatio& a) const {
        const auto& en = m_d.engines[k];
        const double w = a.delta * a.sqrtTheta * wfForCorrectedNg(en, correctedNgLimit(m_ratedTorque[k].in(P), en, wt, a));
        return std::max(w, m_d.engines.front().wfIdle);
    }
    /// The highest upper fuel flow of the running engines: the governor's integral stops beyond it.
    double wfMaxAll(const std::vector<double>& P, const SimTK::Vector& z, const AirRatio& a) const {
        double w = -1e300;
        for (size_t k = 0; k < m_d.engines.size(); ++k)
            if (m_failed[k].in(P) == 0) w = std::max(w, wfMax(P, static_cast<int>(k), m_z.in(z, kPerEngine * static_cast<int>(k) + 3), a));
        return w > -1e300 ? w : wfMax(P, 0, m_z.in(z, 3), a);
    }
    double wfCommand(const State& s, const std::vector<double>& P, double omega, double integral, double wfUpper) const {
        const double wfIdle = m_d.engines.front().wfIdle;
        switch (static_cast<int>(std::lround(m_mode.in(P)))) {
        case 0: return wfIdle;
        case 1: return std::max(wfIdle, m_d.flightIdleWf);
        default: return std::clamp(governorDemand(s, P, omega, integral), wfIdle, wfUpper);
        }
    }

    Outputs calcEngine(const State& s, int k) const {
        const auto& P = m_mode.values(s);
        const auto& z = m_z.values(s);
        const auto& en = m_d.engines[k];
        const int i = kPerEngine * k;
        const double omega = m_rotor->hub.getU(*m_matter, s);
        const bool failed = m_failed[k].in(P) != 0;
        const AirRatio a = calcAirRatio(s);
        const double rated = m_ratedTorque[k].in(P);
        Outputs o;
        o.wf = m_z.in(z, i);
        o.ng = m_z.in(z, i + 1);
        o.turbineSpeed = m_z.in(z, i + 3);
        o.wfCmd = failed ? 0.0 : wfCommand(s, P, omega, m_z.in(z, iIntegral()), wfMax(P, k, o.turbineSpeed, a));
        const double qs = failed ? 0.0 : staticTorque(rated, en, o.ng, o.turbineSpeed, a);
        o.turbineTorque = m_z.in(z, i + 2) + (en.torqueLead / en.torqueLag) * (qs - m_z.in(z, i + 2));
        o.clutchTorque = clutchTorque(m_clutch[k].in(P), o.turbineSpeed - m_d.gearRatio * omega);
        o.correctedNg = o.ng / a.sqrtTheta;
        const double ngcLim = correctedNgLimit(rated, en, o.turbineSpeed, a);
        o.ngLimit = ngcLim * a.sqrtTheta;
        o.shaftPower = o.clutchTorque * o.turbineSpeed;
        o.powerAvailable = failed ? 0.0 : std::max(0.0, steadyPower(rated, en, ngcLim, o.turbineSpeed, a));
        return o;
    }
    /// Power available at the rotor shaft: the running engines' at their fuel limits, less the
    /// transmission loss and the accessory load [W].
    double calcPowerAvailable(const State& s) const {
        double p = 0;
        for (size_t k = 0; k < m_d.engines.size(); ++k) p += calcEngine(s, static_cast<int>(k)).powerAvailable;
        const double omega = m_rotor->hub.getU(*m_matter, s);
        return std::max(0.0, (1 - m_loss.get(s)) * p - m_accessory.get(s) * std::tanh(omega / 1.0) * omega);
    }

    // the torque through the freewheels only: what the hub needs at every evaluation
    double calcHubTorque(const State& s) const {
        const double omega = m_rotor->hub.getU(*m_matter, s);
        const auto& P = m_mode.values(s);
        const auto& z = m_z.values(s);
        double q = 0;
        for (size_t k = 0; k < m_d.engines.size(); ++k)
            q += clutchTorque(m_clutch[k].in(P), m_z.in(z, kPerEngine * static_cast<int>(k) + 3) - m_d.gearRatio * omega);
        return m_d.gearRatio * (1 - m_loss.in(P)) * q - m_accessory.in(P) * std::tanh(omega / 1.0);
    }

    void calcForce(const State& s, Vector_<SpatialVec>&, Vector& mobilityForces) const override {
        m_rotor->hub.applyTorque(*m_matter, s, calcHubTorque(s), mobilityForces);
    }

    /// d(turbine speed)/dt of engine k: J_t dw_t/dt = Q_t - Q_loss - Q_c.
    double turbineAcceleration(const std::vector<double>& P, const Vector& z, int k, double omega, const AirRatio& a) const {
        const auto& en = m_d.engines[static_cast<size_t>(k)];
        const int i = kPerEngine * k;
        const bool failed = m_failed[static_cast<size_t>(k)].in(P) != 0;
        const double ng = m_z.in(z, i + 1), x = m_z.in(z, i + 2), wt = m_z.in(z, i + 3);
        const double rated = m_ratedTorque[static_cast<size_t>(k)].in(P);
        const double ngc = std::max(ng, 0.2);
        const double T2 = en.torqueLag / ngc, T1 = en.torqueLead / ngc;
        const double qs = failed ? 0.0 : staticTorque(rated, en, ng, wt, a);
        const double qt = x + (T1 / T2) * (qs - x);
        const double qc = clutchTorque(m_clutch[static_cast<size_t>(k)].in(P), wt - m_d.gearRatio * omega); // the torque the hub receives
        const double ql = turbineLossTorque(rated, en, wt, a);
        return (qt - ql - qc) / en.turbineInertia;
    }

    void calcStateDerivatives(const State& s, Vector& zdot) const override {
        const auto& P = m_mode.values(s);
        const auto& z = m_z.values(s);
        const double omega = m_rotor->hub.getU(*m_matter, s);
        const double ref = m_speedRef.in(P);
        const double e = (ref - omega) / std::max(ref, 1e-9);
        const double integral = m_z.in(z, iIntegral());
        const double unclamped = governorDemand(s, P, omega, integral);
        const double wfIdle = m_d.engines.front().wfIdle;
        const AirRatio a = calcAirRatio(s);
        // integrate unless saturated and the error pushes further into the limit
        const bool sat = (unclamped >= wfMaxAll(P, z, a) && e > 0) || (unclamped <= wfIdle && e < 0);
        plugin::StateBlock::at(zdot, m_z, iIntegral()) = std::lround(m_mode.in(P)) == 2 && !sat ? e : 0.0;
        for (size_t k = 0; k < m_d.engines.size(); ++k) {
            const auto& en = m_d.engines[k];
            const int i = kPerEngine * static_cast<int>(k);
            const bool failed = m_failed[k].in(P) != 0;
            const double wf = m_z.in(z, i), ng = m_z.in(z, i + 1), x = m_z.in(z, i + 2), wt = m_z.in(z, i + 3);
            const double rated = m_ratedTorque[k].in(P);
            const double cmd = failed ? 0.0 : wfCommand(s, P, omega, integral, wfMax(P, static_cast<int>(k), wt, a));
            const double ngc = std::max(ng, 0.2);
            const double T2 = en.torqueLag / ngc;
            const double qs = failed ? 0.0 : staticTorque(rated, en, ng, wt, a);
            const double ngTarget = failed ? 0.0 : ngSteady(en, wf, a);
            plugin::StateBlock::at(zdot, m_z, i) = (cmd - wf) / en.fuelLag;
            plugin::StateBlock::at(zdot, m_z, i + 1) = (ngTarget - ng) / (en.ggTimeConstant / ngc);
            plugin::StateBlock::at(zdot, m_z, i + 2) = (qs - x) / T2;
            plugin::StateBlock::at(zdot, m_z, i + 3) = turbineAcceleration(P, z, static_cast<int>(k), omega, a);
        }
    }

    // multi-rate: fuel control, gas generator, torque lag and governor slow; the power turbines,
    // coupled to the rotor through the freewheels (a stiff coupling), at the model's step
    const char* getSlowGroup() const override { return "engines"; }
    std::vector<int> getFastStateIndices() const override {
        std::vector<int> fast;
        for (size_t k = 0; k < m_d.engines.size(); ++k) fast.push_back(m_z.start() + kPerEngine * static_cast<int>(k) + 3);
        return fast;
    }
    void calcFastStateDerivatives(const State& s, Vector& zdot) const override {
        const auto& P = m_mode.values(s);
        const auto& z = m_z.values(s);
        const double omega = m_rotor->hub.getU(*m_matter, s);
        const AirRatio a = calcAirRatio(s);
        for (size_t k = 0; k < m_d.engines.size(); ++k)
            plugin::StateBlock::at(zdot, m_z, kPerEngine * static_cast<int>(k) + 3) = turbineAcceleration(P, z, static_cast<int>(k), omega, a);
    }
    /// The fuel lag, the gas generator's tau_g100 / Ng and the torque lag T2 at Ng (Ng at least 0.2 as in
    /// the equations, and at least 1: the time constants at the highest rated speed).
    double getSlowTimeConstant(const State& s) const override {
        const auto& z = m_z.values(s);
        double tau = HUGE_VAL;
        for (size_t k = 0; k < m_d.engines.size(); ++k) {
            const auto& en = m_d.engines[k];
            const double ngc = std::max({m_z.in(z, kPerEngine * static_cast<int>(k) + 1), 0.2, en.maxNg});
            tau = std::min({tau, en.fuelLag, en.ggTimeConstant / ngc, en.torqueLag / ngc});
        }
        return tau;
    }

    void initializeState(State& s) const override {
        if (!m_d.startRunning) return;
        const double omega = m_rotor->hub.getU(*m_matter, s);
        const AirRatio a = calcAirRatio(s);
        for (size_t k = 0; k < m_d.engines.size(); ++k) {
            const auto& en = m_d.engines[k];
            const int i = kPerEngine * static_cast<int>(k);
            m_z.set(s, i, kStartFuel);
            m_z.set(s, i + 1, ngSteady(en, kStartFuel, a));
            m_z.set(s, i + 3, m_d.gearRatio * omega);
            m_z.set(s, i + 2, staticTorque(en.ratedTorque, en, ngSteady(en, kStartFuel, a), m_d.gearRatio * omega, a));
        }
        m_z.set(s, iIntegral(), kStartFuel / std::max(m_d.governorKi, 1e-9));
    }

    void checkStep(double dt, const State& s, std::vector<std::string>& w) const override {
        if (m_model->findPart(m_r.hubPart)->joint.type != JointType::Pin) return;
        const double J = hubAxisInertia(*m_model, m_r.hubPart);
        const double G = m_d.gearRatio;
        const auto& P = m_mode.values(s);
        double rate = 0, turb = 0;
        for (size_t k = 0; k < m_d.engines.size(); ++k) {
            const double c = m_clutch[k].in(P);
            rate += c * G * G / J;
            turb = std::max(turb, c / std::max(m_d.engines[k].turbineInertia, 1e-9));
        }
        couplingWarning(m_r.name, "the engine freewheels (clutch damping)", rate + turb, J, dt, w);
    }

private:
    RotorDesc m_r;
    EngineSystemDesc m_d;
    int m_first = 0; ///< index of its first engine across the aircraft (engine[m_first + 1])
    const ModelDesc* m_model = nullptr;
    const SimbodyMatterSubsystem* m_matter = nullptr;
    const plugin::RotorStructure* m_rotor = nullptr;
    const plugin::PitchControlled* m_pitch = nullptr;
    const plugin::AtmosphereModel* m_atm = nullptr;
    plugin::StateBlock m_z;
    plugin::ParamRef m_mode, m_speedRef, m_kp, m_ki, m_kc, m_thetaRef, m_loss, m_accessory;
    std::vector<plugin::ParamRef> m_ratedTorque, m_clutch, m_failed;
};

void TurboshaftDrive::bindProperties(plugin::PropertyBinder& b) {
    const std::string& n = m_r.name;
    plugin::PropertyBinder db = b.child("drive");
    m_mode = db.input("engine_mode", "", "engine control: 0 ground idle, 1 flight idle, 2 flight (governed)", static_cast<int>(m_d.mode), 0, 2);
    m_speedRef = db.input("speed_ref", "rad/s", "governor rotor-speed reference", m_r.speed, 0, 1e5);
    m_kp = db.parameter("governor_kp", "", "governor proportional gain on the normalised speed error", m_d.governorKp, 0, 1e6);
    m_ki = db.parameter("governor_ki", "1/s", "governor integral gain", m_d.governorKi, 0, 1e6);
    m_kc = db.parameter("governor_collective_gain", "1/rad", "collective anticipator gain", m_d.governorCollectiveGain, 0, 1e6);
    m_thetaRef = db.parameter("governor_collective_reference", "rad", "collective above which the anticipator acts",
                              m_d.governorCollectiveReference, -1.6, 1.6);
    m_loss = db.parameter("loss", "", "transmission loss, fraction of the transmitted torque", m_d.lossFraction, 0, 0.999);
    m_accessory = db.parameter("accessory_torque", "N*m", "accessory load at the rotor shaft", m_d.accessoryTorque, 0, 1e9);
    b.alias(n + ".engine_mode", "drive/engine_mode");
    b.alias(n + ".speed_ref", "drive/speed_ref_rad_s");
    b.output("drive_torque", "N*m", "torque the drive train puts on the hub", [this](const State& s) { return calcHubTorque(s); });
    b.alias(n + "_drive_torque_N_m", "drive_torque_N_m");
    db.output("power_available", "W", "power available at the rotor shaft: the running engines' at their fuel limits (at the current "
              "air and turbine speeds) less the transmission loss and the accessory load",
              [this](const State& s) { return calcPowerAvailable(s); }, {false});
    for (size_t k = 0; k < m_d.engines.size(); ++k) {
        const auto& en = m_d.engines[k];
        plugin::PropertyBinder eb = b.at(enginePath(k));
        const int ki = static_cast<int>(k);
        m_ratedTorque.push_back(eb.parameter("rated_torque", "N*m", "turbine torque at Ng = 1 and rated turbine speed (" + en.name + ")",
                                             en.ratedTorque, 1e-9, 1e9));
        m_clutch.push_back(eb.parameter("clutch_damping", "N*m*s/rad", "freewheel coupling", en.clutchDamping, 1e-9, 1e9));
        m_failed.push_back(eb.inputSwitch("failed", "engine failure: fuel cut, no torque, the gas generator runs down", false));
        auto out = [&](const char* name, const char* unit, const char* what, double Outputs::*f, const char* old) {
            eb.output(name, unit, what, [this, ki, f](const State& s) { return calcEngine(s, ki).*f; });
            eb.at("").alias(n + "_" + en.name + old, eb.fullName(name, unit));
        };
        out("wf", "", "fuel flow, 1 at 100 %", &Outputs::wf, "_wf_1");
        out("wf_command", "", "commanded fuel flow", &Outputs::wfCmd, "_wf_command_1");
        out("ng", "", "gas generator speed, 1 at 100 %", &Outputs::ng, "_ng_1");
        out("turbine", "rad/s", "power turbine speed", &Outputs::turbineSpeed, "_turbine_rad_s");
        out("turbine_torque", "N*m", "power turbine torque", &Outputs::turbineTorque, "_turbine_torque_N_m");
        out("clutch_torque", "N*m", "torque through the freewheel", &Outputs::clutchTorque, "_clutch_torque_N_m");
        auto outNew = [&](const char* name, const char* unit, const char* what, double Outputs::*f) {
            eb.output(name, unit, what, [this, ki, f](const State& s) { return calcEngine(s, ki).*f; }, {false});
        };
        outNew("corrected_ng", "", "corrected gas-generator speed Ng / sqrt(theta), theta = T/T0 at the inlet", &Outputs::correctedNg);
        outNew("ng_limit", "", "gas-generator speed the fuel control allows in the current air (max_ng, max_corrected_ng, "
               "max_power_sea_level)", &Outputs::ngLimit);
        outNew("shaft_power", "W", "power through the freewheel (clutch torque x turbine speed)", &Outputs::shaftPower);
        outNew("power_available", "W", "steady shaft power at the fuel limit, at the current air and turbine speed (0 when failed)",
               &Outputs::powerAvailable);
    }
}

void instantiate(const ModelDesc&, const RotorDesc& r, plugin::ComponentList& out) { out.push_back(std::make_unique<TurboshaftDrive>(r)); }

void read(xml::Elem& d, plugin::ReadContext& ctx) {
    ctx.rotor->drive.mode = DriveMode::Engines;
    xml::readEngines(d, ctx.rotor->engines);
    ctx.rotor->drive.startsAtRest = !ctx.rotor->engines.startRunning;
}

} // namespace

plugin::ComponentKind turboshaftDriveKind() {
    plugin::ComponentKind k;
    k.scope = plugin::Scope::Drive;
    k.tag = "engines";
    k.summary = "turboshaft engines through freewheels and a gearbox, with a PI rotor-speed governor and collective anticipator";
    k.snippet = R"(<drive mode="engines" engine_start="running">
  <gear_ratio value="11.5"/>
  <engine name="e1">
    <rated_torque value="240" unit="N*m"/>
    <rated_turbine_speed value="6000" unit="rpm"/>
    <turbine_inertia value="0.2" unit="kg*m^2"/>
    <clutch_damping value="20" unit="N*m*s/rad"/>
  </engine>
</drive>)";
    k.settings = {
        {"@engine_mode", "", "flight", "ground_idle, flight_idle, flight",
         "initial engine control (input rotor/NAME/drive/engine_mode: 0, 1, 2): idle fuel, flight-idle fuel, or governed"},
        {"@engine_start", "", "stopped", "stopped, running", "stopped: engines and rotor at rest; running: at speed, the governor trimming the fuel"},
        {"gear_ratio", "", "required", "> 0", "power-turbine speed / rotor speed"},
        {"loss", "", "0", "[0, 1)", "transmission loss, fraction of the transmitted torque"},
        {"accessory_torque", "N*m", "0", ">= 0", "accessory load at the rotor shaft"},
        {"governor_kp", "", "5", ">= 0", "governor proportional gain: fuel flow per normalised speed error (speed_ref - speed) / speed_ref"},
        {"governor_ki", "1/s", "2", ">= 0", "governor integral gain"},
        {"governor_collective_gain", "1/rad", "0", ">= 0", "collective anticipator: fuel + K (theta0 - theta_ref) above theta_ref"},
        {"governor_collective_reference", "rad", "0", "any", "theta_ref of the anticipator"},
        {"flight_idle_fuel", "", "0.3", "(0, 1]", "fuel flow at flight idle (1 at 100 %)"},
        {"engine", "", "at least one", "", "one turboshaft, numbered across the aircraft: properties engine[1]/..., engine[2]/..."},
        {"engine/@name", "", "required", "unique in the drive", "its name (old channel names NAME_ENGINE_...)"},
        {"engine/rated_torque", "N*m", "required", "> 0", "turbine torque at Ng = 1 and rated turbine speed"},
        {"engine/rated_turbine_speed", "rad/s", "required", "> 0", "rated power-turbine speed"},
        {"engine/turbine_inertia", "kg*m^2", "required", "> 0", "power-turbine inertia (its own speed state behind the freewheel)"},
        {"engine/clutch_damping", "N*m*s/rad", "required", "> 0", "freewheel coupling: torque c max(0, turbine speed - gear_ratio x rotor speed), smoothed"},
        {"engine/ng_idle", "", "0.6", "(0, 1)", "gas-generator speed at idle fuel"},
        {"engine/wf_idle", "", "0.15", "(0, 1)", "idle fuel flow"},
        {"engine/fuel_lag", "s", "0.05", "> 0", "fuel-flow time constant"},
        {"engine/gas_generator_time_constant", "s", "0.6", "> 0", "gas-generator time constant at 100 % Ng (divided by max(Ng, 0.2))"},
        {"engine/torque_lead", "s", "0.2", ">= 0", "lead T1 of the torque response (1 + T1 s)/(1 + T2 s) at 100 % Ng"},
        {"engine/torque_lag", "s", "0.4", "> 0", "lag T2 of the torque response at 100 % Ng"},
        {"engine/turbine_loss", "", "0.03", ">= 0", "windage and bearing loss at rated turbine speed, fraction of the rated torque"},
        {"engine/max_ng", "", "1", "(ng_idle, 2]", "gas-generator speed limit (topping), 1 at 100 %: the fuel control holds Ng below it"},
        {"engine/max_corrected_ng", "", "1", "(ng_idle, 2]",
         "corrected gas-generator speed limit Ng / sqrt(theta) (theta = T/288.15 K at the inlet): the aerodynamic/temperature "
         "limit; at constant corrected speed the maximum power lapses as delta sqrt(theta) (delta = p/101325 Pa)"},
        {"engine/max_power_sea_level", "W", "0 (none)", ">= 0",
         "corrected shaft-power limit: P <= max_power_sea_level delta sqrt(theta), held by the fuel control at the current turbine speed"},
    };
    k.read = read;
    k.instantiateForRotor = instantiate;
    return k;
}

} // namespace rotorsim::components
