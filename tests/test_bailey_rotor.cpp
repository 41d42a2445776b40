// Bailey-type analytic rotor (aero/BaileyRotor.h, <bailey_rotor>): the tail
// rotor of NLR, Real-time helicopter simulation using the blade element method, 4.2.4.
//
// Oracles not ours: momentum theory plus profile power (hover torque), the
// blade-element closed form for hover thrust, the Lock-number coning closed
// form with delta-3 (Johnson, Helicopter Theory 5.x / Padfield 3.2: beta0 =
// gamma (theta0/8 + theta_tw/10 - lambda/6) / (nu^2 + gamma tan(delta3)/8)), and
// the same rotor built the other way: blades as bodies on skewed flap hinges
// with blade-element loads (the multibody rotor, on the test stand).
#include "TestUtil.h"
#include "aero/BaileyRotor.h"
#include "aero/Inflow.h"
#include "rotorsim/Model.h"
#include "rotorsim/RotorTest.h"
#include "rotorsim/Simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>

namespace {

constexpr double kDeg = rt::kPi / 180;
constexpr double kPowerTol = 0.03;  // issue acceptance: hover power within 3 % of momentum + profile
constexpr double kConingTol = 0.03; // as the issue's Lock-number coning check
// Two builds of one rotor: they differ by what the analytic one leaves out (angles not small,
// the discrete stations of the bodies, nonlinear flap kinematics, higher harmonics): 3 % on
// thrust, 5 % on torque and coning, 10 % (or 0.1 deg) on cyclic flapping, ours.
constexpr double kTwoWaysCT = 0.03, kTwoWaysCQ = 0.05, kTwoWaysCone = 0.05, kTwoWaysFlap = 0.10;

// UH-60A-size tail rotor (CR-166309 tail-rotor data), linear section 5.73 /rad, cd0 0.01
rotorsim::aero::BaileyRotorParams uh60Tail(double tipLoss, double twistDeg, double delta3Deg) {
    rotorsim::aero::BaileyRotorParams p;
    p.blades = 4; p.radius = 1.675; p.chord = 0.25; p.liftSlope = 5.73; p.cd0 = 0.01;
    p.twist = twistDeg * kDeg; p.tipLoss = tipLoss; p.flapInertia = 4.2; p.tanDelta3 = std::tan(delta3Deg * kDeg);
    return p;
}

TEST(BaileyRotor, HoverPowerIsMomentumPlusProfile) {
    for (double B : {1.0, 0.92})
        for (double tw : {0.0, -18.0}) {
            const auto p = uh60Tail(B, tw, 35);
            rotorsim::aero::BaileyInputs in;
            in.omega = 124.62; in.theta0 = 20 * kDeg;
            const auto r = rotorsim::aero::solveBailey(p, in);
            const double cq = std::pow(r.CT, 1.5) / std::sqrt(2.0) + p.solidity() * p.cd0 / 8;
            std::printf("[ measured ] Bailey hover B %.2f twist %+.0f deg: CT %.6f CQ %.7f vs momentum + profile %.7f (%+.3f %%)\n",
                        B, tw, r.CT, r.CQ, cq, 100 * (r.CQ / cq - 1));
            EXPECT_NEAR(r.CQ / cq, 1, kPowerTol);
            EXPECT_NEAR(r.lambdaInduced, std::sqrt(r.CT / 2), 1e-9); // momentum theory in hover
        }
    // thrust: blade-element closed form, untwisted, no tip loss, no delta3
    const auto p = uh60Tail(1, 0, 0);
    rotorsim::aero::BaileyInputs in;
    in.omega = 124.62; in.theta0 = 12 * kDeg;
    const auto r = rotorsim::aero::solveBailey(p, in);
    double CT = 0.005;
    for (int i = 0; i < 200; ++i) CT = 0.5 * p.solidity() * p.liftSlope * (in.theta0 / 3 - 0.5 * std::sqrt(CT / 2));
    std::printf("[ measured ] Bailey hover thrust CT %.7f vs closed form %.7f\n", r.CT, CT);
    EXPECT_NEAR(r.CT / CT, 1, 0.01); // issue: hover thrust within 1 %
}

TEST(BaileyRotor, Delta3ReducesConingAsItsClosedFormPredicts) {
    for (double d3 : {0.0, 30.0, 45.0})
        for (double spring : {0.0, 2e4}) {
            auto p = uh60Tail(1, -8, d3);
            p.flapSpring = spring;
            rotorsim::aero::BaileyInputs in;
            in.omega = 124.62; in.theta0 = 15 * kDeg;
            const auto r = rotorsim::aero::solveBailey(p, in);
            const double gamma = 1.225 * p.liftSlope * p.chord * std::pow(p.radius, 4) / p.flapInertia;
            const double nu2 = 1 + spring / (p.flapInertia * in.omega * in.omega);
            const double expected = gamma * (in.theta0 / 8 + p.twist / 10 - r.lambda / 6) / (nu2 + gamma * p.tanDelta3 / 8);
            std::printf("[ measured ] Bailey delta3 %2.0f deg, nu^2 %.3f: coning %.5f vs closed form %.5f (%+.3f %%)\n", d3, nu2,
                        r.beta0, expected, 100 * (r.beta0 / expected - 1));
            EXPECT_NEAR(r.beta0 / expected, 1, kConingTol);
        }
    // and delta3 reduces the forward-flight flapping too
    rotorsim::aero::BaileyInputs in;
    in.omega = 124.62; in.theta0 = 15 * kDeg; in.mu = 0.2;
    const auto r0 = rotorsim::aero::solveBailey(uh60Tail(1, -8, 0), in);
    const auto r45 = rotorsim::aero::solveBailey(uh60Tail(1, -8, 45), in);
    EXPECT_LT(std::hypot(r45.beta1c, r45.beta1s), std::hypot(r0.beta1c, r0.beta1s));
}

// The inflow solved with the thrust satisfies Glauert's momentum equation in every flow state
// (climb, hover, edgewise flow, descent, thrust reversal), and is the root solveMomentumInflow
// (aero/Inflow.h) picks for that thrust wherever one is consistent with its branch rule; the
// states where none is (the vortex-ring state: flow against the thrust in near-axial flow) are
// counted, not asserted.
TEST(BaileyRotor, InflowIsMomentumTheorysInEveryFlowState) {
    const auto p = uh60Tail(0.92, -18, 35);
    int n = 0, vrs = 0;
    double worstGlauert = 0, worstBranch = 0;
    for (double th : {-5.0, 2.0, 12.0, 25.0})
        for (double mu : {0.0, 0.004, 0.05, 0.2})
            for (double lc = -0.12; lc <= 0.08; lc += 0.004) {
                rotorsim::aero::BaileyInputs in;
                in.omega = 124.62; in.theta0 = th * kDeg; in.mu = mu; in.lambdaClimb = lc;
                const auto r = rotorsim::aero::solveBailey(p, in);
                // the solver's own residual (a convergence check of its iteration, not an outside oracle)
                const double glauert = 2 * r.lambdaInduced * std::hypot(mu, r.lambda) - r.CT;
                worstGlauert = std::max(worstGlauert, std::abs(glauert));
                EXPECT_NEAR(glauert, 0, 1e-12) << "theta " << th << " mu " << mu << " lambda_c " << lc;
                // the outside oracle: in axial climb and hover, momentum theory's closed form for the
                // thrust the solver found, lambda_i = -lc/2 + sqrt(lc^2/4 + CT/2) [Johnson, Helicopter
                // Theory, 4.1] (for CT > 0; the mirrored problem for CT < 0)
                if (mu == 0 && r.CT * lc >= 0) {
                    const double s = r.CT < 0 ? -1.0 : 1.0, l = s * lc, ct = s * r.CT;
                    EXPECT_NEAR(s * r.lambdaInduced, -l / 2 + std::sqrt(l * l / 4 + ct / 2), 1e-9)
                        << "theta " << th << " lambda_c " << lc;
                }
                ++n;
                const double li = rotorsim::aero::solveMomentumInflow(r.CT, mu, lc);
                if (std::abs(r.lambdaInduced - li) > 1e-8) {
                    ++vrs;
                    EXPECT_LT(r.CT * lc, 0) << "off the branch with the flow along the thrust: theta " << th << " lambda_c " << lc;
                    EXPECT_LT(mu, 0.01) << "off the branch in edgewise flow: theta " << th << " lambda_c " << lc;
                } else {
                    worstBranch = std::max(worstBranch, std::abs(r.lambdaInduced - li));
                }
            }
    std::printf("[ measured ] %d flow states: max Glauert residual %.1e; on solveMomentumInflow's branch in %d (max diff %.1e), "
                "vortex-ring states without a consistent root %d\n", n, worstGlauert, n - vrs, worstBranch, vrs);
}

// ---- the same rotor two ways ------------------------------------------------------------------

const char* kSection = R"(<lift_slope value="5.73"/><cd0 value="0.01"/>)";

// blades as bodies: vertical shaft on the test stand
std::string bladedRotor(double delta3Deg) {
    std::ostringstream x;
    x << R"(<rotorsim name="bladed" version="1"><simulation><gravity value="0"/><dt value="0.0002"/></simulation>
      <part name="stand" parent="ground"><joint type="ground"/><mass value="100"/><inertia value="10 10 10"/></part>
      <rotor name="r" parent="stand" blades="4" direction="ccw"><location value="0 0 0"/>
        <radius value="1.675"/><speed value="124.62"/><drive mode="prescribed"/>
        <hub><mass value="10"/><polar_inertia value="0.5"/></hub>
        <hinge type="flap"><offset value="0"/><delta3 value=")" << delta3Deg << R"(" unit="deg"/></hinge>
        <hinge type="feather"><offset value="0"/></hinge>
        <blade><mass value="4.5"/><first_moment value="3.77"/><inertia value="4.2"/><torsion_inertia value="0.0005"/></blade>
        <aerodynamics><airfoil name="lin" form="equation">)" << kSection << R"(</airfoil>
          <chord value="0.25"/><twist value="-8" unit="deg"/><root_cutout value="0"/>
          <stations count="40"/><tip_loss model="factor"><factor value="0.95"/></tip_loss>
          <inflow model="uniform"/></aerodynamics></rotor></rotorsim>)";
    return x.str();
}

