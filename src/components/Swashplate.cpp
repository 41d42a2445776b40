// A rotor's swashplate: the blade-pitch controls theta = theta0 + theta1s sin(psi) +
// theta1c cos(psi) (psi the blade azimuth, zero over the tail, in the direction of
// rotation [Padfield, Helicopter Flight Dynamics, 2nd ed. 2007, 3.2]) and how each
// feathering hinge follows them. Implicit: every rotor has one; its inputs are the
// rotor's <controls> until a flight control system takes them over.
//   pitch_link  a stiff spring-damper between the commanded and the actual pitch,
//               e = theta - theta_c(psi); generalized forces from V = K e^2/2 and C edot^2/2:
//               -(K e + C edot) on theta, +(K e + C edot) dtheta_c/dpsi on the hub azimuth,
//               so the swashplate does no work of its own. Without a given stiffness the pitch
//               mode sits at kPitchModePerRev of the rated speed on the inertia outboard of the
//               hinge, damping ratio kPitchDampingRatio: a numerical choice that keeps the pitch
//               on the swashplate within a small lag, not a property of a control system (real
//               blade torsion/control frequencies are 3-8/rev [Johnson, Helicopter Theory, 1980, 9.2]).
//   constraint  the pitch is held on theta_c(psi) exactly: a holonomic constraint per blade
//               (a Simbody Constraint::Custom reading the controls from the state; slower).
//   prescribed  (the test stand, FeatheringMode::Prescribed) the hub at constant speed, so each
//               blade's pitch theta_c(psi0 + Omega t) is a Simbody motion of time at position
//               level: as exact as the constraint, with no pitch coordinates and no constraint solve.
#include "components/PrescribedRotor.h"
#include "rotorsim/Error.h"
#include "rotorsim/Math.h"
#include "rotorsim/plugin/Component.h"

#include <cmath>

