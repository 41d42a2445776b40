// Model reader, aerodynamic elements: a rotor's <aerodynamics> (airfoils,
// spans, chord and twist, stations, tip loss, inflow, ground effect) and the
// airframe's <aero_body> surfaces. Vocabulary in docs/model-format.md.
#include "model/XmlElem.h"
#include "rotorsim/Math.h"
#include "rotorsim/plugin/Registry.h"

#include <algorithm>
#include <functional>
#include <cmath>
#include <map>
#include <utility>

namespace rotorsim::xml {

using namespace units;

namespace {

// Airfoil table CSV: rows alpha, Mach, cl, cd, cm on a rectangular grid.
AirfoilDesc readAirfoilTable(Elem& e, const std::string& name) {
    const std::string file = e.attr("file");
    double sa = 1;
    if (auto u = e.optAttr("alpha_unit")) {
        Parsed p;
        std::string why;
        if (!parseUnit(*u, p, why)) e.fail("bad unit in 'alpha_unit': " + why);
        if (p.dim != kAngle) e.fail("alpha_unit '" + *u + "' is " + describe(p.dim) + ", expected an angle");
        sa = p.scale;
    }
    const std::string path = e.resolvePath(file);
    std::vector<int> lines;
    auto rows = readCsv(path, e.ctx().file, e.line(), e.name(), &lines);
    AirfoilDesc a;
    a.name = name;
    a.table = true;
    std::map<double, std::map<double, std::array<double, 3>>> grid; // mach -> alpha -> coefficients
    std::map<std::pair<double, double>, int> seen;                  // (mach, alpha) -> CSV line
    const std::string ref = " (table referenced from " + e.ctx().file + ":" + std::to_string(e.line()) + ")";
    for (size_t i = 0; i < rows.size(); ++i) {
        const auto& r = rows[i];
        if (r.size() != 5)
            throw ModelError(path, lines[i], e.name(),
                             "airfoil table row has " + std::to_string(r.size()) +
                                 " columns, expected 5: alpha, Mach, cl, cd, cm" + ref);
        for (int k = 0; k < 5; ++k)
            if (!std::isfinite(r[k])) throw ModelError(path, lines[i], e.name(), "airfoil table row has an empty cell" + ref);
        if (r[1] < 0)
            throw ModelError(path, lines[i], e.name(), "Mach number " + fmtNum(r[1]) + " is negative" + ref);
        const auto key = std::make_pair(r[1], r[0] * sa);
        if (auto it = seen.find(key); it != seen.end())
            throw ModelError(path, lines[i], e.name(),
                             "alpha " + std::to_string(r[0]) + " at Mach " + std::to_string(r[1]) +
                                 " is given twice (also on line " + std::to_string(it->second) + ")" + ref);
        seen[key] = lines[i];
        grid[r[1]][r[0] * sa] = {r[2], r[3], r[4]};
    }
    const auto& first = grid.begin()->second;
    for (auto& [m, col] : grid) {
        if (col.size() != first.size())
            e.fail("airfoil table '" + file + "': Mach " + std::to_string(m) + " has " + std::to_string(col.size()) +
                   " angles, Mach " + std::to_string(grid.begin()->first) + " has " + std::to_string(first.size()) +
                   " (the grid must be rectangular)");
        a.mach.push_back(m);
        std::vector<double> cl, cd, cm;
        auto it = first.begin();
        for (auto& [al, c] : col) {
            if (std::fabs(al - it->first) > 1e-12) e.fail("airfoil table '" + file + "': the angles differ between Mach columns");
            ++it;
            cl.push_back(c[0]);
            cd.push_back(c[1]);
            cm.push_back(c[2]);
        }
        a.cl.push_back(cl);
        a.cd.push_back(cd);
        a.cm.push_back(cm);
    }
    for (auto& [al, c] : first) a.alpha.push_back(al);
    if (a.alpha.front() > -kPi + 1e-9 || a.alpha.back() < kPi - 1e-9)
        e.fail("airfoil table '" + file + "' must span alpha -180..180 deg (it is wrapped around)");
    if (a.alpha.front() < -kPi - 1e-9 || a.alpha.back() > kPi + 1e-9)
        e.fail("airfoil table '" + file + "' has angles of attack beyond +/-180 deg (up to " +
               std::to_string(std::max(-a.alpha.front(), a.alpha.back())) + " rad): a table in degrees needs alpha_unit=\"deg\"");
    // wrapped around: the -180 and +180 deg rows are the same flow and must agree, or the
    // coefficients jump across +/-180 deg
    constexpr double kWrapTol = 1e-6;
    static const char* kNames[3] = {"cl", "cd", "cm"};
    for (size_t m = 0; m < a.mach.size(); ++m) {
        const std::vector<double>* cols[3] = {&a.cl[m], &a.cd[m], &a.cm[m]};
        for (int k = 0; k < 3; ++k)
            if (std::fabs(cols[k]->front() - cols[k]->back()) > kWrapTol)
                throw ModelError(path, seen.at({a.mach[m], a.alpha.back()}), e.name(),
                                 std::string(kNames[k]) + " at +180 deg (" + fmtNum(cols[k]->back()) +
                                     ") differs from its value at -180 deg (" + fmtNum(cols[k]->front()) + ", line " +
                                     std::to_string(seen.at({a.mach[m], a.alpha.front()})) + ") at Mach " +
                                     fmtNum(a.mach[m]) + ": the table is wrapped around, the two rows must agree" + ref);
    }
    return a;
}

Table1 readRadialTable(Elem& e, const Dim& yDim) {
    // x is r/R (dimensionless)
    Table1 t = readTable(e, kDimless, yDim);
    if (t.x.front() > 1e-9 || t.x.back() < 1 - 1e-9) e.fail("radial table must cover r/R = 0 .. 1");
    return t;
}

} // namespace

namespace {

/// <airfoil form="equation">: lift slope, zero-lift angle, cl_max, drag polynomial, cm0.
AirfoilDesc readAirfoilEquation(Elem& af, const std::string& name) {
    AirfoilDesc d;
    d.name = name;
    d.table = false;
    d.liftSlope = af.quantity("lift_slope", kPerAngle, std::nullopt, "lift-curve slope, 1/rad");
    d.alphaZeroLift = af.quantity("alpha_zero_lift", kAngle, 0.0);
    d.clMax = af.quantity("cl_max", kDimless, 1e9);
    d.cd0 = af.quantity("cd0", kDimless, std::nullopt, "profile drag at zero lift");
    d.cd1 = af.quantity("cd1", kPerAngle, 0.0);
    d.cd2 = af.quantity("cd2", kPerAngle2, 0.0);
    d.cm0 = af.quantity("cm0", kDimless, 0.0);
    d.flatPlateCd = af.quantity("flat_plate_cd", kDimless, 2.0);
    if (d.clMax <= 0) af.fail("cl_max must be positive");
    if (!(d.liftSlope > 0)) af.fail("lift_slope must be positive");
    if (d.cd0 < 0) af.fail("cd0 (profile drag at zero lift) must not be negative");
    if (d.flatPlateCd < 0) af.fail("flat_plate_cd must not be negative");
    return d;
}

/// The rotor's airfoils (<airfoil>) and where each goes along the blade (<span>).
void readAirfoilsAndSpans(Elem& e, RotorAeroDesc& a) {
    for (auto& af : e.children("airfoil")) {
        const std::string name = af.nameAttr("name");
        const std::string form = af.choice("form", {"table", "equation"}, std::string("table"));
        AirfoilDesc d;
        if (form == "table") {
            d = readAirfoilTable(af, name);
        } else {
            d = readAirfoilEquation(af, name);
        }
        for (auto& other : a.airfoils)
            if (other.name == name) af.fail("duplicate airfoil name '" + name + "'");
        af.finish();
        a.airfoils.push_back(d);
    }
    if (a.airfoils.empty()) e.fail("missing <airfoil>: at least one airfoil (form table or equation) is needed");
    for (auto& sp : e.children("span")) {
        RotorAeroDesc::Span s;
        s.airfoil = sp.nameAttr("airfoil");
        bool known = false;
        for (auto& af : a.airfoils) known = known || af.name == s.airfoil;
        if (!known) sp.fail("unknown airfoil '" + s.airfoil + "'");
        s.from = sp.quantity("from", kDimless, std::nullopt, "r/R where this airfoil starts");
        s.to = sp.quantity("to", kDimless, std::nullopt, "r/R where it ends");
        if (!(s.from >= 0 && s.to <= 1 + 1e-12 && s.from < s.to)) sp.fail("need 0 <= from < to <= 1 (fractions of R)");
        sp.finish();
        a.spans.push_back(s);
    }
    if (a.spans.empty()) {
        if (a.airfoils.size() > 1) e.fail("several airfoils need <span from to airfoil> elements saying where each goes");
        a.spans.push_back({0, 1, a.airfoils.front().name});
    }
}

} // namespace

void readAero(Elem& e, RotorAeroDesc& a) {
    a.enabled = true;
    readAirfoilsAndSpans(e, a);
    auto chord = e.child("chord");
    auto chordT = e.child("chord_table");
    if (chord && chordT) e.fail("give <chord> or <chord_table>, not both");
    if (chord) {
        const double c = chord->values(kLength, 1)[0];
        if (c <= 0) chord->fail("chord must be positive");
        a.chord = Table1{{0, 1}, {c, c}};
    } else if (chordT) {
        a.chord = readRadialTable(*chordT, kLength);
        chordT->finish();
    } else {
        e.fail("missing required <chord> (a length) or <chord_table>");
    }
    auto tw = e.child("twist");
    auto twT = e.child("twist_table");
    if (tw && twT) e.fail("give <twist> (linear, theta_tw r/R) or <twist_table>, not both");
    if (twT) {
        a.twist = readRadialTable(*twT, kAngle);
        for (double y : a.twist.y)
            if (std::fabs(y) > kPi)
                twT->fail("twist table reaches " + fmtNum(y) + " rad, beyond 180 deg" +
                          std::string(twT->optAttr("y_unit") ? "" : ": a table in degrees needs y_unit=\"deg\""));
        twT->finish();
    } else {
        const double t = tw ? tw->values(kAngle, 1)[0] : 0.0;
        if (std::fabs(t) > kPi)
            tw->fail("twist " + fmtNum(t) + " rad is beyond 180 deg" +
                     std::string(tw->optAttr("unit") ? "" : ": a twist in degrees needs unit=\"deg\""));
        a.twist = Table1{{0, 1}, {0, t}};
    }
    a.rootCutout = e.quantity("root_cutout", kDimless, 0.0);
    if (a.rootCutout < 0 || a.rootCutout >= 1) e.fail("root_cutout is a fraction of R in [0, 1)");
    if (auto st = e.child("stations")) {
        a.stations = st->intAttr("count", std::nullopt);
        if (a.stations < 1 || a.stations > 200) st->fail("count must be 1..200");
        a.distribution = st->choice("distribution", {"uniform", "equal_annulus"}, std::string("uniform")) == "uniform"
                             ? StationDistribution::Uniform : StationDistribution::EqualAnnulus;
        a.tipWidth = st->quantity("tip_width", kDimless, 0.05);
        if (a.distribution == StationDistribution::EqualAnnulus &&
            (a.tipWidth < 1e-3 || a.tipWidth >= 1 - a.rootCutout || a.stations < 2))
            st->fail("equal_annulus needs count >= 2 and 0.001 <= tip_width < 1 - root_cutout (fractions of R)");
        st->finish();
    }
    if (auto tl = e.child("tip_loss")) {
        const std::string m = tl->choice("model", {"none", "factor", "prandtl"}, std::nullopt);
        a.tipLoss = m == "none" ? TipLossModel::None : m == "factor" ? TipLossModel::Factor : TipLossModel::Prandtl;
        // the factor B belongs to model="factor" only (none and prandtl would ignore it: an error)
        if (a.tipLoss == TipLossModel::Factor)
            a.tipLossFactor = tl->quantity("factor", kDimless, std::nullopt, "B: no lift outboard of B R");
        if (a.tipLoss == TipLossModel::Factor && (a.tipLossFactor <= 0 || a.tipLossFactor > 1)) tl->fail("factor must be in (0, 1]");
        if (a.tipLoss == TipLossModel::Factor && a.tipLossFactor <= a.rootCutout)
            tl->fail("factor B = " + fmtNum(a.tipLossFactor) + " is inside the root cut-out (" + fmtNum(a.rootCutout) +
                     "): no blade element would lift");
        tl->finish();
    }
    if (auto in = e.child("inflow")) {
        // the model is a registered inflow kind, which reads its own settings
        const auto& reg = plugin::Registry::global();
        const std::string m = in->attr("model");
        const plugin::InflowKind* kind = reg.findInflow(m);
        if (!kind) {
            std::string known;
            for (const auto& k : reg.listInflow()) known += (known.empty() ? "" : ", ") + k.name;
            in->fail("attribute 'model' = '" + m + "': expected one of " + known);
        }
        a.inflow = m;
        if (kind->read) kind->read(*in, a);
        in->finish();
    }
    if (auto ge = e.child("ground_effect")) {
        ge->choice("model", {"cheeseman_bennett"}, std::nullopt);
        a.groundEffect = true;
        a.groundEffectLimit = ge->quantity("limit", kDimless, 0.5);
        if (a.groundEffectLimit <= 0 || a.groundEffectLimit >= 1) ge->fail("limit of (R/4z)^2 must be in (0, 1)");
        ge->finish();
    }
    // the spans must cover the aerodynamic blade, root cut-out .. tip, without gaps or overlaps
    {
        constexpr double kTol = 1e-9;
        auto sorted = a.spans;
        std::sort(sorted.begin(), sorted.end(), [](const auto& x, const auto& y) { return x.from < y.from; });
        double covered = a.rootCutout;
        std::string prev;
        for (const auto& sp : sorted) {
            if (sp.to <= a.rootCutout + kTol) continue; // entirely inside the cut-out
            if (sp.from > covered + kTol)
                e.fail("no <span> covers r/R = " + std::to_string(covered) + " .. " + std::to_string(sp.from));
            if (sp.from < covered - kTol && !prev.empty())
                e.fail("<span> '" + prev + "' (to " + std::to_string(covered) + ") and '" + sp.airfoil + "' (from " +
                       std::to_string(sp.from) + ") overlap: each radius needs exactly one airfoil");
            covered = std::max(covered, sp.to);
            prev = sp.airfoil;
        }
        if (covered < 1 - kTol) e.fail("no <span> covers r/R = " + std::to_string(covered) + " .. 1");
    }
    e.finish();
}

void readRotorWash(Elem& w, AeroBodyDesc::RotorWash& wash) {
    wash.rotor = w.nameAttr("rotor");
    if (auto t = w.child("downwash_table")) { wash.downwashVsSkew = readTable(*t, kAngle, kDimless); t->finish(); }
    if (auto t = w.child("inplane_table")) { wash.inplaneVsSkew = readTable(*t, kAngle, kDimless); t->finish(); }
    wash.inside = w.quantity("inside", kDimless, 1.0);
    wash.front = w.quantity("front", kDimless, 0.0);
    wash.behind = w.quantity("behind", kDimless, 0.0);
    w.finish();
}

void readRotorHeader(Elem& e, std::string& name, std::string& parent, int& blades, int& direction) {
    name = e.nameAttr("name");
    parent = e.nameAttr("parent");
    blades = e.intAttr("blades", std::nullopt);
    if (blades < 1 || blades > 12) e.fail("attribute 'blades' must be 1..12");
    direction = e.choice("direction", {"ccw", "cw"}, std::nullopt) == "ccw" ? 1 : -1;
}

BaileyRotorDesc readBaileyRotor(Elem& e) {
    BaileyRotorDesc b;
    b.sourceFile = e.ctx().file;
    b.sourceLine = e.line();
    readRotorHeader(e, b.name, b.parent, b.blades, b.direction);
    b.location = e.vec3("location", kLength, std::nullopt);
    b.orientation = e.vec3("hub_orientation", kAngle, std::nullopt);
    b.radius = e.quantity("radius", kLength, std::nullopt);
    b.speed = e.quantity("speed", kAngularRate, std::nullopt, "rated rotor speed, rad/s or rpm");
    auto d = e.requireChild("drive", "mode=\"geared\" rotor=\"...\" with <gear_ratio>: a Bailey rotor is driven by another rotor");
    if (d.choice("mode", {"geared"}, std::nullopt) != "geared") d.fail("a Bailey rotor's drive must be geared");
    b.drivenBy = d.nameAttr("rotor");
    b.driveLine = d.line();
    b.gearRatio = d.quantity("gear_ratio", kDimless, std::nullopt, "its speed over the driving rotor's");
    if (b.gearRatio <= 0) d.fail("gear_ratio must be positive");
    d.finish();
    b.polarInertia = e.quantity("polar_inertia", kInertia, std::nullopt, "the rotor's inertia about its shaft");
    b.chord = e.quantity("chord", kLength, std::nullopt);
    b.twist = e.quantity("twist", kAngle, 0.0, "linear, root to tip");
    b.liftSlope = e.quantity("lift_slope", kPerAngle, std::nullopt, "section lift-curve slope, 1/rad");
    b.cd0 = e.quantity("profile_drag", kDimless, std::nullopt, "section profile-drag coefficient");
    b.tipLoss = e.quantity("tip_loss", kDimless, 1.0);
    b.flapInertia = e.quantity("blade_flap_inertia", kInertia, std::nullopt, "per blade, about the flap hinge");
    b.flapSpring = e.quantity("flap_spring", kRotStiffness, 0.0);
    b.delta3 = e.quantity("delta3", kAngle, 0.0);
    b.collective = e.quantity("collective", kAngle, 0.0);
    if (auto bl = e.child("blockage")) {
        b.blockageHover = bl->quantity("hover", kDimless, std::nullopt, "thrust fraction lost to the fin in hover");
        b.blockageVanishSpeed = bl->quantity("vanish_speed", kVelocity, std::nullopt, "air speed where blockage has gone");
        if (b.blockageHover < 0 || b.blockageHover >= 1) bl->fail("hover blockage must be in [0, 1)");
        if (b.blockageVanishSpeed <= 0) bl->fail("vanish_speed must be positive");
        bl->finish();
    }
    if (auto w = e.child("rotor_wash")) readRotorWash(*w, b.wash);
    if (b.radius <= 0 || b.chord <= 0 || b.liftSlope <= 0 || b.flapInertia <= 0 || b.polarInertia <= 0)
        e.fail("radius, chord, lift_slope, blade_flap_inertia and polar_inertia must be positive");
    if (b.speed <= 0) e.fail("speed must be positive");
    if (b.cd0 < 0 || b.flapSpring < 0) e.fail("profile_drag and flap_spring must not be negative");
    if (b.tipLoss <= 0 || b.tipLoss > 1) e.fail("tip_loss must be in (0, 1]");
    if (std::abs(b.delta3) >= 1.4) e.fail("delta3 must be below 80 deg in magnitude");
    e.finish();
    return b;
}

AeroBodyDesc readAeroBody(Elem& e) {
    AeroBodyDesc b;
    b.sourceLine = e.line();
    b.name = e.nameAttr("name");
    b.location = e.vec3("location", kLength, std::nullopt);
    b.orientation = e.vec3("orientation", kAngle, Vec3{});
    auto area = e.optQuantity("reference_area", dim(0, 2, 0, 0));
    auto len = e.optQuantity("reference_length", kLength);
    b.area = area ? *area : 1.0;
    b.length = len ? *len : 1.0;
    if (b.area <= 0 || b.length <= 0) e.fail("reference_area and reference_length must be positive");
    static const std::vector<std::string> coeffs = {"drag", "side", "lift", "roll", "pitch", "yaw"};
    for (auto& t : e.children("table")) {
        AeroBodyDesc::Table tb;
        const std::string c = t.choice("coefficient", coeffs, std::nullopt);
        tb.coefficient = static_cast<AeroBodyDesc::Coefficient>(std::find(coeffs.begin(), coeffs.end(), c) - coeffs.begin());
        const std::string v = t.choice("variable", {"alpha", "beta", "yaw_angle"}, std::nullopt);
        tb.beta = v != "alpha";
        // the value: a coefficient with reference_area/length, or a dimensional "/q" table without
        const bool moment = tb.coefficient >= AeroBodyDesc::Coefficient::Roll;
        const Dim dimensional = moment ? dim(0, 3, 0, 0) : dim(0, 2, 0, 0);
        Dim yDim = kDimless;
        if (auto yu = t.optAttr("y_unit")) {
            Parsed p;
            std::string why;
            if (!parseUnit(*yu, p, why)) t.fail("bad unit in 'y_unit': " + why);
            if (p.dim != kDimless && p.dim != dimensional)
                t.fail("y_unit '" + *yu + "' is " + describe(p.dim) + ", expected a coefficient (1) or " + describe(dimensional));
            yDim = p.dim;
        }
        if (yDim != kDimless && (area || len))
            t.fail("a dimensional (\"/q\") table cannot be combined with reference_area / reference_length");
        // a coefficient table needs the reference it is a coefficient of: no silent 1 m^2 / 1 m
        if (yDim == kDimless && !area)
            t.fail("a " + c + " coefficient table (y_unit 1) needs <reference_area> on its <aero_body> "
                   "(or give the table as dimensional \"/q\" with y_unit " + (moment ? std::string("m^3 or ft^3") : std::string("m^2 or ft^2")) + ")");
        if (yDim == kDimless && moment && !len)
            t.fail("a " + c + " moment coefficient table needs <reference_length> on its <aero_body>");
        Table1 raw = readTable(t, kAngle, yDim);
        tb.x = raw.x;
        tb.y = raw.y;
        if (v == "yaw_angle") { // psi = -beta
            std::vector<double> x, y;
            for (size_t i = raw.x.size(); i-- > 0;) { x.push_back(-raw.x[i]); y.push_back(raw.y[i]); }
            tb.x = x;
            tb.y = y;
        }
        // beyond the table: hold its end values (default), or for an alpha table over -90..90 deg
        // mirror it fore and aft to -180..180: y(180 - a) = s y(a), s = -1 for lift and pitching
        // moment (their positive senses turn over with the flow), +1 otherwise
        if (t.choice("beyond", {"hold", "mirror"}, std::string("hold")) == "mirror") {
            constexpr double kHalf = 1.5707963267948966;
            if (v != "alpha" || std::abs(tb.x.front() + kHalf) > 1e-9 || std::abs(tb.x.back() - kHalf) > 1e-9)
                t.fail("beyond=\"mirror\" needs an alpha table from -90 to 90 deg");
            const double sgn =
                (tb.coefficient == AeroBodyDesc::Coefficient::Lift || tb.coefficient == AeroBodyDesc::Coefficient::Pitch) ? -1.0 : 1.0;
            Table1 src;
            src.x = tb.x;
            src.y = tb.y;
            std::vector<double> sn{0.0}, sp{0.0}; // source angles of the two extensions
            for (double a : tb.x) {
                if (a > -kHalf && a < 0) sn.push_back(a);
                if (a > 0 && a < kHalf) sp.push_back(a);
            }
            std::sort(sn.begin(), sn.end(), std::greater<>()); // 0, ..., just above -90: -180 .. just below -90
            std::sort(sp.begin(), sp.end(), std::greater<>()); // just below 90, ..., 0: just above 90 .. 180
            std::vector<double> x, y;
            for (double a : sn) { x.push_back(-2 * kHalf - a); y.push_back(sgn * src.eval(a)); }
            x.insert(x.end(), tb.x.begin(), tb.x.end());
            y.insert(y.end(), tb.y.begin(), tb.y.end());
            for (double a : sp) { x.push_back(2 * kHalf - a); y.push_back(sgn * src.eval(a)); }
            tb.x = x;
            tb.y = y;
        }
        t.finish();
        b.tables.push_back(tb);
    }
    if (auto w = e.child("rotor_wash")) readRotorWash(*w, b.wash);
    if (auto in = e.child("interference")) {
        auto& I = b.interference;
        int seenLine[2] = {0, 0};
        for (auto& t : in->children("dynamic_pressure_ratio")) {
            const bool beta = t.choice("variable", {"alpha", "beta"}, std::nullopt) == "beta";
            if (seenLine[beta])
                t.fail(std::string("a second dynamic_pressure_ratio of variable=\"") + (beta ? "beta" : "alpha") + "\" (the first is on line " +
                       std::to_string(seenLine[beta]) + ")");
            seenLine[beta] = t.line();
            (beta ? I.qRatioVsBeta : I.qRatioVsAlpha) = readTable(t, kAngle, kDimless);
            t.finish();
        }
        if (auto t = in->child("downwash_angle")) { I.downwashVsAlpha = readTable(*t, kAngle, kAngle); t->finish(); }
        if (auto t = in->child("sidewash_angle")) { I.sidewashVsBeta = readTable(*t, kAngle, kAngle); t->finish(); }
        in->finish();
    }
    if (b.tables.empty()) e.fail("missing <table>: an aero_body needs at least one coefficient table");
    e.finish();
    return b;
}

} // namespace rotorsim::xml
