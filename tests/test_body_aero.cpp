// Airframe aerodynamics component: forces equal the table coefficients times
// the local dynamic pressure, resolved in wind axes, at several attitudes
// including reversed flow at 180 deg.
#include "TestUtil.h"
#include "aero/BodyAero.h"

#include <gtest/gtest.h>

#include <map>

namespace {

using namespace rotorsim::aero;

BodyAero makeBody() {
    // drag rises with |alpha|, lift ~ sin 2 alpha, pitching moment ~ alpha; side force ~ -beta
    std::vector<BodyTable> t;
    auto tab = [&](BodyCoefficient c, BodyVariable v, std::vector<double> xd, std::vector<double> y) {
        BodyTable b;
        b.coefficient = c;
        b.variable = v;
        for (double d : xd) b.x.push_back(d * rt::kPi / 180);
        b.y = y;
        t.push_back(b);
    };
    tab(BodyCoefficient::Drag, BodyVariable::Alpha, {-180, -90, 0, 90, 180}, {0.6, 1.5, 0.5, 1.5, 0.6});
    tab(BodyCoefficient::Lift, BodyVariable::Alpha, {-180, -135, -90, -45, 0, 45, 90, 135, 180}, {0, 0.4, 0, -0.4, 0, 0.4, 0, -0.4, 0});
    tab(BodyCoefficient::Pitch, BodyVariable::Alpha, {-180, 0, 180}, {-0.2, 0, 0.2});
    tab(BodyCoefficient::Side, BodyVariable::Beta, {-90, 0, 90}, {0.8, 0, -0.8});
    tab(BodyCoefficient::Yaw, BodyVariable::Beta, {-90, 0, 90}, {-0.1, 0, 0.1});
    tab(BodyCoefficient::Drag, BodyVariable::Beta, {-90, 0, 90}, {0.3, 0, 0.3}); // increment with sideslip
    return BodyAero(t, 2.0, 3.0);
}

TEST(BodyAero, ForcesAreCoefficientsTimesDynamicPressureInWindAxes) {
    const BodyAero b = makeBody();
    const double rho = 1.1, V = 40;
    for (double aDeg : {0.0, 10.0, -30.0, 90.0, 170.0, 180.0, -135.0}) {
        for (double bDeg : {0.0, 15.0, -40.0}) {
            const double a = aDeg * rt::kPi / 180, be = bDeg * rt::kPi / 180;
            // body velocity relative to the air from alpha and beta
            const double u = V * std::cos(a) * std::cos(be), v = V * std::sin(be), w = V * std::sin(a) * std::cos(be);
            const auto L = b.calc(u, v, w, rho);
            const auto c = b.calcCoefficients(a, be);
            const double qS = 0.5 * rho * V * V * 2.0;
            // project the force on the wind axes: drag along -V, lift (sin a, 0, -cos a), side y_w
            const double Fd = -(L.force[0] * u + L.force[1] * v + L.force[2] * w) / V;
            const double Fl = L.force[0] * std::sin(a) - L.force[2] * std::cos(a);
            const double Fy = -L.force[0] * std::cos(a) * std::sin(be) + L.force[1] * std::cos(be) -
                              L.force[2] * std::sin(a) * std::sin(be);
            EXPECT_NEAR(Fd, qS * c[0], 1e-9 * qS) << aDeg << " " << bDeg;
            EXPECT_NEAR(Fl, qS * c[2], 1e-9 * qS) << aDeg << " " << bDeg;
            EXPECT_NEAR(Fy, qS * c[1], 1e-9 * qS) << aDeg << " " << bDeg;
            EXPECT_NEAR(L.moment[1], qS * 3.0 * c[4], 1e-9 * qS);
            EXPECT_NEAR(L.moment[2], qS * 3.0 * c[5], 1e-9 * qS);
            EXPECT_NEAR(L.alpha, rotorsim::aero::BodyTable{}.eval(0) + (aDeg == 180.0 ? rt::kPi : a), 1e-12);
        }
    }
    // reversed flow: flying backwards (alpha = 180), drag acts forward (along +x)
    const auto back = b.calc(-30, 0, 0, rho);
    EXPECT_NEAR(back.force[0], 0.5 * rho * 900 * 2.0 * 0.6, 1e-9);
    EXPECT_NEAR(back.force[2], 0, 1e-9);
    // forward flight at zero incidence: pure drag, backwards
    const auto fwd = b.calc(30, 0, 0, rho);
    EXPECT_NEAR(fwd.force[0], -0.5 * rho * 900 * 2.0 * 0.5, 1e-9);
}

} // namespace

#include "rotorsim/Error.h"
#include "rotorsim/Model.h"
#include "rotorsim/Simulation.h"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

