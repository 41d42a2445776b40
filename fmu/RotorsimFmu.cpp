// rotorsim as an FMI 2.0 co-simulation FMU (Modelica Association, FMI 2.0, 2014, chapter 4). The
// instance holds the pending parameter and inputs until fmi2ExitInitializationMode loads the model;
// fmi2DoStep is Simulation::advance over the communication step; FMU states are snapshots.
#include "FmuVariables.h"
#include "fmi2.h"

#include "rotorsim/Error.h"
#include "rotorsim/Simulation.h"

#include <cmath>
#include <cstdarg>
#include <cstring>
#include <map>
#include <memory>
#include <optional>
#include <string>

using namespace rotorsim;

namespace {

enum class Phase { Instantiated, Initializing, Stepping, Terminated, Failed };

struct Instance {
    std::string name;
    std::string resources; ///< the FMU's resources directory (a path)
    fmi2CallbackFunctions cb{};
    bool logging = false;
    Phase phase = Phase::Instantiated;
    std::string modelFile = fmu::kDefaultModelFile;
    double startTime = 0;
    std::map<unsigned, double> inputs; ///< set by the importer, applied when the model is loaded
    std::optional<Simulation> sim;
    std::string rotor; ///< the first rotor with blade-element loads ("" if none)
    std::string modelPathUsed;
};

void log(const Instance* in, fmi2Status st, const char* category, const std::string& msg) {
    if (!in || !in->cb.logger) return;
    if (!in->logging && st == fmi2OK) return;
    in->cb.logger(in->cb.componentEnvironment, in->name.c_str(), st, category, "%s", msg.c_str());
}

fmi2Status fail(Instance* in, const std::string& msg) {
    log(in, fmi2Error, "logStatusError", msg);
    return fmi2Error;
}

/// "file:///a/b%20c/resources" -> "/a/b c/resources" (RFC 8089 file URIs; a plain path passes).
std::string uriToPath(const char* uri) {
    std::string s = uri ? uri : "";
    if (s.rfind("file://", 0) == 0) s = s.substr(7);
    else if (s.rfind("file:", 0) == 0) s = s.substr(5);
    if (s.rfind("localhost/", 0) == 0) s = s.substr(9);
    std::string out;
    for (size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '%' && i + 2 < s.size()) {
            out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            out += s[i];
        }
    }
    while (out.size() > 1 && out.back() == '/') out.pop_back();
    return out;
}

const fmu::RealVariable* findReal(unsigned vr) {
    for (const auto& v : fmu::realVariables())
        if (v.vr == vr) return &v;
    return nullptr;
}

Instance* self(fmi2Component c) { return static_cast<Instance*>(c); }

/// Write an input to the running model: an input whose property the model lacks is an error.
void applyInput(Instance& in, const fmu::RealVariable& v, double value) {
    if (!in.sim->hasProperty(v.property))
        throw UsageError("input '" + v.name + "': the model " + in.modelPathUsed + " has no property " + v.property);
    in.sim->setProperty(v.property, value);
}

std::string firstBladeElementRotor(const Simulation& s) {
    for (const auto& r : s.getModel().rotors) {
        try {
            s.getRotorLoads(r.name);
            return r.name;
        } catch (const UsageError&) {
        }
    }
    return "";
}

void loadInstanceModel(Instance& in) {
    std::string path = in.modelFile;
    if (path.empty()) throw UsageError("parameter model_file is empty");
    if (path[0] != '/') path = in.resources + "/models/" + path;
    in.modelPathUsed = path;
    in.sim.emplace(rotorsim::loadModel(path));
    if (in.startTime != 0) in.sim->advanceTo(in.startTime);
    for (const auto& [vr, value] : in.inputs) applyInput(in, *findReal(vr), value);
    in.rotor = firstBladeElementRotor(*in.sim);
    if (!in.sim->hasFreeRoot()) log(&in, fmi2Warning, "logStatusWarning", "the model has no free root: the rigid-body outputs are 0");
}

template <class F>
fmi2Status guarded(Instance* in, F&& f) {
    if (!in) return fmi2Error;
    try {
        return f();
    } catch (const std::exception& e) {
        return fail(in, e.what());
    } catch (...) {
        return fail(in, "unknown error");
    }
}

fmi2Status unsupported(fmi2Component c, const char* fn) {
    return fail(self(c), std::string(fn) + " is not supported by this FMU (see its modelDescription.xml capabilities)");
}

} // namespace

