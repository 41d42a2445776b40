// Airframe aerodynamics adapter: every <aero_body> of the aircraft in one
// Force::Custom, each surface at its own point with its own axes, fed the
// local air velocity (wind minus the surface point's velocity).
#include "aero/Atmosphere.h"
#include "aero/BodyAero.h"
#include "rotorsim/Error.h"
#include "sim/AirframeAero.h"

namespace rotorsim {

using namespace SimTK;

namespace {

Rotation xyz(const rotorsim::Vec3& a) { return Rotation(BodyRotationSequence, a.x, XAxis, a.y, YAxis, a.z, ZAxis); }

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

std::pair<SimTK::Vec3, SimTK::Vec3> calcAeroBodyLoads(const Assembly& a, const AeroBodyRuntime& b, const State& s,
                                                      aero::BodyAeroLoads* out) {
    const auto& mb = a.matter.getMobilizedBody(b.body);
    const Rotation R_GS = mb.getBodyRotation(s) * b.X_BS.R();
    const auto& atm = a.getModel().atmosphere;
    const SimTK::Vec3 wind = a.calcWind();
    const SimTK::Vec3 vRel = ~R_GS * (mb.findStationVelocityInGround(s, b.X_BS.p()) - wind);
    const double rho = aero::calcIsa(atm.altitude, atm.temperatureOffset).density;
    const aero::BodyAeroLoads L = b.model.calc(vRel[0], vRel[1], vRel[2], rho);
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
            auto rt = std::make_shared<AeroBodyRuntime>(AeroBodyRuntime{
                d.name, aero::BodyAero(tables, d.area, d.length), a.parts[i].mobod,
                Transform(xyz(d.orientation), SimTK::Vec3(d.location.x, d.location.y, d.location.z))});
            a.airframe.push_back(rt);
        }
    if (!a.airframe.empty()) Force::Custom(a.forces, new AirframeForce(&a));
}

} // namespace rotorsim