// A free body (no gravity) in a wind, pitched to an attitude: the airframe
// adapter's forces equal q S C from the tables, and the body accelerates at F/m.
TEST(AirframeAdapter, ForcesFromTablesAtAttitudesIncludingReversedFlow) {
    const std::string csv = (std::filesystem::temp_directory_path() / "rotorsim_body_drag.csv").string();
    {
        std::ofstream f(csv);
        f << "-180,0.6,0\n-90,1.5,0\n0,0.5,0\n30,0.8,0.9\n90,1.5,0\n150,0.7,-0.5\n180,0.6,0\n";
    }
    const double V = 30, m = 1000, S = 2.5, rho = 1.225;
    for (double thetaDeg : {0.0, 30.0, 150.0, 180.0}) {
        std::ostringstream x;
        x << R"(<rotorsim name="b" version="1"><simulation><gravity value="0"/><dt value="0.0001"/></simulation>
          <atmosphere><wind value=")" << -V << R"( 0 0"/></atmosphere>
          <part name="body" parent="ground"><joint type="free"/><mass value=")" << m << R"("/><inertia value="100 100 100"/>
            <initial><attitude value="0 )" << thetaDeg << R"( 0" unit="deg"/></initial>
            <aero_body name="hull"><location value="0 0 0"/><reference_area value=")" << S << R"("/>
              <table coefficient="drag" variable="alpha" file=")" << csv << R"(" x_unit="deg" y_column="2"/>
              <table coefficient="lift" variable="alpha" file=")" << csv << R"(" x_unit="deg" y_column="3"/>
            </aero_body></part></rotorsim>)";
        auto model = rotorsim::loadModelFromString(x.str(), "body.xml");
        rotorsim::Simulation sim(model);
        const double a = thetaDeg * rt::kPi / 180;
        const double alphaDeg = sim.getChannel("aero_hull_alpha_deg"); // +180 and -180 are the same flow
        EXPECT_NEAR(thetaDeg == 180.0 ? std::fabs(alphaDeg) : alphaDeg, thetaDeg, 1e-9);
        // expected drag and lift from the table rows (alpha exactly on a breakpoint)
        const std::map<double, std::pair<double, double>> rows = {{0, {0.5, 0}}, {30, {0.8, 0.9}}, {150, {0.7, -0.5}}, {180, {0.6, 0}}};
        const auto [cd, cl] = rows.at(thetaDeg);
        const double qS = 0.5 * rho * V * V * S;
        const double fx = sim.getChannel("aero_hull_fx_N"), fz = sim.getChannel("aero_hull_fz_N");
        // body moving forward horizontally: u = V cos a, w = V sin a; drag along -(u, w)/V, lift (sin a, -cos a)
        EXPECT_NEAR(fx, qS * (-cd * std::cos(a) + cl * std::sin(a)), 1e-6 * qS) << thetaDeg;
        EXPECT_NEAR(fz, qS * (-cd * std::sin(a) - cl * std::cos(a)), 1e-6 * qS) << thetaDeg;
        // the force is applied: ground-frame horizontal acceleration = drag / m, backwards
        sim.step();
        const double an = sim.getChannel("vn_m_s") / sim.getTime();
        EXPECT_NEAR(an, -qS * cd / m, 1e-3 * qS * cd / m) << thetaDeg;
    }
}

} // namespace

namespace {

// Main-rotor wake interference: the tailplane inside the skewed wake sees the
// added downwash k lambda0 Omega R, so its incidence is atan2(-k lambda0 Omega R, V).
std::string washModel(const std::string& washXml, double V) {
    std::ostringstream x;
    x << R"(<rotorsim name="wash" version="1"><simulation><gravity value="0"/><dt value="0.0005"/></simulation>
      <atmosphere><wind value=")" << -V << R"( 0 0"/></atmosphere>
      <part name="f" parent="ground"><joint type="ground"/>
        <aero_body name="tail"><location value="-3 0 0"/><reference_area value="2"/>
          <table coefficient="lift" variable="alpha" file=")" << rt::sourcePath("models/uh60_aero_stab_h.csv")
      << R"(" x_unit="deg" y_column="3"/>)" << washXml << R"(</aero_body></part>
      <rotor name="main" parent="f" blades="4" direction="ccw"><location value="0 0 -1.5"/><radius value="5"/><speed value="40"/>
        <drive mode="prescribed"/><controls><theta0 value="8" unit="deg"/></controls><swashplate mode="constraint"/>
        <hub><mass value="20"/><polar_inertia value="2"/></hub><hinge type="feather"><offset value="0"/></hinge>
        <blade><mass value="30"/><first_moment value="75"/><inertia value="250"/><torsion_inertia value="0.5"/></blade>
        <aerodynamics><airfoil name="lin" form="equation"><lift_slope value="5.73"/><cd0 value="0.01"/></airfoil>
          <chord value="0.3"/><stations count="20"/><inflow model="uniform"/></aerodynamics></rotor></rotorsim>)";
    return x.str();
}

