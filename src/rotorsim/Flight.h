// The aircraft's rigid-body state, initial conditions and snapshots (plain C++).
//
// Frames (monogram notation, docs/trim.md):
//   G  ground: x north, y east, z down (NED), origin at sea level below the model's origin;
//   B  the free root part's axes (for a helicopter model the fuselage): x forward, y right, z down;
//   C  the reference point: the aircraft's centre of mass at the start of the run, a point fixed
//      in B (p_OC_B from the root's origin O). Velocities and accelerations are those of C, as in
//      flight mechanics (Padfield, Helicopter Flight Dynamics, 2nd ed., ch. 3.2.1). A blade's
//      flapping moves the true centre of mass by millimetres; C does not move with it.
// Euler angles are the 3-2-1 sequence: yaw psi about z_G, then pitch theta, then roll phi.
#pragma once
#include "rotorsim/Export.h"
#include "rotorsim/Model.h"

#include <array>
#include <memory>

namespace rotorsim {

struct RigidBodyState {
    double time = 0;                          ///< [s]
    Vec3 p_GC_G;                              ///< C in ground [m]
    Vec3 p_GO_G;                              ///< the root's origin O in ground [m]
    Vec3 p_OC_B;                              ///< C from O, body axes [m]
    std::array<double, 4> q_GB{1, 0, 0, 0};   ///< quaternion (w, x, y, z) of R_GB
    Vec3 euler;                               ///< phi, theta, psi [rad]
    Vec3 v_GC_B;                              ///< velocity of C in body axes u, v, w [m/s]
    Vec3 v_GC_G;                              ///< velocity of C in ground (north, east, down) [m/s]
    Vec3 w_GB_B;                              ///< angular velocity p, q, r [rad/s]
    Vec3 a_GC_B;                              ///< acceleration of C in body axes (inertial) [m/s^2]
    Vec3 b_GB_B;                              ///< angular acceleration in body axes [rad/s^2]
    Vec3 a_GM_G;                              ///< acceleration of the system's mass centre M in ground [m/s^2]
    double loadFactor = 1;                    ///< n_z = -(a - g)_z / g, body axes (1 in level flight)
    Vec3 v_air_B;                             ///< velocity of C relative to the air, body axes [m/s]
    double airspeed = 0;                      ///< true airspeed [m/s]
    double alpha = 0, beta = 0;               ///< incidence atan(w/u), sideslip asin(v/V) [rad]
    double flightPathAngle = 0;               ///< climb angle of the velocity in ground [rad]
    double mass = 0;                          ///< of everything that moves [kg]
    /// The aircraft's inertia about its centre of mass, body axes, blades as they stand:
    /// Ixx Iyy Izz Ixy Ixz Iyz (tensor elements) [kg m^2].
    std::array<double, 6> inertia{};
};

/// An airborne state to start from or move to. The rotor's own state (azimuth, speed, hinges,
/// inflow) is kept: it is relative to the fuselage.
struct FlightState {
    Vec3 p_GC_G;                         ///< C in ground [m]
    bool useQuaternion = false;          ///< attitude from q_GB instead of euler
    Vec3 euler;                          ///< phi, theta, psi [rad]
    std::array<double, 4> q_GB{1, 0, 0, 0};
    Vec3 v_GC_B;                         ///< body velocity of C [m/s]
    Vec3 w_GB_B;                         ///< body rates p, q, r [rad/s]
};

/// Body velocity of C for a flight condition: true airspeed V along a flight path climbing at
/// gamma, with sideslip beta, for the attitude phi, theta (still air). The incidence follows from
/// the climb constraint: w_G,z = -V sin gamma.
ROTORSIM_API Vec3 calcBodyVelocity(double airspeed, double gamma, double beta, double phi, double theta);

/// What holding the fuselage on its path costs (Simulation::holdFuselage): the force and moment
/// the hold applies, at C in body axes, and the free aircraft's accelerations without it
/// (minus the force over the mass, minus the aircraft's inertia at C inverse times the moment).
struct HoldLoads {
    Vec3 force_B;         ///< [N]
    Vec3 moment_B;        ///< about C [N m]
    Vec3 accel_B;         ///< du/dt, dv/dt, dw/dt of the free aircraft, body axes [m/s^2]
    Vec3 angularAccel_B;  ///< dp/dt, dq/dt, dr/dt [rad/s^2]
};

/// A copy of the whole simulation state (opaque): time, every state variable, every input and
/// parameter, the hold, pending scheduled writes and component state held outside the
/// multibody state (turbulence). Restoring it and running again reproduces the run bit for bit.
class ROTORSIM_API Snapshot {
public:
    Snapshot();
    ~Snapshot();
    Snapshot(const Snapshot&);
    Snapshot& operator=(const Snapshot&);
    Snapshot(Snapshot&&) noexcept;
    Snapshot& operator=(Snapshot&&) noexcept;
    double getTime() const;
    bool isEmpty() const;

private:
    friend class Simulation;
    struct Data;
    std::unique_ptr<Data> m_data;
};

} // namespace rotorsim
