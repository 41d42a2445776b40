#include "systems/FlightControls.h"

#include <algorithm>
#include <cmath>

namespace rotorsim::systems {

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180;
double clampAbs(double v, double lim) { return std::clamp(v, -lim, lim); }
} // namespace

double ControlMap::eval(double p) const {
    if (position.empty()) return 0;
    if (p <= position.front()) return angle.front();
    if (p >= position.back()) return angle.back();
    size_t i = 1;
    while (position[i] < p) ++i;
    const double f = (p - position[i - 1]) / (position[i] - position[i - 1]);
    return angle[i - 1] + f * (angle[i] - angle[i - 1]);
}

FcsOutputs FlightControls::calcCommand(const FcsInputs& in) const {
    const auto& p = m_p;
    const double col = p.collective.eval(in.collective);
    double th0 = col;
    // longitudinal: aft stick tilts the disc aft (theta1s > 0); lateral: right stick tilts it right (theta1c < 0)
    double th1s = p.longitudinal.eval(in.longitudinal);
    double th1c = -p.lateral.eval(in.lateral);
    double tail = p.pedal.eval(in.pedal);
    if (p.casOn) {
        const double dcol = col - p.collective.eval(0.5); // about mid collective
        tail += p.collectiveToTail * dcol;
        th1s += p.collectiveToLongitudinal * dcol;
    }
    if (p.sasOn) {
        // roll: a right roll rate commands left cyclic (theta1c > 0), and so on
        double sRoll = p.kp * in.p, sPitch = -p.kq * in.q, sYaw = p.kr * in.r;
        if (p.attitudeHoldOn) {
            sRoll += p.kphi * (in.phi - in.phiRef);
            sPitch += -p.ktheta * (in.theta - in.thetaRef);
        }
        if (p.headingHoldOn) {
            double e = in.psi - in.psiRef;
            e = std::remainder(e, 2 * 3.14159265358979323846);
            sYaw += p.kpsi * e;
        }
        th1c += clampAbs(sRoll, p.sasAuthority);
        th1s += clampAbs(sPitch, p.sasAuthority);
        tail += clampAbs(sYaw, p.sasAuthority);
    }
    return {th0, th1s, th1c, tail};
}

FcsOutputs FlightControls::clampToRange(const FcsOutputs& a) const {
    auto range = [](const ControlMap& m, double v, bool neg) {
        double lo = *std::min_element(m.angle.begin(), m.angle.end());
        double hi = *std::max_element(m.angle.begin(), m.angle.end());
        if (neg) { const double t = -lo; lo = -hi; hi = t; }
        return std::clamp(v, lo, hi);
    };
    return {range(m_p.collective, a[0], false), range(m_p.longitudinal, a[1], false), range(m_p.lateral, a[2], true),
            range(m_p.pedal, a[3], false)};
}

FcsOutputs FlightControls::calcActuatorRates(const FcsOutputs& act, const FcsInputs& in) const {
    const FcsOutputs cmd = clampToRange(calcCommand(in));
    FcsOutputs r{};
    for (int i = 0; i < 4; ++i)
        r[i] = std::clamp((cmd[i] - act[i]) / m_p.actuatorTimeConstant, -m_p.actuatorRateLimit, m_p.actuatorRateLimit);
    return r;
}

FcsParams makeUh60aPrimary() {
    FcsParams p;
    p.lateral = {{-1, 1}, {-8 * kDeg, 8 * kDeg}};
    p.longitudinal = {{-1, 1}, {-12.3 * kDeg, 16.5 * kDeg}};
    p.collective = {{0, 1}, {9.9 * kDeg, 25.9 * kDeg}};
    p.pedal = {{-1, 1}, {0.1 * kDeg, 29.9 * kDeg}}; // right pedal -1 .. left pedal +1
    return p;
}

} // namespace rotorsim::systems
