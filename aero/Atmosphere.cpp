#include "aero/Atmosphere.h"

#include <cmath>

namespace rotorsim::aero {

// ISO 2533 constants
constexpr double kT0 = 288.15;       // [K]
constexpr double kP0 = 101325.0;     // [Pa]
constexpr double kLapse = -0.0065;   // [K/m] troposphere
constexpr double kR = 287.05287;     // specific gas constant of air [J/(kg K)]
constexpr double kG0 = 9.80665;      // [m/s^2]
constexpr double kGamma = 1.4;
constexpr double kTropopause = 11000; // [m]

AtmosphereState calcIsa(double h, double dT) {
    double Tstd, p;
    if (h <= kTropopause) {
        Tstd = kT0 + kLapse * h;
        p = kP0 * std::pow(Tstd / kT0, -kG0 / (kLapse * kR));
    } else {
        const double T11 = kT0 + kLapse * kTropopause;
        const double p11 = kP0 * std::pow(T11 / kT0, -kG0 / (kLapse * kR));
        Tstd = T11;
        p = p11 * std::exp(-kG0 * (h - kTropopause) / (kR * T11));
    }
    const double T = Tstd + dT;
    return AtmosphereState{T, p, p / (kR * T), std::sqrt(kGamma * kR * T)};
}

} // namespace rotorsim::aero
