#include "framework/ComponentSubsystem.h"

#include "rotorsim/Error.h"

#include <algorithm>
#include <cmath>

namespace rotorsim::framework {

using namespace SimTK;

struct ComponentSubsystem::Data {
    const std::vector<std::unique_ptr<plugin::Component>>* components = nullptr;
    std::vector<double> initialParams;
    std::vector<std::string> zNames;
    std::vector<const plugin::Component*> zOwner; ///< per z index
    std::vector<const plugin::Component*> stateOwners; ///< components with states, in order
    SubsystemIndex index;
    DiscreteVariableIndex paramsVar;
    int numDiscrete = 0; ///< discrete variables of this subsystem: the parameters', then the components'
    // multi-rate
    int divisor = 1;                                  ///< model steps per slow step; 1 = none
    std::vector<const plugin::Component*> slowOwners; ///< state owners of the selected slow groups
    std::vector<const plugin::ForceComponent*> slowForces; ///< force components whose force is sampled and held
    std::vector<int> slowZ;                           ///< z indices advanced at the slow step
    DiscreteVariableIndex heldVar, phaseVar;
    std::vector<const plugin::Component*> paramOwner; ///< per parameter: the component that bound it
    std::vector<bool> slowParam;                      ///< per parameter: read by a slow system (a change restarts its slow step)
};

/// One slow force component's samples: body forces (ground frame) and mobility forces.
struct ForceSample {
    Vector_<SpatialVec> body;
    Vector mobility;
};

/// The slow states' held derivatives and the slow forces' samples, kept in the State (a copy or
/// snapshot carries them).
struct SlowRates {
    bool active = false;      ///< held values in use (from the first slow step of a run on)
    bool hasPrevious = false; ///< previous sample valid (Adams-Bashforth 2; else Euler)
    Vector held, previous;    ///< per slow state: the rate held over the slow step, the last sample
    double t = 0, tPrevious = 0;    ///< the samples' times [s]
    ForceSample force, forcePrevious; ///< the slow force components' total, this sample and the last
    bool hasSlope = false;          ///< forcePrevious valid: extrapolate linearly
};

namespace {
const SlowRates& slowRates(const State& s, const ComponentSubsystem::Data& d) {
    return static_cast<const Value<SlowRates>&>(s.getDiscreteVariable(d.index, d.heldVar)).get();
}
SlowRates& updSlowRates(State& s, const ComponentSubsystem::Data& d) {
    return static_cast<Value<SlowRates>&>(s.updDiscreteVariable(d.index, d.heldVar)).upd();
}
} // namespace

namespace {

class ComponentGuts : public Subsystem::Guts {
public:
    explicit ComponentGuts(std::shared_ptr<ComponentSubsystem::Data> d) : Subsystem::Guts("rotorsim components", "1"), m_d(std::move(d)) {}
    Subsystem::Guts* cloneImpl() const override { return new ComponentGuts(*this); }

