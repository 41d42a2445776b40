// Private: the simulation's implementation (Simbody), shared by the sources of the simulation layer
// (Simulation.cpp: stepping, properties, state; SimulationHost.cpp: the host API).
#pragma once
#include "rotorsim/Simulation.h"

#include "components/StepCheck.h"
#include "rotorsim/Error.h"
#include "sim/Assembly.h"
#include "sim/Integrators.h"
#include "sim/Recorder.h"

#include <cmath>
#include <string>
#include <vector>

namespace rotorsim {

using namespace SimTK;

inline constexpr double kBlowUp = 1e10; // |state| beyond this counts as diverged (SI units)

/// A property write waiting for its time (Simulation::schedulePropertyWrite).
struct ScheduledWrite {
    double time;
    int property;
    double value;
};

struct Simulation::Impl : public plugin::StepContext {
    Impl(const ModelDesc& model, bool merge) : asmb(model, merge) {}
    Assembly asmb;
    std::unique_ptr<Stepper> stepper;
    double dt = 1e-3;
    double outputInterval = 0;
    double nextOutput = 0;
    long steps = 0;
    std::vector<int> channels;              ///< property indices of the CSV columns
    std::vector<std::string> channelNames;
    Stage channelStage = Stage::Velocity;   ///< the highest stage a column needs
    Recorder recorder;
    using Scheduled = ScheduledWrite;
    std::vector<Scheduled> scheduled;       ///< in time order

    const State& state() const { return stepper->getState(); }
    /// The current state realized through \p stage, as outputs need it.
    const State& realized(Stage stage = Stage::Velocity) const {
        const State& s = stepper->getState();
        asmb.system.realize(s, stage);
        return s;
    }
    /// The current state realized through Acceleration with every system's own derivative (the
    /// continuous model: what trim and linearisation need), not the slow systems' held rates.
    /// The held values stay in the State; the next step takes them up again (Stepper: OwnStepper::beginStep),
    /// so a query between steps does not change the run.
    const State& continuousRealized() const {
        if (asmb.compSub->usesHeldRates(state())) asmb.compSub->useContinuousRates(stepper->updState());
        return realized(Stage::Acceleration);
    }

    // --- StepContext (components' discrete work between steps) ---
    const State& getState() const override { return realized(); }
    double getTime() const override { return state().getTime(); }
    double getStepSize() const override { return dt; }
    void setProperty(const std::string& name, double v) override { write(find(name), v); }
    double getProperty(const std::string& name) const override { return read(find(name)); }
    State& updState() override { return stepper->updState(); }
    void setParameter(const plugin::ParamRef& p, double v) override { asmb.compSub->setParam(stepper->updState(), p.getIndex(), v); }
    MassProperties getMassProperties(const std::string& part) const override {
        const int i = asmb.findPart(part);
        if (i < 0) throw UsageError("unknown part '" + part + "'");
        return asmb.getModel().parts[i].mass;
    }
    void setMassProperties(const std::string& part, const MassProperties& m) override {
        stepper->initialize(asmb.changeMass(part, m, state()));
    }

    int find(const std::string& name) const {
        const int i = asmb.props.find(name);
        if (i < 0) throw UsageError("unknown property '" + name + "' (rotorsim props MODEL lists them)");
        return i;
    }
    double read(int i) const {
        const auto& e = asmb.props.at(i);
        const State& s = realized(e.stage);
        if (e.param >= 0) return asmb.compSub->getParams(s)[static_cast<size_t>(e.param)];
        return e.get(s);
    }
    void write(int i, double v) {
        const auto& e = asmb.props.at(i);
        if (!e.ownedBy.empty()) throw UsageError("property '" + e.info.name + "' " + e.ownedBy);
        if (e.param < 0) throw UsageError("property '" + e.info.name + "' is read-only (an output)");
        if (!std::isfinite(v)) throw UsageError("property '" + e.info.name + "' must be finite");
        if (e.isSwitch && v != 0 && v != 1) throw UsageError("switch '" + e.info.name + "' takes 0 (off) or 1 (on)");
        if (v < e.info.min || v > e.info.max)
            throw UsageError("property '" + e.info.name + "' = " + xmlNum(v) + " is outside its range [" + xmlNum(e.info.min) + ", " +
                             xmlNum(e.info.max) + "]" + (e.info.unit.empty() ? "" : " " + e.info.unit));
        State& s = stepper->updState();
        asmb.compSub->setParam(s, e.param, v);
        // a constrained rotor's blades go back on the swashplate at once
        if (asmb.hasConstraints()) {
            asmb.system.realize(s, Stage::Position);
            asmb.system.project(s, 1e-10);
        }
    }
    static std::string xmlNum(double v) {
        char b[32];
        std::snprintf(b, sizeof b, "%g", v);
        return b;
    }

