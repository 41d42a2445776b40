// rotorsim extension API: components. This header includes Simbody: build a
// component library as C++17 against the same Simbody as rotorsim (the host
// API headers, rotorsim/Simulation.h and friends, stay Simbody-free).
//
// A component is one physical model or system of the aircraft: a force on a
// part (the CAE framework's PartForce), a set of states with their
// derivatives (inflow, engines, actuators), or a value others read. One
// Simulation builds one instance of each from the model description:
//
//   build(ctx)          add forces, constraints and states to the Simbody system
//   connect(ctx)        find the components it talks to (by path or interface)
//   bindProperties(b)   name its outputs, inputs and parameters in the property tree
//   realizeTopology()   allocate its lazy cache entries (values computed once per state)
//   calcStateDerivatives / initializeState   its continuous states
//   beforeStep(ctx)     discrete work between steps (events, malfunctions, gusts)
//
// Rules that keep every output the output of the state it is reported for:
// inputs and parameters live in the State (ParamRef), loads that several
// readers need are Simbody lazy cache entries (Cache<T>), and nothing is
// written to a member while a state is being realized.
#pragma once
#include "rotorsim/Export.h"
#include "rotorsim/Model.h"
#include "rotorsim/Properties.h"
#include "rotorsim/RotorLoads.h"
#include "rotorsim/plugin/Registry.h"

#include <Simbody.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace rotorsim {
class Assembly;
namespace framework {
class ComponentSubsystem;
class PropertyTree;
} // namespace framework
} // namespace rotorsim

namespace rotorsim::plugin {

/// Where a part lives in the Simbody tree. Coincident pins (massless parts with
/// one child at the same point) may share one Universal or Gimbal mobilizer;
/// the part's hinge angle is then coordinate qIndex of that mobilizer, times qSign.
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

/// A blade body with the radius of its frame origin from the shaft (hinges at zero).
struct BladeBody {
    std::string part;
    BuiltPart body;
    double r0 = 0; ///< [m]
};

/// A rotor's structure as built: hub, feathering hinges, blade bodies. Frames: J the hub
/// joint frame (= shaft frame S: z up the shaft, x towards azimuth zero), fixed in the hub's parent.
struct RotorStructure {
    RotorDesc desc;
    BuiltPart hub;
    std::vector<BuiltPart> feathering;               ///< per blade; mobod invalid where none
    std::vector<double> azimuthOffset;               ///< blade azimuth at hub q = 0 [rad]
    std::vector<std::vector<BladeBody>> bladeBodies; ///< per blade, root to tip (bodies with mass)
    SimTK::MobilizedBodyIndex hubParent;
    SimTK::Transform X_PJ;                           ///< shaft frame S in the hub's parent body
    /// Shaft frame S in ground.
    SimTK::Transform calcShaftFrame(const SimTK::SimbodyMatterSubsystem& m, const SimTK::State& s) const {
        return m.getMobilizedBody(hubParent).getBodyTransform(s) * X_PJ;
    }
};

/// Air at the aircraft (International Standard Atmosphere, offset), SI.
struct AirState {
    double density = 0, pressure = 0, temperature = 0, speedOfSound = 0;
};

/// An input or parameter value kept in the State (one Simbody discrete variable
/// holds them all), so a change invalidates every value computed from it and a
/// copy of the State carries it.
class ROTORSIM_API ParamRef {
public:
    ParamRef() = default;
    double get(const SimTK::State& s) const;
    /// Every input and parameter at \p s at once, for a component that reads many per evaluation:
    /// const auto& P = ref.values(s); ... ref.in(P).
    const std::vector<double>& values(const SimTK::State& s) const;
    double in(const std::vector<double>& values) const { return values[static_cast<size_t>(m_index)]; }
    bool isValid() const { return m_sub != nullptr; }
    int getIndex() const { return m_index; }

private:
    friend class rotorsim::framework::ComponentSubsystem;
    ParamRef(const framework::ComponentSubsystem* sub, int i) : m_sub(sub), m_index(i) {}
    const framework::ComponentSubsystem* m_sub = nullptr;
    int m_index = -1;
};

/// One component's continuous states (Simbody Z variables of the component subsystem).
class ROTORSIM_API StateBlock {
public:
    StateBlock() = default;
    int size() const { return m_n; }
    int start() const { return m_start; }
    double get(const SimTK::State& s, int k) const;
    void set(SimTK::State& s, int k, double v) const;
    /// Every state of the component subsystem at \p s at once (a component reading several):
    /// const auto& z = block.values(s); ... block.in(z, k).
    const SimTK::Vector& values(const SimTK::State& s) const;
    double in(const SimTK::Vector& z, int k) const { return z[m_start + k]; }
    /// In calcStateDerivatives: this block's part of zdot.
    static double& at(SimTK::Vector& zdot, const StateBlock& b, int k) { return zdot[b.m_start + k]; }

private:
    friend class rotorsim::framework::ComponentSubsystem;
    StateBlock(const framework::ComponentSubsystem* sub, int start, int n) : m_sub(sub), m_start(start), m_n(n) {}
    const framework::ComponentSubsystem* m_sub = nullptr;
    int m_start = 0, m_n = 0;
};

/// A value computed at most once per state (a Simbody lazy cache entry): invalidated
/// by any change of time, q, u, z, an input or a parameter.
template <class T>
class Cache {
public:
    /// Call from Component::realizeTopology.
    void allocate(SimTK::State& s, SimTK::SubsystemIndex sub) const {
        m_sub = sub;
        m_index = s.allocateCacheEntryWithPrerequisites(sub, SimTK::Stage::Velocity, SimTK::Stage::Infinity, false, false,
                                                        true, {}, {}, new SimTK::Value<T>());
    }
    /// The value at \p s (realized to Velocity), computing it with calc(T&) when needed.
    template <class Calc>
    const T& get(const SimTK::State& s, Calc&& calc) const {
        if (!s.isCacheValueRealized(m_sub, m_index)) {
            calc(static_cast<SimTK::Value<T>&>(s.updCacheEntry(m_sub, m_index)).upd());
            s.markCacheValueRealized(m_sub, m_index);
        }
        return static_cast<const SimTK::Value<T>&>(s.getCacheEntry(m_sub, m_index)).get();
    }

private:
    mutable SimTK::SubsystemIndex m_sub;
    mutable SimTK::CacheEntryIndex m_index;
};

/// Options of a bound output.
struct OutputOptions {
    bool csvDefault = true;                      ///< in the CSV's default channel set
    SimTK::Stage stage = SimTK::Stage::Velocity; ///< stage the state is realized to before reading
};

/// Binds a component's properties under its path. Names are given without the unit
/// suffix: output("thrust", "N", ...) under "rotor/main" is rotor/main/thrust_N.
class ROTORSIM_API PropertyBinder {
public:
    PropertyBinder(framework::PropertyTree& tree, framework::ComponentSubsystem& sub, std::string prefix);
    /// The binder for a sub-path, e.g. child("blade[1]").
    PropertyBinder child(const std::string& segment) const;
    /// A binder at an absolute prefix ("engine[1]"), for components that own several items.
    PropertyBinder at(const std::string& absolutePrefix) const;
    const std::string& getPrefix() const { return m_prefix; }

