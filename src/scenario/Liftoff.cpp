// The lift-off scenario's pilot (rotorsim/Scenario.h). Uses only the public
// Simulation API: it reads channels and moves the pilot controls and FCS
// switches every pilotInterval, like a digital autopilot outer loop.
#include "rotorsim/Error.h"
#include "rotorsim/Math.h"
#include "rotorsim/Scenario.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace rotorsim {

namespace {
constexpr double kDeg = kDegToRad;
/// The figure of merit the power check assumes: 0.7, the low end of what full-scale rotors reach in
/// hover (0.7 to 0.8) [Leishman, Principles of Helicopter Aerodynamics, 2nd ed. 2006, ch. 2, figure of merit].
constexpr double kAssumedFigureOfMerit = 0.7;

double wrapPi(double a) { return std::remainder(a, 2 * kPi); }

/// The scenario's pilot: reads properties and moves the pilot's controls every pilot interval.
class LiftoffPilot {
public:
    LiftoffPilot(Simulation& sim, const ScenarioProgress& p)
        : m_sim(sim), m_m(sim.getModel()), m_d(m_m.liftoff), m_dt(m_d.pilotInterval), m_progress(p) {}
    LiftoffResult run();

private:
    double get(const std::string& n) const { return m_sim.getProperty(n); }
    void set(const std::string& n, double v) { m_sim.setProperty(n, v); }
    double height() const { return get("fuselage/height_m"); }
    double climb() const { return -get("fuselage/vd_m_s"); }
    double phi() const { return get("fuselage/phi_deg") * kDeg; }
    double theta() const { return get("fuselage/theta_deg") * kDeg; }
    double psi() const { return get("fuselage/psi_deg") * kDeg; }
    double omega() const { return get("rotor/" + m_main + "/omega_rad_s"); }
    void fly() {
        m_sim.advanceTo(m_sim.getTime() + m_dt);
        if (m_progress && m_sim.getTime() >= m_nextReport) {
            m_progress(m_phase, m_sim.getTime(), m_phaseEnd);
            m_nextReport = m_sim.getTime() + 1.0;
        }
    }
    void phase(const char* name, double end = std::numeric_limits<double>::quiet_NaN()) {
        m_phase = name;
        m_phaseEnd = end;
    }
    [[noreturn]] void fail(const std::string& why) const { throw UsageError(m_m.sourceFile + ": lift-off scenario: " + why); }

    void checkModel();
    void runUp();
    void raiseCollective();
    void climbAndHover();
    void holdHeightAndPosition(double href, double vref);
    void sampleWindow();
    void summarize();

