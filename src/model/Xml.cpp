// Element access for the model reader and for components (rotorsim/plugin/Xml.h).
#include "rotorsim/plugin/Xml.h"

#include "model/Table.h"
#include "rotorsim/Math.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace rotorsim::xml {

using tinyxml2::XMLElement;
namespace fs = std::filesystem;
using units::Dim;

namespace {
const XMLElement* el(const void* p) { return static_cast<const XMLElement*>(p); }

std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
    return s;
}
std::string expected(const std::set<std::string>& used, const char* what) {
    if (used.empty()) return std::string("; this element takes no ") + what;
    std::string s = "; expected one of: ";
    bool first = true;
    for (auto& u : used) {
        s += (first ? "" : ", ") + u;
        first = false;
    }
    return s;
}
} // namespace

std::string fmtNum(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", v);
    return b;
}

Elem::Elem(const void* node, const Ctx& ctx) : m_e(node), m_ctx(&ctx) {}
std::string Elem::name() const { return el(m_e)->Name(); }
int Elem::line() const { return el(m_e)->GetLineNum(); }

void Elem::fail(const std::string& msg) const { throw ModelError(m_ctx->file, line(), name(), msg); }

std::optional<std::string> Elem::optAttr(const char* n) {
    m_usedAttrs.insert(n);
    const char* v = el(m_e)->Attribute(n);
    if (!v) return std::nullopt;
    return std::string(v);
}

std::string Elem::attr(const char* n) {
    auto v = optAttr(n);
    if (!v) fail(std::string("missing required attribute '") + n + "'");
    return *v;
}

std::string Elem::nameAttr(const char* n) {
    const std::string v = attr(n);
    if (v.empty()) fail(std::string("attribute '") + n + "' is empty: it names something and cannot be blank");
    return v;
}

int Elem::intAttr(const char* n, std::optional<int> def) {
    auto v = optAttr(n);
    if (!v) {
        if (!def) fail(std::string("missing required attribute '") + n + "' (an integer)");
        return *def;
    }
    char* end = nullptr;
    errno = 0;
    const long x = std::strtol(v->c_str(), &end, 10);
    if (v->empty() || *end != '\0') fail(std::string("attribute '") + n + "' = '" + *v + "' is not an integer");
    if (errno == ERANGE || x < -1000000000L || x > 1000000000L)
        fail(std::string("attribute '") + n + "' = '" + *v + "' is out of range (|n| <= 1e9)");
    return static_cast<int>(x);
}

bool Elem::boolAttr(const char* n, bool def) {
    auto v = optAttr(n);
    if (!v) return def;
    if (*v == "true" || *v == "1" || *v == "on") return true;
    if (*v == "false" || *v == "0" || *v == "off") return false;
    fail(std::string("attribute '") + n + "' = '" + *v + "': expected true or false");
}

std::string Elem::choice(const char* n, const std::vector<std::string>& allowed, std::optional<std::string> def) {
    auto v = optAttr(n);
    if (!v) {
        if (!def) fail(std::string("missing required attribute '") + n + "' (one of " + join(allowed) + ")");
        return *def;
    }
    for (auto& a : allowed)
        if (a == *v) return *v;
    fail(std::string("attribute '") + n + "' = '" + *v + "': expected one of " + join(allowed));
}

std::vector<Elem> Elem::children(const char* n) {
    m_usedChildren.insert(n);
    std::vector<Elem> out;
    for (auto* c = el(m_e)->FirstChildElement(n); c; c = c->NextSiblingElement(n)) out.emplace_back(c, *m_ctx);
    return out;
}

std::vector<Elem> Elem::allChildren() {
    std::vector<Elem> out;
    for (auto* c = el(m_e)->FirstChildElement(); c; c = c->NextSiblingElement()) {
        m_usedChildren.insert(c->Name());
        out.emplace_back(c, *m_ctx);
    }
    return out;
}