namespace rotorsim::components {

using namespace SimTK;
using plugin::BuiltPart;

namespace {

constexpr double kPitchModePerRev = 10;   ///< automatic pitch-link mode / rated rotor speed
constexpr double kPitchModeAtRest = 100;  ///< [rad/s] the same for a rotor without a rated speed
constexpr double kPitchDampingRatio = 0.3;

/// Commanded pitch and its first and second derivatives with respect to azimuth.
struct Pitch {
    double theta, d1, d2;
};
Pitch calcPitch(const SwashplateControls& c, double psi) {
    const double s = std::sin(psi), co = std::cos(psi);
    return {c.theta0 + c.theta1s * s + c.theta1c * co, c.theta1s * co - c.theta1c * s, -(c.theta1s * s + c.theta1c * co)};
}

class Swashplate;

/// f = theta - theta_c(psi) = 0 for one blade.
class PitchConstraint : public Constraint::Custom::Implementation {
public:
    PitchConstraint(SimbodyMatterSubsystem& m, const BuiltPart& hub, const BuiltPart& f, double az0, const Swashplate* sp)
        : Implementation(m, 1, 0, 0), m_hubPart(hub), m_fPart(f), m_az0(az0), m_sp(sp) {
        m_hub = addConstrainedMobilizer(m.getMobilizedBody(hub.mobod));
        m_f = addConstrainedMobilizer(m.getMobilizedBody(f.mobod));
    }
    Implementation* clone() const override { return new PitchConstraint(*this); }
    void calcPositionErrors(const State& s, const Array_<Transform, ConstrainedBodyIndex>&,
                            const Array_<Real, ConstrainedQIndex>& q, Array_<Real>& perr) const override {
        const Pitch p = calcPitch(controls(s), psi(getOneQ(s, q, m_hub, hubQ())));
        perr[0] = m_fPart.qSign * getOneQ(s, q, m_f, fQ()) - p.theta;
    }
    void calcPositionDotErrors(const State& s, const Array_<SpatialVec, ConstrainedBodyIndex>&,
                               const Array_<Real, ConstrainedQIndex>& qd, Array_<Real>& pverr) const override {
        const Pitch p = calcPitch(controls(s), psi(getOneQFromState(s, m_hub, hubQ())));
        pverr[0] = m_fPart.qSign * getOneQDot(s, qd, m_f, fQ()) - p.d1 * m_hubPart.qSign * getOneQDot(s, qd, m_hub, hubQ());
    }
    void calcPositionDotDotErrors(const State& s, const Array_<SpatialVec, ConstrainedBodyIndex>&,
                                  const Array_<Real, ConstrainedQIndex>& qdd, Array_<Real>& paerr) const override {
        const Pitch p = calcPitch(controls(s), psi(getOneQFromState(s, m_hub, hubQ())));
        const double w = m_hubPart.qSign * getOneQDotFromState(s, m_hub, hubQ());
        paerr[0] = m_fPart.qSign * getOneQDotDot(s, qdd, m_f, fQ()) - p.d2 * w * w -
                   p.d1 * m_hubPart.qSign * getOneQDotDot(s, qdd, m_hub, hubQ());
    }
    void addInPositionConstraintForces(const State& s, const Array_<Real>& lambda, Array_<SpatialVec, ConstrainedBodyIndex>&,
                                       Array_<Real, ConstrainedQIndex>& qForces) const override {
        const Pitch p = calcPitch(controls(s), psi(getOneQFromState(s, m_hub, hubQ())));
        addInOneQForce(s, m_f, fQ(), lambda[0] * m_fPart.qSign, qForces);
        addInOneQForce(s, m_hub, hubQ(), -lambda[0] * p.d1 * m_hubPart.qSign, qForces);
    }

private:
    SwashplateControls controls(const State& s) const;
    double psi(double qHub) const { return m_hubPart.qSign * qHub + m_az0; }
    MobilizerQIndex hubQ() const { return MobilizerQIndex(m_hubPart.qIndex); }
    MobilizerQIndex fQ() const { return MobilizerQIndex(m_fPart.qIndex); }
    BuiltPart m_hubPart, m_fPart;
    double m_az0;
    const Swashplate* m_sp;
    ConstrainedMobilizerIndex m_hub, m_f;
};

/// theta_k(t) = theta_c(psi_hub(t) + azimuth offset) on a feathering pin of its own (one q, sign
/// +1), with qdot = theta_c' Omega and qdotdot = theta_c'' Omega^2 (constant Omega). The controls
/// are inputs (Stage::Instance), so they may be read at the Time stage.
class PitchMotion : public Motion::Custom::Implementation {
public:
    PitchMotion(const HubAzimuth& hub, double az0, const Swashplate* sp) : m_hub(hub), m_az0(az0), m_sp(sp) {}
    Implementation* clone() const override { return new PitchMotion(*this); }
    Motion::Level getLevel(const State&) const override { return Motion::Position; }
    void calcPrescribedPosition(const State& s, int, Real* q) const override { q[0] = pitch(s).theta; }
    void calcPrescribedPositionDot(const State& s, int, Real* qd) const override { qd[0] = pitch(s).d1 * m_hub.omega; }
    void calcPrescribedPositionDotDot(const State& s, int, Real* qdd) const override {
        qdd[0] = pitch(s).d2 * m_hub.omega * m_hub.omega;
    }

private:
    Pitch pitch(const State& s) const;
    HubAzimuth m_hub;
    double m_az0;
    const Swashplate* m_sp;
};

class Swashplate : public plugin::ForceComponent, public plugin::PitchControlled {
public:
    explicit Swashplate(const RotorDesc& r) : ForceComponent("rotor/" + r.name), m_r(r) {}

