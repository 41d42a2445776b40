// rotorsim public API: a running simulation. Plain C++: Simbody stays behind
// the implementation (pimpl), so hosts neither see Simbody headers nor
// inherit its C++ standard requirements.
//
//   auto model = rotorsim::loadModel("models/uh60a_articulated.xml");
//   rotorsim::Simulation sim(model);
//   sim.setControl("main.theta0", 0.15);
//   for (int i = 0; i < 1000; ++i) sim.step();
//   double omega = sim.getChannel("main_omega_rad_s");
#pragma once
#include "rotorsim/Flight.h"
#include "rotorsim/Model.h"
#include "rotorsim/Properties.h"
#include "rotorsim/RotorLoads.h"

#include <functional>
#include <memory>
#include <string>
#include <array>
#include <vector>

namespace rotorsim {

struct SimulationOptions {
    double dt = 0;                 ///< 0: the model's own step
    /// The model's own integrator when not set.
    bool useModelIntegrator = true;
    IntegratorKind integrator = IntegratorKind::RK4; ///< used when useModelIntegrator is false
    std::string csvPath;           ///< "" = no CSV
    /// CSV columns: property globs (rotorsim/Properties.h); empty: the model's <output> directives,
    /// else the documented default set (every output marked csvDefault).
    std::vector<std::string> channels;
    double outputInterval = -1;    ///< <0: the model's own
    /// Build coincident perpendicular hinges (massless parts with one child at
    /// the same point) as one Universal/Gimbal mobilizer: the same dynamics
    /// with fewer bodies. Off builds one Pin per part.
    bool mergeCoincidentHinges = true;
};

/// A load a host program applies to a part (Simulation::setExternalLoad): a force through a point
/// of the part and a pure moment. Frames: P the part's own frame (the frame its mass properties and
/// joints are given in, docs/model-format.md), G ground (north, east, down).
struct ExternalLoad {
    Vec3 force;            ///< [N]
    Vec3 moment;           ///< pure moment, added to the force's own moment about the part [N m]
    Vec3 p_PX_P;           ///< point of application X from the part's origin, part frame [m]
    bool partAxes = false; ///< force and moment in P (they turn with the part); else in G
};

/// Summary of one fixed-step run, for benchmarks.
struct StepTiming {
    long steps = 0;
    double wallSeconds = 0;
    double simSeconds = 0;
    double p99StepMicroseconds = 0;
};

class ROTORSIM_API Simulation {
public:
    explicit Simulation(const ModelDesc& model, const SimulationOptions& opts = {});
    ~Simulation();
    Simulation(const Simulation&) = delete;
    Simulation& operator=(const Simulation&) = delete;
    Simulation(Simulation&&) noexcept;
    Simulation& operator=(Simulation&&) noexcept;

    /// Advance one fixed step. Throws DivergenceError when the state goes
    /// non-finite (the CSV written so far is flushed and kept).
    void step();
    /// Step until time >= t (within half a step).
    void advanceTo(double t);
    /// Run to t, timing every step.
    StepTiming runTimed(double t);
    /// One host frame: step the model at its own step until the host's clock, advanced by
    /// \p hostDt [s], is reached. The rule where a frame is not a whole number of steps: the host
    /// clock is kept exactly (no drift) and the model is stepped while its time is more than half
    /// a step behind it, so the state returned is within half a model step of the frame's end
    /// (a frame of 1/60 s over a 1/420 s step is always 7 steps). The host clock starts at the
    /// model's time and follows it again after step(), advanceTo(), restore() or reset().
    /// Returns the number of model steps taken.
    int advance(double hostDt);

    double getTime() const;
    double getStepSize() const;
    long getStepCount() const;