std::optional<Elem> Elem::child(const char* n) {
    auto all = children(n);
    if (all.empty()) return std::nullopt;
    if (all.size() > 1) all[1].fail(std::string("duplicate <") + n + "> inside <" + name() + ">");
    return all.front();
}

Elem Elem::requireChild(const char* n, const std::string& what) {
    auto c = child(n);
    if (!c) fail(std::string("missing required child <") + n + "> (" + what + ")");
    return *c;
}

double Elem::unitScale(const char* attrName, const Dim& d) {
    auto u = optAttr(attrName);
    if (!u) return 1.0;
    units::Parsed p;
    std::string why;
    if (!units::parseUnit(*u, p, why)) fail("bad unit in '" + std::string(attrName) + "': " + why);
    if (p.dim != d) fail(std::string(attrName) + " '" + *u + "' is " + units::describe(p.dim) + ", expected " + units::describe(d));
    return p.scale;
}

std::vector<double> Elem::values(const Dim& dim, size_t count) {
    std::string text = attr("value");
    auto unit = optAttr("unit");
    double scale = 1;
    if (unit) {
        units::Parsed p;
        std::string why;
        if (!units::parseUnit(*unit, p, why)) fail("bad unit: " + why + "; expected " + units::describe(dim));
        if (p.dim != dim) fail("unit '" + *unit + "' is " + units::describe(p.dim) + ", expected " + units::describe(dim));
        scale = p.scale;
    }
    for (char& c : text)
        if (c == ',') c = ' ';
    std::istringstream ss(text);
    std::vector<double> out;
    std::string tok;
    while (ss >> tok) {
        char* end = nullptr;
        const double v = std::strtod(tok.c_str(), &end);
        // a decimal number only (strtod would also take 0x10, infinity, nan(...))
        const bool whole = *end == '\0' && tok.find_first_not_of("0123456789+-.eE") == std::string::npos; // before tok is shortened
        if (tok.size() > 60) tok = tok.substr(0, 40) + "...(" + std::to_string(tok.size()) + " characters)"; // for the message
        if (!whole || !std::isfinite(v)) fail("value '" + tok + "' is not a finite number");
        // the check is on the value in SI: a unit's scale may overflow a finite number
        if (!std::isfinite(v * scale)) fail("value '" + tok + "' is not a finite number in SI units");
        // a nonzero magnitude below 1e-30 in SI (5e-324, 1e-300) is no physical quantity: in a
        // division or a product it becomes inf or NaN (docs/model-format.md, "Physical ranges")
        if (v != 0 && std::fabs(v * scale) < 1e-30)
            fail("value '" + tok + "' is " + fmtNum(v * scale) + " in SI: a nonzero value below 1e-30 is no physical quantity (0 or a real value)");
        const double limit = units::maxMagnitude(dim);
        if (std::fabs(v * scale) > limit)
            fail("value '" + tok + "' is " + fmtNum(v * scale) + " in SI, beyond the physical range of " + units::describe(dim) +
                 " (|x| <= " + fmtNum(limit) + ", docs/model-format.md)");
        out.push_back(v * scale);
    }
    if (count != 0 && out.size() != count)
        fail("expected " + std::to_string(count) + " number(s) in value, got " + std::to_string(out.size()));
    finish();
    return out;
}

double Elem::quantity(const char* n, const Dim& dim, std::optional<double> def, const std::string& what) {
    auto c = child(n);
    if (!c) {
        if (!def) fail(std::string("missing required <") + n + "> (" + (what.empty() ? units::describe(dim) : what) + ")");
        return *def;
    }
    return c->values(dim, 1)[0];
}

std::optional<double> Elem::optQuantity(const char* n, const Dim& dim) {
    auto c = child(n);
    if (!c) return std::nullopt;
    return c->values(dim, 1)[0];
}

Vec3 Elem::vec3(const char* n, const Dim& dim, std::optional<Vec3> def) {
    auto c = child(n);
    if (!c) {
        if (!def) fail(std::string("missing required <") + n + "> (three numbers, " + units::describe(dim) + ")");
        return *def;
    }
    auto v = c->values(dim, 3);
    return Vec3{v[0], v[1], v[2]};
}