// analytic: on a stand welded to the ground, geared 1:1 to a prescribed-speed driver; the wind
// blows aft, so azimuth 0 of the hub (its x axis, aft) is downwind
std::string baileyRotor(double delta3Deg, double windAft, const std::string& orient = "0 180 0",
                        const std::string& dir = "ccw", const std::string& joint = "ground", double bodyMass = 100) {
    std::ostringstream x;
    x << R"(<rotorsim name="analytic" version="1"><simulation><gravity value="0"/><dt value="0.001"/></simulation>
      <atmosphere><wind value=")" << -windAft << R"( 0 0"/></atmosphere>
      <part name="stand" parent="ground"><joint type=")" << joint << R"("/><mass value=")" << bodyMass << R"("/>
        <inertia value=")" << bodyMass << " " << bodyMass << " " << bodyMass << R"("/></part>
      <rotor name="drv" parent="stand" blades="2" direction="ccw"><location value="0 0 -3"/><radius value="1"/>
        <speed value="124.62"/><drive mode="prescribed"/><hub><mass value="1"/><polar_inertia value="0.1"/></hub>
        <blade><mass value="0.1"/><first_moment value="0.05"/><inertia value="0.04"/></blade></rotor>
      <bailey_rotor name="t" parent="stand" blades="4" direction=")" << dir << R"(">
        <location value="0 0 0"/><hub_orientation value=")" << orient << R"(" unit="deg"/>
        <radius value="1.675"/><speed value="124.62"/>
        <drive mode="geared" rotor="drv"><gear_ratio value="1"/></drive>
        <polar_inertia value="17.3"/><chord value="0.25"/><twist value="-8" unit="deg"/>
        <lift_slope value="5.73"/><profile_drag value="0.01"/><tip_loss value="0.95"/>
        <blade_flap_inertia value="4.2"/><delta3 value=")" << delta3Deg << R"(" unit="deg"/>
        <collective value="15" unit="deg"/>
      </bailey_rotor></rotorsim>)";
    return x.str();
}

