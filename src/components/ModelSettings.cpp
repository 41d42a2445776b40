// Elements that configure the run rather than add a component: <simulation> (step, duration,
// integrator, gravity, output directives) and <liftoff> (the lift-off scenario's pilot). Both are
// read into the description's typed fields (rotorsim/Model.h).
#include "model/XmlElem.h"
#include "rotorsim/plugin/Registry.h"

namespace rotorsim::components {

namespace {
void readSimulation(xml::Elem& e, plugin::ReadContext& ctx) { xml::readSimulation(e, ctx.model); }
void readLiftoff(xml::Elem& e, plugin::ReadContext& ctx) { xml::readLiftoff(e, ctx.model); }
} // namespace

plugin::ComponentKind simulationKind() {
    plugin::ComponentKind k;
    k.tag = "simulation";
    k.summary = "fixed step, duration, integrator, gravity and the CSV's output channels";
    k.snippet = R"(<simulation integrator="rk4">
  <dt value="0.001" unit="s"/>
  <duration value="20" unit="s"/>
  <output_interval value="0.01" unit="s"/>
  <output channels="fuselage/*,rotor/main/omega_rad_s"/>
</simulation>)";
    k.settings = {
        {"@integrator", "", "rk4", "rk4, kutta3, rk3x, heun2, ros2, rk3, see2 (also semi-explicit-euler2), rkmerson",
         "fixed-step integrator: rk4 classic 4-stage Runge-Kutta, kutta3 Kutta's 3-stage third order, rk3x a 4-stage third-order "
         "method with twice RK4's stability interval on the negative real axis (6.0 against 2.785: stiff, overdamped blade-segment "
         "modes), heun2 Heun's "
         "2-stage second order, ros2 the L-stable 2-stage second-order Rosenbrock-W method of Verwer et al. 1999 "
         "for stiff blade-segment modes (all five ours, with constraint projection); rk3 Simbody RungeKutta3; "
         "see2 Simbody SemiExplicitEuler2 (first order); rkmerson Simbody RungeKuttaMerson"},
        {"jacobian_interval", "s", "0.1", ">= 0; 0 = every step", "ros2 only: simulated time between its forward-difference Jacobians"},
        {"dt", "s", "0.001", "> 0, not longer than a non-zero duration", "fixed step (rotorsim run --dt overrides it)"},
        {"slow_systems/@divisor", "", "none: every system at dt", "1 .. 1000 (1 = every system at dt)",
         "multi-rate: the named systems' states advance once per divisor steps, their derivatives sampled at the slow step's "
         "start and held at the Adams-Bashforth 2 rate over it (a change of one of their inputs starts a new slow step); the "
         "slow step must be shorter than their shortest time constant; rk4, kutta3, rk3x, heun2 or ros2 only"},
        {"slow_systems/@systems", "", "required", "engines, flight_controls, airframe, tail_rotor (space separated)",
         "engines: fuel control, gas generator, torque lag and governor (turboshaft), manifold and governor (piston), the turbine "
         "or crankshaft speed staying at dt; flight_controls: the flight control system's actuators and the stabilator; "
         "airframe: every <aero_body>'s loads, tail_rotor: every Bailey rotor's loads, sampled at the slow step's start and "
         "extrapolated linearly from the last two samples over it"},
        {"duration", "s", "5", ">= 0", "default run length (rotorsim run --duration overrides it)"},
        {"gravity", "m/s^2", "9.80665", "any; 0 switches gravity off", "acceleration of gravity along ground +z (down)"},
        {"output_interval", "s", "0 (every step)", ">= 0", "CSV row spacing"},
        {"output/@channels", "", "the default set (outputs marked csv_default)", "property globs that match a property, or an old name",
         "CSV columns: comma-separated property globs ('*' any run, '?' one character); repeatable, the union is written"},
    };
    k.read = readSimulation;
    return k;
}

plugin::ComponentKind liftoffKind() {
    plugin::ComponentKind k;
    k.tag = "liftoff";
    k.summary = "the lift-off scenario's timings and its pilot's outer-loop gains (rotorsim liftoff)";
    k.snippet = R"(<liftoff>
  <ground_idle_time value="10" unit="s"/>
  <hover_height value="15" unit="m"/>
  <climb_rate value="1" unit="m/s"/>
  <hover_duration value="20" unit="s"/>
</liftoff>)";
    k.settings = {
        {"ground_idle_time", "s", "10", ">= 0", "engines at ground idle before flight is selected"},
        {"max_runup_time", "s", "120", "> 0", "the rotor must be governed by then, else an error"},
        {"speed_tolerance", "", "0.01", "> 0", "|speed / speed_ref - 1| that counts as governed"},
        {"speed_settle_time", "s", "3", "> 0", "governed this long before the collective rises"},
        {"collective_rate", "1/s", "0.05", "> 0", "pilot collective rise rate on the ground (collective positions per second)"},
        {"liftoff_rise", "m", "0.3", "> 0", "rise of the root above its rest height that counts as lift-off"},
        {"hover_height", "m", "20", "> 0", "held height of the root part's origin above the ground"},
        {"climb_rate", "m/s", "1", "> 0", "climb from lift-off to the hover height"},
        {"hover_settle_time", "s", "10", ">= 0", "from reaching the hover height to the start of the hover window"},
        {"hover_duration", "s", "20", "> 0", "the hover window the result is measured over"},
        {"pilot_interval", "s", "0.01", "> 0", "the pilot's sample time"},
        {"k_height", "1/m", "0.02", ">= 0", "height hold: collective position per m of height error"},
        {"k_climb_rate", "s/m", "0.05", ">= 0", "height hold: collective position per m/s of climb-rate error"},
        {"k_height_integral", "1/(m*s)", "0.004", ">= 0", "height hold: collective rate per m of height error"},
        {"k_trim_attitude", "1/(rad*s)", "0.5", ">= 0", "trim follow-up: stick rate per rad of attitude error"},
        {"k_trim_heading", "1/(rad*s)", "0.5", ">= 0", "trim follow-up: pedal rate per rad of heading error"},
        {"k_velocity", "rad*s/m", "0.02", ">= 0", "translational-rate hold: attitude reference per m/s of ground speed"},
        {"k_velocity_integral", "rad/m", "0.002", ">= 0", "translational-rate hold: its integral (finds the hover trim attitude)"},
        {"attitude_ref_limit", "rad", "0.26", "> 0", "limit of |phi_ref| and |theta_ref - theta_rest|"},
    };
    k.read = readLiftoff;
    return k;
}

} // namespace rotorsim::components