void Elem::finish() const {
    const XMLElement* e = el(m_e);
    for (auto* a = e->FirstAttribute(); a; a = a->Next())
        if (!m_usedAttrs.count(a->Name()))
            fail(std::string("unknown attribute '") + a->Name() + "'" + expected(m_usedAttrs, "attributes"));
    for (auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
        if (!m_usedChildren.count(c->Name()))
            throw ModelError(m_ctx->file, c->GetLineNum(), c->Name(),
                             std::string("unknown element inside <") + name() + ">" + expected(m_usedChildren, "elements"));
    if (e->GetText() && std::string(e->GetText()).find_first_not_of(" \t\r\n") != std::string::npos)
        fail("unexpected text content");
}

std::string Elem::resolvePath(const std::string& p) const {
    fs::path path(p);
    if (path.is_relative()) path = fs::path(m_ctx->baseDir) / path;
    return path.string();
}

Table1 readTable(Elem& e, const Dim& xDim, const Dim& yDim) {
    const std::string file = e.attr("file");
    const double sx = e.unitScale("x_unit", xDim);
    double sy = e.unitScale("y_unit", yDim);
    if (auto k = e.optAttr("scale")) {
        char* end = nullptr;
        const double v = std::strtod(k->c_str(), &end);
        if (k->empty() || *end != '\0' || !std::isfinite(v)) e.fail("attribute 'scale' = '" + *k + "' is not a finite number");
        sy *= v;
    }
    const int xcol = e.intAttr("x_column", 1), ycol = e.intAttr("y_column", 2);
    if (xcol < 1 || ycol < 1 || xcol > 1000 || ycol > 1000) e.fail("x_column and y_column count from 1 (at most 1000)");
    const std::string path = e.resolvePath(file);
    std::vector<int> lines;
    auto rows = readCsv(path, e.ctx().file, e.line(), e.name(), &lines);
    const std::string ref = " (table referenced from " + e.ctx().file + ":" + std::to_string(e.line()) + ")";
    auto failAt = [&](size_t i, const std::string& why) { throw ModelError(path, lines[i], e.name(), why + ref); };
    Table1 t;
    for (size_t i = 0; i < rows.size(); ++i) {
        const auto& r = rows[i];
        if (static_cast<int>(r.size()) < std::max(xcol, ycol))
            failAt(i, "row has " + std::to_string(r.size()) + " columns, the table reads column " + std::to_string(std::max(xcol, ycol)));
        const double x = r[xcol - 1] * sx, y = r[ycol - 1] * sy;
        if (!std::isfinite(x) || !std::isfinite(y)) failAt(i, "row has an empty or non-finite cell");
        // a repeated breakpoint with the same value is dropped; with another value it is an error
        if (!t.x.empty() && x == t.x.back()) {
            if (y != t.y.back()) failAt(i, "repeats the previous row's breakpoint " + fmtNum(r[xcol - 1]) + " with a different value");
            continue;
        }
        if (!t.x.empty() && x < t.x.back())
            failAt(i, "breakpoint " + fmtNum(r[xcol - 1]) + " is below the previous row's: breakpoints must increase");
        t.x.push_back(x);
        t.y.push_back(y);
    }
    if (t.x.size() < 2) e.fail("table '" + file + "' needs at least two rows");
    // an angle table (flow angles, wake skew) lives within +/-180 deg: larger values are degrees read
    // as radians (the default unit), not a table to interpolate silently
    const double xMax = std::max(std::fabs(t.x.front()), std::fabs(t.x.back()));
    if (xDim == units::kAngle && xMax > kPi + 1e-9)
        e.fail("table '" + file + "' has angles up to " + fmtNum(xMax) + " rad, beyond 180 deg: a table in degrees needs x_unit=\"deg\"");
    return t;
}

} // namespace rotorsim::xml
