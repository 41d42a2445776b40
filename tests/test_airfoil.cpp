// Airfoil tables: interpolation reproduces table points exactly, is
// continuous across Mach columns and across +/-180 deg; the equation form.
#include "TestUtil.h"
#include "aero/Airfoil.h"
#include "aero/BladeElement.h"
#include "rotorsim/Model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <utility>
#include <vector>

namespace {

rotorsim::AirfoilDesc loadTable(const std::string& file) {
    std::ostringstream x;
    x << R"(<rotorsim name="a" version="1"><part name="f" parent="ground"><joint type="ground"/></part>
      <rotor name="m" parent="f" blades="2" direction="ccw"><location value="0 0 0"/><radius value="5"/><speed value="30"/>
        <hub><mass value="1"/><polar_inertia value="1"/></hub><hinge type="feather"><offset value="0.2"/></hinge>
        <blade><mass value="10"/><first_moment value="24"/><inertia value="80"/><torsion_inertia value="0.1"/></blade>
        <aerodynamics><airfoil name="x" file=")" << rt::sourcePath("models/" + file) << R"(" alpha_unit="deg"/><chord value="0.3"/></aerodynamics>
      </rotor></rotorsim>)";
    return rotorsim::loadModelFromString(x.str(), "a.xml").rotors[0].aero.airfoils[0];
}

rotorsim::aero::TableAirfoil make(const rotorsim::AirfoilDesc& d) {
    return rotorsim::aero::TableAirfoil(d.alpha, d.mach, d.cl, d.cd, d.cm, d.name);
}

TEST(Airfoil, TablePointsReproducedExactly) {
    for (const char* f : {"naca0012_tn3361.csv", "sc1095_cr166309.csv"}) {
        const auto d = loadTable(f);
        const auto t = make(d);
        for (size_t m = 0; m < d.mach.size(); ++m)
            for (size_t a = 0; a + 1 < d.alpha.size(); ++a) { // +180 wraps onto -180
                const auto c = t.calc(d.alpha[a], d.mach[m]);
                ASSERT_DOUBLE_EQ(c.cl, d.cl[m][a]) << f;
                ASSERT_DOUBLE_EQ(c.cd, d.cd[m][a]) << f;
                ASSERT_DOUBLE_EQ(c.cm, d.cm[m][a]) << f;
            }
    }
}

// NACA 0012 is a symmetric section: cl and cm odd, cd even in alpha, at every angle in between the
// table points too (the transcription's own negative half was not: session 4 replaced it by the mirror
// of TN-3361's 0..180 deg data, scripts/make_airfoil_tables.py).
TEST(Airfoil, Naca0012TableIsThatOfASymmetricSection) {
    const auto t = make(loadTable("naca0012_tn3361.csv"));
    for (double deg = 0; deg <= 180; deg += 0.37) {
        const double a = deg * rt::kPi / 180;
        const auto p = t.calc(a, 0.3), n = t.calc(-a, 0.3);
        EXPECT_NEAR(n.cl, -p.cl, 1e-12) << deg;
        EXPECT_NEAR(n.cd, p.cd, 1e-12) << deg;
        EXPECT_NEAR(n.cm, -p.cm, 1e-12) << deg;
    }
}

TEST(Airfoil, ContinuousAcrossMachColumnsAndAcross180) {
    const auto d = loadTable("sc1095_cr166309.csv");
    const auto t = make(d);
    constexpr double kEps = 1e-9;
    for (size_t m = 1; m + 1 < d.mach.size(); ++m)
        for (double a : {-0.3, 0.05, 0.2}) {
            const auto lo = t.calc(a, d.mach[m] - kEps), hi = t.calc(a, d.mach[m] + kEps);
            EXPECT_NEAR(lo.cl, hi.cl, 1e-6);
            EXPECT_NEAR(lo.cd, hi.cd, 1e-6);
        }
    for (const char* f : {"naca0012_tn3361.csv", "sc1095_cr166309.csv"}) {
        const auto tf = make(loadTable(f));
        const auto a = tf.calc(rt::kPi - kEps, 0.3), b = tf.calc(-rt::kPi + kEps, 0.3), c = tf.calc(rt::kPi + 0.01, 0.3),
                   e = tf.calc(-rt::kPi + 0.01, 0.3);
        EXPECT_NEAR(a.cl, b.cl, 1e-6) << f;
        EXPECT_NEAR(a.cd, b.cd, 1e-6) << f;
        EXPECT_DOUBLE_EQ(c.cl, e.cl) << f; // wrap-around
    }
    // Mach clamped beyond the last column, not extrapolated
    EXPECT_DOUBLE_EQ(t.calc(0.1, 20.0).cl, t.calc(0.1, d.mach.back()).cl);
}