extern "C" {

const char* fmi2GetTypesPlatform(void) { return "default"; }
const char* fmi2GetVersion(void) { return "2.0"; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t, const fmi2String[]) {
    if (!c) return fmi2Error;
    self(c)->logging = on != fmi2False;
    return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type type, fmi2String guid, fmi2String resources,
                              const fmi2CallbackFunctions* functions, fmi2Boolean, fmi2Boolean loggingOn) {
    auto in = std::make_unique<Instance>();
    in->name = instanceName ? instanceName : "rotorsim";
    if (functions) in->cb = *functions;
    in->logging = loggingOn != fmi2False;
    if (type != fmi2CoSimulation) {
        fail(in.get(), "rotorsim.fmu is a co-simulation FMU: fmi2ModelExchange is not supported");
        return nullptr;
    }
    if (!guid || std::strcmp(guid, fmu::kGuid) != 0) {
        fail(in.get(), std::string("GUID mismatch: expected ") + fmu::kGuid);
        return nullptr;
    }
    in->resources = uriToPath(resources);
    return in.release();
}

void fmi2FreeInstance(fmi2Component c) { delete self(c); }

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean, fmi2Real, fmi2Real startTime, fmi2Boolean, fmi2Real) {
    Instance* in = self(c);
    if (!in) return fmi2Error;
    if (in->phase != Phase::Instantiated) return fail(in, "fmi2SetupExperiment: only after fmi2Instantiate");
    in->startTime = startTime;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    Instance* in = self(c);
    if (!in) return fmi2Error;
    if (in->phase != Phase::Instantiated) return fail(in, "fmi2EnterInitializationMode: only once, after fmi2Instantiate");
    in->phase = Phase::Initializing;
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    Instance* in = self(c);
    return guarded(in, [&] {
        if (in->phase != Phase::Initializing) return fail(in, "fmi2ExitInitializationMode: not in initialization mode");
        try {
            loadInstanceModel(*in);
        } catch (...) {
            in->phase = Phase::Failed;
            in->sim.reset();
            throw;
        }
        in->phase = Phase::Stepping;
        log(in, fmi2OK, "logAll", "model " + in->modelPathUsed + " loaded");
        return fmi2OK;
    });
}