    /// \p fromModel: the globs are the model file's <output> directives (errors name its line).
    void selectChannels(const std::vector<std::string>& globs, bool fromModel) {
        const auto& t = asmb.props;
        std::vector<bool> taken(static_cast<size_t>(t.size()), false);
        if (globs.empty()) {
            for (int i = 0; i < t.size(); ++i)
                if (t.at(i).info.csvDefault) taken[static_cast<size_t>(i)] = true;
        } else {
            for (const auto& g : globs) {
                const auto m = t.match(g);
                const int alias = t.find(g);
                if (m.empty() && alias < 0) {
                    const std::string why = "output channels '" + g + "' match no property (rotorsim props MODEL lists them)";
                    const auto& md = asmb.getModel();
                    if (fromModel) throw ModelError(md.sourceFile, md.settings.sourceLine, "output", why);
                    throw UsageError(why);
                }
                for (int i : m) taken[static_cast<size_t>(i)] = true;
                if (alias >= 0) taken[static_cast<size_t>(alias)] = true;
            }
        }
        for (int i = 0; i < t.size(); ++i) {
            if (!taken[static_cast<size_t>(i)]) continue;
            channels.push_back(i);
            channelNames.push_back(t.at(i).info.name);
            if (t.at(i).stage > channelStage) channelStage = t.at(i).stage;
        }
    }

    std::vector<double> values() const {
        const State& s = realized(channelStage);
        const auto& P = asmb.compSub->getParams(s);
        std::vector<double> v(channels.size());
        for (size_t k = 0; k < v.size(); ++k) {
            const auto& e = asmb.props.at(channels[k]);
            v[k] = e.param >= 0 ? P[static_cast<size_t>(e.param)] : e.get(s);
        }
        return v;
    }

    void record(bool force = false) {
        if (!recorder.isOpen()) return;
        const double t = state().getTime();
        if (!force && t + 0.5 * dt < nextOutput) return;
        recorder.write(values());
        nextOutput = outputInterval > 0 ? nextOutput + outputInterval : t;
        if (outputInterval > 0 && nextOutput < t) nextOutput = t + outputInterval;
    }

    std::string stateVarName(int yi) const {
        const State& s = state();
        const int nq = s.getNQ(), nu = s.getNU();
        if (yi < nq) return yi < int(asmb.qNames.size()) ? asmb.qNames[yi] : "q[" + std::to_string(yi) + "]";
        if (yi < nq + nu) {
            const int ui = yi - nq;
            return ui < int(asmb.uNames.size()) ? asmb.uNames[ui] : "u[" + std::to_string(ui) + "]";
        }
        const int zi = yi - nq - nu;
        const auto& zNames = asmb.compSub->getStateNames();
        return zi < int(zNames.size()) ? zNames[zi] : "z[" + std::to_string(zi) + "]";
    }

    // First non-finite or blown-up entry of y, or -1.
    int findBadState() const {
        const Vector& y = state().getY();
        for (int i = 0; i < y.size(); ++i)
            if (!std::isfinite(y[i])) return i;
        for (int i = 0; i < y.size(); ++i)
            if (std::fabs(y[i]) > kBlowUp) return i;
        return -1;
    }

    [[noreturn]] void diverged(double t, const std::string& extra) {
        recorder.flush(true);
        const int bad = findBadState();
        if (bad >= 0) {
            const double v = state().getY()[bad];
            throw DivergenceError(t, stateVarName(bad), std::string(std::isfinite(v) ? "blew up to " + std::to_string(v) : "became non-finite") + extra);
        }
        throw DivergenceError(t, "(integrator)", "failed" + extra);
    }

