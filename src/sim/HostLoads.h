// Loads a host program applies to parts (Simulation::setExternalLoad): a force at a point of the
// part and a moment, each in ground axes or in the part's own axes, held until changed. Private
// header (Simbody). Written only between steps, so every stage of a step sees the same loads.
#pragma once
#include <Simbody.h>

#include <vector>

namespace rotorsim {

class HostLoads : public SimTK::Force::Custom::Implementation {
public:
    struct Entry {
        SimTK::MobilizedBodyIndex body;
        SimTK::Vec3 force{0}, moment{0}; ///< [N], [N m]
        SimTK::Vec3 p_BP_B{0};           ///< point of application in the body frame B [m]
        bool bodyAxes = false;           ///< force and moment in B (else in ground G)
    };
    /// Replace the load on \p e.body (one per body).
    void set(const Entry& e);
    void clear() { m_entries.clear(); }
    const std::vector<Entry>& entries() const { return m_entries; }
    void setEntries(const std::vector<Entry>& e) { m_entries = e; }

    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces, SimTK::Vector_<SimTK::Vec3>& particleForces,
                   SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

    explicit HostLoads(const SimTK::SimbodyMatterSubsystem& m) : m_matter(m) {}

private:
    const SimTK::SimbodyMatterSubsystem& m_matter;
    std::vector<Entry> m_entries;
};

} // namespace rotorsim
