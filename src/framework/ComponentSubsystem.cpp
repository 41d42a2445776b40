#include "framework/ComponentSubsystem.h"

namespace rotorsim::framework {

using namespace SimTK;

struct ComponentSubsystem::Data {
    const std::vector<std::unique_ptr<plugin::Component>>* components = nullptr;
    std::vector<double> initialParams;
    std::vector<std::string> zNames;
    std::vector<const plugin::Component*> stateOwners; ///< components with states, in order
    SubsystemIndex index;
    DiscreteVariableIndex paramsVar;
    int numDiscrete = 0; ///< discrete variables of this subsystem: the parameters', then the components'
};

namespace {

class ComponentGuts : public Subsystem::Guts {
public:
    explicit ComponentGuts(std::shared_ptr<ComponentSubsystem::Data> d) : Subsystem::Guts("rotorsim components", "1"), m_d(std::move(d)) {}
    Subsystem::Guts* cloneImpl() const override { return new ComponentGuts(*this); }

    int realizeSubsystemTopologyImpl(State& s) const override {
        m_d->index = getMySubsystemIndex();
        allocateZ(s, Vector(static_cast<int>(m_d->zNames.size()), 0.0));
        m_d->paramsVar = allocateDiscreteVariable(s, Stage::Instance, new Value<std::vector<double>>(m_d->initialParams));
        for (const auto& c : *m_d->components) c->realizeTopology(s, getMySubsystemIndex());
        // indices are handed out in order: a marker after the components' counts them
        m_d->numDiscrete = allocateDiscreteVariable(s, Stage::Report, new Value<int>(0));
        return 0;
    }
    int realizeSubsystemAccelerationImpl(const State& s) const override {
        if (m_d->zNames.empty()) return 0;
        Vector& zdot = updZDot(s);
        zdot = 0;
        for (const auto* c : m_d->stateOwners) c->calcStateDerivatives(s, zdot);
        return 0;
    }

private:
    std::shared_ptr<ComponentSubsystem::Data> m_d;
};

} // namespace

ComponentSubsystem::ComponentSubsystem(MultibodySystem& sys, const std::vector<std::unique_ptr<plugin::Component>>* components)
    : m_data(std::make_shared<Data>()) {
    m_data->components = components;
    adoptSubsystemGuts(new ComponentGuts(m_data));
    sys.adoptSubsystem(*this);
    m_data->index = getMySubsystemIndex();
}

int ComponentSubsystem::addParameter(double initial) {
    m_data->initialParams.push_back(initial);
    return static_cast<int>(m_data->initialParams.size()) - 1;
}

plugin::StateBlock ComponentSubsystem::addStates(const plugin::Component& owner, const std::vector<std::string>& names) {
    const int start = static_cast<int>(m_data->zNames.size());
    for (const auto& n : names) m_data->zNames.push_back(n);
    if (m_data->stateOwners.empty() || m_data->stateOwners.back() != &owner) {
        bool known = false;
        for (const auto* c : m_data->stateOwners) known = known || c == &owner;
        if (!known) m_data->stateOwners.push_back(&owner);
    }
    return plugin::StateBlock(this, start, static_cast<int>(names.size()));
}

const std::vector<double>& ComponentSubsystem::getParams(const State& s) const {
    return static_cast<const Value<std::vector<double>>&>(s.getDiscreteVariable(m_data->index, m_data->paramsVar)).get();
}

void ComponentSubsystem::setParam(State& s, int index, double v) const {
    static_cast<Value<std::vector<double>>&>(s.updDiscreteVariable(m_data->index, m_data->paramsVar)).upd()[index] = v;
}

void ComponentSubsystem::copyDiscreteVariables(const State& from, State& to) const {
    for (DiscreteVariableIndex d(0); d < m_data->numDiscrete; ++d)
        to.updDiscreteVariable(m_data->index, d) = from.getDiscreteVariable(m_data->index, d);
}

const std::vector<std::string>& ComponentSubsystem::getStateNames() const { return m_data->zNames; }
int ComponentSubsystem::getNumParams() const { return static_cast<int>(m_data->initialParams.size()); }
int ComponentSubsystem::getNumDiscreteVariables() const { return m_data->numDiscrete; }

} // namespace rotorsim::framework

namespace rotorsim::plugin {

double ParamRef::get(const SimTK::State& s) const { return m_sub->getParams(s)[m_index]; }
const std::vector<double>& ParamRef::values(const SimTK::State& s) const { return m_sub->getParams(s); }

double StateBlock::get(const SimTK::State& s, int k) const { return s.getZ(m_sub->getIndex())[m_start + k]; }
const SimTK::Vector& StateBlock::values(const SimTK::State& s) const { return s.getZ(m_sub->getIndex()); }
void StateBlock::set(SimTK::State& s, int k, double v) const { s.updZ(m_sub->getIndex())[m_start + k] = v; }

} // namespace rotorsim::plugin