TEST(BaileyRotor, SameRotorAsBladesOnHingesGivesTheSameLoads) {
    for (double d3 : {0.0, 35.0})
        for (double mu : {0.0, 0.1, 0.2}) {
            const double V = mu * 124.62 * 1.675;
            rotorsim::RotorTestOptions o;
            o.rotor = "r";
            o.collective = 15 * kDeg;
            o.windSpeed = V;
            o.tolerance = 1e-7;
            const auto b = rotorsim::runRotorTest(rotorsim::loadModelFromString(bladedRotor(d3), "bladed.xml"), o);
            rotorsim::Simulation sim(rotorsim::loadModelFromString(baileyRotor(d3, V), "analytic.xml"));
            sim.advanceTo(0.01);
            const auto a = sim.getRotorLoads("t");
            const double b0 = sim.getChannel("t_beta0_deg") * kDeg, b1c = sim.getChannel("t_beta1c_deg") * kDeg,
                         b1s = sim.getChannel("t_beta1s_deg") * kDeg;
            std::printf("[ measured ] delta3 %2.0f mu %.1f: CT %.6f / %.6f (%+.2f %%), CQ %.7f / %.7f (%+.2f %%), beta0 %.3f / %.3f, "
                        "beta1c %.3f / %.3f, beta1s %.3f / %.3f deg (analytic / bodies)\n",
                        d3, mu, a.CT, b.CT, 100 * (a.CT / b.CT - 1), a.CQ, b.CQ, 100 * (a.CQ / b.CQ - 1), b0 / kDeg,
                        b.beta0 / kDeg, b1c / kDeg, b.beta1c / kDeg, b1s / kDeg, b.beta1s / kDeg);
            EXPECT_NEAR(a.CT / b.CT, 1, kTwoWaysCT);
            EXPECT_NEAR(a.CQ / b.CQ, 1, kTwoWaysCQ);
            EXPECT_NEAR(b0 / b.beta0, 1, kTwoWaysCone);
            EXPECT_NEAR(b1c, b.beta1c, std::max(kTwoWaysFlap * std::abs(b.beta1c), 0.1 * kDeg));
            EXPECT_NEAR(b1s, b.beta1s, std::max(kTwoWaysFlap * std::abs(b.beta1s), 0.1 * kDeg));
            // Consistency, not physics (both sides evaluate solveBailey): the same analytic rotor on the
            // test stand (closed forms, no time integration) is the rotor in the simulation, i.e. the
            // stand's axes and inputs are the simulation's. The physics is the comparison above with the
            // blades as bodies. Tolerance
            // 1e-5 relative, 1e-7 rad: the simulation's driving hub holds its speed to ~1e-6
            rotorsim::RotorTestOptions os = o;
            os.rotor = "t";
            const auto st = rotorsim::runRotorTest(rotorsim::loadModelFromString(baileyRotor(d3, 0), "analytic.xml"), os);
            EXPECT_TRUE(st.closedForm);
            EXPECT_NEAR(st.CT, a.CT, 1e-5 * std::abs(a.CT));
            EXPECT_NEAR(st.CQ, a.CQ, 1e-5 * std::abs(a.CQ));
            EXPECT_NEAR(st.beta0, b0, 1e-7);
            EXPECT_NEAR(st.beta1c, b1c, 1e-7);
            EXPECT_NEAR(st.beta1s, b1s, 1e-7);
        }
}

