// The extension API's services (rotorsim/plugin/Component.h) on the assembly.
#include "rotorsim/plugin/Component.h"
#include "rotorsim/plugin/Inflow.h"
#include "rotorsim/plugin/Plugin.h"

#include "model/MassMath.h"
#include "rotorsim/Error.h"
#include "sim/Assembly.h"

namespace rotorsim::plugin {

using namespace SimTK;


Component::~Component() = default;
StepContext::~StepContext() = default;
AtmosphereModel::~AtmosphereModel() = default;
PitchControlled::~PitchControlled() = default;
WakeSource::~WakeSource() = default;
LoadsReporter::~LoadsReporter() = default;
InflowModel::~InflowModel() = default;

// here, in a translation unit compiled as plugins are (with Simbody's assertion setting)
const char* getPluginAbi() { return ROTORSIM_PLUGIN_ABI_STRING; }

SimTK::Vec3 toSimTK(const rotorsim::Vec3& v) { return SimTK::Vec3(v.x, v.y, v.z); }

SimTK::Rotation rotationXYZ(const rotorsim::Vec3& a) {
    return SimTK::Rotation(BodyRotationSequence, a.x, XAxis, a.y, YAxis, a.z, ZAxis);
}

SimTK::MassProperties toSimbody(const rotorsim::MassProperties& m) {
    if (m.mass <= 0) return SimTK::MassProperties(0, SimTK::Vec3(0), Inertia(0));
    const SimTK::Vec3 com = toSimTK(m.com);
    const Inertia central(SimTK::Vec3(m.Ixx, m.Iyy, m.Izz), SimTK::Vec3(m.Ixy, m.Ixz, m.Iyz));
    return SimTK::MassProperties(m.mass, com, central.shiftFromMassCenter(com, m.mass));
}

namespace {
class ForceAdapter : public Force::Custom::Implementation {
public:
    ForceAdapter(const ForceComponent* c, const framework::ComponentSubsystem* sub) : m_c(c), m_sub(sub) {}
    void calcForce(const State& s, Vector_<SpatialVec>& bodyForces, Vector_<SimTK::Vec3>&, Vector& mobilityForces) const override {
        // multi-rate: a slow force within its slow step comes from its samples
        if (m_sub->applyHeldForce(s, m_c, bodyForces, mobilityForces)) return;
        m_c->calcForce(s, bodyForces, mobilityForces);
    }
    Real calcPotentialEnergy(const State& s) const override { return m_c->calcPotentialEnergy(s); }

private:
    const ForceComponent* m_c;
    const framework::ComponentSubsystem* m_sub;
};
} // namespace

void ForceComponent::addForce(BuildContext& ctx) {
    Force::Custom(ctx.updForces(), new ForceAdapter(this, &ctx.getComponentSubsystem()));
    ctx.nameForce(getPath());
}

const ModelDesc& BuildContext::getModel() const { return m_a.getModel(); }
MultibodySystem& BuildContext::updSystem() { return m_a.system; }
SimbodyMatterSubsystem& BuildContext::updMatter() { return m_a.matter; }
GeneralForceSubsystem& BuildContext::updForces() { return m_a.forces; }
SubsystemIndex BuildContext::getComponentSubsystemIndex() const { return m_a.compSub->getIndex(); }
const framework::ComponentSubsystem& BuildContext::getComponentSubsystem() const { return *m_a.compSub; }

MobilizedBodyIndex BuildContext::findBody(const std::string& part, const std::string& file, int line,
                                          const std::string& element) const {
    const int i = m_a.findPart(part);
    if (i < 0) throw ModelError(file, line, element, "unknown part '" + part + "'");
    if (!m_a.parts[i].ownsBody)
        throw ModelError(file, line, element,
                         "part '" + part + "' is a massless hinge merged into another body's mobilizer: attach it to a body part");
    return m_a.parts[i].mobod;
}

const BuiltPart* BuildContext::findPart(const std::string& part) const {
    const int i = m_a.findPart(part);
    return i < 0 ? nullptr : &m_a.parts[i];
}

const RotorStructure* BuildContext::findRotor(const std::string& name) const {
    for (const auto& r : m_a.rotors)
        if (r.desc.name == name) return &r;
    return nullptr;
}

const std::vector<RotorStructure>& BuildContext::getRotors() const { return m_a.rotors; }

StateBlock BuildContext::addStates(Component& owner, const std::vector<std::string>& names) {
    return m_a.compSub->addStates(owner, names);
}

Component* BuildContext::findComponent(const std::string& path) const { return m_a.findComponent(path); }
const std::vector<std::unique_ptr<Component>>& BuildContext::getComponents() const { return m_a.components; }
void BuildContext::addWarning(const std::string& text) { m_a.warnings.push_back(text); }

double BuildContext::calcInertiaOutboard(const std::string& part) const {
    const int i = m_a.findPart(part);
    if (i < 0) throw UsageError("unknown part '" + part + "'");
    return m_a.calcInertiaOutboard(i);
}

void BuildContext::addPartMass(const std::string& part, const MassProperties& m) {
    const int i = m_a.findPart(part);
    if (i < 0) throw UsageError("unknown part '" + part + "'");
    auto& pm = m_a.m_model.parts[i].mass;
    pm = combineMass(pm, m);
    m_a.matter.updMobilizedBody(m_a.parts[i].mobod).setDefaultMassProperties(toSimbody(pm));
}

int BuildContext::claimIndex(const std::string& family, int count) {
    int& next = m_a.indexCounters[family];
    const int first = next;
    next += count;
    return first;
}

void BuildContext::nameForce(const std::string& name) { m_a.forceNames.push_back(name); }

} // namespace rotorsim::plugin

namespace rotorsim {
ComponentDesc::~ComponentDesc() = default;
}
