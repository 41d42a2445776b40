#include "aero/Airfoil.h"
#include "rotorsim/Math.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rotorsim::aero {

namespace {

// index i with x[i] <= v <= x[i+1] (clamped) and the fraction
void bracket(const std::vector<double>& x, double v, size_t& i, double& f) {
    if (x.size() == 1 || v <= x.front()) { i = 0; f = 0; return; }
    if (v >= x.back()) { i = x.size() - 2; f = 1; return; }
    i = static_cast<size_t>(std::upper_bound(x.begin(), x.end(), v) - x.begin()) - 1;
    f = (v - x[i]) / (x[i + 1] - x[i]);
}
} // namespace

double wrapAngle(double a) {
    if (a >= -kPi && a < kPi) return a; // exact: table points must be reproduced bit for bit
    a = std::fmod(a + kPi, 2 * kPi);
    if (a < 0) a += 2 * kPi;
    return a - kPi;
}

TableAirfoil::TableAirfoil(std::vector<double> alpha, std::vector<double> mach, std::vector<std::vector<double>> cl,
                           std::vector<std::vector<double>> cd, std::vector<std::vector<double>> cm, std::string name)
    : m_alpha(std::move(alpha)), m_mach(std::move(mach)), m_cl(std::move(cl)), m_cd(std::move(cd)), m_cm(std::move(cm)),
      m_name(std::move(name)) {
    if (m_alpha.size() < 2) throw std::invalid_argument("airfoil table needs at least two angles of attack");
    if (m_mach.empty()) throw std::invalid_argument("airfoil table needs at least one Mach number");
    for (size_t i = 1; i < m_alpha.size(); ++i)
        if (!(m_alpha[i] > m_alpha[i - 1])) throw std::invalid_argument("angles of attack must increase");
    for (size_t i = 1; i < m_mach.size(); ++i)
        if (!(m_mach[i] > m_mach[i - 1])) throw std::invalid_argument("Mach numbers must increase");
    constexpr double kEnds = 1e-9;
    if (m_alpha.front() > -kPi + kEnds || m_alpha.back() < kPi - kEnds)
        throw std::invalid_argument("angles of attack must span -180..180 deg (the table is wrapped around)");
    for (auto* t : {&m_cl, &m_cd, &m_cm}) {
        if (t->size() != m_mach.size()) throw std::invalid_argument("one coefficient column per Mach number needed");
        for (auto& c : *t)
            if (c.size() != m_alpha.size()) throw std::invalid_argument("one coefficient per angle of attack needed");
    }
    // bins as fine as the closest table angles, at most kMaxBins (closer points are then scanned)
    constexpr size_t kMaxBins = 4096;
    double closest = m_alpha.back() - m_alpha.front();
    for (size_t i = 1; i < m_alpha.size(); ++i) closest = std::min(closest, m_alpha[i] - m_alpha[i - 1]);
    const double span = m_alpha.back() - m_alpha.front();
    const size_t bins = std::min(kMaxBins, static_cast<size_t>(std::ceil(span / closest)));
    m_binScale = bins / span;
    m_alphaBin.resize(bins);
    for (size_t b = 0; b < bins; ++b) {
        const double edge = m_alpha.front() + b / m_binScale;
        const size_t i = static_cast<size_t>(std::upper_bound(m_alpha.begin(), m_alpha.end(), edge) - m_alpha.begin());
        m_alphaBin[b] = static_cast<unsigned>(std::min(i == 0 ? 0 : i - 1, m_alpha.size() - 2));
    }
}

/// The same i and f as bracket(m_alpha, a, ...): x[i] <= a < x[i+1] inside the table.
void TableAirfoil::bracketAlpha(double a, size_t& i, double& f) const {
    const auto& x = m_alpha;
    if (a <= x.front()) { i = 0; f = 0; return; }
    if (a >= x.back()) { i = x.size() - 2; f = 1; return; }
    const size_t b = std::min(static_cast<size_t>((a - x.front()) * m_binScale), m_alphaBin.size() - 1);
    i = m_alphaBin[b];
    while (i > 0 && x[i] > a) --i; // a rounded below its bin's edge
    while (i + 2 < x.size() && x[i + 1] <= a) ++i;
    f = (a - x[i]) / (x[i + 1] - x[i]);
}

SectionCoefficients TableAirfoil::calc(double alpha, double mach) const {
    // A non-finite angle or Mach number (a diverging state) gives non-finite coefficients, which the
    // simulation's divergence check reports; it must never index outside the table.
    if (!std::isfinite(alpha) || std::isnan(mach)) {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        return {nan, nan, nan};
    }
    size_t ia, im;
    double fa, fm;
    bracketAlpha(wrapAngle(alpha), ia, fa);
    bracket(m_mach, mach, im, fm);
    const size_t im1 = m_mach.size() > 1 ? im + 1 : im;
    auto bil = [&](const std::vector<std::vector<double>>& t) {
        const double lo = t[im][ia] + fa * (t[im][ia + 1] - t[im][ia]);
        const double hi = t[im1][ia] + fa * (t[im1][ia + 1] - t[im1][ia]);
        return lo + fm * (hi - lo);
    };
    return {bil(m_cl), bil(m_cd), bil(m_cm)};
}

SectionCoefficients LinearAirfoil::calc(double alphaIn, double) const {
    const double a = wrapAngle(alphaIn);
    const auto& p = m_p;
    // attached range: |a0 (a - alpha0)| <= clMax, and not reversed flow
    const double clLin = p.liftSlope * (a - p.alphaZeroLift);
    if (std::fabs(a) < kPi / 2 && std::fabs(clLin) <= p.clMax) {
        const double aa = std::fabs(a);
        return {clLin, p.cd0 + p.cd1 * aa + p.cd2 * a * a, p.cm0};
    }
    // stalled or reversed: flat plate normal force
    const double s = std::sin(a), c = std::cos(a);
    return {p.flatPlateCd * s * c, p.cd0 + p.flatPlateCd * s * s, p.cm0};
}

} // namespace rotorsim::aero
