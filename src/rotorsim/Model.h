// rotorsim public API: the checked model description. Plain C++ (no Simbody,
// no Eigen). SI units and radians throughout; frames in monogram notation.
//
// A description is what a model file reads into, and what build() turns into
// a running simulation. It can also be filled in from C++ and then checked
// with checkModel().
#pragma once
#include "rotorsim/Export.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace rotorsim {

struct Vec3 {
    double x = 0, y = 0, z = 0;
};

/// A 1-D table y(x), x strictly increasing; linear interpolation, clamped at
/// the ends.
struct Table1 {
    std::vector<double> x, y;
    bool empty() const { return x.empty(); }
    ROTORSIM_API double eval(double xq) const;
};

/// The description of a component whose kind has no typed field here (a kind
/// added through the registry: a plugin's, or a built-in added that way).
/// Kinds derive their own description from it; it is immutable once read.
struct ROTORSIM_API ComponentDesc {
    virtual ~ComponentDesc();
    std::string kind;       ///< registered tag (or drive mode)
    std::string name;       ///< instance name ("" if the kind has none)
    std::string owner;      ///< enclosing part or rotor ("" at the top level)
    std::string sourceFile;
    int sourceLine = 0;
};

/// Mass properties of one part, in the part's own frame P: mass [kg], centre
/// of mass p_PC_P [m], inertia about the centre of mass [kg m^2] expressed in P.
struct MassProperties {
    double mass = 0;
    Vec3 com;
    double Ixx = 0, Iyy = 0, Izz = 0, Ixy = 0, Ixz = 0, Iyz = 0;
};

enum class JointType {
    Free,   ///< 6 DOF relative to the parent (the root part)
    Ground, ///< welded to the ground (a test stand)
    Rigid,  ///< welded to the parent part
    Pin,    ///< one rotational DOF about an axis
    Slider  ///< one translational DOF along an axis (e.g. a body free only in heave)
};

enum class PartKind {
    Body,       ///< plain rigid body (fuselage, pylon, ...)
    Hub,        ///< rotor hub: rotates about the shaft, takes drive torque
    Hinge,      ///< flap, lag, teeter or any-axis hinge; may be massless
    Feathering, ///< pitches every part outboard of it; follows the swashplate
    Segment     ///< rigid blade segment joined to the previous by a spring hinge
};

/// What a hinge coordinate means, for channels and for the swashplate.
enum class HingeRole { None, Flap, Lag, Pitch, Teeter, SegmentFlap, SegmentLag, SegmentTorsion, Shaft };

/// Spring, damper and stops on one pin joint. Torque on the child about the
/// joint axis: -k (q - q0) - c qdot - D(qdot) + stop torque.
struct HingeSpring {
    double stiffness = 0;  ///< k [N m/rad]
    double restAngle = 0;  ///< q0 [rad]
    double damping = 0;    ///< c [N m s/rad]
    /// Nonlinear damper: axial force [N] vs. stroke rate [m/s] through a lever
    /// arm [m] (torque = arm * F(arm * qdot)). Empty when not used.
    Table1 damperForceVsRate;
    double damperArm = 0;
    bool hasStops = false;
    double lowerStop = 0, upperStop = 0; ///< [rad]
    double stopStiffness = 0;            ///< [N m/rad]
    double stopDamping = 0;              ///< [N m s/rad], only while on a stop
};

struct Joint {
    JointType type = JointType::Rigid;
    Vec3 location;        ///< p_PJ_P: joint origin in the parent frame [m]
    Vec3 orientation;     ///< joint frame J in P: body-fixed X-Y-Z rotations [rad]
    Vec3 axis{0, 0, 1};   ///< pin or slider axis, unit vector in J
    HingeSpring spring;      ///< pin only
    /// q and qdot at t = 0: a pin's angle [rad] and rate [rad/s]; a slider's displacement along
    /// the axis [m] and its rate [m/s] (one pair for both keeps the layout of this struct)
    double initialAngle = 0;
    double initialRate = 0;
};