TEST(RotorWash, TailplaneIncidenceFromWakeDownwash) {
    const double V = 20;
    for (const std::string wash : {std::string("<rotor_wash rotor=\"main\"/>"),
                                   std::string("<rotor_wash rotor=\"main\"><downwash_table file=\"") +
                                       rt::sourcePath("models/uh60_stab_h_mr_downwash.csv") +
                                       "\" x_unit=\"deg\" y_column=\"3\"/></rotor_wash>"}) {
        auto m = rotorsim::loadModelFromString(washModel(wash, V), "wash.xml");
        rotorsim::Simulation sim(m);
        sim.advanceTo(2.0);
        const double k = sim.getChannel("aero_tail_wash_factor_1");
        const double vi = sim.getChannel("main_lambda0_1") * 40 * 5;
        const double expected = std::atan2(-k * vi, V) * 180 / rt::kPi;
        std::printf("[ measured ] rotor wash (%s): factor %.4f, induced %.3f m/s, tail incidence %.4f deg vs %.4f deg\n",
                    wash.find("table") != std::string::npos ? "GenHel table" : "geometric", k, vi,
                    sim.getChannel("aero_tail_alpha_deg"), expected);
        EXPECT_GT(k, 0.1);
        EXPECT_NEAR(sim.getChannel("aero_tail_alpha_deg"), expected, 1e-6);
        EXPECT_LT(sim.getChannel("aero_tail_alpha_deg"), -1.0); // the downwash lowers the incidence
    }
    // no wash: zero incidence in the level free stream
    auto m = rotorsim::loadModelFromString(washModel("", V), "nowash.xml");
    rotorsim::Simulation sim(m);
    sim.advanceTo(0.5);
    EXPECT_NEAR(sim.getChannel("aero_tail_alpha_deg"), 0, 1e-9);
}

} // namespace

namespace {

// Fuselage interference at a tail surface, with the UH-60A tables (CR-166309): at a body
// attitude theta in a horizontal wind the surface sees alpha = theta; the loads are those of the
// lift/drag tables at alpha - eps(alpha), in the flow turned by eps, times q eta(alpha). Oracle:
// the tables read by hand (linear interpolation between their rows) and the force geometry.
TEST(AirframeAdapter, TailInterferenceTurnsTheFlowAndScalesTheDynamicPressure) {
    const double V = 40, rho = 1.225, S = 4.18;
    const std::string stab = rt::sourcePath("models/uh60_aero_stab_h.csv");
    for (double thetaDeg : {-10.0, 0.0, 12.5}) {
        std::ostringstream x;
        x << R"(<rotorsim name="b" version="1"><simulation><gravity value="0"/><dt value="0.001"/></simulation>
          <atmosphere><wind value=")" << -V << R"( 0 0"/></atmosphere>
          <part name="body" parent="ground"><joint type="free"/><mass value="1000"/><inertia value="100 100 100"/>
            <initial><attitude value="0 )" << thetaDeg << R"( 0" unit="deg"/></initial>
            <aero_body name="tp"><location value="0 0 0"/><reference_area value=")" << S << R"("/>
              <table coefficient="drag" variable="alpha" file=")" << stab << R"(" x_unit="deg" y_column="2"/>
              <table coefficient="lift" variable="alpha" file=")" << stab << R"(" x_unit="deg" y_column="3"/>
              <interference>
                <dynamic_pressure_ratio variable="alpha" file=")" << rt::sourcePath("models/uh60_stab_h_press_loss.csv") << R"(" x_unit="deg"/>
                <downwash_angle file=")" << rt::sourcePath("models/uh60_stab_h_f_downwash.csv") << R"(" x_unit="deg" y_unit="deg"/>
              </interference>
            </aero_body></part></rotorsim>)";
        rotorsim::Simulation sim(rotorsim::loadModelFromString(x.str(), "body.xml"));
        // by hand: eps(-10) = 0.55, eps(0) = 0.45, eps(12.5) = (0.38 + 0.33)/2; eta(-10) = eta(0) = 0.76,
        // eta(12.5) = (0.76 + 0.82)/2
        const std::map<double, std::pair<double, double>> hand = {{-10.0, {0.55, 0.76}}, {0.0, {0.45, 0.76}}, {12.5, {0.355, 0.79}}};
        const auto [eps, eta] = hand.at(thetaDeg);
        const double aEff = thetaDeg - eps;
        EXPECT_NEAR(sim.getChannel("aero_tp_alpha_deg"), aEff, 1e-9);
        EXPECT_NEAR(sim.getChannel("aero_tp_q_Pa"), 0.5 * rho * V * V * eta, 1e-7 * 0.5 * rho * V * V); // ISA rho to 1e-8
        // the stab table at aEff by linear interpolation of its rows (10 deg steps near 0)
        auto rowsAt = [&](double a, int col) {
            std::ifstream f(stab);
            std::string line;
            double xa = -1e9, ya = 0;
            while (std::getline(f, line)) {
                std::stringstream ss(line);
                std::string c1, c2, c3;
                std::getline(ss, c1, ','); std::getline(ss, c2, ','); std::getline(ss, c3, ',');
                const double xb = std::stod(c1), yb = std::stod(col == 2 ? c2 : c3);
                if (xb >= a) return ya + (yb - ya) * (a - xa) / (xb - xa);
                xa = xb; ya = yb;
            }
            return ya;
        };
        const double cd = rowsAt(aEff, 2), cl = rowsAt(aEff, 3), qS = 0.5 * rho * V * V * eta * S, a = aEff * rt::kPi / 180;
        EXPECT_NEAR(sim.getChannel("aero_tp_fx_N"), qS * (-cd * std::cos(a) + cl * std::sin(a)), 1e-6 * qS) << thetaDeg;
        EXPECT_NEAR(sim.getChannel("aero_tp_fz_N"), qS * (-cd * std::sin(a) - cl * std::cos(a)), 1e-6 * qS) << thetaDeg;
        std::printf("[ measured ] interference at theta %+.1f deg: tail alpha %.3f deg (eps %.3f), q %.2f Pa (eta %.3f)\n", thetaDeg,
                    sim.getChannel("aero_tp_alpha_deg"), eps, sim.getChannel("aero_tp_q_Pa"), eta);
    }
}

} // namespace