// A diverging state reaches the table as NaN or infinity: the lookup must give non-finite
// coefficients (which the simulation's divergence check reports) and never read outside the table
// (found by a sweep of the rotor stand: a NaN angle indexed past the last row).
TEST(Airfoil, NonFiniteInputGivesNonFiniteCoefficients) {
    const auto t = make(loadTable("sc1095_cr166309.csv"));
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    for (auto in : {std::pair{nan, 0.3}, std::pair{inf, 0.3}, std::pair{-inf, 0.3}, std::pair{0.1, nan}}) {
        const auto c = t.calc(in.first, in.second);
        EXPECT_FALSE(std::isfinite(c.cl));
        EXPECT_FALSE(std::isfinite(c.cd));
    }
    // an infinite Mach number is clamped like any other beyond the last column
    EXPECT_TRUE(std::isfinite(t.calc(0.1, inf).cl));
}

// Blade-element section in reversed flow and in stall, NACA 0012 (TN-3361) table: with the air
// arriving at the trailing edge (UT < 0) the angle of attack is twist + 180 deg, read from the
// table near -180 deg; drag then points to the leading edge and the lift is normal to the reversed
// relative wind. At 20 deg the table's stalled cl is used (the linear slope would give twice it).
TEST(SectionLoads, ReversedFlowAndStallFromTheFullRangeTable) {
    const auto t = make(loadTable("naca0012_tn3361.csv"));
    rotorsim::aero::SectionInput in;
    in.chord = 0.5;
    in.density = 1.2;
    in.soundSpeed = 340;
    in.airfoil = &t;
    in.twist = 0.1;
    in.UT = -60;
    in.UP = 0;
    auto sl = rotorsim::aero::calcSectionLoads(in);
    const auto c = t.calc(0.1 + rt::kPi, 60.0 / 340);
    const double q = 0.5 * 1.2 * 60 * 60;
    EXPECT_NEAR(rotorsim::aero::wrapAngle(sl.alpha), 0.1 - rt::kPi, 1e-12);
    EXPECT_NEAR(sl.cl, c.cl, 1e-12);
    EXPECT_GT(c.cl, 0.3) << "the table near -174 deg (reversed flow, nose up) has positive cl";
    EXPECT_NEAR(sl.fLE, q * 0.5 * c.cd, 1e-9);  // drag towards the leading edge
    EXPECT_NEAR(sl.fZ, -q * 0.5 * c.cl, 1e-9);  // positive pitch in reversed flow pushes down
    // stall: UT > 0, alpha = 20 deg from the pitch alone
    in.twist = 20 * rt::kPi / 180;
    in.UT = 100;
    sl = rotorsim::aero::calcSectionLoads(in);
    const auto cs = t.calc(20 * rt::kPi / 180, 100.0 / 340);
    EXPECT_NEAR(sl.cl, cs.cl, 1e-12);
    EXPECT_LT(cs.cl, 0.75) << "post-stall value of the table";
    EXPECT_NEAR(sl.fZ, 0.5 * 1.2 * 100 * 100 * 0.5 * cs.cl, 1e-9);
    EXPECT_NEAR(sl.fLE, -0.5 * 1.2 * 100 * 100 * 0.5 * cs.cd, 1e-9);
}

