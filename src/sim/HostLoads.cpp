#include "sim/HostLoads.h"

namespace rotorsim {

using namespace SimTK;

void HostLoads::set(const Entry& e) {
    for (auto& x : m_entries)
        if (x.body == e.body) {
            x = e;
            return;
        }
    m_entries.push_back(e);
}

// F applied at P and a pure moment M: Simbody's spatial body force is (moment about the body origin,
// force), both in ground.
void HostLoads::calcForce(const State& s, Vector_<SpatialVec>& bodyForces, Vector_<Vec3>&, Vector&) const {
    for (const auto& e : m_entries) {
        const MobilizedBody& b = m_matter.getMobilizedBody(e.body);
        const Rotation& R_GB = b.getBodyRotation(s);
        const Vec3 F_G = e.bodyAxes ? R_GB * e.force : e.force;
        const Vec3 M_G = e.bodyAxes ? R_GB * e.moment : e.moment;
        const Vec3 p_BP_G = R_GB * e.p_BP_B;
        bodyForces[e.body] += SpatialVec(M_G + p_BP_G % F_G, F_G);
    }
}

} // namespace rotorsim