    /// A read-only value computed from the state.
    void output(const std::string& name, const std::string& unit, const std::string& description,
                std::function<double(const SimTK::State&)> get, OutputOptions opt = {});
    /// A command from outside (pilot, host, script), settable in [lo, hi].
    ParamRef input(const std::string& name, const std::string& unit, const std::string& description, double initial,
                   double lo = -1e300, double hi = 1e300);
    /// A switch: 0 (off) or 1 (on).
    ParamRef inputSwitch(const std::string& name, const std::string& description, bool initial);
    /// A model constant that may be changed while running, settable in [lo, hi].
    ParamRef parameter(const std::string& name, const std::string& unit, const std::string& description, double initial,
                       double lo = -1e300, double hi = 1e300);
    /// A value of the component's own kept in the State but not in the tree (a latched
    /// malfunction, an event done): written between steps with StepContext::setParameter.
    ParamRef discreteState(double initial);
    /// An input that another component owns: reads \p get; writing fails with \p why.
    void owned(const std::string& name, const std::string& unit, const std::string& description,
               std::function<double(const SimTK::State&)> get, const std::string& why);
    /// An old (pre-tree) name kept as a documented alias of a property bound here.
    void alias(const std::string& oldName, const std::string& nameWithSuffix);
    /// The full name a property gets: prefix/name_suffix.
    std::string fullName(const std::string& name, const std::string& unit) const;

private:
    framework::PropertyTree* m_tree;
    framework::ComponentSubsystem* m_sub;
    std::string m_prefix;
};

class Component;

/// What a component reaches while it builds and connects.
class ROTORSIM_API BuildContext {
public:
    explicit BuildContext(Assembly& a) : m_a(a) {}
    const ModelDesc& getModel() const;
    SimTK::MultibodySystem& updSystem();
    SimTK::SimbodyMatterSubsystem& updMatter();
    SimTK::GeneralForceSubsystem& updForces();
    SimTK::SubsystemIndex getComponentSubsystemIndex() const;
    /// The subsystem that holds the components' states (rotorsim internal: its header is private).
    const framework::ComponentSubsystem& getComponentSubsystem() const;
    /// The body a part is on; ModelError naming \p file, \p line, \p element when the part is
    /// unknown or a massless hinge merged into another body's mobilizer.
    SimTK::MobilizedBodyIndex findBody(const std::string& part, const std::string& file, int line,
                                       const std::string& element) const;
    /// How a part was built; nullptr for an unknown part.
    const BuiltPart* findPart(const std::string& part) const;
    /// A rotor's structure; nullptr if none of that name.
    const RotorStructure* findRotor(const std::string& name) const;
    const std::vector<RotorStructure>& getRotors() const;
    /// Continuous states owned by \p owner, named for messages ("rotor/main/inflow/lambda0").
    StateBlock addStates(Component& owner, const std::vector<std::string>& names);
    /// Another component by its path ("rotor/main", "atmosphere"); nullptr if none.
    Component* findComponent(const std::string& path) const;
    /// The first component at \p path offering interface T (dynamic_cast), nullptr if none.
    template <class T>
    T* findInterface(const std::string& path) const; // defined after Component
    const std::vector<std::unique_ptr<Component>>& getComponents() const;
    /// A warning for the user (Simulation::getWarnings), one sentence.
    void addWarning(const std::string& text);
    /// Inertia of a part and everything outboard of it about the part's pin axis, hinges at zero [kg m^2].
    double calcInertiaOutboard(const std::string& part) const;
    /// Add mass to a part before the system is realized (e.g. a geared rotor's inertia on its driver's hub):
    /// \p m in the part frame, combined with the part's own.
    void addPartMass(const std::string& part, const MassProperties& m);
    /// Number items across the aircraft in build order: the first of \p count indices (from 0) of
    /// \p family ("engine": engine[1], engine[2], ... over every engine-driven rotor).
    int claimIndex(const std::string& family, int count);
    /// Name a Simbody force the component added (for the per-force diagnostics).
    void nameForce(const std::string& name);

private:
    Assembly& m_a;
};

/// Discrete work between steps.
class ROTORSIM_API StepContext {
public:
    virtual ~StepContext();
    /// The state the next step starts from (realized to Velocity).
    virtual const SimTK::State& getState() const = 0;
    virtual double getTime() const = 0;
    virtual double getStepSize() const = 0;
    /// Set an input or parameter of this or another component (through the property tree).
    virtual void setProperty(const std::string& name, double value) = 0;
    virtual double getProperty(const std::string& name) const = 0;
    virtual void setParameter(const ParamRef& p, double value) = 0;
    virtual MassProperties getMassProperties(const std::string& part) const = 0;
    /// Change a part's mass properties (part frame, inertia about the new centre of mass);
    /// time and state are kept.
    virtual void setMassProperties(const std::string& part, const MassProperties& m) = 0;
    /// The state the next step starts from, to change a discrete variable the component allocated
    /// in realizeTopology (e.g. a random generator's state, so that a snapshot carries it).
    virtual SimTK::State& updState() = 0;
};

class ROTORSIM_API Component {
public:
    explicit Component(std::string path) : m_path(std::move(path)) {}
    virtual ~Component();
    Component(const Component&) = delete;
    Component& operator=(const Component&) = delete;
    /// Its place in the property tree: "rotor/main", "contact/left_main", "atmosphere".
    const std::string& getPath() const { return m_path; }

