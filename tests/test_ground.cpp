// Ground contact: an aircraft resting on three contact points settles to the
// static load distribution of rigid-body statics,
//   sum N_i = W,  sum N_i x_i = 0,  sum N_i y_i = 0   (moments about the CG),
// solved here by Cramer's rule for arbitrary gear positions.
#include "TestUtil.h"
#include "rotorsim/Model.h"
#include "rotorsim/Simulation.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>

namespace {

constexpr double kStaticsTol = 0.02; // issue acceptance: 2 %

struct Gear { const char* name; double x, y; const char* type; };

void settleAndCompare(const Gear (&g)[3], double mass, double zGear) {
    std::ostringstream x;
    x << R"(<rotorsim name="gear" version="1"><simulation><dt value="0.001"/></simulation>
      <part name="fuselage" parent="ground"><joint type="free"/>
        <mass value=")" << mass << R"("/><inertia value="2000 8000 7000"/>
        <initial><position value="0 0 )" << -(zGear + 0.02) << R"("/></initial>)";
    for (const auto& c : g)
        x << "<contact name=\"" << c.name << "\" type=\"" << c.type << "\"><location value=\"" << c.x << " " << c.y << " "
          << zGear << "\"/><stiffness value=\"3e5\"/><damping value=\"3e4\"/></contact>";
    x << "</part></rotorsim>";
    auto m = rotorsim::loadModelFromString(x.str(), "gear.xml");
    rotorsim::Simulation sim(m);
    sim.advanceTo(6.0);
    const double W = mass * 9.80665;
    // Cramer: [1 1 1; x1 x2 x3; y1 y2 y3] N = [W 0 0]
    auto det3 = [](double a, double b, double c, double d, double e, double f, double gg, double h, double i) {
        return a * (e * i - f * h) - b * (d * i - f * gg) + c * (d * h - e * gg);
    };
    const double D = det3(1, 1, 1, g[0].x, g[1].x, g[2].x, g[0].y, g[1].y, g[2].y);
    const double N[3] = {det3(W, 1, 1, 0, g[1].x, g[2].x, 0, g[1].y, g[2].y) / D,
                         det3(1, W, 1, g[0].x, 0, g[2].x, g[0].y, 0, g[2].y) / D,
                         det3(1, 1, W, g[0].x, g[1].x, 0, g[0].y, g[1].y, 0) / D};
    double sum = 0;
    for (int i = 0; i < 3; ++i) {
        const double got = sim.getChannel(std::string("contact_") + g[i].name + "_load_N");
        sum += got;
        std::printf("[ measured ] %s: %.1f N vs statics %.1f N (%+.3f %%)\n", g[i].name, got, N[i], 100 * (got / N[i] - 1));
        EXPECT_NEAR(got / N[i], 1, kStaticsTol) << g[i].name;
    }
    EXPECT_NEAR(sum / W, 1, 1e-3); // at rest
    EXPECT_LT(std::fabs(sim.getChannel("vd_m_s")), 1e-3);
}

TEST(GroundContact, NoseWheelAircraftSettlesToStatics) {
    const Gear g[3] = {{"nose", 3.0, 0.0, "wheel"}, {"left", -1.0, -1.2, "wheel"}, {"right", -1.0, 1.2, "wheel"}};
    settleAndCompare(g, 3000, 1.5);
}

TEST(GroundContact, AsymmetricSkidsSettleToStatics) {
    const Gear g[3] = {{"front", 2.2, 0.3, "skid"}, {"left", -1.4, -1.1, "skid"}, {"right", -0.9, 1.3, "skid"}};
    settleAndCompare(g, 2200, 1.2);
}

} // namespace