/// Initial state of the free root: position of its origin in ground (NED)
/// [m], Euler angles roll/pitch/yaw (3-2-1) [rad], velocity of the origin in
/// ground [m/s] and angular velocity in the body frame [rad/s].
/// The free root's initial state (<part><initial>): its origin O in ground (north, east, down), the
/// attitude as 3-2-1 Euler angles (roll, pitch, yaw) or a quaternion, the velocity of O in ground or
/// in body axes, or as true airspeed, flight-path angle and sideslip in still air (the body
/// velocity then follows the attitude: rotorsim::calcBodyVelocity), and body rates p q r.
struct RootInitial {
    Vec3 position, euler, velocity, angularVelocity;
    bool hasQuaternion = false;               ///< attitude from quaternion instead of euler
    std::array<double, 4> quaternion{1, 0, 0, 0}; ///< (w, x, y, z) of R_GB, unit
    enum class Velocity { Ground, Body, Airspeed } velocityForm = Velocity::Ground;
    Vec3 bodyVelocity;                        ///< u v w of O [m/s] (Velocity::Body)
    double airspeed = 0, flightPath = 0, sideslip = 0; ///< [m/s], [rad], [rad] (Velocity::Airspeed)
};

/// A ground-contact point on a part (wheel or skid point). Ground is the
/// plane z = groundLevel of the ground frame (NED, z down). Normal force
/// max(0, k d + c d_dot) upwards, d the penetration; friction opposes the
/// sliding velocity: regularised Coulomb mu Fn v / max(|v|, v_s); a wheel
/// rolls along its part's x axis with a rolling coefficient instead.
struct ContactDesc {
    std::string name;
    Vec3 location;            ///< in the part frame [m]
    double stiffness = 0;     ///< [N/m]
    double damping = 0;       ///< [N s/m]
    double friction = 0.5;    ///< sliding / lateral coefficient [-]
    double rolling = 0.02;    ///< wheel rolling coefficient [-]
    bool wheel = true;
    double slipVelocity = 0.05; ///< regularisation v_s [m/s]
    int sourceLine = 0;
};

/// Airframe aerodynamic surface (fuselage, tailplane, fin): tables of drag,
/// side force, lift (wind axes) and roll, pitch, yaw moments (surface axes)
/// vs alpha or beta at the local flow; see aero/BodyAero.h.
struct AeroBodyDesc {
    std::string name;
    Vec3 location, orientation; ///< surface frame in the part frame [m], [rad]
    double area = 1, length = 1; ///< reference area [m^2] and length [m]; 1 for "/q" tables
    /// Which coefficient a table gives: forces in wind axes, moments in surface axes.
    enum class Coefficient { Drag, Side, Lift, Roll, Pitch, Yaw };
    struct Table {
        Coefficient coefficient = Coefficient::Drag;
        bool beta = false;        ///< false: vs alpha, true: vs beta
        std::vector<double> x, y; ///< x [rad]; y coefficient (or m^2 / m^3 for "/q" tables)
    };
    std::vector<Table> tables;
    /// Main-rotor wake interference [NLR, Real-time helicopter simulation using the blade element method, 4.2.3]: added velocity at the surface along the
    /// rotor shaft (downwards) = factor x mean induced velocity, and in the wake-skew plane
    /// (aft) = in-plane factor x mean induced velocity. Factors: tables vs wake skew chi
    /// (GenHel style), or geometric: inside / in front of / behind the skewed wake cylinder.
    struct RotorWash {
        std::string rotor;              ///< "" = none
        Table1 downwashVsSkew, inplaneVsSkew; ///< x: chi [rad]; used when not empty
        double inside = 1, front = 0, behind = 0; ///< geometric downwash factors
    } wash;
    /// Fuselage interference at a tail surface (aero/BodyAero.h BodyInterference): x [rad]
    struct Interference {
        Table1 qRatioVsAlpha, qRatioVsBeta, downwashVsAlpha, sidewashVsBeta; ///< y [-], [-], [rad], [rad]
    } interference;
    int sourceLine = 0;
};