// The hub's own rotation: a very heavy body turning at a steady rate about the hub y axis (pitch)
// or x axis (roll), hover, no wind, no gravity, carries the rotor as blade bodies on flap hinges at
// the centre, and an identical body the analytic rotor; both rotation directions. Oracles: (1) the
// blades as bodies (the same rotor two ways, tolerance as above); (2) the hover closed form of the
// analytic rotor's own equations with nu = 1, no delta3, rates p, q about the hub x (aft) and y axes
// of the counter-clockwise frame: beta1c = p/Omega + 16 q/(gamma B^4 Omega),
// beta1s = q/Omega - 16 p/(gamma B^4 Omega) (the gyroscopic moment against the aerodynamic damping
// of the rotating blade), to 1e-6 rad.
std::string pitchingRig(double rate, const char* axis, const char* dir) {
    std::ostringstream x;
    x << R"(<rotorsim name="pitching" version="1"><simulation><gravity value="0"/><dt value="0.0002"/></simulation>
      <part name="base" parent="ground"><joint type="ground"/><mass value="1"/><inertia value="1 1 1"/></part>
      <part name="bodyA" parent="base"><joint type="pin"><axis value=")" << axis << R"("/><initial_rate value=")" << rate << R"("/></joint>
        <mass value="1e6"/><inertia value="1e7 1e7 1e7"/></part>
      <part name="bodyB" parent="base"><joint type="pin"><axis value=")" << axis << R"("/><initial_rate value=")" << rate << R"("/></joint>
        <mass value="1e6"/><inertia value="1e7 1e7 1e7"/></part>
      <rotor name="r" parent="bodyA" blades="4" direction=")" << dir << R"("><location value="0 0 0"/>
        <radius value="1.675"/><speed value="124.62"/><drive mode="prescribed"/>
        <hub><mass value="10"/><polar_inertia value="0.5"/></hub>
        <hinge type="flap"><offset value="0"/></hinge><hinge type="feather"><offset value="0"/></hinge>
        <blade><mass value="4.5"/><first_moment value="3.77"/><inertia value="4.2"/><torsion_inertia value="0.0005"/></blade>
        <controls><theta0 value="15" unit="deg"/></controls>
        <aerodynamics><airfoil name="lin" form="equation">)" << kSection << R"(</airfoil>
          <chord value="0.25"/><twist value="-8" unit="deg"/><root_cutout value="0"/>
          <stations count="40"/><tip_loss model="factor"><factor value="0.95"/></tip_loss>
          <inflow model="uniform"/></aerodynamics></rotor>
      <rotor name="drv" parent="bodyB" blades="2" direction="ccw"><location value="0 0 -3"/><radius value="1"/>
        <speed value="124.62"/><drive mode="prescribed"/><hub><mass value="1"/><polar_inertia value="0.1"/></hub>
        <blade><mass value="0.1"/><first_moment value="0.05"/><inertia value="0.04"/></blade></rotor>
      <bailey_rotor name="t" parent="bodyB" blades="4" direction=")" << dir << R"(">
        <location value="0 0 0"/><hub_orientation value="0 180 0" unit="deg"/>
        <radius value="1.675"/><speed value="124.62"/>
        <drive mode="geared" rotor="drv"><gear_ratio value="1"/></drive>
        <polar_inertia value="17.3"/><chord value="0.25"/><twist value="-8" unit="deg"/>
        <lift_slope value="5.73"/><profile_drag value="0.01"/><tip_loss value="0.95"/>
        <blade_flap_inertia value="4.2"/><collective value="15" unit="deg"/>
      </bailey_rotor></rotorsim>)";
    return x.str();
}