fmi2Status fmi2Terminate(fmi2Component c) {
    Instance* in = self(c);
    if (!in) return fmi2Error;
    if (in->sim) in->sim->flush();
    in->phase = Phase::Terminated;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c) {
    Instance* in = self(c);
    if (!in) return fmi2Error;
    in->sim.reset();
    in->inputs.clear();
    in->modelFile = fmu::kDefaultModelFile;
    in->startTime = 0;
    in->phase = Phase::Instantiated;
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real value[]) {
    Instance* in = self(c);
    return guarded(in, [&] {
        for (size_t i = 0; i < n; ++i) {
            const fmu::RealVariable* v = findReal(vr[i]);
            if (!v) return fail(in, "fmi2GetReal: unknown value reference " + std::to_string(vr[i]));
            if (v->causality == fmu::Causality::Input) {
                if (in->sim && in->sim->hasProperty(v->property)) value[i] = in->sim->getProperty(v->property);
                else value[i] = in->inputs.count(v->vr) ? in->inputs.at(v->vr) : 0.0;
            } else {
                if (!in->sim) return fail(in, "fmi2GetReal: output '" + v->name + "' before fmi2ExitInitializationMode");
                value[i] = v->read(*in->sim, in->rotor);
            }
        }
        return fmi2OK;
    });
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real value[]) {
    Instance* in = self(c);
    return guarded(in, [&] {
        for (size_t i = 0; i < n; ++i) {
            const fmu::RealVariable* v = findReal(vr[i]);
            if (!v || v->causality != fmu::Causality::Input) return fail(in, "fmi2SetReal: value reference " + std::to_string(vr[i]) + " is not an input");
            if (in->sim) applyInput(*in, *v, value[i]);
            in->inputs[v->vr] = value[i];
        }
        return fmi2OK;
    });
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String value[]) {
    Instance* in = self(c);
    if (!in) return fmi2Error;
    for (size_t i = 0; i < n; ++i) {
        if (vr[i] != fmu::kModelFileVr) return fail(in, "fmi2GetString: unknown value reference " + std::to_string(vr[i]));
        value[i] = in->modelFile.c_str();
    }
    return fmi2OK;
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String value[]) {
    Instance* in = self(c);
    if (!in) return fmi2Error;
    for (size_t i = 0; i < n; ++i) {
        if (vr[i] != fmu::kModelFileVr) return fail(in, "fmi2SetString: unknown value reference " + std::to_string(vr[i]));
        if (in->phase != Phase::Instantiated && in->phase != Phase::Initializing)
            return fail(in, "fmi2SetString: model_file is a fixed parameter, set before fmi2ExitInitializationMode");
        in->modelFile = value[i] ? value[i] : "";
    }
    return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference[], size_t n, fmi2Integer[]) {
    return n == 0 ? fmi2OK : fail(self(c), "fmi2GetInteger: the FMU has no integer variables");
}
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference[], size_t n, fmi2Boolean[]) {
    return n == 0 ? fmi2OK : fail(self(c), "fmi2GetBoolean: the FMU has no boolean variables");
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference[], size_t n, const fmi2Integer[]) {
    return n == 0 ? fmi2OK : fail(self(c), "fmi2SetInteger: the FMU has no integer variables");
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference[], size_t n, const fmi2Boolean[]) {
    return n == 0 ? fmi2OK : fail(self(c), "fmi2SetBoolean: the FMU has no boolean variables");
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* state) {
    Instance* in = self(c);
    return guarded(in, [&] {
        if (!in->sim || !state) return fail(in, "fmi2GetFMUstate: no running model");
        auto* snap = static_cast<Snapshot*>(*state);
        if (snap) *snap = in->sim->snapshot();
        else *state = new Snapshot(in->sim->snapshot());
        return fmi2OK;
    });
}
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state) {
    Instance* in = self(c);
    return guarded(in, [&] {
        if (!in->sim || !state) return fail(in, "fmi2SetFMUstate: no running model or no state");
        in->sim->restore(*static_cast<const Snapshot*>(state));
        return fmi2OK;
    });
}
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* state) {
    if (!c) return fmi2Error;
    if (state) {
        delete static_cast<Snapshot*>(*state);
        *state = nullptr;
    }
    return fmi2OK;
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate state, size_t* size) {
    Instance* in = self(c);
    return guarded(in, [&] {
        if (!in->sim || !state || !size) return fail(in, "fmi2SerializedFMUstateSize: no running model or no state");
        *size = in->sim->serializeSnapshot(*static_cast<const Snapshot*>(state)).size();
        return fmi2OK;
    });
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate state, fmi2Byte bytes[], size_t size) {
    Instance* in = self(c);
    return guarded(in, [&] {
        if (!in->sim || !state || !bytes) return fail(in, "fmi2SerializeFMUstate: no running model or no state");
        const std::vector<char> b = in->sim->serializeSnapshot(*static_cast<const Snapshot*>(state));
        if (b.size() != size) return fail(in, "fmi2SerializeFMUstate: size " + std::to_string(size) + ", the state needs " + std::to_string(b.size()));
        std::memcpy(bytes, b.data(), b.size());
        return fmi2OK;
    });
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte bytes[], size_t size, fmi2FMUstate* state) {
    Instance* in = self(c);
    return guarded(in, [&] {
        if (!in->sim || !bytes || !state) return fail(in, "fmi2DeSerializeFMUstate: no running model");
        Snapshot s = in->sim->deserializeSnapshot(std::vector<char>(bytes, bytes + size));
        if (*state) *static_cast<Snapshot*>(*state) = std::move(s);
        else *state = new Snapshot(std::move(s));
        return fmi2OK;
    });
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference[], size_t, const fmi2ValueReference[], size_t,
                                        const fmi2Real[], fmi2Real[]) {
    return unsupported(c, "fmi2GetDirectionalDerivative");
}
fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t, const fmi2Integer[], const fmi2Real[]) {
    return unsupported(c, "fmi2SetRealInputDerivatives");
}
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t, const fmi2Integer[], fmi2Real[]) {
    return unsupported(c, "fmi2GetRealOutputDerivatives");
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean) {
    Instance* in = self(c);
    return guarded(in, [&] {
        if (in->phase != Phase::Stepping || !in->sim) return fail(in, "fmi2DoStep: not initialized (or the model failed to load)");
        const double now = in->sim->getTime();
        if (std::fabs(t - now) > 0.5 * in->sim->getStepSize())
            return fail(in, "fmi2DoStep: communication point " + std::to_string(t) + " s is not the FMU's time " + std::to_string(now) + " s");
        try {
            in->sim->advance(h);
        } catch (const DivergenceError&) {
            in->phase = Phase::Failed;
            throw;
        }
        return fmi2OK;
    });
}
fmi2Status fmi2CancelStep(fmi2Component c) { return unsupported(c, "fmi2CancelStep (fmi2DoStep never returns fmi2Pending)"); }

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind, fmi2Status*) { return unsupported(c, "fmi2GetStatus"); }
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind k, fmi2Real* value) {
    Instance* in = self(c);
    if (!in) return fmi2Error;
    if (k != fmi2LastSuccessfulTime || !value || !in->sim) return unsupported(c, "fmi2GetRealStatus (only fmi2LastSuccessfulTime)");
    *value = in->sim->getTime();
    return fmi2OK;
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind, fmi2Integer*) { return unsupported(c, "fmi2GetIntegerStatus"); }
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind k, fmi2Boolean* value) {
    Instance* in = self(c);
    if (!in) return fmi2Error;
    if (k != fmi2Terminated || !value) return unsupported(c, "fmi2GetBooleanStatus (only fmi2Terminated)");
    *value = in->phase == Phase::Terminated ? fmi2True : fmi2False;
    return fmi2OK;
}
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind, fmi2String*) { return unsupported(c, "fmi2GetStringStatus"); }

} // extern "C"