struct PartDesc {
    std::string name;
    std::string parent;          ///< "ground" for the root
    PartKind kind = PartKind::Body;
    Joint joint;
    MassProperties mass;
    HingeRole role = HingeRole::None;
    std::string rotor;           ///< the rotor this part belongs to ("" if none)
    int blade = -1;              ///< blade index 0..N-1 within the rotor, -1 if none
    int segment = -1;            ///< segment index along the blade, -1 if none
    bool featheringActive = true;
    std::vector<ContactDesc> contacts;
    std::vector<AeroBodyDesc> aeroBodies;
    // where it came from, for error messages
    std::string sourceFile;
    int sourceLine = 0;
};

enum class DriveMode {
    PrescribedSpeed, ///< hub speed held exactly (test stand / ideal governor)
    ConstantTorque,  ///< constant drive torque
    Governor,        ///< torque = base + gain * (speed_ref - speed), clamped
    Free,            ///< no drive torque: the rotor coasts
    Engines,         ///< turboshaft engines through free turbines, freewheels and gearing (EngineDesc)
    Geared,          ///< driven from another rotor through a stiff torsional shaft (tail rotor)
    Custom           ///< a drive kind from the registry (e.g. "piston"): RotorDrive::kind and ::custom
};

/// One turboshaft [NLR, Real-time helicopter simulation using the blade element method, 4.2.7]: fuel-flow lag, gas generator, lead-lag
/// torque response, free power turbine with its own inertia, overrunning clutch.
/// Normalised quantities: Wf (fuel flow) and Ng (gas generator speed) are 1 at 100 %.
struct EngineDesc {
    std::string name;
    double ratedTorque = 0;       ///< turbine torque at Ng = 1 and rated turbine speed [N m]
    double ratedTurbineSpeed = 0; ///< [rad/s]
    double turbineInertia = 0;    ///< power turbine and its shafting [kg m^2]
    double clutchDamping = 0;     ///< freewheel coupling [N m s/rad]: torque ~ max(0, c (w_t - G w_r)), smoothed over 0.5 rad/s
    double ngIdle = 0.6;          ///< Ng at idle fuel flow
    double wfIdle = 0.15;         ///< fuel flow that holds Ng at ngIdle
    double fuelLag = 0.05;        ///< fuel metering time constant [s]
    double ggTimeConstant = 0.6;  ///< gas generator time constant at Ng = 1 [s]; scales as 1/Ng
    double torqueLead = 0.2, torqueLag = 0.4; ///< lead-lag of the torque response at Ng = 1 [s]; scale as 1/Ng
    double turbineLoss = 0.03;    ///< windage and bearing loss at rated turbine speed, fraction of rated torque (~ w^2)
    // Gas-generator limits in the corrected parameters (delta = p/p0, theta = T/T0 at the inlet, ISA sea
    // level 101325 Pa, 288.15 K): the fuel control holds Ng <= maxNg, Ng / sqrt(theta) <= maxCorrectedNg
    // and the shaft power <= maxPowerSeaLevel delta sqrt(theta) (TurboshaftDrive.cpp states the model).
    double maxNg = 1;             ///< gas-generator speed limit (topping), 1 at 100 %
    double maxCorrectedNg = 1;    ///< corrected gas-generator speed limit Ng / sqrt(theta)
    double maxPowerSeaLevel = 0;  ///< corrected shaft-power limit P / (delta sqrt(theta)) [W]; 0: none
};