TEST(BaileyRotor, HubRatesFlapTheRotorAsBladesOnHingesDo) {
    // The closed form is the textbook quasi-steady flapping response to hub pitch and roll rates
    // (beta1c = p + 16 q / (gamma B^4), beta1s = q - 16 p / (gamma B^4); e.g. Padfield, Helicopter
    // Flight Dynamics, 2nd ed. 2007, ch. 3), written here from the publication; the analytic rotor
    // implements the same expressions, hence the tight tolerance (round-off of its harmonic solve):
    // it checks the transcription and the axes. The physics is checked by the blades on hinges (the
    // multibody rotor, a different computation) within kTwoWaysFlap.
    constexpr double kClosedFormTol = 1e-6; // rad
    struct Case {
        double rate;
        const char *axis, *dir;
    };
    for (const Case& c : {Case{0.5, "0 1 0", "ccw"}, Case{-0.3, "0 1 0", "ccw"}, Case{0.4, "1 0 0", "ccw"},
                          Case{0.4, "0 1 0", "cw"}, Case{0.4, "1 0 0", "cw"}}) {
        const bool roll = c.axis[0] == '1';
        const int d = c.dir[1] == 'c' ? 1 : -1; // "ccw" / "cw"
        rotorsim::Simulation sim(rotorsim::loadModelFromString(pitchingRig(c.rate, c.axis, c.dir), "pitching.xml"));
        sim.advanceTo(0.6); // ~12 revolutions: the flap transient has decayed (gamma ~ 3.3)
        // blades as bodies: first harmonics of the tip flapping over one revolution
        const int steps = static_cast<int>(std::lround(2 * rt::kPi / 124.62 / 0.0002));
        double b0 = 0, bc = 0, bs = 0;
        int n = 0;
        for (int k = 0; k < steps; ++k) {
            sim.step();
            const auto L = sim.getRotorLoads("r");
            for (size_t b = 0; b < L.tipFlap.size(); ++b, ++n) {
                b0 += L.tipFlap[b];
                bc += 2 * L.tipFlap[b] * std::cos(L.tipAzimuth[b]);
                bs += 2 * L.tipFlap[b] * std::sin(L.tipAzimuth[b]);
            }
        }
        b0 /= n, bc /= n, bs /= n;
        const double a1c = sim.getChannel("t_beta1c_deg") * kDeg, a1s = sim.getChannel("t_beta1s_deg") * kDeg;
        const double gamma = 1.225 * 5.73 * 0.25 * std::pow(1.675, 4) / 4.2, B4 = std::pow(0.95, 4);
        // hub axes: x aft (= -part x), y = part y; the counter-clockwise frame mirrors y, which turns an
        // angular velocity's x over: p = -d * rate about part x (roll), q = rate about part y (pitch)
        const double pb = roll ? -d * c.rate / 124.62 : 0.0, qb = roll ? 0.0 : c.rate / 124.62;
        const double cf1c = pb + 16 * qb / (gamma * B4), cf1s = qb - 16 * pb / (gamma * B4);
        std::printf("[ measured ] hub %s rate %+.1f rad/s, %s: beta1c %.3f / %.3f / %.3f deg, beta1s %.3f / %.3f / %.3f deg "
                    "(analytic / bodies / closed form)\n",
                    roll ? "roll" : "pitch", c.rate, c.dir, a1c / kDeg, bc / kDeg, cf1c / kDeg, a1s / kDeg, bs / kDeg, cf1s / kDeg);
        EXPECT_NEAR(a1c, cf1c, kClosedFormTol);
        EXPECT_NEAR(a1s, cf1s, kClosedFormTol);
        EXPECT_NEAR(a1c, bc, std::max(kTwoWaysFlap * std::abs(bc), 0.1 * kDeg));
        EXPECT_NEAR(a1s, bs, std::max(kTwoWaysFlap * std::abs(bs), 0.1 * kDeg));
    }
}

