// Model file reader: XML -> ModelDesc. Every element is read through Elem (XmlElem.h),
// which checks presence, numbers and units, and rejects any attribute or
// child it was not asked for. The element vocabulary is documented in
// docs/model-format.md; keep the two in step.
#include "model/MassMath.h"
#include "rotorsim/Math.h"
#include "model/RotorSpec.h"
#include "model/Table.h"
#include "model/Units.h"
#include "model/XmlElem.h"
#include "rotorsim/Error.h"
#include "rotorsim/Model.h"
#include "framework/PluginLoader.h"
#include "rotorsim/plugin/Plugin.h"
#include "rotorsim/plugin/Registry.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <system_error>

namespace rotorsim {


namespace xml {

using tinyxml2::XMLElement;
namespace fs = std::filesystem;
using namespace units;

MassProperties readMass(Elem& e, bool massRequired) {
    MassProperties m;
    auto massEl = e.child("mass");
    if (!massEl) {
        if (massRequired) e.fail("missing required <mass> (a mass (kg, lb, slug))");
        return m;
    }
    m.mass = massEl->values(kMass, 1)[0];
    if (m.mass < 0) massEl->fail("negative mass " + std::to_string(m.mass) + " kg; expected a mass >= 0");
    if (m.mass > 0 && m.mass < kMinPositiveMass) massEl->fail("mass " + fmtNum(m.mass) + " kg is below 1e-6 kg (1 mg): 0 (massless) or a real mass");
    m.com = e.vec3("com", kLength, Vec3{});
    auto in = e.child("inertia");
    if (in) {
        auto v = in->values(kInertia, 0);
        if (v.size() != 3 && v.size() != 6)
            in->fail("expected 3 (Ixx Iyy Izz) or 6 (Ixx Iyy Izz Ixy Ixz Iyz) numbers in value");
        m.Ixx = v[0]; m.Iyy = v[1]; m.Izz = v[2];
        if (v.size() == 6) { m.Ixy = v[3]; m.Ixz = v[4]; m.Iyz = v[5]; }
        double ev[3];
        principalMoments(m, ev);
        const double tol = 1e-9 * std::max({std::fabs(ev[0]), std::fabs(ev[2]), 1e-12});
        if (ev[0] < -tol)
            in->fail("inertia is not positive semi-definite (principal moment " + std::to_string(ev[0]) + " kg*m^2)");
        if (ev[0] + ev[1] < ev[2] - tol)
            in->fail("non-physical inertia: principal moments " + std::to_string(ev[0]) + ", " + std::to_string(ev[1]) + ", " +
                     std::to_string(ev[2]) + " kg*m^2 violate the triangle inequality (each <= sum of the other two)");
        if (m.mass == 0 && ev[2] > 0) in->fail("a part with zero mass cannot have inertia");
    }
    return m;
}


void readSpring(Elem& e, HingeSpring& s) {
    s.stiffness = e.quantity("stiffness", kRotStiffness, 0.0);
    s.damping = e.quantity("damping", kRotDamping, 0.0);
    s.restAngle = e.quantity("rest_angle", kAngle, 0.0);
    if (auto d = e.child("damper")) {
        s.damperForceVsRate = readTable(*d, kVelocity, kForce);
        s.damperArm = d->quantity("arm", kLength, std::nullopt, "the damper's lever arm about the hinge");
        if (s.damperArm <= 0) d->fail("lever arm must be positive");
        d->finish();
    }
    if (auto st = e.child("stops")) {
        s.hasStops = true;
        s.lowerStop = st->quantity("lower", kAngle, std::nullopt);
        s.upperStop = st->quantity("upper", kAngle, std::nullopt);
        s.stopStiffness = st->quantity("stiffness", kRotStiffness, std::nullopt);
        s.stopDamping = st->quantity("damping", kRotDamping, 0.0);
        if (s.lowerStop >= s.upperStop) st->fail("lower stop must be below the upper stop");
        if (s.stopStiffness <= 0) st->fail("stop stiffness must be positive");
        if (s.stopDamping < 0) st->fail("stop damping must not be negative");
        st->finish();
    }
    if (s.stiffness < 0) e.fail("stiffness must not be negative");
    if (s.damping < 0) e.fail("damping must not be negative");
}

// The joint's axis (pin, slider), normalised; a zero axis is an error at the joint's line.
Vec3 readJointAxis(Elem& e, const char* what) {
    const Vec3 a = e.vec3("axis", kDimless, std::nullopt);
    const double n = std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
    if (!(n >= 1e-12)) e.fail(std::string(what) + " axis must not be zero");
    return Vec3{a.x / n, a.y / n, a.z / n};
}

/// <initial> of a free root: position; attitude (Euler) or quaternion; velocity (ground), body_velocity
/// or airspeed with flight_path and sideslip; angular_velocity (body axes).
void readInitial(Elem& init, RootInitial& in) {
    in.position = init.vec3("position", kLength, Vec3{});
    const bool hasEuler = init.child("attitude").has_value(), hasQuat = init.child("quaternion").has_value();
    if (hasEuler && hasQuat) init.fail("give the attitude as <attitude> (Euler angles) or as <quaternion>, not both");
    in.euler = init.vec3("attitude", kAngle, Vec3{});
    if (auto q = init.child("quaternion")) {
        const auto v = q->values(kDimless, 4);
        const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
        if (!(n > 1e-9)) q->fail("quaternion (w x y z) must not be zero");
        if (std::fabs(n - 1) > 1e-3) q->fail("quaternion (w x y z) must be a unit quaternion (norm " + std::to_string(n) + ")");
        in.hasQuaternion = true;
        for (int k = 0; k < 4; ++k) in.quaternion[static_cast<size_t>(k)] = v[static_cast<size_t>(k)] / n;
        q->finish();
    }
    const int forms = int(init.child("velocity").has_value()) + int(init.child("body_velocity").has_value()) + int(init.child("airspeed").has_value());
    if (forms > 1) init.fail("give one of <velocity> (ground axes), <body_velocity> or <airspeed> (with <flight_path>, <sideslip>)");
    in.velocity = init.vec3("velocity", kVelocity, Vec3{});
    if (init.child("body_velocity")) {
        in.velocityForm = RootInitial::Velocity::Body;
        in.bodyVelocity = init.vec3("body_velocity", kVelocity, std::nullopt);
    }
    if (init.child("airspeed")) {
        in.velocityForm = RootInitial::Velocity::Airspeed;
        in.airspeed = init.quantity("airspeed", kVelocity, std::nullopt, "true airspeed");
        in.flightPath = init.quantity("flight_path", kAngle, 0.0, "flight-path angle, climb positive");
        in.sideslip = init.quantity("sideslip", kAngle, 0.0);
        if (in.airspeed < 0) init.fail("airspeed must not be negative");
        if (std::fabs(in.flightPath) > kPi / 2 || std::fabs(in.sideslip) > kPi / 2) init.fail("flight_path and sideslip must be within +-90 deg");
    } else if (init.child("flight_path") || init.child("sideslip")) {
        init.fail("<flight_path> and <sideslip> go with <airspeed>");
    }
    in.angularVelocity = init.vec3("angular_velocity", kAngularRate, Vec3{});
    init.finish();
}

Joint readJoint(Elem& e) {
    Joint j;
    const std::string type = e.choice("type", {"free", "ground", "rigid", "pin", "slider"}, std::nullopt);
    j.type = type == "free" ? JointType::Free
           : type == "ground" ? JointType::Ground
           : type == "rigid" ? JointType::Rigid
           : type == "pin" ? JointType::Pin : JointType::Slider;
    j.location = e.vec3("location", kLength, Vec3{});
    j.orientation = e.vec3("orientation", kAngle, Vec3{});
    if (j.type == JointType::Pin) {
        j.axis = readJointAxis(e, "pin");
        readSpring(e, j.spring);
        j.initialAngle = e.quantity("initial_angle", kAngle, 0.0);
        j.initialRate = e.quantity("initial_rate", kAngularRate, 0.0);
    }
    if (j.type == JointType::Slider) {
        // one translation along the axis; no spring, damper or stops (a pin's)
        j.axis = readJointAxis(e, "slider");
        j.initialAngle = e.quantity("initial_position", kLength, 0.0); // [m]: the joint's q at t = 0
        j.initialRate = e.quantity("initial_velocity", kVelocity, 0.0);
    }
    e.finish();
    return j;
}

void readEngines(Elem& d, EngineSystemDesc& es) {
    es.gearRatio = d.quantity("gear_ratio", kDimless, std::nullopt, "turbine speed / rotor speed");
    es.lossFraction = d.quantity("loss", kDimless, 0.0);
    es.accessoryTorque = d.quantity("accessory_torque", kTorque, 0.0);
    es.governorKp = d.quantity("governor_kp", kDimless, 5.0);
    es.governorKi = d.quantity("governor_ki", dim(0, 0, -1, 0), 2.0);
    es.governorCollectiveGain = d.quantity("governor_collective_gain", kPerAngle, 0.0);
    es.governorCollectiveReference = d.quantity("governor_collective_reference", kAngle, 0.0);
    if (es.governorCollectiveGain < 0) d.fail("governor_collective_gain must not be negative");
    if (es.accessoryTorque < 0) d.fail("accessory_torque (a load on the drive train) must not be negative");
    if (es.governorKp < 0 || es.governorKi < 0) d.fail("governor_kp and governor_ki must not be negative");
    es.flightIdleWf = d.quantity("flight_idle_fuel", kDimless, 0.3);
    if (!(es.flightIdleWf > 0 && es.flightIdleWf <= 1)) d.fail("flight_idle_fuel (a share of the fuel flow) must be in (0, 1]");
    const std::string mode = d.choice("engine_mode", {"ground_idle", "flight_idle", "flight"}, std::string("flight"));
    es.mode = mode == "ground_idle"   ? EngineSystemDesc::Mode::GroundIdle
              : mode == "flight_idle" ? EngineSystemDesc::Mode::FlightIdle
                                      : EngineSystemDesc::Mode::Flight;
    es.startRunning = d.choice("engine_start", {"stopped", "running"}, std::string("stopped")) == "running";
    if (es.gearRatio <= 0) d.fail("gear_ratio must be positive");
    if (es.lossFraction < 0 || es.lossFraction >= 1) d.fail("loss must be in [0, 1)");
    for (auto& e : d.children("engine")) {
        EngineDesc en;
        en.name = e.nameAttr("name");
        for (const auto& o : es.engines)
            if (o.name == en.name) e.fail("duplicate engine name '" + en.name + "'");
        en.ratedTorque = e.quantity("rated_torque", kTorque, std::nullopt, "turbine torque at 100 % Ng, N*m");
        en.ratedTurbineSpeed = e.quantity("rated_turbine_speed", kAngularRate, std::nullopt);
        en.turbineInertia = e.quantity("turbine_inertia", kInertia, std::nullopt);
        en.clutchDamping = e.quantity("clutch_damping", kRotDamping, std::nullopt, "freewheel coupling, N*m*s/rad");
        en.ngIdle = e.quantity("ng_idle", kDimless, 0.6);
        en.wfIdle = e.quantity("wf_idle", kDimless, 0.15);
        en.fuelLag = e.quantity("fuel_lag", kTime, 0.05);
        en.ggTimeConstant = e.quantity("gas_generator_time_constant", kTime, 0.6);
        en.torqueLead = e.quantity("torque_lead", kTime, 0.2);
        en.torqueLag = e.quantity("torque_lag", kTime, 0.4);
        en.turbineLoss = e.quantity("turbine_loss", kDimless, 0.03);
        en.maxNg = e.quantity("max_ng", kDimless, 1.0);
        en.maxCorrectedNg = e.quantity("max_corrected_ng", kDimless, 1.0);
        en.maxPowerSeaLevel = e.quantity("max_power_sea_level", dim(1, 2, -3, 0), 0.0);
        if (!(en.maxNg > en.ngIdle && en.maxNg <= 2) || !(en.maxCorrectedNg > en.ngIdle && en.maxCorrectedNg <= 2))
            e.fail("max_ng and max_corrected_ng must be above ng_idle and at most 2");
        if (en.maxPowerSeaLevel < 0) e.fail("max_power_sea_level must not be negative (0: no power limit)");
        if (en.turbineLoss < 0) e.fail("turbine_loss must not be negative");
        if (en.ratedTorque <= 0 || en.ratedTurbineSpeed <= 0 || en.turbineInertia <= 0 || en.clutchDamping <= 0)
            e.fail("rated torque, turbine speed, turbine inertia and clutch damping must be positive");
        if (!(en.ngIdle > 0 && en.ngIdle < 1 && en.wfIdle > 0 && en.wfIdle < 1)) e.fail("ng_idle and wf_idle must be in (0, 1)");
        if (en.fuelLag <= 0 || en.ggTimeConstant <= 0 || en.torqueLag <= 0 || en.torqueLead < 0)
            e.fail("time constants must be positive");
        e.finish();
        es.engines.push_back(en);
    }
    if (es.engines.empty()) d.fail("drive mode 'engines' needs at least one <engine>");
}

void readGearedDrive(Elem& d, RotorDrive& drive) {
    drive.gearedTo = d.nameAttr("rotor");
    drive.gearRatio = d.quantity("gear_ratio", kDimless, std::nullopt, "this rotor's speed / the driving rotor's");
    // absent: automatic (the values 0 and -1 say so inside); given: a real shaft
    drive.shaftStiffness = d.quantity("shaft_stiffness", kRotStiffness, 0.0);
    drive.shaftDamping = d.quantity("shaft_damping", kRotDamping, -1.0);
    if (drive.gearRatio <= 0) d.fail("gear_ratio must be positive");
    if (d.child("shaft_stiffness") && !(drive.shaftStiffness > 0))
        d.fail("shaft_stiffness must be positive (leave it out for the automatic stiffness)");
    if (d.child("shaft_damping") && drive.shaftDamping < 0)
        d.fail("shaft_damping must not be negative (leave it out for the automatic damping)");
}

// modes torque and governor: torque = base + gain (speed_ref - speed), limited to [0, max]
// (prescribed and free read nothing: a torque, gain or limit there would do nothing, so it is an
// unknown element; torque reads only <torque>)
void readSimpleDrive(Elem& d, RotorDrive& drive) {
    if (drive.mode == DriveMode::PrescribedSpeed || drive.mode == DriveMode::Free) return;
    drive.torque = d.quantity("torque", kTorque, 0.0);
    if (drive.mode != DriveMode::Governor) return;
    drive.gain = d.quantity("gain", kRotDamping, std::nullopt, "governor gain, N*m*s/rad");
    drive.maxTorque = d.quantity("max_torque", kTorque, 1e300);
    if (drive.gain < 0) d.fail("gain must not be negative");
    if (!(drive.maxTorque > 0)) d.fail("max_torque must be positive");
}

// <drive mode="..."> of a rotor: the mode is a registered drive kind
void readDrive(Elem& d, ModelDesc& model, RotorDesc& rotor) {
    const auto& reg = plugin::Registry::global();
    const std::string mode = d.attr("mode");
    const plugin::ComponentKind* kind = reg.find(plugin::Scope::Drive, mode);
    if (!kind) d.fail("attribute 'mode' = '" + mode + "': expected one of " + reg.describe(plugin::Scope::Drive));
    rotor.drive.kind = mode;
    plugin::ReadContext ctx{model, rotor.name, nullptr, &rotor};
    kind->read(d, ctx);
    d.finish();
}

void readControls(Elem& c, SwashplateControls& ctl) {
    ctl.sourceLine = c.line();
    ctl.theta0 = c.quantity("theta0", kAngle, 0.0);
    ctl.theta1s = c.quantity("theta1s", kAngle, 0.0);
    ctl.theta1c = c.quantity("theta1c", kAngle, 0.0);
    c.finish();
}

void readSwashplate(Elem& e, FeatheringMode& mode, double& k, double& c) {
    mode = e.choice("mode", {"pitch_link", "constraint"}, std::string("pitch_link")) == "constraint"
               ? FeatheringMode::Constraint : FeatheringMode::PitchLink;
    k = e.quantity("stiffness", kRotStiffness, 0.0);
    c = e.quantity("damping", kRotDamping, -1.0);
    if (k < 0) e.fail("stiffness must not be negative (leave it out for the automatic pitch link)");
    if (e.child("damping") && c < 0) e.fail("damping must not be negative (leave it out for the automatic damping)");
    if (mode == FeatheringMode::Constraint && (k > 0 || c >= 0))
        e.fail("stiffness and damping belong to mode=\"pitch_link\", not to a constraint");
    if (k < 0) e.fail("pitch-link stiffness must be positive");
    e.finish();
}

void readAtmosphere(Elem& e, ModelDesc& m) {
    if (m.atmosphere.sourceLine > 0) e.fail("duplicate <atmosphere> (the first is on line " + std::to_string(m.atmosphere.sourceLine) + ")");
    m.atmosphere.sourceLine = e.line();
    m.atmosphere.altitude = e.quantity("altitude", kLength, 0.0);
    m.atmosphere.temperatureOffset = e.quantity("temperature_offset", kTemperature, 0.0);
    m.atmosphere.wind = e.vec3("wind", kVelocity, Vec3{});
    m.atmosphere.groundLevel = e.quantity("ground_level", kLength, 0.0);
    if (auto t = e.child("turbulence")) {
        t->choice("model", {"dryden"}, std::nullopt);
        m.atmosphere.turbulence = true;
        m.atmosphere.turbulenceSigma = t->vec3("sigma", kVelocity, std::nullopt);
        m.atmosphere.turbulenceLength = t->vec3("length", kLength, std::nullopt);
        const int seed = t->intAttr("seed", std::nullopt);
        if (seed < 0) t->fail("seed must not be negative");
        m.atmosphere.turbulenceSeed = static_cast<unsigned long long>(seed);
        const auto& sg = m.atmosphere.turbulenceSigma;
        const auto& L = m.atmosphere.turbulenceLength;
        if (sg.x < 0 || sg.y < 0 || sg.z < 0) t->fail("sigma must not be negative");
        if (L.x <= 0 || L.y <= 0 || L.z <= 0) t->fail("scale lengths must be positive");
        t->finish();
    }
    if (m.atmosphere.altitude < -1000 || m.atmosphere.altitude > 20000) e.fail("altitude must be within -1000 .. 20000 m (ISA)");
    // ISA sea-level 288.15 K: an offset at or below -200 K would leave no physical air at 20 km
    if (m.atmosphere.temperatureOffset <= -150 || m.atmosphere.temperatureOffset >= 150)
        e.fail("temperature_offset must be within -150 .. 150 K of ISA");
    e.finish();
}

void readContact(Elem& c, PartDesc& p) {
    ContactDesc cd;
    cd.sourceLine = c.line();
    cd.name = c.nameAttr("name");
    cd.wheel = c.choice("type", {"wheel", "skid"}, std::string("wheel")) == "wheel";
    cd.location = c.vec3("location", kLength, std::nullopt);
    cd.stiffness = c.quantity("stiffness", dim(1, 0, -2, 0), std::nullopt, "normal stiffness, N/m");
    cd.damping = c.quantity("damping", kForcePerVelocity, std::nullopt, "normal damping, N*s/m");
    cd.friction = c.quantity("friction", kDimless, 0.5);
    cd.rolling = c.quantity("rolling_friction", kDimless, 0.02);
    cd.slipVelocity = c.quantity("slip_velocity", kVelocity, 0.05);
    if (cd.stiffness <= 0) c.fail("stiffness must be positive");
    if (cd.damping < 0 || cd.friction < 0 || cd.rolling < 0) c.fail("damping and friction must not be negative");
    if (cd.slipVelocity <= 0) c.fail("slip_velocity must be positive");
    for (auto& o : p.contacts)
        if (o.name == cd.name) c.fail("duplicate contact name '" + cd.name + "'");
    c.finish();
    p.contacts.push_back(cd);
}

HingeRole roleFromString(Elem& e, const std::string& s) {
    static const std::map<std::string, HingeRole> m = {
        {"none", HingeRole::None}, {"flap", HingeRole::Flap}, {"lag", HingeRole::Lag},
        {"pitch", HingeRole::Pitch}, {"teeter", HingeRole::Teeter},
        {"segment_flap", HingeRole::SegmentFlap}, {"segment_lag", HingeRole::SegmentLag},
        {"segment_torsion", HingeRole::SegmentTorsion}, {"shaft", HingeRole::Shaft}};
    auto it = m.find(s);
    if (it == m.end())
        e.fail("attribute 'role' = '" + s + "': expected none, flap, lag, pitch, teeter, segment_flap, segment_lag, segment_torsion or shaft");
    return it->second;
}

// The children of a part or compact rotor that are not its structure: registered kinds, read by
// the kind's reader. A rotor's (Scope::Rotor: its aerodynamics, ...) when \p rotor is given, else
// or otherwise a part's (Scope::Part: contacts, airframe surfaces, plugin forces). \p structural
// are read by the caller.
void dispatchChildren(Elem& e, ModelDesc& model, PartDesc* part, RotorDesc* rotor,
                      const std::vector<std::string>& structural) {
    const auto& reg = plugin::Registry::global();
    for (auto& c : e.allChildren()) {
        const std::string tag = c.name();
        bool skip = false;
        for (const auto& s : structural) skip = skip || tag == s;
        if (skip) continue;
        const plugin::ComponentKind* kind = rotor ? reg.find(plugin::Scope::Rotor, tag) : nullptr;
        if (!kind && part) kind = reg.find(plugin::Scope::Part, tag);
        if (!kind) {
            std::string expected = rotor ? reg.describe(plugin::Scope::Rotor) : "";
            if (part) expected += (expected.empty() ? "" : ", ") + reg.describe(plugin::Scope::Part);
            c.fail(std::string("unknown element inside <") + e.name() + ">; expected one of its structure or: " + expected);
        }
        plugin::ReadContext ctx{model, rotor ? rotor->name : part->name, part, rotor};
        kind->read(c, ctx);
    }
}

void readPart(Elem& e, const std::string& implicitParent, ModelDesc& model) {
    std::vector<RotorDesc> rotorDescs; // a hub part's rotor, added after the part
    PartDesc p;
    p.sourceFile = e.ctx().file;
    p.sourceLine = e.line();
    p.name = e.nameAttr("name");
    auto parentAttr = e.optAttr("parent");
    if (parentAttr && !implicitParent.empty() && *parentAttr != implicitParent)
        e.fail("attribute 'parent' = '" + *parentAttr + "' contradicts the enclosing <part name=\"" + implicitParent + "\">");
    if (!parentAttr && implicitParent.empty())
        e.fail("missing required attribute 'parent' (a part name, or 'ground' for the root)");
    p.parent = parentAttr ? *parentAttr : implicitParent;
    const std::string kind = e.choice("kind", {"body", "hub", "hinge", "feathering", "segment"}, std::string("body"));
    p.kind = kind == "body" ? PartKind::Body : kind == "hub" ? PartKind::Hub
           : kind == "hinge" ? PartKind::Hinge : kind == "feathering" ? PartKind::Feathering : PartKind::Segment;
    if (auto r = e.optAttr("role")) p.role = roleFromString(e, *r);
    if (e.optAttr("rotor")) p.rotor = e.nameAttr("rotor");
    if (parentAttr) p.parent = e.nameAttr("parent");
    p.blade = e.intAttr("blade", -1);
    p.segment = e.intAttr("segment", -1);
    p.featheringActive = e.boolAttr("active", true);
    auto j = e.child("joint");
    if (!j) e.fail("missing required child <joint> (type free, ground, rigid, pin or slider)");
    p.joint = readJoint(*j);
    p.mass = readMass(e, false);
    if (p.kind == PartKind::Hub) {
        if (p.rotor.empty()) e.fail("a hub part needs attribute 'rotor' (the rotor's name)");
        RotorDesc r;
        r.name = p.rotor;
        r.hubPart = p.name;
        r.sourceFile = p.sourceFile;
        r.sourceLine = p.sourceLine;
        r.bladeCount = e.intAttr("blades", std::nullopt);
        if (r.bladeCount < 1 || r.bladeCount > 12) e.fail("attribute 'blades' must be 1..12");
        r.direction = e.choice("direction", {"ccw", "cw"}, std::nullopt) == "ccw" ? 1 : -1;
        r.radius = e.quantity("radius", kLength, std::nullopt);
        r.speed = e.quantity("speed", kAngularRate, std::nullopt, "rated rotor speed");
        if (r.radius <= 0) e.fail("radius must be positive");
        if (r.speed < 0) e.fail("speed must not be negative");
        if (auto d = e.child("drive")) readDrive(*d, model, r);
        if (auto c = e.child("controls")) readControls(*c, r.controls);
        if (auto sw = e.child("swashplate")) readSwashplate(*sw, r.feathering, r.pitchLinkStiffness, r.pitchLinkDamping);
        rotorDescs.push_back(r);
    }
    if (p.joint.type == JointType::Free) {
        if (auto init = e.child("initial")) readInitial(*init, model.initial);
    }
    // everything else is a component attached to the part (or, on a hub, to its rotor)
    std::vector<std::string> structural{"joint", "mass", "com", "inertia", "part"};
    if (p.joint.type == JointType::Free) structural.push_back("initial");
    if (!rotorDescs.empty()) structural.insert(structural.end(), {"radius", "speed", "drive", "controls", "swashplate"});
    dispatchChildren(e, model, &p, rotorDescs.empty() ? nullptr : &rotorDescs.front(), structural);
    auto kids = e.children("part");
    e.finish();
    model.parts.push_back(p);
    for (auto& r : rotorDescs) model.rotors.push_back(r);
    for (auto& k : kids) readPart(k, p.name, model);
}

HingeSpec readHinge(Elem& e) {
    HingeSpec h;
    h.line = e.line();
    const std::string t = e.choice("type", {"flap", "lag", "feather", "teeter"}, std::nullopt);
    h.type = t == "flap" ? HingeType::Flap : t == "lag" ? HingeType::Lag
           : t == "feather" ? HingeType::Feather : HingeType::Teeter;
    h.active = e.boolAttr("active", true);
    h.delta3 = e.quantity("delta3", kAngle, 0.0);
    if (h.type != HingeType::Flap && h.delta3 != 0) e.fail("delta3 belongs on a flap hinge");
    if (std::fabs(h.delta3) >= 1.4) e.fail("delta3 must be within +/-80 deg");
    h.offset = e.quantity("offset", kLength, h.type == HingeType::Teeter ? std::optional<double>(0.0) : std::nullopt,
                          "distance of the hinge from the shaft axis");
    readSpring(e, h.spring);
    h.initialAngle = e.quantity("initial_angle", kAngle, 0.0);
    h.initialRate = e.quantity("initial_rate", kAngularRate, 0.0);
    h.mass = readMass(e, false);
    e.finish();
    return h;
}

BladeSpec readBlade(Elem& e) {
    BladeSpec b;
    b.line = e.line();
    b.segments = e.intAttr("segments", 1);
    if (b.segments < 1 || b.segments > 100) e.fail("attribute 'segments' must be 1..100");
    if (auto el = e.optAttr("elastic")) {
        std::istringstream ss(*el);
        std::string w;
        while (ss >> w) {
            if (w == "flap") b.elasticFlap = true;
            else if (w == "lag") b.elasticLag = true;
            else if (w == "torsion") b.elasticTorsion = true;
            else if (w == "none") {}
            else e.fail("attribute 'elastic' word '" + w + "': expected flap, lag, torsion or none");
        }
    }
    b.dampingFactor = e.quantity("structural_damping", kTime, 0.0,
                                 "stiffness-proportional damping factor of the segment joints, c = factor*k");
    if (b.dampingFactor < 0) e.fail("structural_damping must not be negative");
    b.rootRadius = e.quantity("root", kLength, -1.0);
    auto props = e.child("properties");
    auto massEl = e.child("mass");
    if (props && massEl) e.fail("give either <properties> (distributed) or <mass>/<first_moment>/<inertia> (lumped), not both");
    if (massEl) {
        b.lumped = true;
        b.mass = massEl->values(kMass, 1)[0];
        b.firstMoment = e.quantity("first_moment", kFirstMoment, std::nullopt, "S about the outermost hinge, kg*m");
        b.flapInertia = e.quantity("inertia", kInertia, std::nullopt, "flap inertia about the outermost hinge, kg*m^2");
        b.torsionInertia = e.quantity("torsion_inertia", kInertia, 0.0);
        // a thin blade's chordwise mass adds the torsion inertia to the lag inertia
        b.lagInertia = e.quantity("lag_inertia", kInertia, b.flapInertia + b.torsionInertia);
        if (!(b.firstMoment > 0))
            e.fail("first_moment must be positive: the blade's centre of mass lies outboard of its hinge");
        if (b.segments != 1) e.fail("a lumped blade (<mass>) has exactly one segment; use <properties> for segments");
        if (b.elasticFlap || b.elasticLag || b.elasticTorsion) e.fail("a lumped blade cannot be elastic; use <properties>");
    } else if (props) {
        auto scale = [&](const char* a, const Dim& d) {
            auto u = props->optAttr(a);
            if (!u) return 1.0;
            Parsed p;
            std::string why;
            if (!parseUnit(*u, p, why)) props->fail("bad unit in '" + std::string(a) + "': " + why);
            if (p.dim != d) props->fail(std::string(a) + " '" + *u + "' is " + describe(p.dim) + ", expected " + describe(d));
            return p.scale;
        };
        const double sr = scale("r_unit", kLength), sm = scale("mass_unit", kMassPerLength),
                     se = scale("ei_unit", kBendingStiffness), si = scale("inertia_unit", kFirstMoment);
        for (auto& st : props->children("station")) {
            auto num = [&](const char* a, bool req) {
                auto v = st.optAttr(a);
                if (!v) {
                    if (req) st.fail(std::string("missing required attribute '") + a + "'");
                    return 0.0;
                }
                char* end = nullptr;
                double x = std::strtod(v->c_str(), &end);
                if (v->empty() || *end != '\0' || !std::isfinite(x))
                    st.fail(std::string("attribute '") + a + "' = '" + *v + "' is not a finite number");
                return x;
            };
            BladeStation s;
            s.r = num("r", true) * sr;
            s.mass = num("mass", true) * sm;
            s.eiFlap = num("ei_flap", b.elasticFlap) * se;
            s.eiLag = num("ei_lag", b.elasticLag) * se;
            s.gj = num("gj", b.elasticTorsion) * se;
            s.iTorsion = num("i_torsion", false) * si;
            if (s.mass < 0) st.fail("mass per length must not be negative");
            if (s.eiFlap < 0 || s.eiLag < 0 || s.gj < 0) st.fail("stiffness must not be negative");
            if (!b.stations.empty() && s.r <= b.stations.back().r) st.fail("stations must have increasing r");
            st.finish();
            b.stations.push_back(s);
        }
        if (b.stations.size() < 2) props->fail("need at least two <station> rows");
        props->finish();
    } else {
        e.fail("missing blade mass: give <mass>, <first_moment>, <inertia> (lumped) or <properties> with <station> rows");
    }
    e.finish();
    return b;
}

void readRotor(Elem& e, ModelDesc& model) {
    RotorSpec r;
    r.file = e.ctx().file;
    r.line = e.line();
    readRotorHeader(e, r.name, r.parent, r.blades, r.direction);
    r.location = e.vec3("location", kLength, std::nullopt);
    r.shaftTiltForward = e.quantity("shaft_tilt", kAngle, 0.0);
    r.shaftTiltRight = e.quantity("shaft_tilt_lateral", kAngle, 0.0);
    constexpr double kHalfPi = kPi / 2;
    if (std::fabs(r.shaftTiltForward) > kHalfPi || std::fabs(r.shaftTiltRight) > kHalfPi)
        e.fail("shaft_tilt and shaft_tilt_lateral must be within +/-90 deg (an angle without unit=\"deg\" is in radians)");
    if (auto ho = e.child("hub_orientation")) {
        auto v = ho->values(kAngle, 3);
        r.hasHubOrientation = true;
        r.hubOrientation = {v[0], v[1], v[2]};
    }
    r.radius = e.quantity("radius", kLength, std::nullopt);
    r.speed = e.quantity("speed", kAngularRate, std::nullopt, "rated rotor speed, rad/s or rpm");
    r.initialAzimuth = e.quantity("initial_azimuth", kAngle, 0.0);
    if (r.radius <= 0) e.fail("radius must be positive");
    if (r.speed < 0) e.fail("speed must not be negative");
    // the drive and the rotor's components (aerodynamics, ...) read into a rotor description
    RotorDesc rd;
    rd.name = r.name;
    rd.bladeCount = r.blades;
    rd.direction = r.direction;
    rd.radius = r.radius;
    rd.speed = r.speed;
    rd.sourceFile = r.file;
    rd.sourceLine = r.line;
    if (auto d = e.child("drive")) readDrive(*d, model, rd);
    if (auto c = e.child("controls")) readControls(*c, r.controls);
    if (auto sw = e.child("swashplate")) readSwashplate(*sw, r.feathering, r.pitchLinkStiffness, r.pitchLinkDamping);
    auto hub = e.requireChild("hub", "hub mass and inertia");
    r.hubMass = hub.quantity("mass", kMass, std::nullopt);
    r.hubPolarInertia = hub.quantity("polar_inertia", kInertia, std::nullopt, "about the shaft");
    r.hubTransverseInertia = hub.quantity("transverse_inertia", kInertia, r.hubPolarInertia / 2);
    hub.finish();
    for (auto& h : e.children("hinge")) r.hinges.push_back(readHinge(h));
    auto bladeEl = e.child("blade");
    if (!bladeEl) e.fail("missing required child <blade> (blade mass and structure)");
    r.blade = readBlade(*bladeEl);
    dispatchChildren(e, model, nullptr, &rd,
                     {"location", "shaft_tilt", "shaft_tilt_lateral", "hub_orientation", "radius", "speed", "initial_azimuth",
                      "drive", "controls", "swashplate", "hub", "hinge", "blade"});
    e.finish();
    r.drive = rd.drive;
    r.engines = rd.engines;
    r.aero = rd.aero;
    expandRotor(r, model);
}

// <slow_systems divisor="N" systems="GROUP ..."/>: multi-rate, the groups' states once per N steps
void readSlowSystems(Elem& e, SimulationSettings& s) {
    s.slowSourceLine = e.line();
    const int n = e.intAttr("divisor", std::nullopt);
    if (n < 1 || n > 1000) e.fail("divisor must be a whole number of model steps from 1 to 1000, got " + std::to_string(n));
    s.slowDivisor = n;
    std::istringstream words(e.attr("systems"));
    for (std::string w; words >> w;) {
        if (w != "engines" && w != "flight_controls" && w != "airframe" && w != "tail_rotor")
            e.fail("unknown slow system '" + w + "' in systems: expected engines, flight_controls, airframe or tail_rotor, space separated");
        if (std::find(s.slowGroups.begin(), s.slowGroups.end(), w) != s.slowGroups.end()) e.fail("systems names '" + w + "' twice");
        s.slowGroups.push_back(w);
    }
    if (s.slowGroups.empty()) e.fail("systems names no system: expected engines, flight_controls, airframe or tail_rotor");
    e.finish();
}

void readSimulation(Elem& e, ModelDesc& model) {
    auto& s = model.settings;
    if (s.sourceLine > 0) e.fail("duplicate <simulation> (the first is on line " + std::to_string(s.sourceLine) + ")");
    s.sourceLine = e.line();
    s.dt = e.quantity("dt", kTime, s.dt);
    s.duration = e.quantity("duration", kTime, s.duration);
    s.gravity = e.quantity("gravity", kAccel, s.gravity);
    s.outputInterval = e.quantity("output_interval", kTime, 0.0);
    s.jacobianInterval = e.quantity("jacobian_interval", kTime, s.jacobianInterval);
    // output directives: the CSV's columns, property globs (docs/model-format.md, the property tree)
    for (auto& o : e.children("output")) {
        s.outputs.push_back(o.nameAttr("channels"));
        o.finish();
    }
    if (auto slow = e.child("slow_systems")) readSlowSystems(*slow, s);
    if (auto i = e.optAttr("integrator")) {
        try {
            s.integrator = integratorFromString(*i);
        } catch (const UsageError& ex) {
            e.fail(ex.what());
        }
    }
    if (s.slowDivisor > 1 && !isOwnIntegrator(s.integrator))
        e.fail("<slow_systems> (line " + std::to_string(s.slowSourceLine) + ") needs one of rotorsim's own integrators (rk4, kutta3, rk3x, heun2, ros2), not " +
               toString(s.integrator));
    if (s.dt < kMinStep) e.fail("dt (" + xml::fmtNum(s.dt) + " s) must be at least " + xml::fmtNum(kMinStep) + " s");
    if (s.duration / s.dt > kMaxStepsPerRun)
        e.fail("duration / dt = " + xml::fmtNum(s.duration / s.dt) + " steps, more than the limit of " + xml::fmtNum(kMaxStepsPerRun) + " per run");
    if (!(s.gravity >= 0)) e.fail("gravity must not be negative (it acts along ground +z, down; 0 for none)");
    if (s.duration < 0) e.fail("duration must not be negative");
    if (s.duration > 0 && s.dt > s.duration)
        e.fail("dt (" + xml::fmtNum(s.dt) + " s) is longer than the duration (" + xml::fmtNum(s.duration) +
               " s): no step would be taken");
    if (s.outputInterval < 0) e.fail("output_interval must not be negative (0 = every step)");
    if (!(s.jacobianInterval >= 0)) e.fail("jacobian_interval must not be negative (0 = a Jacobian every step)");
    e.finish();
}

void readLiftoff(Elem& e, ModelDesc& m) {
    auto& d = m.liftoff;
    if (d.present) e.fail("duplicate <liftoff> (the first is on line " + std::to_string(d.sourceLine) + ")");
    d.present = true;
    d.sourceLine = e.line();
    d.groundIdleTime = e.quantity("ground_idle_time", kTime, d.groundIdleTime);
    d.maxRunupTime = e.quantity("max_runup_time", kTime, d.maxRunupTime);
    d.speedTolerance = e.quantity("speed_tolerance", kDimless, d.speedTolerance);
    d.speedSettleTime = e.quantity("speed_settle_time", kTime, d.speedSettleTime);
    d.collectiveRate = e.quantity("collective_rate", dim(0, 0, -1, 0), d.collectiveRate);
    d.liftoffRise = e.quantity("liftoff_rise", kLength, d.liftoffRise);
    d.hoverHeight = e.quantity("hover_height", kLength, d.hoverHeight);
    d.climbRate = e.quantity("climb_rate", kVelocity, d.climbRate);
    d.hoverSettleTime = e.quantity("hover_settle_time", kTime, d.hoverSettleTime);
    d.hoverDuration = e.quantity("hover_duration", kTime, d.hoverDuration);
    d.pilotInterval = e.quantity("pilot_interval", kTime, d.pilotInterval);
    d.kHeight = e.quantity("k_height", dim(0, -1, 0, 0), d.kHeight);
    d.kClimbRate = e.quantity("k_climb_rate", dim(0, -1, 1, 0), d.kClimbRate);
    d.kHeightIntegral = e.quantity("k_height_integral", dim(0, -1, -1, 0), d.kHeightIntegral);
    d.kTrimAttitude = e.quantity("k_trim_attitude", dim(0, 0, -1, -1), d.kTrimAttitude);
    d.kTrimHeading = e.quantity("k_trim_heading", dim(0, 0, -1, -1), d.kTrimHeading);
    d.kVelocity = e.quantity("k_velocity", dim(0, -1, 1, 1), d.kVelocity);
    d.kVelocityIntegral = e.quantity("k_velocity_integral", dim(0, -1, 0, 1), d.kVelocityIntegral);
    d.attitudeRefLimit = e.quantity("attitude_ref_limit", kAngle, d.attitudeRefLimit);
    const std::pair<const char*, double> nonNegative[] = {
        {"ground_idle_time", d.groundIdleTime}, {"hover_settle_time", d.hoverSettleTime}, {"k_height", d.kHeight},
        {"k_climb_rate", d.kClimbRate}, {"k_height_integral", d.kHeightIntegral}, {"k_trim_attitude", d.kTrimAttitude},
        {"k_trim_heading", d.kTrimHeading}, {"k_velocity", d.kVelocity}, {"k_velocity_integral", d.kVelocityIntegral}};
    for (const auto& [n, v] : nonNegative)
        if (v < 0) e.fail(std::string("<") + n + "> must not be negative");
    const std::pair<const char*, double> positive[] = {
        {"max_runup_time", d.maxRunupTime}, {"speed_tolerance", d.speedTolerance}, {"speed_settle_time", d.speedSettleTime},
        {"collective_rate", d.collectiveRate}, {"liftoff_rise", d.liftoffRise}, {"hover_height", d.hoverHeight},
        {"climb_rate", d.climbRate}, {"hover_duration", d.hoverDuration}, {"pilot_interval", d.pilotInterval},
        {"attitude_ref_limit", d.attitudeRefLimit}};
    for (const auto& [n, v] : positive)
        if (v <= 0) e.fail(std::string("<") + n + "> must be positive");
    if (d.pilotInterval < kMinStep) e.fail("<pilot_interval> must be at least the smallest step, 1e-6 s");
    e.finish();
}

void readFlightControls(Elem& e, ModelDesc& m) {
    auto& f = m.flightControls;
    if (f.enabled) e.fail("duplicate <flight_controls> (the first is on line " + std::to_string(f.sourceLine) + "): one system flies the aircraft");
    f.enabled = true;
    f.sourceLine = e.line();
    f.rotor = e.nameAttr("rotor");
    if (e.optAttr("tail_rotor")) f.tailRotor = e.nameAttr("tail_rotor");
    const std::string preset = e.choice("preset", {"uh60a", "none"}, std::string("none"));
    constexpr double d = kPi / 180;
    if (preset == "uh60a") { // Howlett, NASA CR-166309 (1981), control ranges
        f.lateralRange = 8 * d; f.longMin = -12.3 * d; f.longMax = 16.5 * d;
        f.collMin = 9.9 * d; f.collMax = 25.9 * d; f.pedalMin = 0.1 * d; f.pedalMax = 29.9 * d;
    }
    if (auto r = e.child("ranges")) {
        f.lateralRange = r->quantity("lateral", kAngle, preset == "none" ? std::nullopt : std::optional<double>(f.lateralRange), "+/- lateral cyclic");
        f.longMin = r->quantity("longitudinal_forward", kAngle, preset == "none" ? std::nullopt : std::optional<double>(f.longMin));
        f.longMax = r->quantity("longitudinal_aft", kAngle, preset == "none" ? std::nullopt : std::optional<double>(f.longMax));
        f.collMin = r->quantity("collective_low", kAngle, preset == "none" ? std::nullopt : std::optional<double>(f.collMin));
        f.collMax = r->quantity("collective_high", kAngle, preset == "none" ? std::nullopt : std::optional<double>(f.collMax));
        f.pedalMin = r->quantity("pedal_right", kAngle, preset == "none" ? std::nullopt : std::optional<double>(f.pedalMin));
        f.pedalMax = r->quantity("pedal_left", kAngle, preset == "none" ? std::nullopt : std::optional<double>(f.pedalMax));
        r->finish();
    } else if (preset == "none") {
        e.fail("missing <ranges> (or preset=\"uh60a\"): the primary control ranges are required");
    }
    if (f.collMin >= f.collMax || f.longMin >= f.longMax || f.pedalMin >= f.pedalMax || f.lateralRange <= 0)
        e.fail("control ranges must be increasing");
    if (auto s = e.child("sas")) {
        f.sas = s->boolAttr("on", true);
        f.attitudeHold = s->boolAttr("attitude_hold", false);
        f.headingHold = s->boolAttr("heading_hold", false);
        const Dim perRate = dim(0, 0, 1, 0); // rad per (rad/s)
        f.kp = s->quantity("kp", perRate, 0.0);
        f.kq = s->quantity("kq", perRate, 0.0);
        f.kr = s->quantity("kr", perRate, 0.0);
        f.kphi = s->quantity("kphi", kDimless, 0.0);
        f.ktheta = s->quantity("ktheta", kDimless, 0.0);
        f.kpsi = s->quantity("kpsi", kDimless, 0.0);
        f.authority = s->quantity("authority", kAngle, 1e9);
        if (!(f.authority > 0)) s->fail("authority (the SAS's share of blade pitch) must be positive");
        s->finish();
    }
    if (auto c = e.child("cas")) {
        f.cas = c->boolAttr("on", true);
        f.collectiveToTail = c->quantity("collective_to_tail", kDimless, 0.0);
        f.collectiveToLongitudinal = c->quantity("collective_to_longitudinal", kDimless, 0.0);
        c->finish();
    }
    if (auto a = e.child("actuators")) {
        f.actuatorTimeConstant = a->quantity("time_constant", kTime, 0.05);
        f.actuatorRateLimit = a->quantity("rate_limit", kAngularRate, 1e9);
        if (f.actuatorTimeConstant <= 0 || f.actuatorRateLimit <= 0) a->fail("time constant and rate limit must be positive");
        a->finish();
    }
    if (auto pl = e.child("pilot")) {
        f.lateral = pl->quantity("lateral", kDimless, 0.0);
        f.longitudinal = pl->quantity("longitudinal", kDimless, 0.0);
        f.collective = pl->quantity("collective", kDimless, 0.5);
        f.pedal = pl->quantity("pedal", kDimless, 0.0);
        const std::pair<const char*, double> stick[] = {{"lateral", f.lateral}, {"longitudinal", f.longitudinal}, {"pedal", f.pedal}};
        for (const auto& [n, v] : stick)
            if (!(v >= -1 && v <= 1)) pl->fail(std::string("<") + n + "> = " + fmtNum(v) + " is outside the control's travel [-1, 1]");
        if (!(f.collective >= 0 && f.collective <= 1))
            pl->fail("<collective> = " + fmtNum(f.collective) + " is outside the lever's travel [0, 1]");
        pl->finish();
    }
    e.finish();
}

void readMassChange(Elem& e, ModelDesc& model) {
    MassChange c;
    c.part = e.nameAttr("part");
    c.sourceLine = e.line();
    c.time = e.quantity("time", kTime, std::nullopt);
    c.mass = readMass(e, true);
    e.finish();
    model.massChanges.push_back(c);
}

// <plugin file="..."/>: an extension library, looked up next to the model file or on ROTORSIM_PLUGIN_PATH.
void readPlugin(Elem& e, ModelDesc& model) {
    const std::string file = e.nameAttr("file");
    e.finish();
#ifdef ROTORSIM_FUZZING
    (void)model;
    e.fail("plugin loading is disabled in the fuzz build");
#endif
    std::string why;
    const std::string path = plugin::findModelPlugin(file, e.ctx().pluginDir, why);
    if (path.empty()) e.fail(why);
    try {
        model.plugins.push_back(plugin::loadPlugin(path));
    } catch (const UsageError& ex) {
        e.fail(ex.what());
    }
}

/// Bodies of one model (docs/model-format.md, "Limits"): 12 blades of 100 elastic segments with three
/// hinges each are 3,600; ten times that is no aircraft.
constexpr size_t kMaxParts = 40000;

ModelDesc readDocument(tinyxml2::XMLDocument& doc, const Ctx& ctx) {
    const XMLElement* root = doc.RootElement();
    if (!root) throw ModelError(ctx.file, 1, "", "no root element; expected <rotorsim>");
    if (std::string(root->Name()) != "rotorsim")
        throw ModelError(ctx.file, root->GetLineNum(), root->Name(), "root element must be <rotorsim>");
    Elem e(root, ctx);
    ModelDesc model;
    model.sourceFile = ctx.file;
    model.name = e.nameAttr("name");
    // the default CSV file is MODELNAME.csv: no path in the name
    for (char c : model.name)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.') || model.name.size() > 100 || model.name == "..")
            e.fail("name '" + model.name + "': a model name has at most 100 letters, digits, '_', '-' or '.' (it names the default CSV file)");
    const int version = e.intAttr("version", 1);
    if (version != 1) e.fail("unsupported format version " + std::to_string(version) + "; this reader knows version 1");
    // extension libraries first: their kinds may appear anywhere in the file
    for (auto& p : e.children("plugin")) readPlugin(p, model);
    // the part tree: explicit parts, then compact rotors (which hang on them)
    for (auto& p : e.children("part")) readPart(p, "", model);
    for (auto& r : e.children("rotor")) readRotor(r, model);
    // everything else is a registered kind, in file order
    const auto& reg = plugin::Registry::global();
    for (auto& c : e.allChildren()) {
        const std::string tag = c.name();
        if (tag == "plugin" || tag == "part" || tag == "rotor") continue;
        const plugin::ComponentKind* kind = reg.find(plugin::Scope::Model, tag);
        if (!kind)
            c.fail("unknown element inside <rotorsim>; expected one of: <plugin>, <part>, <rotor>, " + reg.describe(plugin::Scope::Model));
        plugin::ReadContext rc{model, "", nullptr, nullptr};
        kind->read(c, rc);
    }
    e.finish();
    if (model.parts.empty()) e.fail("the model has no parts; expected at least a root <part>");
    if (model.parts.size() > kMaxParts)
        e.fail("the model has " + std::to_string(model.parts.size()) + " parts (bodies), more than the limit of " + std::to_string(kMaxParts));
    checkModel(model);
    return model;
}

// The element a syntax error sits in: the last tag opened at or before the
// error line (tinyxml2 reports only the line).
std::string elementNear(const std::string& text, int line) {
    size_t end = 0;
    for (int l = 1; l <= line && end != std::string::npos; ++l) end = text.find('\n', end + (l > 1));
    if (end == std::string::npos) end = text.size();
    for (size_t i = std::min(end, text.size()); i-- > 0;) {
        if (text[i] != '<' || i + 1 >= text.size()) continue;
        const char c = text[i + 1];
        if (!(std::isalpha(static_cast<unsigned char>(c)) || c == '_')) continue;
        size_t j = i + 1;
        while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_' || text[j] == '-')) ++j;
        return text.substr(i + 1, j - i - 1);
    }
    return "";
}

ModelDesc parse(const std::string& text, const Ctx& ctx) {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
        const int line = std::max(1, doc.ErrorLineNum()); // an empty document: tinyxml2 says line 0
        std::string what;
        switch (doc.ErrorID()) {
        case tinyxml2::XML_ERROR_PARSING_ELEMENT: what = "an element is not closed or is malformed"; break;
        case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE: what = "an attribute is malformed (expected name=\"value\")"; break;
        case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT: what = "a closing tag does not match its opening tag"; break;
        case tinyxml2::XML_ERROR_EMPTY_DOCUMENT: what = "the document is empty"; break;
        default: what = doc.ErrorName(); break;
        }
        throw ModelError(ctx.file, line, elementNear(text, line), std::string("XML syntax error: ") + what);
    }
    return readDocument(doc, ctx);
}

} // namespace xml

using xml::Ctx;
namespace fs = std::filesystem;

ModelDesc loadModel(const std::string& path) {
    const std::string text = readBoundedFile(path, kMaxModelFileBytes, "model file");
    const std::string dir = fs::path(path).parent_path().string();
    Ctx ctx{path, dir, dir.empty() ? "." : dir};
    return xml::parse(text, ctx);
}

ModelDesc loadModelFromString(const std::string& text, const std::string& sourceName) {
    if (text.size() > kMaxModelFileBytes)
        throw ModelError(sourceName, 1, "", "the model text has " + std::to_string(text.size()) + " bytes, more than the limit of " +
                                                std::to_string(kMaxModelFileBytes));
    // tables relative to the current directory (the caller's), plugins never from it
    Ctx ctx{sourceName, fs::current_path().string(), ""};
    return xml::parse(text, ctx);
}

} // namespace rotorsim