/// Drive train and governor of one rotor.
struct EngineSystemDesc {
    std::vector<EngineDesc> engines;
    double gearRatio = 1;         ///< turbine speed / rotor speed
    double lossFraction = 0;      ///< transmission loss, fraction of the transmitted torque
    double accessoryTorque = 0;   ///< at the rotor shaft [N m]
    // PI rotor-speed governor on the normalised error e = (W_ref - W) / W_ref, commanding fuel flow
    double governorKp = 5, governorKi = 2; ///< [-], [1/s]
    /// Collective anticipator (feed-forward): Wf += Kc max(0, theta0 - theta_ref), theta0 the
    /// rotor's collective pitch. 0: none.
    double governorCollectiveGain = 0;      ///< [1/rad]
    double governorCollectiveReference = 0; ///< [rad]
    enum class Mode { GroundIdle = 0, FlightIdle = 1, Flight = 2 };
    Mode mode = Mode::Flight;     ///< the initial engine control (rotor/NAME/drive/engine_mode 0, 1, 2)
    double flightIdleWf = 0.3;    ///< fuel flow in flight idle
    bool startRunning = false;    ///< true: start at a mid-power point with the turbines at rotor speed; false: from rest
};

struct RotorDrive {
    DriveMode mode = DriveMode::PrescribedSpeed;
    std::string gearedTo;     ///< Geared: the driving rotor
    double gearRatio = 1;     ///< Geared: this rotor's speed / the driving rotor's speed
    double shaftStiffness = 0, shaftDamping = -1; ///< Geared: [N m/rad], [N m s/rad]; 0 / <0: automatic
    bool startsAtRest = false; ///< the hub starts at rest (engines stopped), not at the rated speed
    double torque = 0;    ///< base torque [N m]
    double gain = 0;      ///< governor gain [N m s/rad]
    double maxTorque = 1e300; ///< governor torque limit [N m]
    std::string kind;         ///< the <drive mode="..."> value
    std::shared_ptr<const ComponentDesc> custom; ///< Custom: the kind's own description
};

/// Swashplate controls of one rotor: theta = theta0 + theta1s sin(psi) +
/// theta1c cos(psi), psi the blade azimuth (zero over the tail, increasing
/// in the direction of rotation) [rad].
struct SwashplateControls {
    double theta0 = 0, theta1s = 0, theta1c = 0;
    int sourceLine = 0; ///< of <controls>, 0 when the rotor has none
};

/// One airfoil: a table over (alpha, Mach) or the equation form.
struct AirfoilDesc {
    std::string name;
    bool table = true;
    std::vector<double> alpha, mach;              ///< [rad], [-] (table)
    std::vector<std::vector<double>> cl, cd, cm;  ///< [mach][alpha] (table)
    // equation form
    double liftSlope = 6.2832, alphaZeroLift = 0, clMax = 1e9;
    double cd0 = 0.01, cd1 = 0, cd2 = 0, cm0 = 0, flatPlateCd = 2.0;
};

enum class StationDistribution {
    Uniform,      ///< equal widths from the root cut-out to the tip
    EqualAnnulus  ///< equal annulus areas, with a separately sized tip element [NLR, Real-time helicopter simulation using the blade element method]
};
enum class TipLossModel { None, Factor, Prandtl };

/// Blade-element aerodynamics of one rotor. Radii are fractions of R.
struct RotorAeroDesc {
    bool enabled = false;
    std::vector<AirfoilDesc> airfoils;
    struct Span { double from = 0, to = 1; std::string airfoil; };
    std::vector<Span> spans;     ///< which airfoil where (r/R)
    Table1 chord;                ///< chord [m] vs r/R
    Table1 twist;                ///< built-in twist [rad] vs r/R
    double rootCutout = 0;       ///< r/R where the aerodynamic blade starts
    int stations = 10;           ///< per blade
    StationDistribution distribution = StationDistribution::Uniform;
    double tipWidth = 0.05;      ///< r/R width of the tip element (EqualAnnulus)
    TipLossModel tipLoss = TipLossModel::None;
    double tipLossFactor = 0.97; ///< B: no lift outboard of B R
    /// Inflow model, a registered name (<inflow model="...">): "none", "uniform" (one state:
    /// momentum / Glauert mean with its apparent mass), "mangler_squire" (the same mean, distributed
    /// by Mangler & Squire), "pitt_peters" (three states), "annulus" (one state per radial station:
    /// blade-element momentum theory), or one a plugin registers.
    std::string inflow = "uniform";
    int manglerSquireTerms = 4;  ///< mangler_squire: harmonics kept
    std::shared_ptr<const ComponentDesc> inflowSettings; ///< settings of an inflow kind without typed fields
    /// Ground effect on the induced velocity the blades see [Cheeseman & Bennett, ARC R&M 3021, 1955]:
    /// k = 1 - (R / 4z)^2 / (1 + (mu / lambda_i)^2), z the hub height above the ground plane,
    /// (R / 4z)^2 limited to groundEffectLimit (the formula is singular at z = R/4).
    bool groundEffect = false;
    double groundEffectLimit = 0.5;
};