    void build(plugin::BuildContext& ctx) override {
        m_matter = &ctx.updMatter();
        m_rotor = ctx.findRotor(m_r.name);
        const int n = m_r.bladeCount;
        m_K.assign(n, 0.0);
        m_C.assign(n, 0.0);
        bool links = false;
        for (int k = 0; k < n; ++k) {
            const auto& f = m_rotor->feathering[k];
            if (!f.mobod.isValid()) continue;
            if (m_r.feathering == FeatheringMode::Constraint) {
                Constraint::Custom(new PitchConstraint(ctx.updMatter(), m_rotor->hub, f, m_rotor->azimuthOffset[k], this));
                continue;
            }
            if (m_r.feathering == FeatheringMode::Prescribed) {
                addPitchMotion(ctx, f, m_rotor->azimuthOffset[k]);
                continue;
            }
            const double I = ctx.calcInertiaOutboard(m_r.featheringParts[k]);
            const double wp = m_r.speed > 0 ? kPitchModePerRev * m_r.speed : kPitchModeAtRest;
            m_K[k] = m_r.pitchLinkStiffness > 0 ? m_r.pitchLinkStiffness : I * wp * wp;
            m_C[k] = m_r.pitchLinkDamping >= 0 ? m_r.pitchLinkDamping : 2 * kPitchDampingRatio * std::sqrt(m_K[k] * I);
            links = links || m_K[k] > 0;
        }
        if (links) addForce(ctx);
    }

    void bindProperties(plugin::PropertyBinder& b) override {
        const std::string& n = m_r.name;
        const char* names[] = {"theta0", "theta1s", "theta1c"};
        const double init[] = {m_r.controls.theta0, m_r.controls.theta1s, m_r.controls.theta1c};
        const char* what[] = {"collective pitch", "longitudinal cyclic (sin psi)", "lateral cyclic (cos psi)"};
        for (int i = 0; i < 3; ++i) {
            if (m_source) {
                b.owned(names[i], "rad", std::string(what[i]) + " (from " + m_owner + ")",
                        [this, i](const State& s) { return get(calcControls(s), i); },
                        "belongs to " + m_owner + ": move its inputs (fcs/collective, fcs/longitudinal, fcs/lateral, fcs/pedal)");
            } else {
                m_ctl[i] = b.input(names[i], "rad", what[i], init[i], -kPi, kPi);
            }
            b.alias(n + "." + names[i], std::string(names[i]) + "_rad");
        }
    }

    SwashplateControls calcControls(const State& s) const override {
        if (m_source) return m_source(s);
        const auto& P = m_ctl[0].values(s);
        return {m_ctl[0].in(P), m_ctl[1].in(P), m_ctl[2].in(P)};
    }
    void takeControls(const std::string& owner, std::function<SwashplateControls(const State&)> source) override {
        if (m_r.feathering == FeatheringMode::Prescribed)
            throw ModelError(m_r.sourceFile, m_r.sourceLine, "rotor", "prescribed blade pitch reads the rotor's own controls: " + owner + " cannot take them");
        m_owner = owner;
        m_source = std::move(source);
    }

    // the blades start on the swashplate
    void initializeState(State& s) const override {
        const SwashplateControls c = calcControls(s);
        const double psiHub = m_rotor->hub.getQ(*m_matter, s), rate = m_rotor->hub.getU(*m_matter, s);
        for (size_t k = 0; k < m_rotor->feathering.size(); ++k) {
            const auto& f = m_rotor->feathering[k];
            if (!f.mobod.isValid()) continue;
            const Pitch p = calcPitch(c, psiHub + m_rotor->azimuthOffset[k]);
            const auto& mb = m_matter->getMobilizedBody(f.mobod);
            mb.setOneQ(s, f.qIndex, f.qSign * p.theta);
            mb.setOneU(s, f.qIndex, f.qSign * rate * p.d1);
        }
    }

    void calcForce(const State& s, Vector_<SpatialVec>&, Vector& mobilityForces) const override {
        const double psiHub = m_rotor->hub.getQ(*m_matter, s), rate = m_rotor->hub.getU(*m_matter, s);
        const SwashplateControls ctl = calcControls(s);
        double hubTorque = 0;
        for (size_t k = 0; k < m_rotor->feathering.size(); ++k) {
            const auto& f = m_rotor->feathering[k];
            if (!f.mobod.isValid() || m_K[k] <= 0) continue;
            const Pitch p = calcPitch(ctl, psiHub + m_rotor->azimuthOffset[k]);
            const double e = f.getQ(*m_matter, s) - p.theta;
            const double edot = f.getU(*m_matter, s) - p.d1 * rate;
            const double load = m_K[k] * e + m_C[k] * edot;
            f.applyTorque(*m_matter, s, -load, mobilityForces);
            hubTorque += load * p.d1;
        }
        if (hubTorque != 0) m_rotor->hub.applyTorque(*m_matter, s, hubTorque, mobilityForces);
    }

