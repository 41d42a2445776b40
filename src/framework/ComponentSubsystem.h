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

    /// The parameters added since index \p first were bound by \p owner (a slow system's own
    /// inputs: a change restarts its slow step).
    void setParameterOwner(int first, const plugin::Component* owner);

    // --- multi-rate (after the components' build and binding, before realizeTopology) ---
    /// Advance the states of the components in \p groups at every \p divisor-th step (1: none);
    /// ModelError (naming \p file and \p line) for a group no component with states belongs to.
    void selectSlowGroups(const std::vector<std::string>& groups, int divisor, const std::string& file, int line);
    bool hasSlowStates() const;
    int getSlowDivisor() const;
    /// The shortest time constant of the slow states at \p s [s] (HUGE_VAL when none is declared).
    double calcShortestSlowTimeConstant(const SimTK::State& s) const;
    /// At the start of a model step: true at a slow step's start; counts the step (in the State).
    bool advanceSlowPhase(SimTK::State& s) const;
    /// At a slow step's start, before its first evaluation: that evaluation is the continuous model's.
    void beginSlowStep(SimTK::State& s) const;
    /// After it (\p s realized through Acceleration, \p ydot its derivative of y = (q, u, z)): take the
    /// slow states' derivatives from \p ydot and hold their Adams-Bashforth 2 rate over the slow step
    /// (written into \p ydot too), sample the slow forces, and use both from now on.
    void sampleSlowRates(SimTK::State& s, SimTK::Vector& ydot) const;
    /// A slow force component's force at \p s from its samples, added to the vectors; false (nothing
    /// added) when \p c is not slow or the held values are not in use.
    bool applyHeldForce(const SimTK::State& s, const plugin::ForceComponent* c, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                        SimTK::Vector& mobilityForces) const;
    /// zdot of \p s as the continuous model's (every system's own derivative), for trim and queries.
    void useContinuousRates(SimTK::State& s) const;
    bool usesHeldRates(const SimTK::State& s) const;
    /// Inside a slow step: the held values again after useContinuousRates (a query between steps).
    void resumeHeldRates(SimTK::State& s) const;
    /// The next step starts a slow step, with an Euler sample (after a change of a slow system's input).
    void restartSlowStep(SimTK::State& s) const;
    /// The multi-rate samples (one of this subsystem's discrete variables) as numbers, for a
    /// serialized snapshot; false when \p v is not that variable. unpack: UsageError on numbers that
    /// do not fit.
    bool packSlowRates(const SimTK::AbstractValue& v, std::vector<double>& out) const;
    bool unpackSlowRates(const std::vector<double>& in, SimTK::AbstractValue& v) const;

    struct Data;

private:
    std::shared_ptr<Data> m_data;
};

} // namespace rotorsim::framework
