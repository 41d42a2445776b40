// FlightGear's native-FDM packet, FGNetFDM version 24: the field list of FlightGear's published
// src/Network/net_fdm.hxx (version 24), written here from that list. Every field goes over the
// wire in network byte order (big-endian; doubles and floats as their IEEE-754 bit patterns).
// Units are FlightGear's: radians, radians per second, metres for position, feet per second for
// velocities, feet per second squared for accelerations, knots for the airspeed, rev/min.
#pragma once
#include <cstdint>

namespace rotorsim::adapters {

constexpr uint32_t kFgNetFdmVersion = 24;
/// The international foot [m] (FlightGear's velocity and acceleration unit).
constexpr double kFoot = 0.3048;
constexpr int kFgMaxEngines = 4, kFgMaxWheels = 3, kFgMaxTanks = 4;

struct FgNetFdm {
    uint32_t version;  // kFgNetFdmVersion
    uint32_t padding;
    // positions
    double longitude;  // geodetic [rad]
    double latitude;   // geodetic [rad]
    double altitude;   // above sea level [m]
    float agl;         // above ground level [m]
    float phi, theta, psi;  // roll, pitch, true heading [rad]
    float alpha, beta;      // angle of attack, sideslip [rad]
    // velocities
    float phidot, thetadot, psidot;  // Euler angle rates [rad/s]
    float vcas;                      // calibrated airspeed [kt]
    float climb_rate;                // [ft/s]
    float v_north, v_east, v_down;   // [ft/s]
    float v_body_u, v_body_v, v_body_w; // [ft/s]
    // accelerations at the pilot, body axes [ft/s^2]
    float A_X_pilot, A_Y_pilot, A_Z_pilot;
    // stall
    float stall_warning;  // 0..1
    float slip_deg;       // slip ball deflection
    // engines
    uint32_t num_engines;
    uint32_t eng_state[kFgMaxEngines];  // 0 off, 1 cranking, 2 running
    float rpm[kFgMaxEngines];           // [rev/min]
    float fuel_flow[kFgMaxEngines];
    float fuel_px[kFgMaxEngines];
    float egt[kFgMaxEngines];
    float cht[kFgMaxEngines];
    float mp_osi[kFgMaxEngines];
    float tit[kFgMaxEngines];
    float oil_temp[kFgMaxEngines];
    float oil_px[kFgMaxEngines];
    // consumables
    uint32_t num_tanks;
    float fuel_quantity[kFgMaxTanks];
    // gear
    uint32_t num_wheels;
    uint32_t wow[kFgMaxWheels];
    float gear_pos[kFgMaxWheels];
    float gear_steer[kFgMaxWheels];
    float gear_compression[kFgMaxWheels];
    // environment
    uint32_t cur_time;  // Unix time [s]
    int32_t warp;       // offset to Unix time [s]
    float visibility;   // [m]
    // control surfaces, normalised
    float elevator, elevator_trim_tab, left_flap, right_flap, left_aileron, right_aileron, rudder, nose_wheel,
        speedbrake, spoilers;
};
static_assert(sizeof(FgNetFdm) == 408, "FGNetFDM version 24 is 408 bytes");

/// The packet as sent: every 4- and 8-byte field in network byte order.
void encodeNetworkOrder(const FgNetFdm& host, unsigned char out[sizeof(FgNetFdm)]);

} // namespace rotorsim::adapters