    double calcPotentialEnergy(const State& s) const override {
        const double psiHub = m_rotor->hub.getQ(*m_matter, s);
        const SwashplateControls ctl = calcControls(s);
        double pe = 0;
        for (size_t k = 0; k < m_rotor->feathering.size(); ++k) {
            const auto& f = m_rotor->feathering[k];
            if (!f.mobod.isValid() || m_K[k] <= 0) continue;
            const double e = f.getQ(*m_matter, s) - calcPitch(ctl, psiHub + m_rotor->azimuthOffset[k]).theta;
            pe += 0.5 * m_K[k] * e * e;
        }
        return pe;
    }

private:
    void addPitchMotion(plugin::BuildContext& ctx, const BuiltPart& f, double az0) {
        if (m_r.drive.mode != DriveMode::PrescribedSpeed)
            throw ModelError(m_r.sourceFile, m_r.sourceLine, "rotor", "prescribed blade pitch needs a prescribed-speed hub (<drive mode=\"prescribed\">)");
        if (f.qIndex != 0 || f.qSign != 1 || !f.ownsBody || m_rotor->hub.qIndex != 0 || !m_rotor->hub.ownsBody)
            throw ModelError(m_r.sourceFile, m_r.sourceLine, "rotor", "prescribed blade pitch needs the hub and each feathering hinge on a pin of its own");
        Motion::Custom(ctx.updMatter().updMobilizedBody(f.mobod), new PitchMotion(calcHubAzimuth(ctx, m_r), az0, this));
    }
    static double get(const SwashplateControls& c, int i) { return i == 0 ? c.theta0 : i == 1 ? c.theta1s : c.theta1c; }
    RotorDesc m_r;
    const SimbodyMatterSubsystem* m_matter = nullptr;
    const plugin::RotorStructure* m_rotor = nullptr;
    std::vector<double> m_K, m_C;
    plugin::ParamRef m_ctl[3];
    std::string m_owner;
    std::function<SwashplateControls(const State&)> m_source;
};

SwashplateControls PitchConstraint::controls(const State& s) const { return m_sp->calcControls(s); }
Pitch PitchMotion::pitch(const State& s) const { return calcPitch(m_sp->calcControls(s), m_hub.at(s.getTime()) + m_az0); }

void instantiate(const ModelDesc& m, plugin::ComponentList& out) {
    for (const auto& r : m.rotors) out.push_back(std::make_unique<Swashplate>(r));
}

} // namespace

plugin::ComponentKind swashplateKind() {
    plugin::ComponentKind k;
    k.tag = "(swashplate)";
    k.summary = "every rotor's blade-pitch controls and how the feathering hinges follow them (<swashplate mode>, <controls>)";
    // read from a compact <rotor> (or a hub <part>): its <controls> and <swashplate>
    k.settings = {
        {"rotor/controls/theta0", "rad", "0", "-pi .. pi", "initial collective pitch (input rotor/NAME/theta0_rad unless flight controls own it)"},
        {"rotor/controls/theta1s", "rad", "0", "-pi .. pi", "initial longitudinal cyclic: theta = theta0 + theta1s sin psi + theta1c cos psi"},
        {"rotor/controls/theta1c", "rad", "0", "-pi .. pi", "initial lateral cyclic"},
        {"rotor/swashplate/@mode", "", "pitch_link", "pitch_link, constraint",
         "pitch_link: a stiff spring-damper pitch link, reaction on the hub; constraint: the pitch held on the swashplate exactly (slower)"},
        {"rotor/swashplate/stiffness", "N*m/rad", "automatic: pitch mode at 10/rev on the inertia outboard of the feathering hinge",
         ">= 0 (0: automatic); pitch_link only", "pitch-link stiffness"},
        {"rotor/swashplate/damping", "N*m*s/rad", "automatic: damping ratio 0.3", ">= 0 (leave out for automatic); pitch_link only",
         "pitch-link damping"},
    };
    k.instantiate = instantiate;
    return k;
}

} // namespace rotorsim::components
