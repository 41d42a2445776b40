// Checks a description: one root, known parents, no cycles, physical masses,
// no massless terminal body, no massless free root with children. Sorts the
// parts parents-first. Every failure names the file and line of the part.
#include "model/MassMath.h"
#include "rotorsim/Math.h"
#include "rotorsim/Error.h"
#include "rotorsim/Model.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

namespace rotorsim {

const PartDesc* ModelDesc::findPart(const std::string& n) const {
    for (auto& p : parts)
        if (p.name == n) return &p;
    return nullptr;
}
PartDesc* ModelDesc::updPart(const std::string& n) {
    for (auto& p : parts)
        if (p.name == n) return &p;
    return nullptr;
}

MassProperties shiftOrigin(const MassProperties& m, const Vec3& d) {
    MassProperties o = m;
    o.com = {m.com.x - d.x, m.com.y - d.y, m.com.z - d.z};
    return o;
}

MassProperties combineMass(const MassProperties& a, const MassProperties& b) {
    MassProperties c;
    c.mass = a.mass + b.mass;
    if (c.mass <= 0) return c;
    c.com = {(a.mass * a.com.x + b.mass * b.com.x) / c.mass, (a.mass * a.com.y + b.mass * b.com.y) / c.mass,
             (a.mass * a.com.z + b.mass * b.com.z) / c.mass};
    auto add = [&c](const MassProperties& p) {
        const double dx = p.com.x - c.com.x, dy = p.com.y - c.com.y, dz = p.com.z - c.com.z;
        const double m = p.mass;
        c.Ixx += p.Ixx + m * (dy * dy + dz * dz);
        c.Iyy += p.Iyy + m * (dx * dx + dz * dz);
        c.Izz += p.Izz + m * (dx * dx + dy * dy);
        c.Ixy += p.Ixy - m * dx * dy;
        c.Ixz += p.Ixz - m * dx * dz;
        c.Iyz += p.Iyz - m * dy * dz;
    };
    add(a);
    add(b);
    return c;
}

void principalMoments(const MassProperties& m, double ev[3]) {
    // eigenvalues of a symmetric 3x3 (closed form, trigonometric)
    const double a = m.Ixx, b = m.Iyy, c = m.Izz, d = m.Ixy, e = m.Iyz, f = m.Ixz;
    const double p1 = d * d + e * e + f * f;
    if (p1 <= 1e-30 * (a * a + b * b + c * c + 1e-300)) {
        ev[0] = a; ev[1] = b; ev[2] = c;
    } else {
        const double q = (a + b + c) / 3;
        const double p2 = (a - q) * (a - q) + (b - q) * (b - q) + (c - q) * (c - q) + 2 * p1;
        const double p = std::sqrt(p2 / 6);
        const double B11 = (a - q) / p, B22 = (b - q) / p, B33 = (c - q) / p, B12 = d / p, B23 = e / p, B13 = f / p;
        const double detB = B11 * (B22 * B33 - B23 * B23) - B12 * (B12 * B33 - B23 * B13) + B13 * (B12 * B23 - B22 * B13);
        double r = detB / 2;
        r = std::max(-1.0, std::min(1.0, r));
        const double phi = std::acos(r) / 3;
        ev[0] = q + 2 * p * std::cos(phi);
        ev[2] = q + 2 * p * std::cos(phi + 2 * kPi / 3);
        ev[1] = 3 * q - ev[0] - ev[2];
    }
    std::sort(ev, ev + 3);
}

namespace {

std::string xmlNum(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", v);
    return b;
}

void checkMass(const MassProperties& m, const std::string& file, int line, const std::string& what) {
    const double v[] = {m.mass, m.com.x, m.com.y, m.com.z, m.Ixx, m.Iyy, m.Izz, m.Ixy, m.Ixz, m.Iyz};
    for (double x : v)
        if (!std::isfinite(x)) throw ModelError(file, line, "part", what + ": mass properties must be finite");
    if (m.mass < 0) throw ModelError(file, line, "part", what + ": negative mass " + std::to_string(m.mass) + " kg");
    if (m.mass > 0 && m.mass < kMinPositiveMass)
        throw ModelError(file, line, "part", what + ": mass " + xmlNum(m.mass) + " kg is below 1e-6 kg (1 mg): 0 (massless) or a real mass");
    double ev[3];
    principalMoments(m, ev);
    const double scale = std::max({std::fabs(ev[0]), std::fabs(ev[1]), std::fabs(ev[2]), 1e-12});
    const double tol = 1e-9 * scale;
    if (ev[0] < -tol)
        throw ModelError(file, line, "part", what + ": inertia is not positive semi-definite (principal moment " +
                                                 std::to_string(ev[0]) + " kg*m^2)");
    if (ev[0] + ev[1] < ev[2] - tol)
        throw ModelError(file, line, "part", what + ": non-physical inertia, principal moments violate the triangle inequality");
    if (m.mass == 0 && scale > 1e-12 && ev[2] > 0)
        throw ModelError(file, line, "part", what + ": a massless part cannot have inertia");
}

} // namespace

namespace {

/// Part names: present, not "ground", unique; their index.
std::map<std::string, size_t> indexParts(const ModelDesc& model) {
    std::map<std::string, size_t> index;
    for (size_t i = 0; i < model.parts.size(); ++i) {
        const auto& p = model.parts[i];
        if (p.name.empty()) throw ModelError(p.sourceFile, p.sourceLine, "part", "empty part name");
        if (p.name == "ground") throw ModelError(p.sourceFile, p.sourceLine, "part", "'ground' is reserved and cannot name a part");
        if (!index.emplace(p.name, i).second)
            throw ModelError(p.sourceFile, p.sourceLine, "part", "duplicate part name '" + p.name + "'");
    }
    return index;
}

/// Exactly one root, joint types where they belong, known parents; the root.
const PartDesc& findRoot(const ModelDesc& model, const std::map<std::string, size_t>& index) {
    const PartDesc* root = nullptr;
    for (const auto& p : model.parts) {
        const bool isRoot = p.parent == "ground";
        // free and ground only at the root; a slider anywhere (at the root: a body free in one translation)
        const bool rootOnly = p.joint.type == JointType::Free || p.joint.type == JointType::Ground;
        const bool rootAllowed = rootOnly || p.joint.type == JointType::Slider;
        if (isRoot ? !rootAllowed : rootOnly)
            throw ModelError(p.sourceFile, p.sourceLine, "joint",
                             isRoot ? "part '" + p.name + "' on the ground needs joint type free, ground or slider"
                                    : "part '" + p.name + "': joint types free and ground are for the root part only");
        if (isRoot) {
            if (root)
                throw ModelError(p.sourceFile, p.sourceLine, "part",
                                 "a second root part '" + p.name + "' (the root is '" + root->name + "')");
            root = &p;
        }
        if (!isRoot && !index.count(p.parent))
            throw ModelError(p.sourceFile, p.sourceLine, "part", "part '" + p.name + "' has unknown parent '" + p.parent + "'");
        if (p.parent == p.name) throw ModelError(p.sourceFile, p.sourceLine, "part", "part '" + p.name + "' is its own parent");
    }
    if (!root) {
        const auto& p = model.parts.front();
        throw ModelError(p.sourceFile, p.sourceLine, "part", "no root part: one part needs parent=\"ground\"");
    }
    return *root;
}

/// No part is its own ancestor.
void checkCycles(const ModelDesc& model, const std::map<std::string, size_t>& index) {
    for (const auto& p : model.parts) {
        std::set<std::string> seen;
        const PartDesc* q = &p;
        while (q->parent != "ground") {
            if (!seen.insert(q->name).second)
                throw ModelError(p.sourceFile, p.sourceLine, "part", "parent cycle through part '" + p.name + "'");
            q = &model.parts[index.at(q->parent)];
        }
    }
}

/// A part's mass and joint: no singular body, no zero axis, no negative spring.
void checkPartBody(const PartDesc& p, bool terminal) {
    checkMass(p.mass, p.sourceFile, p.sourceLine, "part '" + p.name + "'");
    if (terminal && p.mass.mass <= 0 && p.joint.type != JointType::Ground)
        throw ModelError(p.sourceFile, p.sourceLine, "part",
                         "part '" + p.name + "' is a massless terminal body (no children): give it a <mass>");
    if (p.joint.type == JointType::Free && p.mass.mass <= 0)
        throw ModelError(p.sourceFile, p.sourceLine, "part",
                         "the free root '" + p.name + "' is massless: a massless free body is singular");
    if (p.joint.type == JointType::Free && p.mass.mass > 0 &&
        (p.mass.Ixx <= 0 || p.mass.Iyy <= 0 || p.mass.Izz <= 0))
        throw ModelError(p.sourceFile, p.sourceLine, "part",
                         "the free part '" + p.name + "' has mass but no <inertia> about every axis (Ixx, Iyy, Izz > 0 "
                         "needed): its rotations would be singular");
    if (terminal && p.joint.type == JointType::Pin) {
        // inertia about the pin axis through the joint origin
        const auto& a = p.joint.axis;
        const auto& m = p.mass;
        const double Iaxis = a.x * a.x * m.Ixx + a.y * a.y * m.Iyy + a.z * a.z * m.Izz +
                             2 * (a.x * a.y * m.Ixy + a.x * a.z * m.Ixz + a.y * a.z * m.Iyz);
        const double cx = m.com.y * a.z - m.com.z * a.y, cy = m.com.z * a.x - m.com.x * a.z,
                     cz = m.com.x * a.y - m.com.y * a.x;
        if (Iaxis + m.mass * (cx * cx + cy * cy + cz * cz) <= 0)
            throw ModelError(p.sourceFile, p.sourceLine, "part",
                             "part '" + p.name + "' has no inertia about its hinge axis (singular)");
    }
    const auto& ax = p.joint.axis; // the reader normalises it; a description built in C++ may not
    const bool hasAxis = p.joint.type == JointType::Slider || p.joint.type == JointType::Pin;
    if (hasAxis && !(ax.x * ax.x + ax.y * ax.y + ax.z * ax.z > 1e-24 && std::isfinite(ax.x + ax.y + ax.z)))
        throw ModelError(p.sourceFile, p.sourceLine, "joint",
                         std::string(p.joint.type == JointType::Pin ? "pin" : "slider") + " joint of part '" + p.name + "' has a zero or non-finite axis");
    const auto& s = p.joint.spring;
    if (s.stiffness < 0 || s.damping < 0)
        throw ModelError(p.sourceFile, p.sourceLine, "joint", "negative hinge stiffness or damping on '" + p.name + "'");
}

/// The parts reordered parents first (the cycle check has run).
void sortParentsFirst(ModelDesc& model, const PartDesc& rootPart) {
    const PartDesc root = rootPart;
    std::vector<PartDesc> sorted;
    std::set<std::string> placed;
    sorted.push_back(root);
    placed.insert(root.name);
    while (sorted.size() < model.parts.size()) {
        const size_t before = sorted.size();
        for (const auto& p : model.parts)
            if (!placed.count(p.name) && placed.count(p.parent)) {
                sorted.push_back(p);
                placed.insert(p.name);
            }
        if (sorted.size() == before) break; // cannot happen after the cycle check
    }
    model.parts = std::move(sorted);

}

/// Rotors: unique names, a hub on a pin, blades and their feathering parts; the names other
/// elements give (flight controls, Bailey rotors, rotor wash, mass changes) exist.
void checkRotors(ModelDesc& model) {
    const std::string& file = model.sourceFile;
    std::set<std::string> rotorNames;
    for (auto& r : model.rotors) {
        if (!rotorNames.insert(r.name).second)
            throw ModelError(r.sourceFile, r.sourceLine, "rotor", "duplicate rotor name '" + r.name + "'");
        const PartDesc* hub = model.findPart(r.hubPart);
        if (!hub || hub->kind != PartKind::Hub || hub->joint.type != JointType::Pin)
            throw ModelError(r.sourceFile, r.sourceLine, "rotor", "rotor '" + r.name + "' needs a hub part with a pin joint");
        if (r.bladeCount < 1) throw ModelError(r.sourceFile, r.sourceLine, "rotor", "rotor '" + r.name + "' needs at least one blade");
        if (r.featheringParts.empty()) {
            // explicit tree: collect feathering parts by blade index
            r.featheringParts.assign(r.bladeCount, "");
            for (const auto& p : model.parts)
                if (p.kind == PartKind::Feathering && p.rotor == r.name) {
                    if (p.blade < 0 || p.blade >= r.bladeCount)
                        throw ModelError(p.sourceFile, p.sourceLine, "part",
                                         "feathering part '" + p.name + "' needs blade=\"0.." + std::to_string(r.bladeCount - 1) + "\"");
                    if (!r.featheringParts[p.blade].empty())
                        throw ModelError(p.sourceFile, p.sourceLine, "part", "two feathering parts on blade " + std::to_string(p.blade));
                    r.featheringParts[p.blade] = p.name;
                }
        }
    }
    for (const auto& p : model.parts) {
        if (p.kind == PartKind::Feathering && p.joint.type != JointType::Pin)
            throw ModelError(p.sourceFile, p.sourceLine, "part", "feathering part '" + p.name + "' needs a pin joint");
        if (p.kind == PartKind::Feathering && p.rotor.empty())
            throw ModelError(p.sourceFile, p.sourceLine, "part", "feathering part '" + p.name + "' needs attribute rotor=\"...\"");
        if (!p.rotor.empty() && !rotorNames.count(p.rotor))
            throw ModelError(p.sourceFile, p.sourceLine, "part", "part '" + p.name + "' names unknown rotor '" + p.rotor + "'");
    }
    const auto& fc = model.flightControls;
    for (const auto& r : model.rotors)
        if (fc.enabled && (r.name == fc.rotor || r.name == fc.tailRotor) && r.controls.sourceLine > 0)
            throw ModelError(r.sourceFile, r.controls.sourceLine, "controls",
                             "rotor '" + r.name + "' is flown by <flight_controls> (line " + std::to_string(fc.sourceLine) +
                                 "), which sets its swashplate: these controls would be ignored (set the pilot's <pilot> instead)");
    if (model.flightControls.enabled && !rotorNames.count(model.flightControls.rotor))
        throw ModelError(file, model.flightControls.sourceLine, "flight_controls",
                         "flight_controls names unknown rotor '" + model.flightControls.rotor + "'");
    for (const auto& b : model.baileyRotors) {
        const PartDesc* p = model.findPart(b.parent);
        if (!p || p->kind != PartKind::Body)
            throw ModelError(b.sourceFile, b.sourceLine, "bailey_rotor", "parent '" + b.parent + "' is not a body part");
        if (rotorNames.count(b.name))
            throw ModelError(b.sourceFile, b.sourceLine, "bailey_rotor", "rotor name '" + b.name + "' is used twice");
        if (!rotorNames.count(b.drivenBy))
            throw ModelError(b.sourceFile, b.driveLine, "drive", "geared drive names unknown rotor '" + b.drivenBy + "'");
        if (!b.wash.rotor.empty() && !rotorNames.count(b.wash.rotor))
            throw ModelError(b.sourceFile, b.sourceLine, "rotor_wash", "rotor_wash names unknown rotor '" + b.wash.rotor + "'");
        rotorNames.insert(b.name);
    }
    if (model.flightControls.enabled && !model.flightControls.tailRotor.empty() && !rotorNames.count(model.flightControls.tailRotor))
        throw ModelError(file, model.flightControls.sourceLine, "flight_controls",
                         "flight_controls names unknown tail rotor '" + model.flightControls.tailRotor + "'");
    for (const auto& c : model.massChanges) {
        const PartDesc* p = model.findPart(c.part);
        if (!p) throw ModelError(file, c.sourceLine, "mass_change", "unknown part '" + c.part + "'");
        if (!std::isfinite(c.time) || c.time < 0) throw ModelError(file, c.sourceLine, "mass_change", "the time must be finite and >= 0");
        checkMass(c.mass, file, c.sourceLine, "mass change of '" + c.part + "'");
        // the part after the change is a part like any other: no massless free root, no massless leaf
        PartDesc after = *p;
        after.mass = c.mass;
        after.sourceFile = file;
        after.sourceLine = c.sourceLine;
        bool terminal = true;
        for (const auto& q : model.parts) terminal = terminal && q.parent != p->name;
        checkPartBody(after, terminal);
    }
}

/// Names unique per kind (docs/model-format.md): each names a branch of the property tree
/// (contact/NAME, airframe/NAME, engine NAME of a rotor), so two of a kind would be one property twice.
/// A name is a segment of property paths and of the default CSV file name: letters, digits, '_', '-'
/// and '.', at most 100 characters ("rotor/main", "contact/skid_lf"; no '/', space or glob character).
void checkName(const std::string& name, const std::string& file, int line, const char* element) {
    if (name.empty()) throw ModelError(file, line, element, std::string("empty name: a <") + element + "> needs a name");
    bool ok = name.size() <= 100 && name != "." && name != "..";
    for (char c : name) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.');
    if (!ok)
        throw ModelError(file, line, element, "name '" + name + "': a name has at most 100 letters, digits, '_', '-' or '.' "
                                              "(it is a segment of the property paths)");
}

void checkUniqueNames(const ModelDesc& model) {
    std::map<std::string, int> contacts, bodies;
    auto once = [](std::map<std::string, int>& seen, const std::string& name, const std::string& file, int line, const char* element) {
        checkName(name, file, line, element);
        const auto [it, fresh] = seen.emplace(name, line);
        if (!fresh)
            throw ModelError(file, line, element, std::string("duplicate <") + element + "> name '" + name + "' (the first is on line " +
                                                      std::to_string(it->second) + ")");
    };
    for (const auto& p : model.parts) {
        checkName(p.name, p.sourceFile, p.sourceLine, "part");
        for (const auto& c : p.contacts) once(contacts, c.name, p.sourceFile, c.sourceLine, "contact");
        for (const auto& b : p.aeroBodies) once(bodies, b.name, p.sourceFile, b.sourceLine, "aero_body");
    }
    for (const auto& b : model.baileyRotors) checkName(b.name, b.sourceFile, b.sourceLine, "bailey_rotor");
    for (const auto& r : model.rotors) {
        checkName(r.name, r.sourceFile, r.sourceLine, "rotor");
        std::map<std::string, int> engines;
        for (const auto& e : r.engines.engines) once(engines, e.name, r.sourceFile, r.sourceLine, "engine");
    }
}

} // namespace

void checkModel(ModelDesc& model) {
    const std::string& file = model.sourceFile;
    if (model.parts.empty()) throw ModelError(file, 0, "rotorsim", "the model has no parts; expected at least a root <part>");
    const std::map<std::string, size_t> index = indexParts(model);
    const PartDesc& root = findRoot(model, index);
    checkCycles(model, index);
    // per part: mass and joint (a terminal part has no children)
    std::map<std::string, int> children;
    for (const auto& p : model.parts)
        if (p.parent != "ground") ++children[p.parent];
    for (const auto& p : model.parts) checkPartBody(p, children[p.name] == 0);
    sortParentsFirst(model, root);
    checkUniqueNames(model);

    checkRotors(model);
}

const char* toString(HingeRole role) {
    switch (role) {
    case HingeRole::None: return "none";
    case HingeRole::Flap: return "flap";
    case HingeRole::Lag: return "lag";
    case HingeRole::Pitch: return "pitch";
    case HingeRole::Teeter: return "teeter";
    case HingeRole::SegmentFlap: return "segment_flap";
    case HingeRole::SegmentLag: return "segment_lag";
    case HingeRole::SegmentTorsion: return "segment_torsion";
    case HingeRole::Shaft: return "shaft";
    }
    return "none";
}

bool isOwnIntegrator(IntegratorKind k) {
    return k == IntegratorKind::RK4 || k == IntegratorKind::Kutta3 || k == IntegratorKind::Rk3x || k == IntegratorKind::Heun2 ||
           k == IntegratorKind::Ros2;
}

const char* toString(IntegratorKind k) {
    switch (k) {
    case IntegratorKind::RK4: return "rk4";
    case IntegratorKind::RK3: return "rk3";
    case IntegratorKind::SemiExplicitEuler2: return "see2";
    case IntegratorKind::RKMerson: return "rkmerson";
    case IntegratorKind::Kutta3: return "kutta3";
    case IntegratorKind::Heun2: return "heun2";
    case IntegratorKind::Ros2: return "ros2";
    case IntegratorKind::Rk3x: return "rk3x";
    }
    return "rk4";
}

IntegratorKind integratorFromString(const std::string& s) {
    if (s == "rk4") return IntegratorKind::RK4;
    if (s == "rk3") return IntegratorKind::RK3;
    if (s == "see2" || s == "semi-explicit-euler2") return IntegratorKind::SemiExplicitEuler2;
    if (s == "rkmerson") return IntegratorKind::RKMerson;
    if (s == "kutta3") return IntegratorKind::Kutta3;
    if (s == "rk3x") return IntegratorKind::Rk3x;
    if (s == "heun2") return IntegratorKind::Heun2;
    if (s == "ros2") return IntegratorKind::Ros2;
    throw UsageError("unknown integrator '" + s + "': expected rk4, kutta3, rk3x, heun2, ros2, rk3, see2 or rkmerson");
}

} // namespace rotorsim
