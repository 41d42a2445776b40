// International Standard Atmosphere (ISO 2533 troposphere and lower
// stratosphere), with a temperature offset. Plain C++: aero/ knows no Simbody.
// This is where the blade-element, inflow and tail-rotor models go next.
#pragma once

namespace rotorsim::aero {

struct AtmosphereState {
    double temperature; ///< [K]
    double pressure;    ///< [Pa]
    double density;     ///< [kg/m^3]
    double speedOfSound;///< [m/s]
};

/// ISA at geopotential altitude h [m] (valid to 20 km), temperature offset dT [K].
AtmosphereState calcIsa(double altitude, double temperatureOffset = 0);

} // namespace rotorsim::aero