TEST(Airfoil, EquationForm) {
    rotorsim::aero::LinearAirfoilParams p;
    p.liftSlope = 5.7;
    p.clMax = 1.2;
    p.cd0 = 0.008;
    p.cd2 = 0.3;
    const rotorsim::aero::LinearAirfoil a(p);
    EXPECT_NEAR(a.calc(0.1, 0.5).cl, 0.57, 1e-12);
    EXPECT_NEAR(a.calc(0.1, 0.5).cd, 0.008 + 0.3 * 0.01, 1e-12);
    // stalled (5.7 x 0.5 rad > cl_max): a flat plate, normal force coefficient 2 (the default; a flat
    // plate across the flow of infinite aspect ratio has a drag coefficient of about 2, Hoerner,
    // Fluid-Dynamic Drag, 1965, ch. 3), resolved into lift and drag:
    // cl = 2 sin a cos a, cd = cd0 + 2 sin^2 a
    for (double alpha : {0.5, 1.0, -0.7, 2.5}) {
        const auto c = a.calc(alpha, 0);
        EXPECT_NEAR(c.cl, 2.0 * std::sin(alpha) * std::cos(alpha), 1e-12) << alpha;
        EXPECT_NEAR(c.cd, 0.008 + 2.0 * std::sin(alpha) * std::sin(alpha), 1e-12) << alpha;
    }
    EXPECT_NEAR(a.calc(rt::kPi, 0).cl, 0, 1e-12);
}

TEST(Airfoil, BinnedAngleLookupEqualsABinarySearch) {
    // Equivalence check of the table's binned angle bracket (a speed change) against a plain binary
    // search and the bilinear formula written out here: equal bit for bit at random angles, at every
    // table angle and just beside it, on an uneven grid with a pair of angles 1e-9 rad apart.
    std::vector<double> alpha{-rt::kPi};
    for (double a = -0.5; a <= 0.5; a += 0.0173) alpha.push_back(a);
    alpha.push_back(0.5); // then its neighbour 1e-9 rad away: the bins are capped, so scanned
    alpha.push_back(0.5 + 1e-9);
    for (double a = 0.7; a < 3.1; a += 0.31) alpha.push_back(a);
    alpha.push_back(rt::kPi);
    const std::vector<double> mach{0.0, 0.4, 0.8};
    std::vector<std::vector<double>> cl, cd, cm;
    for (double m : mach) {
        std::vector<double> l, d, c;
        for (double a : alpha) {
            l.push_back(std::sin(2 * a) * (1 + m));
            d.push_back(0.01 + a * a * (1 + m * m));
            c.push_back(-0.01 * std::cos(a) + m);
        }
        cl.push_back(l);
        cd.push_back(d);
        cm.push_back(c);
    }
    const rotorsim::aero::TableAirfoil t(alpha, mach, cl, cd, cm, "uneven");
    auto reference = [&](double a, double m) {
        auto bracket = [](const std::vector<double>& x, double v, size_t& i, double& f) {
            if (v <= x.front()) { i = 0; f = 0; return; }
            if (v >= x.back()) { i = x.size() - 2; f = 1; return; }
            i = static_cast<size_t>(std::upper_bound(x.begin(), x.end(), v) - x.begin()) - 1;
            f = (v - x[i]) / (x[i + 1] - x[i]);
        };
        size_t ia, im;
        double fa, fm;
        bracket(alpha, a, ia, fa);
        bracket(mach, m, im, fm);
        const double lo = cl[im][ia] + fa * (cl[im][ia + 1] - cl[im][ia]);
        const double hi = cl[im + 1][ia] + fa * (cl[im + 1][ia + 1] - cl[im + 1][ia]);
        return lo + fm * (hi - lo);
    };
    std::vector<double> probes;
    for (double a : alpha) probes.insert(probes.end(), {a, std::nextafter(a, -10.0), std::nextafter(a, 10.0)});
    unsigned seed = 12345;
    for (int k = 0; k < 20000; ++k) {
        seed = seed * 1103515245u + 12345u;
        probes.push_back(-rt::kPi + 2 * rt::kPi * (seed % 1000003) / 1000003.0);
    }
    int mismatches = 0;
    for (double a : probes) {
        if (a < -rt::kPi || a >= rt::kPi) continue; // wrapped angles are another test's
        if (t.calc(a, 0.3).cl != reference(a, 0.3)) ++mismatches;
    }
    EXPECT_EQ(mismatches, 0) << "of " << probes.size() << " angles";
}

} // namespace
