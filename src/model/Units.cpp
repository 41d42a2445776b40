#include "model/Units.h"
#include "rotorsim/Error.h"
#include "rotorsim/Math.h"

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cmath>
#include <map>
#include <sstream>

namespace rotorsim::units {
namespace {

// Bounds of a unit string (docs/model-format.md "Rules that hold everywhere"): a power beyond 9 is
// no physical unit and km^400 overflows a double; a unit string of more than 200 characters is not
// one a person wrote.
constexpr long kMaxUnitPower = 9;
constexpr size_t kMaxUnitLength = 200;

struct Base {
    double scale;
    Dim dim;
};

const std::map<std::string, Base>& baseUnits() {
    static const std::map<std::string, Base> table = {
        {"1", {1, kDimless}},          {"-", {1, kDimless}},
        {"kg", {1, kMass}},            {"g", {1e-3, kMass}},
        {"lb", {0.45359237, kMass}},   {"lbm", {0.45359237, kMass}},
        {"slug", {14.5939029372, kMass}},
        {"m", {1, kLength}},           {"mm", {1e-3, kLength}},
        {"cm", {1e-2, kLength}},       {"km", {1e3, kLength}},
        {"ft", {0.3048, kLength}},     {"in", {0.0254, kLength}},
        {"nmi", {1852, kLength}},
        {"s", {1, kTime}},             {"ms", {1e-3, kTime}},
        {"min", {60, kTime}},          {"h", {3600, kTime}},
        {"rad", {1, kAngle}},          {"deg", {kPi / 180, kAngle}},
        {"rev", {2 * kPi, kAngle}},
        {"rpm", {2 * kPi / 60, kAngularRate}},
        {"Hz", {1, dim(0, 0, -1, 0)}},
        {"kt", {1852.0 / 3600.0, kVelocity}},
        {"N", {1, kForce}},            {"kN", {1e3, kForce}},
        {"lbf", {4.4482216152605, kForce}},
        {"Pa", {1, dim(1, -1, -2, 0)}},
        {"J", {1, dim(1, 2, -2, 0)}},
        {"W", {1, dim(1, 2, -3, 0)}},  {"kW", {1e3, dim(1, 2, -3, 0)}},
        {"hp", {745.69987158227, dim(1, 2, -3, 0)}},
        {"K", {1, kTemperature}},
    };
    return table;
}

} // namespace

namespace {
bool parseUnitText(const std::string& unitIn, Parsed& out, std::string& why);
}

bool parseUnit(const std::string& unitIn, Parsed& out, std::string& why) {
    if (parseUnitText(unitIn, out, why)) return true;
    why = oneLine(why); // the unit's text is echoed: one printable line whatever it holds
    return false;
}

namespace {
bool parseUnitText(const std::string& unitIn, Parsed& out, std::string& why) {
    out = Parsed{};
    std::string unit;
    for (char c : unitIn)
        if (!std::isspace(static_cast<unsigned char>(c))) unit += c;
    if (unit.empty()) { why = "empty unit"; return false; }
    if (unit.size() > kMaxUnitLength) { why = "unit of " + std::to_string(unit.size()) + " characters (at most " + std::to_string(kMaxUnitLength) + ")"; return false; }
    int sign = +1;
    size_t i = 0;
    while (i < unit.size()) {
        size_t j = i;
        while (j < unit.size() && unit[j] != '*' && unit[j] != '/') ++j;
        std::string tok = unit.substr(i, j - i);
        if (tok.empty()) { why = "malformed unit '" + oneLine(unitIn) + "'"; return false; }
        int power = 1;
        size_t caret = tok.find('^');
        if (caret != std::string::npos) {
            std::string p = tok.substr(caret + 1);
            tok = tok.substr(0, caret);
            char* end = nullptr;
            errno = 0;
            const long v = std::strtol(p.c_str(), &end, 10);
            if (p.empty() || *end != '\0') {
                why = "bad power '" + p + "' in unit '" + oneLine(unitIn) + "'";
                return false;
            }
            if (errno == ERANGE || v < -kMaxUnitPower || v > kMaxUnitPower) {
                why = "power '" + p + "' in unit '" + oneLine(unitIn) + "' is out of range (at most " +
                      std::to_string(kMaxUnitPower) + " in magnitude)";
                return false;
            }
            power = static_cast<int>(v);
        }
        auto it = baseUnits().find(tok);
        if (it == baseUnits().end()) {
            why = "unknown unit '" + oneLine(tok) + "' in '" + oneLine(unitIn) + "'";
            return false;
        }
        const int p = sign * power;
        out.scale *= std::pow(it->second.scale, p);
        for (int k = 0; k < 5; ++k) out.dim.e[k] += p * it->second.dim.e[k];
        if (j < unit.size()) sign = unit[j] == '/' ? -1 : +1;
        i = j + 1;
        if (j == unit.size()) break;
        if (i >= unit.size()) { why = "malformed unit '" + oneLine(unitIn) + "'"; return false; }
    }
    for (int k = 0; k < 5; ++k)
        if (std::abs(out.dim.e[k]) > kMaxUnitPower) {
            why = "unit '" + oneLine(unitIn) + "' has a dimension exponent beyond " + std::to_string(kMaxUnitPower);
            return false;
        }
    // km^9/km^9 style: each factor's scale is finite (|power| <= 9, the largest base 1852^9 ~ 3e29),
    // and so is the product; the check stays for the general case
    if (!std::isfinite(out.scale) || !(out.scale > 0)) {
        why = "unit '" + oneLine(unitIn) + "' does not convert to a finite positive SI scale";
        return false;
    }
    return true;
}
} // namespace

double maxMagnitude(const Dim& d) {
    // per dimension, generous beside any aircraft: 1000 km, 1e9 kg (a supertanker is 6e8), 1e7 s
    // (116 days), 1e6 rad, 1e5 m/s (Mach 300), 1e4 K; every other dimension 1e12 in SI (a contact
    // stiffness of 1e12 N/m is a steel block a metre thick)
    if (d == kLength) return 1e6;
    if (d == kMass) return 1e9;
    if (d == kTime) return 1e7;
    if (d == kAngle) return 1e6;
    if (d == kVelocity) return 1e5;
    if (d == kTemperature) return 1e4;
    return 1e12;
}

std::string describe(const Dim& d) {
    static const std::map<std::array<int, 5>, std::string> names = {
        {kDimless.e, "a dimensionless number (1)"},
        {kLength.e, "a length (m, ft, in, mm)"},
        {kMass.e, "a mass (kg, lb, slug)"},
        {kTime.e, "a time (s)"},
        {kAngle.e, "an angle (rad, deg)"},
        {kAngularRate.e, "an angular rate (rad/s, rpm, deg/s)"},
        {kVelocity.e, "a velocity (m/s, kt, ft/s)"},
        {kAccel.e, "an acceleration (m/s^2)"},
        {kInertia.e, "a moment of inertia (kg*m^2, slug*ft^2)"},
        {kFirstMoment.e, "a first moment of mass (kg*m)"},
        {kTorque.e, "a torque (N*m, ft*lbf)"},
        {kForce.e, "a force (N, lbf)"},
        {kRotStiffness.e, "a rotational stiffness (N*m/rad)"},
        {kRotDamping.e, "a rotational damping (N*m*s/rad)"},
        {kMassPerLength.e, "a mass per length (kg/m)"},
        {kBendingStiffness.e, "a bending stiffness (N*m^2)"},
        {kForcePerVelocity.e, "a force per velocity (N*s/m)"},
        {kPerAngle.e, "a per-angle slope (1/rad, 1/deg)"},
        {kPerAngle2.e, "a per-angle-squared coefficient (1/rad^2)"},
        {kTemperature.e, "a temperature difference (K)"},
    };
    auto it = names.find(d.e);
    if (it != names.end()) return it->second;
    std::ostringstream os;
    os << "kg^" << d.e[0] << "*m^" << d.e[1] << "*s^" << d.e[2] << "*rad^" << d.e[3] << "*K^" << d.e[4];
    return os.str();
}

} // namespace rotorsim::units