/// Air: ISA at an altitude with a temperature offset, and a steady wind;
/// the ground plane's height.
struct AtmosphereDesc {
    double groundLevel = 0;       ///< ground plane z in the ground frame (NED: 0 = sea level) [m]
    double altitude = 0;          ///< [m]
    double temperatureOffset = 0; ///< [K]
    Vec3 wind;                    ///< air velocity in ground (NED) [m/s]
    /// Dryden turbulence (aero/Turbulence.h), frozen over each step, in flight-path axes.
    bool turbulence = false;
    Vec3 turbulenceSigma{1, 1, 1};       ///< rms u, v, w [m/s]
    Vec3 turbulenceLength{200, 200, 50}; ///< scale lengths [m]
    unsigned long long turbulenceSeed = 1;
    int sourceLine = 0;           ///< of <atmosphere>, 0 when the model has none
};

/// How the blade pitch follows the swashplate.
enum class FeatheringMode {
    PitchLink,  ///< stiff spring-damper pitch link; reaction on the hub azimuth (default, fast)
    Constraint, ///< exact holonomic coupling of pitch to hub azimuth (slower: constraint solve)
    /// The pitch a prescribed motion of time, theta_k(t) on psi_k = psi0 + Omega t: exact like the
    /// constraint without its solve. Needs a prescribed-speed hub (<drive mode="prescribed">) and
    /// the rotor's own controls; the rotor test stand uses it (not a model-file setting).
    Prescribed
};

struct RotorDesc {
    std::string name;
    std::string hubPart;
    int bladeCount = 0;
    double radius = 0;      ///< [m]
    double speed = 0;       ///< rated rotor speed [rad/s]
    int direction = 1;      ///< +1 counter-clockwise seen from above, -1 clockwise
    RotorDrive drive;
    EngineSystemDesc engines;     ///< used when drive.mode is Engines
    SwashplateControls controls;
    FeatheringMode feathering = FeatheringMode::PitchLink;
    /// Pitch-link stiffness [N m/rad] and damping [N m s/rad]; <= 0 / < 0 means
    /// automatic: stiffness puts the pitch mode at 10/rev of the rated speed
    /// (on the inertia outboard of the feathering hinge), damping ratio 0.3.
    double pitchLinkStiffness = 0, pitchLinkDamping = -1;
    std::vector<std::string> featheringParts; ///< one per blade, "" where none
    RotorAeroDesc aero;
    std::string sourceFile;
    int sourceLine = 0;
};

