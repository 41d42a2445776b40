// The host API of a Simulation: frames of the host's clock, loads a host applies to parts, the wind.
#include "sim/SimulationImpl.h"

#include <algorithm>

namespace rotorsim {

namespace {
SimTK::Vec3 toSimTK(const rotorsim::Vec3& v) { return {v.x, v.y, v.z}; }
bool isFinite(const rotorsim::Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
const char* const kWindProperties[3] = {"atmosphere/wind_north_m_s", "atmosphere/wind_east_m_s", "atmosphere/wind_down_m_s"};
} // namespace

int Simulation::advance(double hostDt) {
    auto& im = *m_impl;
    if (!std::isfinite(hostDt) || hostDt <= 0) throw UsageError("advance: the host frame must be a finite time > 0 s");
    if (im.hostSteps != im.steps) im.hostClock = getTime();
    if ((im.hostClock + hostDt - getTime()) / im.dt + static_cast<double>(im.steps) > kMaxStepsPerRun)
        throw UsageError("advance: a frame of " + std::to_string(hostDt) + " s is beyond the limit of 1e9 steps per run");
    im.hostClock += hostDt;
    const long before = im.steps;
    while (getTime() + 0.5 * im.dt < im.hostClock) im.doStep();
    im.hostSteps = im.steps;
    return static_cast<int>(im.steps - before);
}

// The part's body: only a part with a body of its own (not a hinge merged into its child's
// mobilizer, whose frame is not the mobilizer body's frame) and not welded to ground.
static SimTK::MobilizedBodyIndex loadedBody(const Assembly& a, const std::string& part) {
    const int i = a.findPart(part);
    if (i < 0) throw UsageError("external load: unknown part '" + part + "'");
    const BuiltPart& b = a.parts[static_cast<size_t>(i)];
    if (!b.ownsBody)
        throw UsageError("external load: part '" + part + "' is a massless hinge merged into its child's mobilizer; load the child part");
    if (a.matter.getMobilizedBody(b.mobod).isGround() || b.mobod == SimTK::GroundIndex)
        throw UsageError("external load: part '" + part + "' is ground");
    return b.mobod;
}

void Simulation::setExternalLoad(const std::string& part, const ExternalLoad& load) {
    auto& im = *m_impl;
    if (!isFinite(load.force) || !isFinite(load.moment) || !isFinite(load.p_PX_P))
        throw UsageError("external load on '" + part + "': force, moment and point must be finite");
    HostLoads::Entry e;
    e.body = loadedBody(im.asmb, part);
    e.force = toSimTK(load.force);
    e.moment = toSimTK(load.moment);
    e.p_BP_B = toSimTK(load.p_PX_P);
    e.bodyAxes = load.partAxes;
    im.asmb.hostLoads->set(e);
    im.stepper->updState().invalidateAllCacheAtOrAbove(Stage::Dynamics);
}

void Simulation::clearExternalLoad(const std::string& part) {
    auto& im = *m_impl;
    const SimTK::MobilizedBodyIndex b = loadedBody(im.asmb, part);
    auto e = im.asmb.hostLoads->entries();
    e.erase(std::remove_if(e.begin(), e.end(), [b](const HostLoads::Entry& x) { return x.body == b; }), e.end());
    im.asmb.hostLoads->setEntries(e);
    im.stepper->updState().invalidateAllCacheAtOrAbove(Stage::Dynamics);
}

void Simulation::clearExternalLoads() {
    m_impl->asmb.hostLoads->clear();
    m_impl->stepper->updState().invalidateAllCacheAtOrAbove(Stage::Dynamics);
}

void Simulation::setWind(const Vec3& w) {
    if (!isFinite(w)) throw UsageError("setWind: the wind must be finite");
    const double v[3] = {w.x, w.y, w.z};
    for (int k = 0; k < 3; ++k) setProperty(kWindProperties[k], v[k]);
}

Vec3 Simulation::getWind() const {
    return {getProperty(kWindProperties[0]), getProperty(kWindProperties[1]), getProperty(kWindProperties[2])};
}

} // namespace rotorsim
