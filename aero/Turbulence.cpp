#include "aero/Turbulence.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <istream>
#include <ostream>

namespace rotorsim::aero {

DrydenTurbulence::DrydenTurbulence(const DrydenParams& p) : m_p(p), m_rng(p.seed) {
    // start in the stationary distribution
    m_u = m_p.sigma[0] * m_n(m_rng);
    m_out[0] = m_u;
}

std::array<double, 3> DrydenTurbulence::step(double dt, double airspeed) {
    const double V = std::max(airspeed, 1.0);
    // u: exact AR(1) of the first-order Dryden process
    {
        const double a = std::exp(-V * dt / m_p.length[0]);
        m_u = a * m_u + m_p.sigma[0] * std::sqrt(1 - a * a) * m_n(m_rng);
        m_out[0] = m_u;
    }
    // v, w: x'' + 2 x'/T + x/T^2 = n/T^2 with T = L/V (two cascaded first-order lags, exact for held
    // noise), output y = x1 + sqrt(3) T x1' ~ (1 + sqrt(3) T s) / (1 + T s)^2
    for (int k = 0; k < 2; ++k) {
        const double T = m_p.length[k + 1] / V;
        const double a = std::exp(-dt / T);
        auto& x = m_x[k];
        const double n = m_n(m_rng);
        // stage 1: x0' = (n - x0)/T ; stage 2: x1' = (x0 - x1)/T (exact discretisation, n held)
        const double x0 = x[0], x1 = x[1];
        const double x0n = a * x0 + (1 - a) * n;
        const double x1n = a * x1 + (dt / T) * a * x0 + (1 - a - (dt / T) * a) * n;
        x[0] = x0n;
        x[1] = x1n;
        const double y = x1n + std::sqrt(3.0) * (x0n - x1n); // T x1' = x0 - x1
        // stationary variance of y for unit held noise: S = A S A^T + B B^T with
        // A = [[a, 0], [c, a]], B = [1 - a, g], c = b a, b = dt / T, g = 1 - a - b a
        const double b = dt / T, c = b * a, g = 1 - a - b * a;
        const double s00 = (1 - a) * (1 - a) / (1 - a * a);
        const double s01 = (a * c * s00 + (1 - a) * g) / (1 - a * a);
        const double s11 = (c * c * s00 + g * g + 2 * a * c * s01) / (1 - a * a);
        const double var = s11 + 3 * (s00 - 2 * s01 + s11) + 2 * std::sqrt(3.0) * (s01 - s11);
        m_out[k + 1] = m_p.sigma[k + 1] * y / std::sqrt(std::max(var, 1e-300));
    }
    return m_out;
}

namespace {
void putBits(std::ostream& o, double v) {
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    o << b << ' ';
}
double getBits(std::istream& i) {
    std::uint64_t b = 0;
    i >> b;
    double v;
    std::memcpy(&v, &b, sizeof v);
    return v;
}
} // namespace

void DrydenTurbulence::save(std::ostream& o) const {
    for (double v : {m_p.sigma[0], m_p.sigma[1], m_p.sigma[2], m_p.length[0], m_p.length[1], m_p.length[2], m_u, m_x[0][0], m_x[0][1],
                     m_x[1][0], m_x[1][1], m_out[0], m_out[1], m_out[2]})
        putBits(o, v);
    o << m_p.seed << ' ' << m_rng << ' ' << m_n;
}

void DrydenTurbulence::load(std::istream& i) {
    for (double* v : {&m_p.sigma[0], &m_p.sigma[1], &m_p.sigma[2], &m_p.length[0], &m_p.length[1], &m_p.length[2], &m_u, &m_x[0][0],
                      &m_x[0][1], &m_x[1][0], &m_x[1][1], &m_out[0], &m_out[1], &m_out[2]})
        *v = getBits(i);
    i >> m_p.seed >> m_rng >> m_n;
}

} // namespace rotorsim::aero