/// A rotor as closed-form blade-element integrals (aero/BaileyRotor.h), with no
/// blade bodies: forces and torque on its parent part at the hub, the drive
/// torque on the rotor it is geared to. `<bailey_rotor>` (docs/model-format.md).
struct BaileyRotorDesc {
    std::string name, parent;
    int blades = 0;
    int direction = 1;           ///< +1 counter-clockwise seen from the thrust side, -1 clockwise
    Vec3 location, orientation;  ///< hub frame in the parent part frame: z along the thrust, x at azimuth 0 [m], [rad]
    double radius = 0, speed = 0;///< [m], rated speed [rad/s]
    std::string drivenBy;        ///< the rotor it is geared to
    int driveLine = 0;           ///< line of its <drive>, for errors
    double gearRatio = 0;        ///< its speed / the driving rotor's
    double polarInertia = 0;     ///< about its shaft [kg m^2]; the driving hub gets G^2 times this
    double chord = 0, twist = 0, liftSlope = 0, cd0 = 0, tipLoss = 1;
    double flapInertia = 0, flapSpring = 0, delta3 = 0; ///< per blade [kg m^2], [N m/rad]; [rad]
    double blockageHover = 0;    ///< fin blockage: thrust fraction lost in hover
    double blockageVanishSpeed = 1e9; ///< air speed at which blockage has fallen linearly to 0 [m/s]
    AeroBodyDesc::RotorWash wash;///< the main rotor's wake at the hub
    double collective = 0;       ///< blade pitch at the root (before delta3) unless flight controls own it [rad]
    std::string sourceFile;
    int sourceLine = 0;
};

enum class IntegratorKind { RK4, RK3, SemiExplicitEuler2, RKMerson, Kutta3, Heun2, Ros2, Rk3x };

/// Bounds of every run (docs/model-format.md, "Limits"): a fixed step of at least 1 us (the elastic
/// rotor's step is 1e-4 s; below 1 us a double's time loses the step after a day of simulated time)
/// and at most 1e9 steps per run (a one-hour soak at 1e-4 s is 3.6e7 steps): a run's step count is
/// finite and known before it starts.
inline constexpr double kMinStep = 1e-6;          ///< [s]
inline constexpr double kMaxStepsPerRun = 1e9;

struct SimulationSettings {
    double dt = 1e-3;          ///< fixed step [s]
    double duration = 5.0;     ///< default run length [s]
    IntegratorKind integrator = IntegratorKind::RK4;
    double jacobianInterval = 0.1; ///< ros2: simulated time between its forward-difference Jacobians [s]
    double gravity = 9.80665;  ///< [m/s^2], along ground +z (down)
    double outputInterval = 0; ///< CSV row spacing [s]; 0 = every step
    std::vector<std::string> outputs; ///< <output channels="GLOB"/>: CSV columns (property globs); empty = the default set
    int sourceLine = 0;        ///< of <simulation>, 0 when the model has none
    /// <slow_systems divisor="N">GROUP ...</slow_systems>: these systems' states advance once per N
    /// steps (multi-rate); divisor 1 or no groups: every system at the model's step.
    int slowDivisor = 1;
    std::vector<std::string> slowGroups; ///< "engines", "flight_controls"
    int slowSourceLine = 0;              ///< of <slow_systems>
};

/// A scheduled change of one part's mass properties (ice, tip-cap loss).
struct MassChange {
    double time = 0;
    std::string part;
    MassProperties mass;
    int sourceLine = 0;
};

/// Flight control system on one rotor (src/systems/FlightControls.h). When
/// present it owns that rotor's swashplate: pilot positions (controls
/// "fcs.lateral", "fcs.longitudinal", "fcs.collective", "fcs.pedal") go through
/// the primary maps, mixing, SAS and rate-limited actuators to theta0/1s/1c.
struct FlightControlsDesc {
    bool enabled = false;
    std::string rotor;
    std::string tailRotor;   ///< "" = none; else its theta0 follows the pedal channel
    // primary maps as [min, max] angle ranges over the pilot range (linear)
    double lateralRange = 0, longMin = 0, longMax = 0, collMin = 0, collMax = 0, pedalMin = 0, pedalMax = 0; ///< [rad]
    double collectiveToTail = 0, collectiveToLongitudinal = 0;
    double kp = 0, kq = 0, kr = 0, kphi = 0, ktheta = 0, kpsi = 0, authority = 1e9;
    bool sas = true, attitudeHold = false, headingHold = false, cas = true;
    double actuatorTimeConstant = 0.05, actuatorRateLimit = 1e9;
    double lateral = 0, longitudinal = 0, collective = 0.5, pedal = 0; ///< initial pilot positions
    int sourceLine = 0;
};

