// Snapshots as bytes (Simulation::serializeSnapshot): the FMU's serialized states. The format is
// private to one build of rotorsim and one model: a magic word and version, the model's shape
// (checked on reading), then the state (time, q, u, z), the components' discrete variables, the
// holds, the masses, the host loads and the bookkeeping of the run. Doubles are stored as their
// bytes, so a restored state is bit for bit the saved one.
#include "aero/Turbulence.h"
#include "sim/SimulationImpl.h"

#include <cstring>
#include <sstream>

namespace rotorsim {

namespace {
constexpr char kMagic[8] = {'R', 'S', 'I', 'M', 'S', 'N', 'P', '1'};

class Writer {
public:
    template <class T>
    void pod(const T& v) {
        const char* p = reinterpret_cast<const char*>(&v);
        m_b.insert(m_b.end(), p, p + sizeof v);
    }
    void vec(const SimTK::Vec3& v) { for (int k = 0; k < 3; ++k) pod(v[k]); }
    void str(const std::string& s) {
        pod(static_cast<std::uint64_t>(s.size()));
        m_b.insert(m_b.end(), s.begin(), s.end());
    }
    void vector(const Vector& v) {
        pod(static_cast<std::int32_t>(v.size()));
        for (int i = 0; i < v.size(); ++i) pod(v[i]);
    }
    std::vector<char> take() { return std::move(m_b); }

private:
    std::vector<char> m_b;
};

class Reader {
public:
    explicit Reader(const std::vector<char>& b) : m_b(b) {}
    template <class T>
    T pod() {
        T v;
        need(sizeof v);
        std::memcpy(&v, m_b.data() + m_at, sizeof v);
        m_at += sizeof v;
        return v;
    }
    SimTK::Vec3 vec() {
        SimTK::Vec3 v;
        for (int k = 0; k < 3; ++k) v[k] = pod<double>();
        return v;
    }
    std::string str() {
        const auto n = pod<std::uint64_t>();
        need(n);
        std::string s(m_b.data() + m_at, n);
        m_at += n;
        return s;
    }
    void vector(Vector& v, const char* what) {
        const auto n = pod<std::int32_t>();
        if (n != v.size()) throw UsageError(std::string("deserializeSnapshot: ") + what + " of another model");
        for (int i = 0; i < n; ++i) v[i] = pod<double>();
    }
    bool atEnd() const { return m_at == m_b.size(); }

private:
    void need(size_t n) const {
        if (m_at + n > m_b.size()) throw UsageError("deserializeSnapshot: the bytes end early (not a rotorsim snapshot, or cut short)");
    }
    const std::vector<char>& m_b;
    size_t m_at = 0;
};

// The value types components keep in discrete variables; another type cannot be serialized.
enum class Kind : std::uint8_t { Doubles = 1, Int = 2, Double = 3, Turbulence = 4, SlowRates = 5 };

void writeDiscrete(Writer& w, const AbstractValue& v, const framework::ComponentSubsystem& sub) {
    std::vector<double> slow;
    if (sub.packSlowRates(v, slow)) {
        w.pod(Kind::SlowRates);
        w.pod(static_cast<std::uint64_t>(slow.size()));
        for (double x : slow) w.pod(x);
    } else if (const auto* d = dynamic_cast<const Value<std::vector<double>>*>(&v)) {
        w.pod(Kind::Doubles);
        w.pod(static_cast<std::uint64_t>(d->get().size()));
        for (double x : d->get()) w.pod(x);
    } else if (const auto* i = dynamic_cast<const Value<int>*>(&v)) {
        w.pod(Kind::Int);
        w.pod(static_cast<std::int32_t>(i->get()));
    } else if (const auto* x = dynamic_cast<const Value<double>*>(&v)) {
        w.pod(Kind::Double);
        w.pod(x->get());
    } else if (const auto* t = dynamic_cast<const Value<aero::DrydenTurbulence>*>(&v)) {
        std::ostringstream o;
        t->get().save(o);
        w.pod(Kind::Turbulence);
        w.str(o.str());
    } else {
        throw UsageError("serializeSnapshot: a component keeps a discrete variable of type " + v.getTypeName() +
                         ", which rotorsim cannot serialize");
    }
}

void readDiscrete(Reader& r, AbstractValue& v, const framework::ComponentSubsystem& sub) {
    const auto kind = r.pod<Kind>();
    if (kind == Kind::SlowRates) {
        const auto n = r.pod<std::uint64_t>();
        std::vector<double> slow;
        for (std::uint64_t k = 0; k < n; ++k) slow.push_back(r.pod<double>());
        if (!sub.unpackSlowRates(slow, v)) throw UsageError("deserializeSnapshot: a discrete variable of another model");
        return;
    }
    auto* d = dynamic_cast<Value<std::vector<double>>*>(&v);
    auto* i = dynamic_cast<Value<int>*>(&v);
    auto* x = dynamic_cast<Value<double>*>(&v);
    auto* t = dynamic_cast<Value<aero::DrydenTurbulence>*>(&v);
    if (kind == Kind::Doubles && d) {
        const auto n = r.pod<std::uint64_t>();
        if (n != d->get().size()) throw UsageError("deserializeSnapshot: the parameters are of another model");
        for (auto& e : d->upd()) e = r.pod<double>();
    } else if (kind == Kind::Int && i) {
        i->upd() = r.pod<std::int32_t>();
    } else if (kind == Kind::Double && x) {
        x->upd() = r.pod<double>();
    } else if (kind == Kind::Turbulence && t) {
        std::istringstream in(r.str());
        t->upd().load(in);
        if (!in) throw UsageError("deserializeSnapshot: a turbulence state does not read back");
    } else {
        throw UsageError("deserializeSnapshot: a discrete variable of another model");
    }
}

void writeMass(Writer& w, const MassProperties& m) {
    for (double v : {m.mass, m.com.x, m.com.y, m.com.z, m.Ixx, m.Iyy, m.Izz, m.Ixy, m.Ixz, m.Iyz}) w.pod(v);
}
MassProperties readMass(Reader& r) {
    MassProperties m;
    for (double* v : {&m.mass, &m.com.x, &m.com.y, &m.com.z, &m.Ixx, &m.Iyy, &m.Izz, &m.Ixy, &m.Ixz, &m.Iyz}) *v = r.pod<double>();
    return m;
}
} // namespace

std::vector<char> Simulation::serializeSnapshot(const Snapshot& snap) const {
    const auto& a = m_impl->asmb;
    if (snap.isEmpty()) throw UsageError("serializeSnapshot: the snapshot is empty");
    const auto& d = *snap.m_data;
    const State& s = d.state;
    Writer w;
    for (char c : kMagic) w.pod(c);
    w.str(a.getModel().name);
    w.pod(static_cast<std::int32_t>(a.getModel().parts.size()));
    w.pod(s.getTime());
    w.vector(s.getQ());
    w.vector(s.getU());
    w.vector(s.getZ());
    const int nd = a.compSub->getNumDiscreteVariables();
    w.pod(static_cast<std::int32_t>(nd));
    for (DiscreteVariableIndex k(0); k < nd; ++k) writeDiscrete(w, s.getDiscreteVariable(a.compSub->getIndex(), k), *a.compSub);
    const bool held = a.rootHold && a.rootHold->isHeld(s);
    w.pod(static_cast<std::uint8_t>(held));
    if (held) {
        const RootHoldParams p = a.rootHold->getParams(s);
        w.vec(p.w_G), w.vec(p.v_C_B), w.vec(p.p_OC_B);
    }
    for (const auto& h : a.hubHolds) {
        const bool on = !h.isEmptyHandle() && !h.isDisabled(s);
        w.pod(static_cast<std::uint8_t>(on));
        if (on) w.pod(h.getOneRate(s, MobilizerUIndex(0)));
    }
    for (const auto& m : d.masses) writeMass(w, m);
    w.pod(static_cast<std::int32_t>(d.hostLoads.size()));
    for (const auto& e : d.hostLoads) {
        w.pod(static_cast<std::int32_t>(e.body)), w.vec(e.force), w.vec(e.moment), w.vec(e.p_BP_B);
        w.pod(static_cast<std::uint8_t>(e.bodyAxes));
    }
    w.pod(static_cast<std::int64_t>(d.steps));
    w.pod(d.nextOutput);
    w.pod(static_cast<std::int32_t>(d.scheduled.size()));
    for (const auto& x : d.scheduled) w.pod(x.time), w.pod(static_cast<std::int32_t>(x.property)), w.pod(x.value);
    return w.take();
}

Snapshot Simulation::deserializeSnapshot(const std::vector<char>& bytes) const {
    const auto& a = m_impl->asmb;
    Reader r(bytes);
    for (char c : kMagic)
        if (r.pod<char>() != c) throw UsageError("deserializeSnapshot: not a rotorsim snapshot (or of another version)");
    if (r.str() != a.getModel().name || r.pod<std::int32_t>() != static_cast<std::int32_t>(a.getModel().parts.size()))
        throw UsageError("deserializeSnapshot: the snapshot is of another model");
    State s = a.system.getDefaultState();
    s.setTime(r.pod<double>());
    r.vector(s.updQ(), "coordinates");
    r.vector(s.updU(), "speeds");
    r.vector(s.updZ(), "component states");
    const int nd = r.pod<std::int32_t>();
    if (nd != a.compSub->getNumDiscreteVariables()) throw UsageError("deserializeSnapshot: discrete variables of another model");
    for (DiscreteVariableIndex k(0); k < nd; ++k) readDiscrete(r, s.updDiscreteVariable(a.compSub->getIndex(), k), *a.compSub);
    if (r.pod<std::uint8_t>()) {
        RootHoldParams p;
        p.w_G = r.vec(), p.v_C_B = r.vec(), p.p_OC_B = r.vec();
        if (!a.rootHold) throw UsageError("deserializeSnapshot: a fuselage hold in a model without a free root");
        a.rootHold->hold(a.system, s, p);
    }
    for (const auto& h : a.hubHolds)
        if (r.pod<std::uint8_t>()) {
            const double rate = r.pod<double>();
            if (h.isEmptyHandle()) throw UsageError("deserializeSnapshot: a rotor-speed hold of another model");
            h.setRate(s, rate);
            h.enable(s);
        }
    a.system.realize(s, Stage::Velocity);
    Snapshot snap;
    snap.m_data = std::make_unique<Snapshot::Data>();
    auto& d = *snap.m_data;
    d.state = s;
    for (size_t i = 0; i < a.getModel().parts.size(); ++i) d.masses.push_back(readMass(r));
    d.hostLoads.resize(static_cast<size_t>(r.pod<std::int32_t>()));
    for (auto& e : d.hostLoads) {
        e.body = MobilizedBodyIndex(r.pod<std::int32_t>());
        if (e.body < 1 || e.body >= a.matter.getNumBodies()) throw UsageError("deserializeSnapshot: a host load on a body of another model");
        e.force = r.vec(), e.moment = r.vec(), e.p_BP_B = r.vec();
        e.bodyAxes = r.pod<std::uint8_t>() != 0;
    }
    d.steps = r.pod<std::int64_t>();
    d.nextOutput = r.pod<double>();
    d.scheduled.resize(static_cast<size_t>(r.pod<std::int32_t>()));
    for (auto& x : d.scheduled) {
        x.time = r.pod<double>();
        x.property = r.pod<std::int32_t>();
        x.value = r.pod<double>();
        if (x.property < 0 || x.property >= a.props.size()) throw UsageError("deserializeSnapshot: a scheduled write of another model");
    }
    if (!r.atEnd()) throw UsageError("deserializeSnapshot: bytes left over (not a snapshot of this model)");
    return snap;
}

} // namespace rotorsim
