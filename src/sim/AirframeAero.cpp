// Airframe aerodynamics adapter: every <aero_body> of the aircraft in one
// Force::Custom, each surface at its own point with its own axes, fed the
// local air velocity (wind minus the surface point's velocity).
#include "aero/Atmosphere.h"
#include "aero/BodyAero.h"
#include "rotorsim/Error.h"
#include "sim/AirframeAero.h"
#include "sim/RotorAero.h"

#include <cmath>

namespace rotorsim {

using namespace SimTK;

namespace {

class AirframeForce : public Force::Custom::Implementation {
public:
    explicit AirframeForce(const Assembly* a) : m_a(a) {}
    void calcForce(const State& s, Vector_<SpatialVec>& bodyForces, Vector_<SimTK::Vec3>&, Vector&) const override {
        for (const auto& b : m_a->airframe) {
            const auto L = calcAeroBodyLoads(*m_a, *b, s);
            const auto& mb = m_a->matter.getMobilizedBody(b->body);
            mb.applyForceToBodyPoint(s, b->X_BS.p(), L.first, bodyForces);
            mb.applyBodyTorque(s, L.second, bodyForces);
        }
    }
    Real calcPotentialEnergy(const State&) const override { return 0; }

private:
    const Assembly* m_a;
};

} // namespace

SimTK::Vec3 calcRotorWashAt(const Assembly& a, const AeroBodyDesc::RotorWash& wash, int washRotor, const SimTK::Vec3& p_G,
                            const State& s, double* factorOut) {
    const RotorRuntime& r = a.rotors[washRotor];
    const RotorWakeState w = calcRotorWake(a, r, s);
    const SimTK::Vec3 pS = ~w.X_GS * p_G; // the point in shaft axes
    double kz = 0, kx = 0;
    if (!wash.downwashVsSkew.empty() || !wash.inplaneVsSkew.empty()) {
        kz = wash.downwashVsSkew.eval(w.skew);
        kx = wash.inplaneVsSkew.eval(w.skew);
    } else {
        // skewed wake cylinder: follow the point up the wake direction to the rotor plane
        const double R = r.aero->radius, below = -pS[2]; // height below the rotor plane
        const double c = std::cos(w.psiDownwind), sn = std::sin(w.psiDownwind);
        const double xd = c * pS[0] + sn * r.aero->direction * pS[1];  // along the downwind direction
        const double yd = -sn * pS[0] + c * r.aero->direction * pS[1];
        const double x0 = below > 0 ? xd - below * std::tan(w.skew) : xd;
        if (below > 0 && x0 * x0 + yd * yd <= R * R) kz = wash.inside;
        else kz = x0 < 0 ? wash.front : wash.behind;
    }
    if (factorOut) *factorOut = kz;
    const double v = w.lambda0 * w.omegaR;
    const SimTK::Vec3 downS(0, 0, -kz * v);
    const SimTK::Vec3 aftS(kx * v * std::cos(w.psiDownwind), kx * v * std::sin(w.psiDownwind) * r.aero->direction, 0);
    return w.X_GS.R() * (downS + aftS);
}

SimTK::Vec3 calcRotorWash(const Assembly& a, const AeroBodyRuntime& b, const State& s, double* factorOut) {
    const auto& mb = a.matter.getMobilizedBody(b.body);
    return calcRotorWashAt(a, b.wash, b.washRotor, mb.getBodyTransform(s) * b.X_BS.p(), s, factorOut);
}

std::pair<SimTK::Vec3, SimTK::Vec3> calcAeroBodyLoads(const Assembly& a, const AeroBodyRuntime& b, const State& s,
                                                      aero::BodyAeroLoads* out) {
    const auto& mb = a.matter.getMobilizedBody(b.body);
    const Rotation R_GS = mb.getBodyRotation(s) * b.X_BS.R();
    SimTK::Vec3 wind = a.calcWind();
    if (b.washRotor >= 0) wind += calcRotorWash(a, b, s);
    const SimTK::Vec3 vRel = ~R_GS * (mb.findStationVelocityInGround(s, b.X_BS.p()) - wind);
    const aero::BodyAeroLoads L = b.model.calc(vRel[0], vRel[1], vRel[2], b.rho);
    if (out) *out = L;
    return {R_GS * SimTK::Vec3(L.force[0], L.force[1], L.force[2]), R_GS * SimTK::Vec3(L.moment[0], L.moment[1], L.moment[2])};
}

void addAirframeAerodynamics(Assembly& a) {
    const auto& model = a.getModel();
    for (size_t i = 0; i < model.parts.size(); ++i)
        for (const auto& d : model.parts[i].aeroBodies) {
            if (!a.parts[i].ownsBody)
                throw ModelError(model.parts[i].sourceFile, d.sourceLine, "aero_body",
                                 "aero_body '" + d.name + "' is on a massless hinge merged into another body: put it on a body part");
            std::vector<aero::BodyTable> tables;
            for (const auto& t : d.tables) {
                aero::BodyTable bt;
                bt.coefficient = static_cast<aero::BodyCoefficient>(t.coefficient);
                bt.variable = t.beta ? aero::BodyVariable::Beta : aero::BodyVariable::Alpha;
                bt.x = t.x;
                bt.y = t.y;
                tables.push_back(bt);
            }
            auto toBody = [](const Table1& t) {
                aero::BodyTable b;
                b.x = t.x;
                b.y = t.y;
                return b;
            };
            const aero::BodyInterference inter{toBody(d.interference.qRatioVsAlpha), toBody(d.interference.qRatioVsBeta),
                                               toBody(d.interference.downwashVsAlpha), toBody(d.interference.sidewashVsBeta)};
            auto rt = std::make_shared<AeroBodyRuntime>(AeroBodyRuntime{
                d.name, aero::BodyAero(tables, d.area, d.length, inter), a.parts[i].mobod,
                Transform(rotationXYZ(d.orientation), SimTK::Vec3(d.location.x, d.location.y, d.location.z)), d.wash, -1});
            rt->rho = aero::calcIsa(model.atmosphere.altitude, model.atmosphere.temperatureOffset).density;
            if (!d.wash.rotor.empty()) {
                for (size_t k = 0; k < a.rotors.size(); ++k)
                    if (a.rotors[k].desc.name == d.wash.rotor) rt->washRotor = static_cast<int>(k);
                if (rt->washRotor < 0 || !a.rotors[rt->washRotor].aero)
                    throw ModelError(model.parts[i].sourceFile, d.sourceLine, "rotor_wash",
                                     "rotor_wash names '" + d.wash.rotor + "', which is not a rotor with <aerodynamics>");
            }
            a.airframe.push_back(rt);
        }
    if (!a.airframe.empty()) Force::Custom(a.forces, new AirframeForce(&a));
}

} // namespace rotorsim