/// The lift-off scenario's pilot (`rotorsim liftoff`, rotorsim/Scenario.h):
/// its timings and the outer-loop gains of its height hold, trim follow-up
/// and translational-rate hold. `<liftoff>` in a model file; every value has
/// the documented default below (docs/model-format.md).
struct LiftoffDesc {
    bool present = false;
    double groundIdleTime = 10;    ///< [s] engines at ground idle before the pilot selects flight
    double maxRunupTime = 120;     ///< [s] the rotor must be governed by then
    double speedTolerance = 0.01;  ///< |Omega/Omega_ref - 1| that counts as governed
    double speedSettleTime = 3;    ///< [s] governed this long before the collective rises
    double collectiveRate = 0.05;  ///< pilot collective rise rate on the ground [1/s]
    double liftoffRise = 0.3;      ///< rise of the root above its rest height that counts as lift-off [m]
    double hoverHeight = 20;       ///< hover height of the root above the ground [m]
    double climbRate = 1.0;        ///< [m/s]
    double hoverSettleTime = 10;   ///< [s] from reaching the hover height to the start of the hover window
    double hoverDuration = 20;     ///< [s] hover window
    double pilotInterval = 0.01;   ///< the pilot's sample time [s]
    double kHeight = 0.02;         ///< height hold: collective per m of height error [1/m]
    double kClimbRate = 0.05;      ///< collective per m/s of climb-rate error [s/m]
    double kHeightIntegral = 0.004;///< collective rate per m of height error [1/(m s)]
    double kTrimAttitude = 0.5;    ///< stick trim follow-up: stick rate per rad of attitude error [1/(rad s)]
    double kTrimHeading = 0.5;     ///< pedal trim follow-up [1/(rad s)]
    double kVelocity = 0.02;       ///< attitude reference per m/s of ground speed [rad s/m]
    double kVelocityIntegral = 0.002; ///< its integral (finds the hover trim attitude) [rad/m]
    double attitudeRefLimit = 0.26;///< |phi_ref|, |theta_ref - theta_rest| limit [rad]
    int sourceLine = 0;
};

struct ModelDesc {
    std::string name;
    std::string sourceFile;
    std::vector<PartDesc> parts;   ///< parents before children after checkModel()
    std::vector<RotorDesc> rotors;
    std::vector<BaileyRotorDesc> baileyRotors;
    SimulationSettings settings;
    RootInitial initial;
    AtmosphereDesc atmosphere;
    FlightControlsDesc flightControls;
    LiftoffDesc liftoff;
    std::vector<MassChange> massChanges;
    /// Components of kinds without a typed field above (registry kinds, plugins), in file order.
    std::vector<std::shared_ptr<const ComponentDesc>> components;
    /// Extension libraries the model loaded (absolute paths), in order.
    std::vector<std::string> plugins;

    ROTORSIM_API const PartDesc* findPart(const std::string& name) const;
    ROTORSIM_API PartDesc* updPart(const std::string& name);
};

/// Read and check a model file. Throws ModelError naming file, line and
/// element on any malformed input.
ROTORSIM_API ModelDesc loadModel(const std::string& path);
/// Same, from XML text; \p sourceName is used in error messages.
ROTORSIM_API ModelDesc loadModelFromString(const std::string& xml, const std::string& sourceName);
/// Check a description (tree, masses, units already SI) and sort the parts so
/// parents come first. Throws ModelError.
ROTORSIM_API void checkModel(ModelDesc& model);

ROTORSIM_API const char* toString(HingeRole role);
ROTORSIM_API const char* toString(IntegratorKind k);
ROTORSIM_API IntegratorKind integratorFromString(const std::string& s); ///< throws UsageError
/// One of rotorsim's own fixed-step methods (rk4, kutta3, rk3x, heun2, ros2), not a Simbody integrator.
ROTORSIM_API bool isOwnIntegrator(IntegratorKind k);

} // namespace rotorsim