    Simulation& m_sim;
    const ModelDesc& m_m;
    const LiftoffDesc& m_d;
    const double m_dt;
    std::string m_main, m_tail, m_modeCtl;
    LiftoffResult m_res;
    double m_col = 0, m_lat = 0, m_lon = 0, m_ped = 0;
    double m_phiRef = 0, m_thetaRef = 0, m_psiRef = 0, m_thetaRest = 0;
    double m_colInt = 0, m_phiTrim = 0, m_thetaTrim = 0;
    std::vector<double> m_phis, m_thetas, m_psis;
    ScenarioProgress m_progress;
    std::string m_phase = "run-up";
    double m_phaseEnd = std::numeric_limits<double>::quiet_NaN(), m_nextReport = 0;
    double m_sumT = 0, m_sumP = 0, m_sumCT = 0, m_sumW = 0, m_sumTt = 0, m_sumPt = 0;
    long m_n = 0;
};

void LiftoffPilot::checkModel() {
    // every pilot action advances the simulation by at least one step (a shorter interval takes none)
    if (m_dt < m_sim.getStepSize())
        throw ModelError(m_m.sourceFile, m_d.sourceLine, "liftoff",
                         "pilot_interval (" + std::to_string(m_dt) + " s) is shorter than the step (" + std::to_string(m_sim.getStepSize()) + " s)");
    const FlightControlsDesc& f = m_m.flightControls;
    if (!f.enabled) throw UsageError(m_m.sourceFile + ": the lift-off scenario needs <flight_controls>");
    if (f.kphi <= 0 || f.ktheta <= 0 || f.kpsi <= 0)
        throw UsageError(m_m.sourceFile + ": the lift-off scenario needs attitude- and heading-hold gains "
                                          "(<flight_controls><sas kphi=.. ktheta=.. kpsi=..>)");
    m_main = f.rotor;
    m_tail = f.tailRotor;
    m_modeCtl = "rotor/" + m_main + "/drive/engine_mode";
    if (!m_sim.hasProperty(m_modeCtl))
        throw UsageError(m_m.sourceFile + ": the lift-off scenario needs rotor '" + m_main + "' driven by engines (a drive with " + m_modeCtl + ")");
}

// 1. engines start: ground idle, then flight; wait for the governor
void LiftoffPilot::runUp() {
    const double omegaRef = get("rotor/" + m_main + "/drive/speed_ref_rad_s");
    set("fcs/collective", 0);
    set("fcs/attitude_hold", 0);
    set("fcs/heading_hold", 0);
    const double t0 = m_sim.getTime();
    set(m_modeCtl, 0);
    while (m_sim.getTime() < t0 + m_d.groundIdleTime - 0.5 * m_dt) fly();
    set(m_modeCtl, 2);
    double inBand = 0;
    while (inBand < m_d.speedSettleTime) {
        if (m_sim.getTime() > t0 + m_d.maxRunupTime)
            fail("rotor '" + m_main + "' not governed within " + std::to_string(m_d.maxRunupTime) + " s (omega " +
                 std::to_string(omega()) + " rad/s, reference " + std::to_string(omegaRef) + " rad/s)");
        fly();
        inBand = std::abs(omega() / omegaRef - 1) < m_d.speedTolerance ? inBand + m_dt : 0;
    }
    m_res.governedTime = m_sim.getTime();
}

// 2. collective up until the aircraft leaves the ground; the holds keep the rest attitude
void LiftoffPilot::raiseCollective() {
    const double h0 = height();
    m_thetaRest = theta();
    m_phiRef = phi();
    m_thetaRef = m_thetaRest;
    m_psiRef = psi();
    set("fcs/phi_ref_rad", m_phiRef);
    set("fcs/theta_ref_rad", m_thetaRef);
    set("fcs/psi_ref_rad", m_psiRef);
    set("fcs/attitude_hold", 1);
    set("fcs/heading_hold", 1);
    m_lat = get("fcs/lateral");
    m_lon = get("fcs/longitudinal");
    m_ped = get("fcs/pedal");
    double atFull = 0; // time spent at full collective
    while (height() < h0 + m_d.liftoffRise) {
        atFull = m_col >= 1 ? atFull + m_dt : 0;
        if (atFull > 5)
            fail("no lift-off after 5 s at full collective (main thrust " + std::to_string(get("rotor/" + m_main + "/thrust_N")) +
                 " N, weight " + std::to_string(m_res.weight) + " N)");
        m_col = std::min(1.0, m_col + m_d.collectiveRate * m_dt);
        set("fcs/collective", m_col);
        fly();
    }
    m_res.liftoffTime = m_sim.getTime();
    m_res.liftoffCollective = m_col;
}

// The pilot's outer loops for one interval: height hold on the collective, translational-rate
// hold on the attitude references, trim follow-up on stick and pedals.
void LiftoffPilot::holdHeightAndPosition(double href, double vref) {
    const auto& d = m_d;
    const double eh = href - height();
    m_colInt += d.kHeightIntegral * eh * m_dt;
    m_col = std::clamp(m_colInt + d.kHeight * eh + d.kClimbRate * (vref - climb()), 0.0, 1.0);
    m_colInt = std::clamp(m_colInt, 0.0, 1.0);
    // ground speed in heading axes: u forward, v to the right
    const double ps = psi(), vn = get("fuselage/vn_m_s"), ve = get("fuselage/ve_m_s");
    const double u = vn * std::cos(ps) + ve * std::sin(ps), v = -vn * std::sin(ps) + ve * std::cos(ps);
    const double lim = d.attitudeRefLimit;
    m_thetaTrim = std::clamp(m_thetaTrim + d.kVelocityIntegral * u * m_dt, m_thetaRest - lim, m_thetaRest + lim);
    m_phiTrim = std::clamp(m_phiTrim - d.kVelocityIntegral * v * m_dt, -lim, lim);
    m_thetaRef = std::clamp(m_thetaTrim + d.kVelocity * u, m_thetaRest - lim, m_thetaRest + lim);
    m_phiRef = std::clamp(m_phiTrim - d.kVelocity * v, -lim, lim);
    // trim follow-up: the stick moves to take over what the holds' proportional paths carry
    m_lon = std::clamp(m_lon - d.kTrimAttitude * (theta() - m_thetaRef) * m_dt, -1.0, 1.0);
    m_lat = std::clamp(m_lat - d.kTrimAttitude * (phi() - m_phiRef) * m_dt, -1.0, 1.0);
    m_ped = std::clamp(m_ped + d.kTrimHeading * wrapPi(ps - m_psiRef) * m_dt, -1.0, 1.0);
    set("fcs/collective", m_col);
    set("fcs/longitudinal", m_lon);
    set("fcs/lateral", m_lat);
    set("fcs/pedal", m_ped);
    set("fcs/phi_ref_rad", m_phiRef);
    set("fcs/theta_ref_rad", m_thetaRef);
}

void LiftoffPilot::sampleWindow() {
    m_res.maxHeightError = std::max(m_res.maxHeightError, std::abs(height() - m_d.hoverHeight));
    m_phis.push_back(phi());
    m_thetas.push_back(theta());
    m_psis.push_back(wrapPi(psi() - m_psiRef));
    m_res.maxGroundSpeed = std::max(m_res.maxGroundSpeed, std::hypot(get("fuselage/vn_m_s"), get("fuselage/ve_m_s")));
    const RotorLoads lm = m_sim.getRotorLoads(m_main);
    m_sumT += lm.thrust;
    m_sumP += lm.power;
    m_sumCT += lm.CT;
    m_sumW += lm.omega;
    if (!m_tail.empty()) {
        const RotorLoads lt = m_sim.getRotorLoads(m_tail);
        m_sumTt += lt.thrust;
        m_sumPt += lt.power;
    }
    ++m_n;
}

// 3. climb and hover: the height reference climbs at climb_rate and eases into the hover height over
// the last climb_rate x kEase metres (v_ref = (h_hover - h_ref) / kEase there), so the collective sees no step
void LiftoffPilot::climbAndHover() {
    constexpr double kEase = 2.0; // [s]
    m_colInt = m_col;
    m_phiTrim = m_phiRef;
    m_thetaTrim = m_thetaRef;
    const double hStart = height();
    m_res.heightRef = m_d.hoverHeight;
    double href = hStart;
    bool reached = false;
    m_res.hoverStart = m_res.hoverEnd = 1e300;
    const double climbLimit = m_res.liftoffTime + 3 * std::abs(m_d.hoverHeight - hStart) / m_d.climbRate + 60;
    while (m_sim.getTime() < m_res.hoverEnd - 0.5 * m_dt) {
        const double t = m_sim.getTime();
        if (!reached && t > climbLimit) fail("the height reference did not reach the hover height");
        const double vref = std::clamp((m_d.hoverHeight - href) / kEase, -m_d.climbRate, m_d.climbRate);
        href += vref * m_dt;
        if (!reached && std::abs(m_d.hoverHeight - href) < 0.01) {
            reached = true;
            m_res.hoverStart = t + m_d.hoverSettleTime;
            m_res.hoverEnd = m_res.hoverStart + m_d.hoverDuration;
            phase("hover", m_res.hoverEnd);
        }
        holdHeightAndPosition(href, vref);
        fly();
        if (m_sim.getTime() >= m_res.hoverStart - 0.5 * m_dt) sampleWindow();
    }
}

void LiftoffPilot::summarize() {
    auto meanDev = [](const std::vector<double>& x, double& mean, double& dev) {
        mean = 0;
        for (double v : x) mean += v;
        mean /= std::max<size_t>(1, x.size());
        dev = 0;
        for (double v : x) dev = std::max(dev, std::abs(v - mean));
    };
    auto& r = m_res;
    meanDev(m_phis, r.meanPhi, r.maxPhiDev);
    meanDev(m_thetas, r.meanTheta, r.maxThetaDev);
    meanDev(m_psis, r.meanPsi, r.maxPsiDev);
    r.meanPsi += m_psiRef;
    r.psiRef = m_psiRef;
    const double N = std::max<long>(1, m_n);
    r.mainThrust = m_sumT / N;
    r.mainPower = m_sumP / N;
    r.mainCT = m_sumCT / N;
    r.mainOmega = m_sumW / N;
    r.tailThrust = m_sumTt / N;
    r.tailPower = m_sumPt / N;
    double R = 0;
    for (const auto& rot : m_m.rotors)
        if (rot.name == m_main) R = rot.radius;
    r.mainIdealPower = r.mainThrust * r.mainOmega * R * std::sqrt(std::max(0.0, r.mainCT) / 2);
    r.powerRatio = (r.mainPower + r.tailPower) / (r.mainIdealPower / kAssumedFigureOfMerit + r.tailPower);
}

LiftoffResult LiftoffPilot::run() {
    checkModel();
    m_res.weight = m_sim.getTotalMass() * m_m.settings.gravity;
    phase("run-up");
    runUp();
    phase("lift-off");
    raiseCollective();
    phase("climb");
    climbAndHover();
    summarize();
    return m_res;
}

} // namespace

std::vector<LiftoffCriterion> judgeLiftoff(const LiftoffResult& r) {
    const double d = 1 / kDeg;
    std::vector<LiftoffCriterion> c = {
        {"height within 0.5 m [m]", r.maxHeightError, 0.5},
        {"roll within 2 deg [deg]", r.maxPhiDev * d, 2},
        {"pitch within 2 deg [deg]", r.maxThetaDev * d, 2},
        {"heading within 2 deg of the held one [deg]", (std::abs(wrapPi(r.meanPsi - r.psiRef)) + r.maxPsiDev) * d, 2},
        {"ground speed below 2 m/s [m/s]", r.maxGroundSpeed, 2},
        {"main thrust within 5 % of the weight [%]", 100 * std::abs(r.mainThrust / r.weight - 1), 5},
        {"power within 15 % of ideal/0.7 + tail [%]", 100 * std::abs(r.powerRatio - 1), 15}};
    for (auto& x : c) x.passed = x.measured <= x.limit;
    return c;
}

LiftoffResult runLiftoff(Simulation& sim, const ScenarioProgress& progress) { return LiftoffPilot(sim, progress).run(); }

} // namespace rotorsim
