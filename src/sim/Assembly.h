// Description -> Simbody multibody system. Private header: includes Simbody,
// so only the simulation layer's sources include it.
#pragma once
#include "rotorsim/Model.h"
#include "systems/FlightControls.h"

#include <Simbody.h>

#include <memory>
#include <string>
#include <vector>

namespace rotorsim {

struct RotorAeroRuntime;
struct EngineSystemRuntime;
struct AeroBodyRuntime;
struct BaileyRuntime;
namespace aero { struct BodyAeroLoads; }

/// Where a part lives in the Simbody tree. Coincident pins (massless parts
/// with one child at the same point) share one Universal or Gimbal mobilizer;
/// each part's hinge angle is then coordinate qIndex of that mobilizer, times qSign.
struct BuiltPart {
    SimTK::MobilizedBodyIndex mobod;
    int qIndex = 0;
    double qSign = 1;
    bool isPin = false;
    bool isFree = false;
    bool ownsBody = true; ///< false for a massless hinge merged into its child's mobilizer

    double getQ(const SimTK::SimbodyMatterSubsystem& m, const SimTK::State& s) const {
        return qSign * m.getMobilizedBody(mobod).getOneQ(s, qIndex);
    }
    double getU(const SimTK::SimbodyMatterSubsystem& m, const SimTK::State& s) const {
        return qSign * m.getMobilizedBody(mobod).getOneU(s, qIndex);
    }
    void applyTorque(const SimTK::SimbodyMatterSubsystem& m, const SimTK::State& s, double tau,
                     SimTK::Vector& mobilityForces) const {
        m.getMobilizedBody(mobod).applyOneMobilityForce(s, qIndex, qSign * tau, mobilityForces);
    }
};

struct PinRuntime {
    BuiltPart joint;
    HingeSpring spring;
    mutable int qi = -1, ui = -1; ///< index into the State's q and u, found on first use (topology is fixed)
};

/// Values the force adapters and constraints read while running. Owned by the
/// Assembly; adapters hold a pointer. One per System (no globals).
struct RotorRuntime {
    RotorDesc desc;
    BuiltPart hub;
    std::vector<BuiltPart> feathering;                   ///< per blade; mobod invalid if none
    std::vector<double> azimuthOffset;                   ///< blade azimuth at hub q = 0 [rad]
    SwashplateControls controls;
    std::vector<double> linkStiffness, linkDamping;     ///< per blade, pitch-link mode
    std::shared_ptr<RotorAeroRuntime> aero;              ///< blade-element aerodynamics, null if none
    std::shared_ptr<EngineSystemRuntime> engines;        ///< engines and drive train, null if none
    double driveTorque = 0; ///< base torque [N m]
    double speedRef = 0;    ///< governor reference [rad/s]
    double engineMode = 2;  ///< 0 ground idle, 1 flight idle, 2 flight (engines drive mode)
    // geared drive: driving rotor, shaft stiffness / damping, initial angles (no preload)
    int gearedTo = -1;
    double shaftK = 0, shaftC = 0, psiDriver0 = 0, psiDriven0 = 0;
    double shaftJ = 0; ///< driven side's inertia about the shaft [kg m^2]
    mutable double lastDriveTorque = 0;
};

struct ContactRuntime {
    ContactDesc desc;
    SimTK::MobilizedBodyIndex body;
    SimTK::Vec3 p_BC;        ///< contact point in the body frame
    std::string part;
};
/// Normal and friction force of one contact at a state, in ground [N].
/// Flight controls on the system: the component, the rotor it drives, the pilot's inputs.
struct FcsRuntime {
    mutable systems::FlightControls model; ///< switches may change while running
    int rotor = -1;
    int tailRotor = -1;
    int baileyTail = -1;   ///< index into Assembly::bailey when the tail rotor is a Bailey rotor
    mutable systems::FcsInputs pilot; ///< positions, switches-free references; rates filled from the state
    SimTK::MobilizedBodyIndex root;
    mutable double tailPitch = 0;     ///< tail-rotor collective from the actuators [rad]
};

class Assembly {
public:
    explicit Assembly(const ModelDesc& model, bool mergeCoincidentHinges = true);
    Assembly(const Assembly&) = delete;

    /// Initial state: hinge angles and rates, root pose and velocity, hub speeds.
    SimTK::State makeInitialState() const;
    /// Change one part's mass properties; returns the new state with time, q,
    /// u and z copied from \p old (the old state is invalid afterwards).
    SimTK::State changeMass(const std::string& part, const MassProperties& m, const SimTK::State& old);