    // --- the property tree (rotorsim/Properties.h; docs/model-format.md lists it) ---
    /// Every property matching the glob list, in tree order.
    std::vector<PropertyInfo> listProperties(const std::string& globs = "*") const;
    bool hasProperty(const std::string& name) const;
    /// A property (or a documented old name) by name; UsageError when unknown.
    const PropertyInfo& getPropertyInfo(const std::string& name) const;
    /// Value at the current state (realized as far as the property needs).
    double getProperty(const std::string& name) const;
    /// Write an input or parameter; takes effect at the next step. UsageError for a read-only
    /// property (the message says who owns it), a value outside its range, or a non-finite value.
    void setProperty(const std::string& name, double value);
    /// A handle for repeated access: reading through it costs little more than the value itself.
    struct PropertyHandle {
        int index = -1;
    };
    PropertyHandle findProperty(const std::string& name) const;
    double getProperty(PropertyHandle h) const;
    void setProperty(PropertyHandle h, double value);
    /// Write a property when the simulation reaches \p time (before the first step that starts at or
    /// after it, within half a step).
    void schedulePropertyWrite(const std::string& name, double value, double time);

    /// The CSV's columns (property names, each ending in its unit).
    const std::vector<std::string>& getChannelNames() const;
    /// A property's value (alias of getProperty, kept for the old flat channel names).
    double getChannel(const std::string& name) const;
    /// The values of the CSV's columns, in the order of getChannelNames().
    std::vector<double> getChannels() const;

    /// Old control names ("main.theta0", "fcs.collective", ...) are documented aliases of
    /// properties; setControl/getControl are setProperty/getProperty.
    void setControl(const std::string& name, double value);
    double getControl(const std::string& name) const;
    /// Every writable property (inputs and parameters).
    std::vector<std::string> getControlNames() const;

    // --- the host's loads and air (held until changed; part of a snapshot) ---
    /// Apply \p load to \p part (replacing what was applied to it), from the next step on.
    /// UsageError for an unknown part, a massless hinge part merged into its child's mobilizer
    /// (no body of its own), a part fixed to ground, or non-finite values.
    void setExternalLoad(const std::string& part, const ExternalLoad& load);
    void clearExternalLoad(const std::string& part);
    void clearExternalLoads();
    /// The steady wind in ground axes, north, east, down [m/s] (atmosphere/wind_* properties;
    /// gusts: atmosphere/gust_*, turbulence: atmosphere/turbulence/*).
    void setWind(const Vec3& wind_G);
    Vec3 getWind() const;

    /// Change a part's mass properties while running (ice, tip-cap loss).
    /// Time and state are kept.
    void setMassProperties(const std::string& part, const MassProperties& mass);
    MassProperties getMassProperties(const std::string& part) const;

    /// Loads of a rotor with blade-element aerodynamics (throws UsageError otherwise).
    RotorLoads getRotorLoads(const std::string& rotor) const;

    /// Total mechanical energy (kinetic + gravity + hinge springs) [J].
    double calcTotalEnergy() const;
    /// System angular momentum about the system mass centre, in ground [kg m^2/s].
    Vec3 calcAngularMomentum() const;
    /// System linear momentum in ground [kg m/s].
    Vec3 calcLinearMomentum() const;
    /// Diagnostic: generalized force on a rotor's shaft (hub) coordinate from
    /// each force element, in the order the elements were built (gravity
    /// included) [N m]. A power-balance aid.
    std::vector<double> calcShaftTorqueByForce(const std::string& rotor) const;
    /// Diagnostic: power each force element delivers to the multibody system
    /// (generalized force times generalized speed), same order [W]. Their sum
    /// is the rate of change of kinetic energy.
    std::vector<double> calcPowerByForce() const;
    /// Mass of everything that moves (ground excluded) [kg].
    double getTotalMass() const;
    /// Kinetic energy of the multibody system [J].
    double calcKineticEnergy() const;