    int realizeSubsystemTopologyImpl(State& s) const override {
        m_d->index = getMySubsystemIndex();
        allocateZ(s, Vector(static_cast<int>(m_d->zNames.size()), 0.0));
        m_d->paramsVar = allocateDiscreteVariable(s, Stage::Instance, new Value<std::vector<double>>(m_d->initialParams));
        // the held rates and forces change the forces (Dynamics) and zdot; the phase changes nothing computed
        m_d->heldVar = allocateDiscreteVariable(s, Stage::Dynamics, new Value<SlowRates>());
        m_d->phaseVar = allocateDiscreteVariable(s, Stage::Report, new Value<int>(0));
        for (const auto& c : *m_d->components) c->realizeTopology(s, getMySubsystemIndex());
        // indices are handed out in order: a marker after the components' counts them
        m_d->numDiscrete = allocateDiscreteVariable(s, Stage::Report, new Value<int>(0));
        return 0;
    }
    int realizeSubsystemAccelerationImpl(const State& s) const override {
        if (m_d->zNames.empty()) return 0;
        Vector& zdot = updZDot(s);
        zdot = 0;
        const SlowRates* slow = m_d->slowOwners.empty() ? nullptr : &slowRates(s, *m_d);
        if (!slow || !slow->active) {
            for (const auto* c : m_d->stateOwners) c->calcStateDerivatives(s, zdot);
            return 0;
        }
        for (const auto* c : m_d->stateOwners) {
            if (isSlow(c)) c->calcFastStateDerivatives(s, zdot);
            else c->calcStateDerivatives(s, zdot);
        }
        for (size_t i = 0; i < m_d->slowZ.size(); ++i) zdot[m_d->slowZ[i]] = slow->held[static_cast<int>(i)];
        return 0;
    }
    bool isSlow(const plugin::Component* c) const {
        return std::find(m_d->slowOwners.begin(), m_d->slowOwners.end(), c) != m_d->slowOwners.end();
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
    for (const auto& n : names) {
        m_data->zNames.push_back(n);
        m_data->zOwner.push_back(&owner);
    }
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
    double& p = static_cast<Value<std::vector<double>>&>(s.updDiscreteVariable(m_data->index, m_data->paramsVar)).upd()[index];
    const bool changed = p != v;
    p = v;
    if (changed && static_cast<size_t>(index) < m_data->slowParam.size() && m_data->slowParam[static_cast<size_t>(index)]) restartSlowStep(s);
}

void ComponentSubsystem::setParameterOwner(int first, const plugin::Component* owner) {
    m_data->paramOwner.resize(m_data->initialParams.size(), nullptr);
    for (size_t i = static_cast<size_t>(first); i < m_data->paramOwner.size(); ++i) m_data->paramOwner[i] = owner;
}

// A slow system's own input changed (a pilot's step, an engine failure, a switch): sample at the next
// step and restart the recursion there with Euler, rather than hold the rate of before the change
// to the slow step's end (up to a slow step late) and extrapolate across the jump (50 % over).
void ComponentSubsystem::restartSlowStep(State& s) const {
    static_cast<Value<int>&>(s.updDiscreteVariable(m_data->index, m_data->phaseVar)).upd() = 0;
    updSlowRates(s, *m_data).hasPrevious = false;
}

void ComponentSubsystem::copyDiscreteVariables(const State& from, State& to) const {
    for (DiscreteVariableIndex d(0); d < m_data->numDiscrete; ++d)
        to.updDiscreteVariable(m_data->index, d) = from.getDiscreteVariable(m_data->index, d);
}

void ComponentSubsystem::selectSlowGroups(const std::vector<std::string>& groups, int divisor, const std::string& file, int line) {
    auto& d = *m_data;
    d.divisor = std::max(1, divisor);
    d.slowOwners.clear();
    d.slowForces.clear();
    d.slowZ.clear();
    if (d.divisor == 1) return;
    for (const auto& g : groups) {
        bool found = false;
        for (const auto* c : d.stateOwners) {
            const char* cg = c->getSlowGroup();
            if (!cg || g != cg) continue;
            found = true;
            d.slowOwners.push_back(c);
        }
        for (const auto& c : *d.components) {
            const char* cg = c->getSlowGroup();
            const auto* f = dynamic_cast<const plugin::ForceComponent*>(c.get());
            if (!cg || g != cg || !f || !f->hasSlowForce()) continue;
            found = true;
            d.slowForces.push_back(f);
        }
        if (!found) throw ModelError(file, line, "slow_systems", "the model has no " + g + " with states or forces to run at the slow rate");
    }
    for (size_t k = 0; k < d.zOwner.size(); ++k) {
        const auto* c = d.zOwner[k];
        if (std::find(d.slowOwners.begin(), d.slowOwners.end(), c) == d.slowOwners.end()) continue;
        const auto fast = c->getFastStateIndices();
        if (std::find(fast.begin(), fast.end(), static_cast<int>(k)) == fast.end()) d.slowZ.push_back(static_cast<int>(k));
    }
    d.slowParam.assign(d.paramOwner.size(), false);
    for (size_t i = 0; i < d.paramOwner.size(); ++i)
        d.slowParam[i] = std::find(d.slowOwners.begin(), d.slowOwners.end(), d.paramOwner[i]) != d.slowOwners.end();
}

bool ComponentSubsystem::hasSlowStates() const { return !m_data->slowZ.empty() || !m_data->slowForces.empty(); }
int ComponentSubsystem::getSlowDivisor() const { return m_data->divisor; }

double ComponentSubsystem::calcShortestSlowTimeConstant(const State& s) const {
    double tau = HUGE_VAL;
    for (const auto* c : m_data->slowOwners) tau = std::min(tau, c->getSlowTimeConstant(s));
    return tau;
}

bool ComponentSubsystem::advanceSlowPhase(State& s) const {
    if (!hasSlowStates()) return false;
    int& phase = static_cast<Value<int>&>(s.updDiscreteVariable(m_data->index, m_data->phaseVar)).upd();
    const bool boundary = phase == 0;
    phase = (phase + 1) % m_data->divisor;
    return boundary;
}

void ComponentSubsystem::beginSlowStep(State& s) const { useContinuousRates(s); }

void ComponentSubsystem::sampleSlowRates(State& s, Vector& ydot) const {
    const auto& d = *m_data;
    // the forces first, at the state as realized (their cached loads are still valid): their sum
    // (all are added to the same vectors, so one sample of the total is applied)
    ForceSample force;
    if (!d.slowForces.empty()) {
        force.body.resize(MultibodySystem::downcast(getSystem()).getMatterSubsystem().getNumBodies());
        force.body.setToZero();
        force.mobility.resize(s.getNU());
        force.mobility.setToZero();
        for (const auto* c : d.slowForces) c->calcForce(s, force.body, force.mobility);
    }
    SlowRates& r = updSlowRates(s, d);
    const int z0 = s.getZStart() + s.getZStart(d.index); // the subsystem's first z in y
    const int n = static_cast<int>(d.slowZ.size());
    r.held.resize(n);
    r.previous.resize(n);
    for (int i = 0; i < n; ++i) {
        const double f = ydot[z0 + d.slowZ[static_cast<size_t>(i)]];
        // Adams-Bashforth 2: the rate at the slow step's middle, extrapolated from this sample and the last
        r.held[i] = r.hasPrevious ? 1.5 * f - 0.5 * r.previous[i] : f;
        r.previous[i] = f;
        ydot[z0 + d.slowZ[static_cast<size_t>(i)]] = r.held[i];
    }
    if (r.hasPrevious) std::swap(r.forcePrevious, r.force);
    r.hasSlope = r.hasPrevious && !d.slowForces.empty(); // after a restart: no slope across the change
    r.force = std::move(force);
    r.tPrevious = r.t;
    r.t = s.getTime();
    r.hasPrevious = true;
    r.active = true;
}

bool ComponentSubsystem::applyHeldForce(const State& s, const plugin::ForceComponent* c, Vector_<SpatialVec>& bodyForces,
                                        Vector& mobilityForces) const {
    const auto& d = *m_data;
    if (d.slowForces.empty()) return false;
    const SlowRates& r = slowRates(s, d);
    if (!r.active) return false;
    const auto it = std::find(d.slowForces.begin(), d.slowForces.end(), c);
    if (it == d.slowForces.end()) return false;
    if (it != d.slowForces.begin()) return true; // the first slow force adds the total
    // linear extrapolation from the last two samples (its mean over the slow step is their
    // Adams-Bashforth 2 combination, as for the states); the sample alone after a restart
    const double tau = r.hasSlope && r.t > r.tPrevious ? (s.getTime() - r.t) / (r.t - r.tPrevious) : 0.0;
    const int nb = r.force.body.size(), nu = r.force.mobility.size();
    const SpatialVec* f = &r.force.body[0];
    const SpatialVec* fp = tau != 0 ? &r.forcePrevious.body[0] : f;
    for (int b = 0; b < nb; ++b) bodyForces[b] += f[b] + tau * (f[b] - fp[b]);
    const double* m = &r.force.mobility[0];
    const double* mp = tau != 0 ? &r.forcePrevious.mobility[0] : m;
    for (int u = 0; u < nu; ++u) mobilityForces[u] += m[u] + tau * (m[u] - mp[u]);
    return true;
}

namespace {
void putVector(std::vector<double>& out, const Vector& v) {
    out.push_back(v.size());
    for (int i = 0; i < v.size(); ++i) out.push_back(v[i]);
}
void putSample(std::vector<double>& out, const ForceSample& f) {
    out.push_back(f.body.size());
    for (int b = 0; b < f.body.size(); ++b)
        for (int k = 0; k < 2; ++k)
            for (int j = 0; j < 3; ++j) out.push_back(f.body[b][k][j]);
    putVector(out, f.mobility);
}
/// Reads back what putVector/putSample wrote; UsageError on bytes that do not fit.
class Unpacker {
public:
    explicit Unpacker(const std::vector<double>& in) : m_in(in) {}
    double next() {
        if (m_at >= m_in.size()) throw UsageError("deserializeSnapshot: the multi-rate samples end early");
        return m_in[m_at++];
    }
    int count(int limit) {
        const double n = next();
        if (!(n >= 0 && n <= limit && n == std::floor(n))) throw UsageError("deserializeSnapshot: the multi-rate samples are of another model");
        return static_cast<int>(n);
    }
    void vector(Vector& v, int limit) {
        v.resize(count(limit));
        for (int i = 0; i < v.size(); ++i) v[i] = next();
    }
    void sample(ForceSample& f, int limit) {
        f.body.resize(count(limit));
        for (int b = 0; b < f.body.size(); ++b)
            for (int k = 0; k < 2; ++k)
                for (int j = 0; j < 3; ++j) f.body[b][k][j] = next();
        vector(f.mobility, limit);
    }
    bool atEnd() const { return m_at == m_in.size(); }

private:
    const std::vector<double>& m_in;
    size_t m_at = 0;
};
constexpr int kMaxSampleSize = 1 << 24; ///< a bound on any vector read back (bodies, mobilities, slow states)
} // namespace

bool ComponentSubsystem::packSlowRates(const AbstractValue& v, std::vector<double>& out) const {
    const auto* p = dynamic_cast<const Value<SlowRates>*>(&v);
    if (!p) return false;
    const SlowRates& r = p->get();
    out = {double(r.active), double(r.hasPrevious), double(r.hasSlope), r.t, r.tPrevious};
    putVector(out, r.held);
    putVector(out, r.previous);
    putSample(out, r.force);
    putSample(out, r.forcePrevious);
    return true;
}

bool ComponentSubsystem::unpackSlowRates(const std::vector<double>& in, AbstractValue& v) const {
    auto* p = dynamic_cast<Value<SlowRates>*>(&v);
    if (!p) return false;
    SlowRates r;
    Unpacker u(in);
    r.active = u.next() != 0;
    r.hasPrevious = u.next() != 0;
    r.hasSlope = u.next() != 0;
    r.t = u.next();
    r.tPrevious = u.next();
    u.vector(r.held, kMaxSampleSize);
    u.vector(r.previous, kMaxSampleSize);
    u.sample(r.force, kMaxSampleSize);
    u.sample(r.forcePrevious, kMaxSampleSize);
    if (!u.atEnd()) throw UsageError("deserializeSnapshot: the multi-rate samples are of another model");
    p->upd() = std::move(r);
    return true;
}

// (written only when it changes: a write invalidates the Dynamics stage)
void ComponentSubsystem::useContinuousRates(State& s) const {
    if (usesHeldRates(s)) updSlowRates(s, *m_data).active = false;
}

void ComponentSubsystem::resumeHeldRates(State& s) const {
    if (!hasSlowStates()) return;
    const SlowRates& r = slowRates(s, *m_data);
    if (!r.active && r.hasPrevious) updSlowRates(s, *m_data).active = true;
}

bool ComponentSubsystem::usesHeldRates(const State& s) const { return hasSlowStates() && slowRates(s, *m_data).active; }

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