    const ModelDesc& getModel() const { return m_model; }
    int findPart(const std::string& name) const; ///< index into parts, -1 if none
    double calcInertiaOutboard(int part) const;  ///< about the part's pin axis [kg m^2]
    bool hasConstraints() const { return m_numConstraints > 0; }

    // Data first: the System's adapters point into it.
    ModelDesc m_model;
    mutable std::vector<RotorRuntime> rotors; // controls are written by the flight-control subsystem while realizing
    std::vector<PinRuntime> pins;
    std::vector<BuiltPart> parts; ///< parallel to m_model.parts
    std::vector<ContactRuntime> contacts;
    std::vector<std::shared_ptr<AeroBodyRuntime>> airframe;
    std::vector<std::shared_ptr<BaileyRuntime>> bailey; ///< analytic (Bailey-type) rotors
    std::shared_ptr<FcsRuntime> fcs;
    SimTK::SubsystemIndex fcsSubsystem;
    /// Steady wind plus the current turbulence gust, in ground [m/s] (gust frozen over a step).
    SimTK::Vec3 calcWind() const {
        const auto& w = m_model.atmosphere.wind;
        return SimTK::Vec3(w.x, w.y, w.z) + gust;
    }
    SimTK::Vec3 gust{0};

    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter;
    SimTK::GeneralForceSubsystem forces;
    std::vector<std::string> qNames, uNames, zNames; ///< state variable names, by q, u and z index
    SimTK::SubsystemIndex inflowSubsystem;            ///< owner of the inflow states, invalid if none
    SimTK::SubsystemIndex engineSubsystem;            ///< owner of the engine states, invalid if none
    /// Part frame in the frame of an ancestor part at zero hinge angles; false if not a descendant.
    bool calcX_AncestorPart(int ancestor, int part, SimTK::Transform& X) const;

private:
    int m_numConstraints = 0;
};

SimTK::MassProperties toSimbody(const MassProperties& m);
/// Body-fixed x-y-z rotation from the model file's three angles [rad].
inline SimTK::Rotation rotationXYZ(const Vec3& a) {
    return SimTK::Rotation(SimTK::BodyRotationSequence, a.x, SimTK::XAxis, a.y, SimTK::YAxis, a.z, SimTK::ZAxis);
}

/// Force adapters (HingeForces.cpp): one for all hinge springs, dampers and
/// stops; one for all rotor drive torques.
void addHingeForces(Assembly& a);
void addDriveForces(Assembly& a);
void addPitchLinkForces(Assembly& a);
void addGroundContacts(Assembly& a);
void addAirframeAerodynamics(Assembly& a);
void addBaileyRotors(Assembly& a);
void addEngines(Assembly& a);
void addFlightControls(Assembly& a);
/// Swashplate controls of a rotor at a state: from the flight-control
/// actuator states when the flight controls drive this rotor, else the
/// rotor's set controls. Force adapters read this, never a value cached by
/// another stage's realization.
SwashplateControls calcControlsAt(const Assembly& a, const RotorRuntime& r, const SimTK::State& s);
void initFlightControls(const Assembly& a, SimTK::State& s);
systems::FcsInputs calcFcsInputs(const Assembly& a, const SimTK::State& s);
/// Force and moment of one airframe surface at a state, in ground (force at its point).
std::pair<SimTK::Vec3, SimTK::Vec3> calcAeroBodyLoads(const Assembly& a, const AeroBodyRuntime& b, const SimTK::State& s,
                                                      aero::BodyAeroLoads* out = nullptr);
/// Rotor-wash velocity added at an airframe surface, in ground [m/s]; the downwash factor used.
SimTK::Vec3 calcRotorWash(const Assembly& a, const AeroBodyRuntime& b, const SimTK::State& s, double* factorOut = nullptr);
/// Main-rotor wake velocity at a point p_G (ground frame) [m/s], the wash factor in *factorOut.
SimTK::Vec3 calcRotorWashAt(const Assembly& a, const AeroBodyDesc::RotorWash& wash, int washRotor, const SimTK::Vec3& p_G,
                            const SimTK::State& s, double* factorOut = nullptr);

SimTK::Vec3 calcContactForce(const Assembly& a, const ContactRuntime& c, const SimTK::State& s);

/// Commanded pitch and its derivative with respect to azimuth.
inline void calcSwashplatePitch(const SwashplateControls& c, double psi, double& theta, double& dtheta) {
    const double s = std::sin(psi), co = std::cos(psi);
    theta = c.theta0 + c.theta1s * s + c.theta1c * co;
    dtheta = c.theta1s * co - c.theta1c * s;
}

} // namespace rotorsim