    void applyScheduled() {
        const double t = state().getTime();
        while (!scheduled.empty() && scheduled.front().time <= t + 0.5 * dt) {
            const Scheduled w = scheduled.front();
            scheduled.erase(scheduled.begin());
            write(w.property, w.value);
        }
    }

    void doStep() {
        applyScheduled();
        for (auto& c : asmb.components) c->beforeStep(*this);
        const double t = state().getTime();
        try {
            stepper->step(dt);
        } catch (const UsageError&) {
            throw; // a component's write error (the recorder), not a divergence
        } catch (const std::exception&) {
            // the multibody library's multi-line text is no message for a user (docs/reliability.md)
            diverged(t + dt, " (the multibody solver stopped on a non-finite value)");
        }
        ++steps;
        if (findBadState() >= 0) diverged(state().getTime(), "");
        record();
    }

    /// <slow_systems>: one of our own steppers, and a slow step below the slow states' time constants.
    void checkSlowSystems(IntegratorKind kind, const ModelDesc& model) const;
    std::vector<std::string> checkStep() const {
        std::vector<std::string> w = asmb.warnings;
        const State& s = realized();
        for (const auto& c : asmb.components)
            if (const auto* h = dynamic_cast<const components::HubCoupling*>(c.get())) h->checkStep(dt, s, w);
        return w;
    }
    std::vector<std::string> warnings;

    // --- the free root ---
    SimTK::Vec3 p_OC_B{0};   ///< the reference point C from the root's origin (the initial centre of mass)
    bool basePrescribing = false;
    Snapshot initial;

    const MobilizedBody& root() const {
        if (asmb.rootPart < 0) throw UsageError("the model's root part has no free joint (it is fixed to ground or on a slider): it has no flight state");
        return asmb.matter.getMobilizedBody(asmb.parts[static_cast<size_t>(asmb.rootPart)].mobod);
    }
    void findReferencePoint() {
        if (asmb.rootPart < 0) return;
        const State& s = realized(Stage::Position);
        const Transform& X_GB = root().getBodyTransform(s);
        p_OC_B = ~X_GB.R() * (asmb.matter.calcSystemMassCenterLocationInGround(s) - X_GB.p());
    }
    void updatePrescribing() {
        const State& s = state();
        bool on = asmb.rootHold && asmb.rootHold->isHeld(s);
        for (const auto& h : asmb.hubHolds) on = on || (!h.isEmptyHandle() && !h.isDisabled(s));
        stepper->setPrescribing(on || basePrescribing);
    }
    size_t rotorIndex(const std::string& rotor) const {
        for (size_t k = 0; k < asmb.rotors.size(); ++k)
            if (asmb.rotors[k].desc.name == rotor) return k;
        throw UsageError("unknown rotor '" + rotor + "'");
    }
    int zIndex(const std::string& name) const {
        const auto& n = asmb.compSub->getStateNames();
        for (size_t k = 0; k < n.size(); ++k)
            if (n[k] == name) return static_cast<int>(k);
        throw UsageError("no component state '" + name + "' (Simulation::getComponentStateNames lists them)");
    }
    RigidBodyState rigidBodyState() const;
    void moveTo(const FlightState& f);
    RootHoldParams holdParams(const State& s) const {
        const Rotation& R_GB = root().getBodyRotation(s);
        RootHoldParams p;
        p.w_G = root().getBodyAngularVelocity(s);
        p.v_C_B = ~R_GB * root().findStationVelocityInGround(s, p_OC_B);
        p.p_OC_B = p_OC_B;
        return p;
    }
    HoldLoads holdLoads() const;
    void restoreFrom(const Snapshot& snap);

    // --- the host's frame clock (Simulation::advance) ---
    double hostClock = 0; ///< end of the host's last frame [s]
    long hostSteps = -1;  ///< the step count when it was set; another count means resynchronise
};

struct Snapshot::Data {
    State state;
    long steps = 0;
    double nextOutput = 0;
    std::vector<ScheduledWrite> scheduled;
    std::vector<MassProperties> masses; ///< of every part
    std::vector<HostLoads::Entry> hostLoads;
};

} // namespace rotorsim