    virtual void build(BuildContext& ctx) = 0;
    virtual void connect(BuildContext&) {}
    virtual void bindProperties(PropertyBinder&) {}
    /// Allocate cache entries (Cache<T>::allocate) in the component subsystem \p sub.
    virtual void realizeTopology(SimTK::State&, SimTK::SubsystemIndex) const {}
    /// Derivatives of this component's StateBlocks: write zdot at their indices.
    virtual void calcStateDerivatives(const SimTK::State&, SimTK::Vector& /*zdot*/) const {}
    /// Initial values of its states (and anything that follows from the initial state).
    virtual void initializeState(SimTK::State&) const {}
    virtual void beforeStep(StepContext&) {}

    // --- multi-rate (<simulation><slow_systems divisor="N">GROUP ...</slow_systems>) ---
    // A component of a slow group has its states advanced at N model steps: its derivatives are
    // sampled once per N steps and held (Adams-Bashforth 2) in between, except for the states it
    // names as fast (e.g. a turbine speed coupled stiffly to the rotor).
    /// The slow group this component belongs to ("engines", "flight_controls"), nullptr for none.
    virtual const char* getSlowGroup() const { return nullptr; }
    /// Of a slow-group component: the shortest time constant of its slow states [s] (the slow step
    /// must stay below it: Adams-Bashforth 2 is stable on a lag for H / tau < 1).
    virtual double getSlowTimeConstant(const SimTK::State&) const { return 0; }
    /// Of a slow-group component: the z indices of its states that stay at the model's step.
    virtual std::vector<int> getFastStateIndices() const { return {}; }
    /// Of a slow-group component running slow: the derivatives of those fast states only.
    virtual void calcFastStateDerivatives(const SimTK::State&, SimTK::Vector& /*zdot*/) const {}
    /// Of a slow-group force component: true when its force may be sampled at the slow step's start
    /// and extrapolated over it (airframe aerodynamics, an analytic tail rotor), false when it must
    /// be computed at every evaluation (a drive's torque through a stiff coupling).
    virtual bool hasSlowForce() const { return false; }

private:
    std::string m_path;
};

template <class T>
T* BuildContext::findInterface(const std::string& path) const {
    for (const auto& c : getComponents())
        if (c->getPath() == path)
            if (auto* t = dynamic_cast<T*>(c.get())) return t;
    return nullptr;
}

// --- interfaces components offer each other (found at connect time) ----------

/// The air: ISA at the model's altitude with its temperature offset, the wind and the gust.
class ROTORSIM_API AtmosphereModel {
public:
    virtual ~AtmosphereModel();
    virtual AirState calcAir(const SimTK::State& s) const = 0;
    /// Steady wind plus the current gust, in ground (NED) [m/s].
    virtual SimTK::Vec3 calcWind(const SimTK::State& s) const = 0;
    /// Height of the ground plane in the ground frame (z, NED) [m].
    virtual double getGroundLevel(const SimTK::State& s) const = 0;
};

/// A rotor's blade-pitch controls: theta = theta0 + theta1s sin(psi) + theta1c cos(psi).
class ROTORSIM_API PitchControlled {
public:
    virtual ~PitchControlled();
    virtual SwashplateControls calcControls(const SimTK::State& s) const = 0;
    /// Hand the controls to another component (flight controls): from then on they come from
    /// \p source, and writing the rotor's own control inputs fails naming \p owner.
    virtual void takeControls(const std::string& owner, std::function<SwashplateControls(const SimTK::State&)> source) = 0;
};

/// The main rotor's wake as the airframe sees it: mean induced velocity and wake skew.
struct RotorWake {
    SimTK::Transform X_GS;  ///< shaft frame in ground
    double lambda0 = 0, mu = 0, lambdaClimb = 0, omegaR = 0, skew = 0; ///< skew chi [rad], 0 in hover
    double psiDownwind = 0; ///< azimuth of the downwind direction [rad]
    double radius = 0;
    int direction = 1;
};

class ROTORSIM_API WakeSource {
public:
    virtual ~WakeSource();
    virtual RotorWake calcWake(const SimTK::State& s) const = 0;
};

/// A component that is a force element (the first design's PartForce): addForce() in build()
/// puts one Simbody Force::Custom into the system that calls calcForce at every evaluation.
class ROTORSIM_API ForceComponent : public Component {
public:
    using Component::Component;
    /// Add body forces (ground frame, at body origins) and mobility forces at \p s.
    virtual void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                           SimTK::Vector& mobilityForces) const = 0;
    /// Potential energy stored in the element (springs), for energy checks [J].
    virtual double calcPotentialEnergy(const SimTK::State&) const { return 0; }

protected:
    void addForce(BuildContext& ctx);
};

/// A rotor that reports its loads (Simulation::getRotorLoads). The hub reaction (hubRoll,
/// hubPitch, hubForce*) of a rotor with blade bodies is filled in by the simulation.
class ROTORSIM_API LoadsReporter {
public:
    virtual ~LoadsReporter();
    virtual RotorLoads calcRotorLoads(const SimTK::State& s) const = 0;
    /// True when the rotor's blades are bodies of the tree (the hub reaction is then Simbody's).
    virtual bool hasBladeBodies() const = 0;
};

/// Helpers for component code.
ROTORSIM_API SimTK::Vec3 toSimTK(const Vec3& v);
/// Body-fixed x-y-z rotation from the model file's three angles [rad].
ROTORSIM_API SimTK::Rotation rotationXYZ(const Vec3& a);
ROTORSIM_API SimTK::MassProperties toSimbody(const MassProperties& m);

} // namespace rotorsim::plugin
