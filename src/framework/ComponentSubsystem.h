// The Simbody subsystem that holds every component's continuous states (Z),
// the input/parameter vector (one discrete variable at Stage::Instance) and
// the components' lazy cache entries. Private header (Simbody).
#pragma once
#include "rotorsim/plugin/Component.h"

#include <Simbody.h>

#include <memory>
#include <string>
#include <vector>

namespace rotorsim::framework {

class ComponentSubsystem : public SimTK::Subsystem {
public:
    /// Adds itself to \p sys; \p components are realized in order (owned by the caller).
    ComponentSubsystem(SimTK::MultibodySystem& sys, const std::vector<std::unique_ptr<plugin::Component>>* components);

    // --- before realizeTopology ---
    int addParameter(double initial);
    plugin::ParamRef makeParamRef(int index) const { return plugin::ParamRef(this, index); }
    plugin::StateBlock addStates(const plugin::Component& owner, const std::vector<std::string>& names);

    // --- running ---
    const std::vector<double>& getParams(const SimTK::State& s) const;
    /// Writes one value; invalidates Stage::Instance and everything computed from it.
    void setParam(SimTK::State& s, int index, double v) const;
    /// Every discrete variable of the components (inputs, parameters, what they allocated in
    /// realizeTopology) from one state into another of the same topology.
    void copyDiscreteVariables(const SimTK::State& from, SimTK::State& to) const;
    SimTK::SubsystemIndex getIndex() const { return getMySubsystemIndex(); }
    const std::vector<std::string>& getStateNames() const;
    int getNumParams() const;
    /// Discrete variables of this subsystem (0 .. n-1): the parameters' vector, then the components'.
    int getNumDiscreteVariables() const;

    struct Data;

private:
    std::shared_ptr<Data> m_data;
};

} // namespace rotorsim::framework