// A very heavy free body: side acceleration follows the thrust direction (tail rotor to
// starboard or to port of the fin, tractor or pusher by geometry) and the torque reaction about
// the shaft (body y) flips with the direction of rotation.
void loadsOnBody(const std::string& dir, const std::string& orient, double& sideAccel, double& pitchAccel) {
    rotorsim::Simulation sim(rotorsim::loadModelFromString(baileyRotor(35, 0, orient, dir, "free", 1e6), "analytic.xml"));
    sim.advanceTo(0.2);
    const double t0 = sim.getTime(), v0 = sim.getChannel("ve_m_s"), q0 = sim.getChannel("q_deg_s");
    sim.advanceTo(0.25);
    sideAccel = (sim.getChannel("ve_m_s") - v0) / (sim.getTime() - t0);
    pitchAccel = (sim.getChannel("q_deg_s") - q0) / (sim.getTime() - t0);
}

TEST(BaileyRotor, SideForceFollowsShaftAndTorqueFollowsRotation) {
    double s1, q1, s2, q2, s3, q3, s4, q4;
    loadsOnBody("ccw", "-90 0 0", s1, q1); // thrust to starboard
    loadsOnBody("cw", "-90 0 0", s2, q2);  // same thrust, opposite rotation
    loadsOnBody("ccw", "90 0 0", s3, q3);  // thrust to port
    loadsOnBody("cw", "90 0 0", s4, q4);
    std::printf("[ measured ] Bailey side accel %.3e / %.3e / %.3e / %.3e m/s^2, pitch accel %.3e / %.3e / %.3e / %.3e deg/s^2\n",
                s1, s2, s3, s4, q1, q2, q3, q4);
    EXPECT_GT(s1, 0);
    EXPECT_GT(s2, 0);
    EXPECT_LT(s3, 0);
    EXPECT_LT(s4, 0);
    EXPECT_LT(q1 * q2, 0);
    EXPECT_LT(q3 * q4, 0);
    // a ccw rotor seen from its thrust side spins about +z_hub; the air's torque on it is -Q z_hub:
    // thrust to starboard (z_hub = +y body): nose-down pitch acceleration
    EXPECT_LT(q1, 0);
}

} // namespace
