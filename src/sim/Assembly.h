// Description -> Simbody multibody system. Private header: includes Simbody,
// so only the simulation layer's sources include it.
//
// The assembly builds the part tree (the first design's HCL: bodies, hubs,
// hinges, feathering) and the rotors' structure, then the components the
// registry makes from the description (everything that is a force, a state or
// a value: src/components/), and binds their properties. It knows no
// component kind by name.
#pragma once
#include "framework/ComponentSubsystem.h"
#include "framework/PropertyTree.h"
#include "rotorsim/Model.h"
#include "rotorsim/plugin/Component.h"
#include "sim/RootHold.h"
#include "sim/HostLoads.h"

#include <Simbody.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace rotorsim {

using plugin::BuiltPart;
using RotorRuntime = plugin::RotorStructure;

class Assembly {
public:
    explicit Assembly(const ModelDesc& model, bool mergeCoincidentHinges = true);
    Assembly(const Assembly&) = delete;

    /// Initial state: hinge angles and rates, root pose and velocity, hub speeds, component states.
    SimTK::State makeInitialState() const;
    /// Change one part's mass properties; returns the new state with time, q, u, z and the
    /// inputs and parameters copied from \p old (the old state is invalid afterwards).
    SimTK::State changeMass(const std::string& part, const MassProperties& m, const SimTK::State& old);
    /// A state of the current topology with the time, q, u, z, inputs, parameters, component
    /// discrete variables and hold of \p old (a state of this system before a topology change).
    SimTK::State adoptState(const SimTK::State& old) const;

    const ModelDesc& getModel() const { return m_model; }
    int findPart(const std::string& name) const; ///< index into parts, -1 if none
    double calcInertiaOutboard(int part) const;  ///< about the part's pin axis [kg m^2]
    bool hasConstraints() const { return matter.getNumConstraints() > 0; }
    /// Part frame in the frame of an ancestor part at zero hinge angles; false if not a descendant.
    bool calcX_AncestorPart(int ancestor, int part, SimTK::Transform& X) const;
    /// The first component with this path offering interface T; nullptr if none.
    plugin::Component* findComponent(const std::string& path) const;

    // Data first: the System's force adapters point into it.
    ModelDesc m_model;
    std::vector<BuiltPart> parts; ///< parallel to m_model.parts
    std::vector<RotorRuntime> rotors;
    std::vector<std::unique_ptr<plugin::Component>> components;
    framework::PropertyTree props;
    std::vector<std::string> qNames, uNames; ///< state variable names by q and u index
    std::vector<std::string> warnings;
    std::vector<std::string> forceNames;     ///< one per Simbody force, in build order
    std::map<std::string, int> indexCounters; ///< items numbered across the aircraft (BuildContext::claimIndex)

    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter;
    SimTK::GeneralForceSubsystem forces;
    std::unique_ptr<framework::ComponentSubsystem> compSub;
    int rootPart = -1;                  ///< the free root's index into parts, -1 when none
    std::unique_ptr<RootHold> rootHold; ///< on the free root: holds it on a steady path (trim)
    /// Per rotor (parallel to rotors): a disabled steady-speed motion of its hub, to hold the
    /// rotor speed in trim; empty handle where the hub already has a motion (prescribed drive).
    std::vector<SimTK::Motion::Steady> hubHolds;
    /// Loads the host applies (Simulation::setExternalLoad); owned by its Force::Custom.
    HostLoads* hostLoads = nullptr;

private:
    void buildTree(bool merge);
    void buildRotorStructures();
    void buildComponents();
    void addHubHolds();
};

} // namespace rotorsim