    // --- rigid-body state, airborne starts, snapshots (rotorsim/Flight.h names the frames) ---
    /// false for a model whose root part is fixed to ground (a rotor stand): the calls below then
    /// throw UsageError, except snapshot, restore and reset.
    bool hasFreeRoot() const;
    RigidBodyState getRigidBodyState() const;
    /// Move the aircraft to \p f (position, attitude, body velocity and rates of C). The rotor's
    /// state relative to the fuselage is kept; a hold in force follows the new velocity and rates.
    void setFlightState(const FlightState& f);
    /// Hold the fuselage on the steady path through its current state: the angular velocity in
    /// ground and the velocity of C in body axes stay as they are (straight, climbing or turning
    /// flight) while the rotor, the inflow, the engines and the controls run free. What the hold
    /// supplies is getHoldLoads(): zero in trim. releaseFuselage() lets the aircraft fly.
    void holdFuselage();
    void releaseFuselage();
    bool isFuselageHeld() const;
    HoldLoads getHoldLoads() const;
    /// Hold a rotor's speed at \p omega [rad/s] (trim: the governor's integral or the speed itself
    /// becomes an unknown, the torque the hold supplies its equation); UsageError for a rotor whose
    /// drive prescribes its speed already or whose hub is not a single pin.
    void holdRotorSpeed(const std::string& rotor, double omega);
    void releaseRotorSpeed(const std::string& rotor);
    bool canHoldRotorSpeed(const std::string& rotor) const;
    /// Torque the speed hold supplies to the hub, in the sense of rotation [N m] (0 in trim), and
    /// the hub's own generalized inertia (rotor about its shaft with what moves with it) [kg m^2].
    double getRotorHoldTorque(const std::string& rotor) const;
    double getRotorShaftInertia(const std::string& rotor) const;

    /// The components' continuous states by name (engine[1]/ng, rotor/main/drive/governor_integral,
    /// rotor/main/inflow states ...): read, and set between steps.
    const std::vector<std::string>& getComponentStateNames() const;
    double getComponentState(const std::string& name) const;
    void setComponentState(const std::string& name, double value);
    /// Its time derivative at the current state (realized to Acceleration): the system's own
    /// derivative, also for a system of <slow_systems> (whose step uses a held rate).
    double getComponentStateDerivative(const std::string& name) const;

    /// The whole state; restore() returns to it (time included). The CSV file is not rewound.
    Snapshot snapshot() const;
    void restore(const Snapshot& s);
    /// A snapshot as bytes and back (the FMU's serialized states): exact (a restored run repeats
    /// the saved one bit for bit) and private to this build and this model (UsageError for bytes
    /// of another model or version, or a component keeping a value type rotorsim cannot write).
    std::vector<char> serializeSnapshot(const Snapshot& s) const;
    Snapshot deserializeSnapshot(const std::vector<char>& bytes) const;
    /// Back to the state the simulation started in (the initial snapshot).
    void reset();
    /// The continuous state as one vector: every generalized coordinate q (a free root's
    /// quaternion among them), then every generalized speed u, then every component state z
    /// (inflow, engines, controls ...), in Simbody's order. For numerical linearisation about a
    /// state (Linearization::FullOrder); setStateVector() takes a vector of the same length and
    /// normalises quaternions, applies prescribed motions and projects onto constraints.
    std::vector<double> getStateVector() const;
    void setStateVector(const std::vector<double>& y);
    /// The time derivative of getStateVector() at the current state (q', u', z'; realizes it to
    /// the Acceleration stage, so the next step reuses the evaluation). The continuous model's:
    /// the states of <slow_systems> have their own derivatives here, not the rate their slow step holds.
    std::vector<double> calcStateVectorDerivative() const;
    /// How many of getStateVector()'s values are q, u and z.
    std::array<int, 3> getStateVectorSizes() const;

    /// Warnings found when the simulation was built (e.g. a drive-train or
    /// damper coupling too fast for the fixed step), one sentence each.
    const std::vector<std::string>& getWarnings() const;

    const ModelDesc& getModel() const;
    /// Flush the CSV file.
    void flush();

    /// Number of bodies in the multibody tree (ground excluded), and of
    /// generalized speeds.
    int getNumBodies() const;
    int getNumMobilities() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace rotorsim
