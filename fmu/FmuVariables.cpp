#include "FmuVariables.h"

namespace rotorsim::fmu {

namespace {
RigidBodyState body(const Simulation& s) { return s.hasFreeRoot() ? s.getRigidBodyState() : RigidBodyState{}; }
RotorLoads loads(const Simulation& s, const std::string& rotor) { return rotor.empty() ? RotorLoads{} : s.getRotorLoads(rotor); }
} // namespace

// Frames: G ground (north, east, down), B body axes, C the reference point (rotorsim/Flight.h).
const std::vector<RealVariable>& realVariables() {
    using C = Causality;
    static const std::vector<RealVariable> v = {
        {0, "collective", "1", "collective lever, 0 down .. 1 up", C::Input, "fcs/collective"},
        {1, "lateral", "1", "lateral stick, -1 .. 1, right positive", C::Input, "fcs/lateral"},
        {2, "longitudinal", "1", "longitudinal stick, -1 .. 1, aft positive", C::Input, "fcs/longitudinal"},
        {3, "pedal", "1", "pedals, -1 .. 1, left positive", C::Input, "fcs/pedal"},
        {4, "wind_north", "m/s", "steady wind towards north", C::Input, "atmosphere/wind_north_m_s"},
        {5, "wind_east", "m/s", "steady wind towards east", C::Input, "atmosphere/wind_east_m_s"},
        {6, "wind_down", "m/s", "steady wind downwards", C::Input, "atmosphere/wind_down_m_s"},
        {10, "x", "m", "C north of the origin, p_GC_G x", C::Output, "", [](const Simulation& s, const std::string&) { return body(s).p_GC_G.x; }},
        {11, "y", "m", "C east of the origin, p_GC_G y", C::Output, "", [](const Simulation& s, const std::string&) { return body(s).p_GC_G.y; }},
        {12, "z", "m", "C below the origin, p_GC_G z", C::Output, "", [](const Simulation& s, const std::string&) { return body(s).p_GC_G.z; }},
        {13, "phi", "rad", "roll angle (3-2-1 Euler)", C::Output, "", [](const Simulation& s, const std::string&) { return body(s).euler.x; }},
        {14, "theta", "rad", "pitch angle (3-2-1 Euler)", C::Output, "", [](const Simulation& s, const std::string&) { return body(s).euler.y; }},
        {15, "psi", "rad", "yaw angle (3-2-1 Euler)", C::Output, "", [](const Simulation& s, const std::string&) { return body(s).euler.z; }},
        {16, "u", "m/s", "velocity of C, body x", C::Output, "", [](const Simulation& s, const std::string&) { return body(s).v_GC_B.x; }},
        {17, "v", "m/s", "velocity of C, body y", C::Output, "", [](const Simulation& s, const std::string&) { return body(s).v_GC_B.y; }},
        {18, "w", "m/s", "velocity of C, body z", C::Output, "", [](const Simulation& s, const std::string&) { return body(s).v_GC_B.z; }},
        {19, "p", "rad/s", "roll rate, body x", C::Output, "", [](const Simulation& s, const std::string&) { return body(s).w_GB_B.x; }},
        {20, "q", "rad/s", "pitch rate, body y", C::Output, "", [](const Simulation& s, const std::string&) { return body(s).w_GB_B.y; }},
        {21, "r", "rad/s", "yaw rate, body z", C::Output, "", [](const Simulation& s, const std::string&) { return body(s).w_GB_B.z; }},
        {22, "airspeed", "m/s", "true airspeed of C", C::Output, "", [](const Simulation& s, const std::string&) { return body(s).airspeed; }},
        {23, "rotor_speed", "rad/s", "speed of the model's first rotor", C::Output, "",
         [](const Simulation& s, const std::string& r) { return loads(s, r).omega; }},
        {24, "rotor_power", "W", "aerodynamic power of the first rotor", C::Output, "",
         [](const Simulation& s, const std::string& r) { return loads(s, r).power; }},
        {25, "rotor_thrust", "N", "aerodynamic thrust of the first rotor, up its shaft", C::Output, "",
         [](const Simulation& s, const std::string& r) { return loads(s, r).thrust; }},
        {26, "rotor_torque", "N.m", "aerodynamic torque of the first rotor", C::Output, "",
         [](const Simulation& s, const std::string& r) { return loads(s, r).torque; }},
        {27, "hub_roll_moment", "N.m", "roll moment the first rotor puts on its mount, shaft x", C::Output, "",
         [](const Simulation& s, const std::string& r) { return loads(s, r).hubRoll; }},
        {28, "hub_pitch_moment", "N.m", "pitch moment the first rotor puts on its mount, shaft y", C::Output, "",
         [](const Simulation& s, const std::string& r) { return loads(s, r).hubPitch; }},
    };
    return v;
}

} // namespace rotorsim::fmu
