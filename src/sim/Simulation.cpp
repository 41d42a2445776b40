#include "sim/SimulationImpl.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

namespace rotorsim {

Snapshot::Snapshot() = default;
Snapshot::~Snapshot() = default;
Snapshot::Snapshot(const Snapshot& o) : m_data(o.m_data ? std::make_unique<Data>(*o.m_data) : nullptr) {}
Snapshot& Snapshot::operator=(const Snapshot& o) {
    if (this != &o) m_data = o.m_data ? std::make_unique<Data>(*o.m_data) : nullptr;
    return *this;
}
Snapshot::Snapshot(Snapshot&&) noexcept = default;
Snapshot& Snapshot::operator=(Snapshot&&) noexcept = default;
double Snapshot::getTime() const { return m_data ? m_data->state.getTime() : 0; }
bool Snapshot::isEmpty() const { return !m_data; }

namespace {
rotorsim::Vec3 toVec(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }
SimTK::Vec3 toSim(const rotorsim::Vec3& v) { return {v.x, v.y, v.z}; }
constexpr double kG0 = 9.80665; // standard gravity [m/s^2] for the load factor (ISO 80000-3)
bool sameMass(const MassProperties& a, const MassProperties& b) {
    return a.mass == b.mass && a.com.x == b.com.x && a.com.y == b.com.y && a.com.z == b.com.z && a.Ixx == b.Ixx && a.Iyy == b.Iyy &&
           a.Izz == b.Izz && a.Ixy == b.Ixy && a.Ixz == b.Ixz && a.Iyz == b.Iyz;
}
} // namespace

RigidBodyState Simulation::Impl::rigidBodyState() const {
    const State& s = realized(Stage::Acceleration);
    const MobilizedBody& b = root();
    const Rotation& R_GB = b.getBodyRotation(s);
    RigidBodyState r;
    r.time = s.getTime();
    r.p_GO_G = toVec(b.getBodyOriginLocation(s));
    r.p_OC_B = toVec(p_OC_B);
    r.p_GC_G = toVec(b.findStationLocationInGround(s, p_OC_B));
    const Quaternion q = R_GB.convertRotationToQuaternion();
    r.q_GB = {q[0], q[1], q[2], q[3]};
    const SimTK::Vec3 zyx = R_GB.convertThreeAxesRotationToThreeAngles(BodyRotationSequence, ZAxis, YAxis, XAxis);
    r.euler = {zyx[2], zyx[1], zyx[0]};
    const SimTK::Vec3 v_G = b.findStationVelocityInGround(s, p_OC_B);
    r.v_GC_G = toVec(v_G);
    r.v_GC_B = toVec(~R_GB * v_G);
    r.w_GB_B = toVec(~R_GB * b.getBodyAngularVelocity(s));
    const SimTK::Vec3 a_G = b.findStationAccelerationInGround(s, p_OC_B);
    r.a_GC_B = toVec(~R_GB * a_G);
    r.b_GB_B = toVec(~R_GB * b.getBodyAngularAcceleration(s));
    r.a_GM_G = toVec(asmb.matter.calcSystemMassCenterAccelerationInGround(s));
    r.loadFactor = -(~R_GB * (a_G - SimTK::Vec3(0, 0, kG0)))[2] / kG0;
    SimTK::Vec3 wind(0);
    for (const auto& c : asmb.components)
        if (const auto* atm = dynamic_cast<const plugin::AtmosphereModel*>(c.get())) wind = atm->calcWind(s);
    const SimTK::Vec3 va_B = ~R_GB * (v_G - wind);
    r.v_air_B = toVec(va_B);
    r.airspeed = va_B.norm();
    r.alpha = std::atan2(va_B[2], va_B[0]);
    r.beta = r.airspeed > 1e-9 ? std::asin(va_B[1] / r.airspeed) : 0;
    const double vg = v_G.norm();
    r.flightPathAngle = vg > 1e-9 ? std::asin(-v_G[2] / vg) : 0;
    const SimTK::MassProperties mp = asmb.matter.calcSystemMassPropertiesInGround(s);
    const Mat33 I_B = ~R_GB.asMat33() * mp.calcCentralInertia().toMat33() * R_GB.asMat33();
    r.mass = mp.getMass();
    r.inertia = {I_B(0, 0), I_B(1, 1), I_B(2, 2), I_B(0, 1), I_B(0, 2), I_B(1, 2)};
    return r;
}

void Simulation::Impl::moveTo(const FlightState& f) {
    const MobilizedBody& b = root();
    State& s = stepper->updState();
    const Rotation R_GB = f.useQuaternion ? Rotation(Quaternion(Vec4(f.q_GB[0], f.q_GB[1], f.q_GB[2], f.q_GB[3])))
                                          : Rotation(BodyRotationSequence, f.euler.z, ZAxis, f.euler.y, YAxis, f.euler.x, XAxis);
    const SimTK::Vec3 w_B = toSim(f.w_GB_B);
    const SimTK::Vec3 p_GO = toSim(f.p_GC_G) - R_GB * p_OC_B;
    b.setQToFitTransform(s, Transform(R_GB, p_GO));
    const SimTK::Vec3 v_O_G = R_GB * (toSim(f.v_GC_B) - w_B % p_OC_B);
    b.setUToFitVelocity(s, SpatialVec(R_GB * w_B, v_O_G));
    if (asmb.rootHold->isHeld(s)) {
        RootHoldParams p;
        p.w_G = R_GB * w_B;
        p.v_C_B = toSim(f.v_GC_B);
        p.p_OC_B = p_OC_B;
        asmb.rootHold->hold(asmb.system, s, p);
    }
    asmb.system.realize(s, Stage::Position);
    if (asmb.hasConstraints()) asmb.system.project(s, 1e-10);
    asmb.system.realize(s, Stage::Velocity);
}

HoldLoads Simulation::Impl::holdLoads() const {
    const State& s = realized(Stage::Acceleration);
    const MobilizedBody& b = root();
    const SpatialVec F_O = asmb.rootHold->calcHoldForce(s); // moment about O and force, ground
    const Rotation& R_GB = b.getBodyRotation(s);
    const SimTK::Vec3 p_OC_G = R_GB * p_OC_B;
    const SimTK::Vec3 M_C = F_O[0] - p_OC_G % F_O[1];
    const SimTK::MassProperties mp = asmb.matter.calcSystemMassPropertiesInGround(s);
    const Inertia I_C = mp.calcCentralInertia();
    HoldLoads h;
    h.force_B = toVec(~R_GB * F_O[1]);
    h.moment_B = toVec(~R_GB * M_C);
    h.accel_B = toVec(~R_GB * (-F_O[1] / mp.getMass()));
    h.angularAccel_B = toVec(~R_GB * (I_C.toMat33().invert() * (-M_C)));
    return h;
}

void Simulation::Impl::restoreFrom(const Snapshot& snap) {
    if (snap.isEmpty()) throw UsageError("restore: the snapshot is empty");
    const auto& d = *snap.m_data;
    const auto& parts = asmb.getModel().parts;
    if (d.masses.size() != parts.size()) throw UsageError("restore: the snapshot is of another model");
    bool massChanged = false;
    for (size_t i = 0; i < parts.size(); ++i) {
        const auto& a = parts[i].mass;
        const auto& b = d.masses[i];
        if (sameMass(a, b)) continue;
        stepper->initialize(asmb.changeMass(parts[i].name, b, state()));
        massChanged = true;
    }
    // a mass change rebuilt the topology: carry the snapshot's values into a state of the new one
    stepper->initialize(massChanged ? asmb.adoptState(d.state) : d.state);
    steps = d.steps;
    nextOutput = d.nextOutput;
    scheduled = d.scheduled;
    asmb.hostLoads->setEntries(d.hostLoads);
    hostSteps = -1;
    updatePrescribing();
}

void Simulation::Impl::checkSlowSystems(IntegratorKind kind, const ModelDesc& model) const {
    const auto& set = model.settings;
    const auto fail = [&](const std::string& why) { throw ModelError(model.sourceFile, set.slowSourceLine, "slow_systems", why); };
    if (!isOwnIntegrator(kind))
        fail("multi-rate needs one of rotorsim's own integrators (rk4, kutta3, rk3x, heun2, ros2), not " + std::string(toString(kind)));
    const int n = asmb.compSub->getSlowDivisor();
    const double slowStep = n * dt;
    const double tau = asmb.compSub->calcShortestSlowTimeConstant(realized());
    // Adams-Bashforth 2 on a lag of time constant tau is stable for H / tau < 1 [Hairer & Wanner, Solving
    // Ordinary Differential Equations II, 2nd ed. 1996, V.1, the stability domain of the 2-step Adams method]
    if (!(slowStep < tau))
        fail("the slow step " + xmlNum(slowStep) + " s (divisor " + std::to_string(n) + " x the step " + xmlNum(dt) +
             " s) is not shorter than the slow systems' shortest time constant " + xmlNum(tau) +
             " s, where their Adams-Bashforth 2 step is unstable: use a divisor below " + xmlNum(tau / dt));
}

Simulation::Simulation(const ModelDesc& model, const SimulationOptions& opts)
    : m_impl(std::make_unique<Impl>(model, opts.mergeCoincidentHinges)) {
    auto& im = *m_impl;
    const auto& set = model.settings;
    im.dt = opts.dt > 0 ? opts.dt : set.dt;
    if (!(im.dt >= kMinStep) || !std::isfinite(im.dt))
        throw UsageError("the step " + Impl::xmlNum(im.dt) + " s is below the smallest of " + Impl::xmlNum(kMinStep) + " s");
    im.outputInterval = opts.outputInterval >= 0 ? opts.outputInterval : set.outputInterval;
    const IntegratorKind kind = opts.useModelIntegrator ? set.integrator : opts.integrator;
    StepperNeeds needs;
    for (const auto& p : im.asmb.parts) needs.quaternions = needs.quaternions || p.isFree;
    needs.constraints = im.asmb.hasConstraints();
    needs.jacobianInterval = set.jacobianInterval;
    needs.slow = im.asmb.compSub->hasSlowStates() ? im.asmb.compSub.get() : nullptr;
    for (const auto& r : model.rotors) needs.motions = needs.motions || r.drive.mode == DriveMode::PrescribedSpeed;
    im.stepper = makeStepper(kind, im.asmb.system, needs);
    im.stepper->initialize(im.asmb.makeInitialState());
    if (needs.slow) im.checkSlowSystems(kind, model);
    im.warnings = im.checkStep();
    im.basePrescribing = needs.motions;
    im.findReferencePoint();
    im.initial = snapshot();
    im.selectChannels(opts.channels.empty() ? set.outputs : opts.channels, opts.channels.empty());
    if (!opts.csvPath.empty()) {
        im.recorder.open(opts.csvPath, im.channelNames);
        im.record(true);
    }
}

Simulation::~Simulation() {
    if (m_impl) m_impl->recorder.flush(true);
}
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

void Simulation::step() { m_impl->doStep(); }

namespace {
/// A run's step count is bounded before it starts (kMaxStepsPerRun, Model.h).
void checkStepBudget(double now, double t, double dt, long done) {
    if (std::isnan(t)) throw UsageError("advanceTo: the time must be finite");
    if (t < now - 0.5 * dt)
        throw UsageError("advanceTo(" + std::to_string(t) + " s): the simulation is already at t = " + std::to_string(now) +
                         " s; it cannot go back (restore a snapshot or reset)");
    if ((t - now) / dt + static_cast<double>(done) > kMaxStepsPerRun)
        throw UsageError("advanceTo(" + std::to_string(t) + " s): " + std::to_string((t - now) / dt) + " more steps of " + std::to_string(dt) +
                         " s, beyond the limit of 1e9 steps per run");
}
} // namespace

void Simulation::advanceTo(double t) {
    checkStepBudget(getTime(), t, m_impl->dt, m_impl->steps);
    while (getTime() + 0.5 * m_impl->dt < t) m_impl->doStep();
}

StepTiming Simulation::runTimed(double t) {
    using clock = std::chrono::steady_clock;
    std::vector<double> us;
    const double t0 = getTime();
    checkStepBudget(t0, t, m_impl->dt, m_impl->steps);
    const auto w0 = clock::now();
    while (getTime() + 0.5 * m_impl->dt < t) {
        const auto a = clock::now();
        m_impl->doStep();
        us.push_back(std::chrono::duration<double, std::micro>(clock::now() - a).count());
    }
    StepTiming r;
    r.wallSeconds = std::chrono::duration<double>(clock::now() - w0).count();
    r.simSeconds = getTime() - t0;
    r.steps = static_cast<long>(us.size());
    if (!us.empty()) {
        std::sort(us.begin(), us.end());
        r.p99StepMicroseconds = us[std::min(us.size() - 1, static_cast<size_t>(0.99 * us.size()))];
    }
    return r;
}

double Simulation::getTime() const { return m_impl->state().getTime(); }
double Simulation::getStepSize() const { return m_impl->dt; }
long Simulation::getStepCount() const { return m_impl->steps; }

std::vector<PropertyInfo> Simulation::listProperties(const std::string& globs) const {
    std::vector<PropertyInfo> out;
    for (int i : m_impl->asmb.props.match(globs)) out.push_back(m_impl->asmb.props.at(i).info);
    return out;
}
bool Simulation::hasProperty(const std::string& name) const { return m_impl->asmb.props.find(name) >= 0; }
const PropertyInfo& Simulation::getPropertyInfo(const std::string& name) const { return m_impl->asmb.props.at(m_impl->find(name)).info; }
double Simulation::getProperty(const std::string& name) const { return m_impl->read(m_impl->find(name)); }
void Simulation::setProperty(const std::string& name, double value) { m_impl->write(m_impl->find(name), value); }
Simulation::PropertyHandle Simulation::findProperty(const std::string& name) const { return {m_impl->find(name)}; }

double Simulation::getProperty(PropertyHandle h) const {
    if (h.index < 0 || h.index >= m_impl->asmb.props.size()) throw UsageError("invalid property handle");
    return m_impl->read(h.index);
}
void Simulation::setProperty(PropertyHandle h, double value) {
    if (h.index < 0 || h.index >= m_impl->asmb.props.size()) throw UsageError("invalid property handle");
    m_impl->write(h.index, value);
}

void Simulation::schedulePropertyWrite(const std::string& name, double value, double time) {
    const int i = m_impl->find(name);
    const auto& e = m_impl->asmb.props.at(i);
    if (e.param < 0 || !e.ownedBy.empty())
        throw UsageError("property '" + e.info.name + "' " + (e.ownedBy.empty() ? "is read-only (an output)" : e.ownedBy));
    if (!std::isfinite(time)) throw UsageError("write of '" + name + "': the time must be finite");
    auto& q = m_impl->scheduled;
    const Impl::Scheduled w{time, i, value};
    q.insert(std::upper_bound(q.begin(), q.end(), w, [](const auto& a, const auto& b) { return a.time < b.time; }), w);
}

const std::vector<std::string>& Simulation::getChannelNames() const { return m_impl->channelNames; }
double Simulation::getChannel(const std::string& name) const { return getProperty(name); }
std::vector<double> Simulation::getChannels() const { return m_impl->values(); }
void Simulation::setControl(const std::string& name, double value) { setProperty(name, value); }
double Simulation::getControl(const std::string& name) const { return getProperty(name); }

std::vector<std::string> Simulation::getControlNames() const {
    std::vector<std::string> out;
    const auto& t = m_impl->asmb.props;
    for (int i = 0; i < t.size(); ++i)
        // only what setControl accepts: a property another component owns (a rotor's swashplate under
        // the flight controls) is read-write in the tree but refuses a write
        if (t.at(i).info.access == PropertyAccess::ReadWrite && t.at(i).ownedBy.empty()) out.push_back(t.at(i).info.name);
    return out;
}

void Simulation::setMassProperties(const std::string& part, const MassProperties& mass) {
    const int i = m_impl->asmb.findPart(part);
    if (i < 0) throw UsageError("unknown part '" + part + "'");
    if (mass.mass <= 0) {
        bool terminal = true;
        for (const auto& p : m_impl->asmb.getModel().parts) terminal = terminal && p.parent != part;
        if (terminal) throw UsageError("part '" + part + "' has no children: it cannot become massless");
    }
    m_impl->setMassProperties(part, mass);
}

MassProperties Simulation::getMassProperties(const std::string& part) const { return m_impl->getMassProperties(part); }

RotorLoads Simulation::getRotorLoads(const std::string& rotor) const {
    const auto& a = m_impl->asmb;
    const plugin::LoadsReporter* rep = nullptr;
    for (const auto& c : a.components)
        if (c->getPath() == "rotor/" + rotor)
            if ((rep = dynamic_cast<const plugin::LoadsReporter*>(c.get()))) break;
    if (!rep) {
        for (const auto& r : a.rotors)
            if (r.desc.name == rotor) throw UsageError("rotor '" + rotor + "' has no <aerodynamics>");
        throw UsageError("unknown rotor '" + rotor + "'");
    }
    const State& s = m_impl->realized();
    RotorLoads out = rep->calcRotorLoads(s);
    if (!rep->hasBladeBodies()) return out;
    // what the rotor puts on its mount: minus the hub mobilizer's reaction
    const RotorRuntime* r = nullptr;
    for (const auto& x : a.rotors)
        if (x.desc.name == rotor) r = &x;
    a.system.realize(s, Stage::Acceleration);
    Vector_<SpatialVec> reactions;
    a.matter.calcMobilizerReactionForces(s, reactions);
    const SpatialVec& rh = reactions[r->hub.mobod];
    const Rotation R_GS = r->calcShaftFrame(a.matter, s).R();
    const SimTK::Vec3 m = ~R_GS * (-rh[0]), f = ~R_GS * (-rh[1]);
    out.hubRoll = m[0];
    out.hubPitch = m[1];
    out.hubForceX = f[0];
    out.hubForceY = f[1];
    out.hubForceZ = f[2];
    return out;
}

double Simulation::calcTotalEnergy() const { return m_impl->asmb.system.calcEnergy(m_impl->realized(Stage::Dynamics)); }

Vec3 Simulation::calcAngularMomentum() const {
    const SpatialVec h = m_impl->asmb.matter.calcSystemCentralMomentum(m_impl->realized());
    return Vec3{h[0][0], h[0][1], h[0][2]};
}

namespace {
// Generalized force of each force element at a state (body forces mapped through
// the system Jacobian, plus mobility forces), in the elements' build order.
std::vector<Vector> calcGeneralizedForceByElement(const Assembly& a, const State& s) {
    a.system.realize(s, Stage::Dynamics);
    const int nb = a.matter.getNumBodies();
    std::vector<Vector> out;
    for (int k = 0; k < a.forces.getNumForces(); ++k) {
        Vector_<SpatialVec> F(nb, SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
        Vector_<SimTK::Vec3> P(a.matter.getNumParticles(), SimTK::Vec3(0));
        Vector m(s.getNU(), 0.0), f;
        a.forces.getForce(ForceIndex(k)).calcForceContribution(s, F, P, m);
        a.matter.multiplyBySystemJacobianTranspose(s, F, f);
        out.push_back(f + m);
    }
    return out;
}
} // namespace

std::vector<double> Simulation::calcShaftTorqueByForce(const std::string& rotor) const {
    const auto& a = m_impl->asmb;
    for (const auto& r : a.rotors) {
        if (r.desc.name != rotor) continue;
        const State& s = m_impl->state();
        const int ui = a.matter.getMobilizedBody(r.hub.mobod).getFirstUIndex(s) + r.hub.qIndex;
        std::vector<double> out;
        for (const Vector& f : calcGeneralizedForceByElement(a, s)) out.push_back(r.hub.qSign * f[ui]);
        return out;
    }
    throw UsageError("no rotor '" + rotor + "'");
}

std::vector<double> Simulation::calcPowerByForce() const {
    const State& s = m_impl->state();
    std::vector<double> out;
    for (const Vector& f : calcGeneralizedForceByElement(m_impl->asmb, s)) out.push_back(~f * s.getU());
    return out;
}

double Simulation::getTotalMass() const { return m_impl->asmb.matter.calcSystemMass(m_impl->realized()); }
double Simulation::calcKineticEnergy() const { return m_impl->asmb.matter.calcKineticEnergy(m_impl->realized()); }

Vec3 Simulation::calcLinearMomentum() const {
    const SpatialVec h = m_impl->asmb.matter.calcSystemCentralMomentum(m_impl->realized());
    return Vec3{h[1][0], h[1][1], h[1][2]};
}

bool Simulation::hasFreeRoot() const { return m_impl->asmb.rootPart >= 0; }
RigidBodyState Simulation::getRigidBodyState() const { return m_impl->rigidBodyState(); }
void Simulation::setFlightState(const FlightState& f) { m_impl->moveTo(f); }

void Simulation::holdFuselage() {
    auto& im = *m_impl;
    im.root();
    State& s = im.stepper->updState();
    im.asmb.system.realize(s, Stage::Velocity);
    const RootHoldParams p = im.holdParams(s);
    im.asmb.rootHold->hold(im.asmb.system, s, p);
    im.updatePrescribing();
}

void Simulation::releaseFuselage() {
    auto& im = *m_impl;
    im.root();
    im.asmb.rootHold->release(im.stepper->updState());
    im.updatePrescribing();
}

bool Simulation::isFuselageHeld() const { return m_impl->asmb.rootHold && m_impl->asmb.rootHold->isHeld(m_impl->state()); }

HoldLoads Simulation::getHoldLoads() const {
    if (!isFuselageHeld()) throw UsageError("getHoldLoads: the fuselage is not held (holdFuselage)");
    return m_impl->holdLoads();
}

bool Simulation::canHoldRotorSpeed(const std::string& rotor) const {
    return !m_impl->asmb.hubHolds[m_impl->rotorIndex(rotor)].isEmptyHandle();
}

void Simulation::holdRotorSpeed(const std::string& rotor, double omega) {
    auto& im = *m_impl;
    const size_t k = im.rotorIndex(rotor);
    const auto& h = im.asmb.hubHolds[k];
    if (h.isEmptyHandle()) throw UsageError("rotor '" + rotor + "': its speed cannot be held (its drive prescribes it, or its hub is not one pin)");
    if (!std::isfinite(omega)) throw UsageError("rotor '" + rotor + "': the held speed must be finite");
    State& s = im.stepper->updState();
    h.setRate(s, im.asmb.rotors[k].hub.qSign * omega);
    h.enable(s);
    im.asmb.system.realize(s, Stage::Time);
    im.asmb.system.prescribe(s);
    im.asmb.system.realize(s, Stage::Velocity);
    im.updatePrescribing();
}

void Simulation::releaseRotorSpeed(const std::string& rotor) {
    auto& im = *m_impl;
    const auto& h = im.asmb.hubHolds[im.rotorIndex(rotor)];
    if (h.isEmptyHandle()) return;
    h.disable(im.stepper->updState());
    im.updatePrescribing();
}

double Simulation::getRotorHoldTorque(const std::string& rotor) const {
    const auto& im = *m_impl;
    const size_t k = im.rotorIndex(rotor);
    const State& s = im.realized(Stage::Acceleration);
    Vector tau;
    im.asmb.matter.findMotionForces(s, tau);
    const auto& hub = im.asmb.rotors[k].hub;
    const int ui = im.asmb.matter.getMobilizedBody(hub.mobod).getFirstUIndex(s) + hub.qIndex;
    return -hub.qSign * tau[ui]; // the applied torque: minus the motion force (RootHold::calcHoldForce)
}

double Simulation::getComponentStateDerivative(const std::string& name) const {
    const int i = m_impl->zIndex(name);
    return m_impl->continuousRealized().getZDot()[i];
}

double Simulation::getRotorShaftInertia(const std::string& rotor) const {
    const auto& im = *m_impl;
    const auto& hub = im.asmb.rotors[im.rotorIndex(rotor)].hub;
    const State& s = im.realized(Stage::Position);
    const int ui = im.asmb.matter.getMobilizedBody(hub.mobod).getFirstUIndex(s) + hub.qIndex;
    Vector e(s.getNU(), 0.0), Me;
    e[ui] = 1;
    im.asmb.matter.multiplyByM(s, e, Me);
    return Me[ui];
}

const std::vector<std::string>& Simulation::getComponentStateNames() const { return m_impl->asmb.compSub->getStateNames(); }
double Simulation::getComponentState(const std::string& name) const { return m_impl->state().getZ()[m_impl->zIndex(name)]; }

void Simulation::setComponentState(const std::string& name, double value) {
    if (!std::isfinite(value)) throw UsageError("component state '" + name + "' must be finite");
    const int i = m_impl->zIndex(name);
    m_impl->stepper->updState().updZ()[i] = value;
}

Snapshot Simulation::snapshot() const {
    const auto& im = *m_impl;
    Snapshot snap;
    snap.m_data = std::make_unique<Snapshot::Data>();
    snap.m_data->state = im.state();
    snap.m_data->steps = im.steps;
    snap.m_data->nextOutput = im.nextOutput;
    snap.m_data->scheduled = im.scheduled;
    snap.m_data->hostLoads = im.asmb.hostLoads->entries();
    for (const auto& p : im.asmb.getModel().parts) snap.m_data->masses.push_back(p.mass);
    return snap;
}

std::vector<double> Simulation::getStateVector() const {
    const State& s = m_impl->state();
    std::vector<double> y;
    y.reserve(static_cast<size_t>(s.getNY()));
    for (const Vector* v : {&s.getQ(), &s.getU(), &s.getZ()})
        for (int i = 0; i < v->size(); ++i) y.push_back((*v)[i]);
    return y;
}

std::vector<double> Simulation::calcStateVectorDerivative() const {
    const State& s = m_impl->continuousRealized();
    std::vector<double> yd;
    yd.reserve(static_cast<size_t>(s.getNY()));
    for (const Vector* v : {&s.getQDot(), &s.getUDot(), &s.getZDot()})
        for (int i = 0; i < v->size(); ++i) yd.push_back((*v)[i]);
    return yd;
}

std::array<int, 3> Simulation::getStateVectorSizes() const {
    const State& s = m_impl->state();
    return {s.getNQ(), s.getNU(), s.getNZ()};
}

void Simulation::setStateVector(const std::vector<double>& y) {
    auto& im = *m_impl;
    State s = im.state();
    if (static_cast<int>(y.size()) != s.getNY())
        throw UsageError("setStateVector: expected " + std::to_string(s.getNY()) + " values, got " + std::to_string(y.size()));
    size_t k = 0;
    for (Vector* v : {&s.updQ(), &s.updU(), &s.updZ()})
        for (int i = 0; i < v->size(); ++i) (*v)[i] = y[k++];
    im.asmb.system.realize(s, Stage::Time);
    im.asmb.matter.normalizeQuaternions(s); // needs Stage::Time
    im.asmb.system.prescribe(s);
    im.asmb.system.realize(s, Stage::Position);
    if (im.asmb.hasConstraints()) im.asmb.system.project(s, 1e-10);
    im.asmb.system.realize(s, Stage::Velocity);
    im.stepper->initialize(s);
    im.updatePrescribing();
}

void Simulation::restore(const Snapshot& s) { m_impl->restoreFrom(s); }
void Simulation::reset() { m_impl->restoreFrom(m_impl->initial); }

const std::vector<std::string>& Simulation::getWarnings() const { return m_impl->warnings; }
const ModelDesc& Simulation::getModel() const { return m_impl->asmb.getModel(); }
void Simulation::flush() { m_impl->recorder.flush(); }
int Simulation::getNumBodies() const { return m_impl->asmb.matter.getNumBodies() - 1; }
int Simulation::getNumMobilities() const { return m_impl->state().getNU(); }

} // namespace rotorsim