namespace {

// beyond="mirror": a -90..90 deg alpha table (the UH-60A fuselage's, CR-166309) extended fore and
// aft to +/-180 deg: drag(180 - a) = drag(a), lift(180 - a) = -lift(a), pitch(180 - a) = -pitch(a).
// Oracle: the CSV rows read by hand.
TEST(AirframeAdapter, MirroredAlphaTableCoversReversedFlow) {
    const std::string f = rt::sourcePath("models/uh60_aero_fuselage_alfwf.csv");
    std::ostringstream x;
    x << R"(<rotorsim name="b" version="1"><part name="body" parent="ground"><joint type="free"/><mass value="1000"/>
        <inertia value="100 100 100"/><aero_body name="f"><location value="0 0 0"/>
          <table coefficient="drag" variable="alpha" file=")" << f << R"(" x_unit="deg" y_unit="ft^2" y_column="2" beyond="mirror"/>
          <table coefficient="lift" variable="alpha" file=")" << f << R"(" x_unit="deg" y_unit="ft^2" y_column="3" beyond="mirror"/>
          <table coefficient="pitch" variable="alpha" file=")" << f << R"(" x_unit="deg" y_unit="ft^3" y_column="4" beyond="mirror"/>
        </aero_body></part></rotorsim>)";
    const auto m = rotorsim::loadModelFromString(x.str(), "body.xml");
    const auto& tabs = m.parts[0].aeroBodies[0].tables;
    ASSERT_EQ(tabs.size(), 3u);
    auto at = [](const rotorsim::AeroBodyDesc::Table& t, double deg) {
        rotorsim::Table1 tt{t.x, t.y};
        return tt.eval(deg * rt::kPi / 180);
    };
    const double ft2 = 0.3048 * 0.3048;
    for (double a : {0.0, 30.0, 60.0, -30.0, -80.0}) {
        const double mirror = a >= 0 ? 180 - a : -180 - a;
        EXPECT_NEAR(at(tabs[0], mirror), at(tabs[0], a), 1e-12) << a;
        EXPECT_NEAR(at(tabs[1], mirror), -at(tabs[1], a), 1e-12) << a;
        EXPECT_NEAR(at(tabs[2], mirror), -at(tabs[2], a), 1e-12) << a;
    }
    EXPECT_NEAR(at(tabs[0], 180), 23.58 * ft2, 0.01 * ft2); // backward flight: the forward drag area (CSV row 0)
    EXPECT_NEAR(at(tabs[0], -180), at(tabs[0], 180), 1e-12); // continuous across +/-180
    EXPECT_NEAR(at(tabs[0], 90), 150.0 * ft2, 1e-9);       // the original rows kept
    // and it is refused where it does not apply
    std::string bad = x.str();
    bad.replace(bad.find("variable=\"alpha\""), 16, "variable=\"beta\"");
    EXPECT_THROW(rotorsim::loadModelFromString(bad, "body.xml"), rotorsim::ModelError);
}

} // namespace
