// Dryden turbulence [MIL-F-8785C; MIL-HDBK-1797], seeded and reproducible.
// Plain C++. Gust velocities in a frame whose x is along the mean flight path:
//   Phi_u(w) = sigma_u^2 (2 L_u / pi V) / (1 + (L_u w / V)^2)
//   Phi_v,w(w) = sigma^2 (L / pi V) (1 + 3 (L w / V)^2) / (1 + (L w / V)^2)^2
// Filters driven by unit white noise, advanced once per step dt with the noise
// held over the step: u is an exact AR(1) (its variance and correlation
// exp(-V tau / L_u) are exact at any step), v and w a second-order filter
// (1 + sqrt(3) L s / V) / (1 + L s / V)^2 discretised with the same held noise
// and scaled so the discrete variance is exactly sigma^2.
#pragma once
#include <array>
#include <cstdint>
#include <iosfwd>
#include <random>

namespace rotorsim::aero {

struct DrydenParams {
    std::array<double, 3> sigma{1, 1, 1};       ///< rms gust u, v, w [m/s]
    std::array<double, 3> length{200, 200, 50}; ///< scale lengths L_u, L_v, L_w [m]
    std::uint64_t seed = 1;
};

class DrydenTurbulence {
public:
    explicit DrydenTurbulence(const DrydenParams& p);
    /// Advance by dt [s] at airspeed V [m/s] (V floored at 1 m/s); returns (u, v, w) [m/s].
    std::array<double, 3> step(double dt, double airspeed);
    const std::array<double, 3>& get() const { return m_out; }
    /// Its whole state (parameters, filter states, random generator) as text and back, exactly
    /// (doubles as their bit patterns): the FMU's serialized states carry it.
    void save(std::ostream& o) const;
    void load(std::istream& i);

private:
    DrydenParams m_p;
    std::mt19937_64 m_rng;
    std::normal_distribution<double> m_n{0.0, 1.0};
    double m_u = 0;
    std::array<std::array<double, 2>, 2> m_x{}; ///< second-order filter states for v and w
    std::array<double, 3> m_out{};
};

} // namespace rotorsim::aero
