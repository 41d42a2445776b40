// An FMI 2.0 co-simulation importer of our own (no importer is packaged for Debian): loads an
// unpacked rotorsim.fmu with dlopen as an importer does, binds every function the standard lists
// for co-simulation, runs 10 s of the default model at 1/60 s communication steps and compares
// every output with the library's own run (host_api's reference file) to 1e-12 relative; checks
// FMU state get/set/serialize, and that a wrong model path is fmi2Error with a logged message.
// Usage: fmu_driver UNPACKED_FMU_DIR REFERENCE.csv
#include "fmi2.h"

#include <dlfcn.h>

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {
int g_failures = 0;
std::string g_lastLog;
void check(bool ok, const std::string& what) {
    std::printf("%s: %s\n", ok ? "PASS" : "FAIL", what.c_str());
    if (!ok) ++g_failures;
}
void logger(fmi2ComponentEnvironment, fmi2String instance, fmi2Status status, fmi2String category, fmi2String message, ...) {
    char buf[2048];
    va_list ap;
    va_start(ap, message);
    std::vsnprintf(buf, sizeof buf, message, ap);
    va_end(ap);
    g_lastLog = buf;
    std::printf("  [fmu log] %s %d %s: %s\n", instance, static_cast<int>(status), category, buf);
}

struct Api {
    void* lib = nullptr;
    std::map<std::string, void*> fn;
    template <class F>
    F get(const char* name) const {
        return reinterpret_cast<F>(fn.at(name));
    }
};

// Every function of the FMI 2.0 standard an FMU for co-simulation exports (sections 2.1 and 4.2).
const char* const kFunctions[] = {
    "fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2SetDebugLogging", "fmi2Instantiate", "fmi2FreeInstance", "fmi2SetupExperiment",
    "fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2Terminate", "fmi2Reset", "fmi2GetReal", "fmi2GetInteger",
    "fmi2GetBoolean", "fmi2GetString", "fmi2SetReal", "fmi2SetInteger", "fmi2SetBoolean", "fmi2SetString", "fmi2GetFMUstate",
    "fmi2SetFMUstate", "fmi2FreeFMUstate", "fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate", "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative", "fmi2SetRealInputDerivatives", "fmi2GetRealOutputDerivatives", "fmi2DoStep", "fmi2CancelStep",
    "fmi2GetStatus", "fmi2GetRealStatus", "fmi2GetIntegerStatus", "fmi2GetBooleanStatus", "fmi2GetStringStatus"};

bool load(const std::string& dir, Api& api) {
    const std::string so = dir + "/binaries/linux64/rotorsim.so";
    api.lib = dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!api.lib) {
        check(false, std::string("dlopen: ") + dlerror());
        return false;
    }
    int missing = 0;
    for (const char* f : kFunctions) {
        api.fn[f] = dlsym(api.lib, f);
        if (!api.fn[f]) {
            std::printf("  missing %s\n", f);
            ++missing;
        }
    }
    check(missing == 0, "the FMU exports all " + std::to_string(sizeof kFunctions / sizeof *kFunctions) + " co-simulation functions");
    return missing == 0;
}

std::string readFile(const std::string& path) {
    std::ifstream f(path);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

/// name -> valueReference of the ScalarVariables, and the guid, from modelDescription.xml.
std::map<std::string, unsigned> variables(const std::string& xml) {
    std::map<std::string, unsigned> v;
    size_t at = 0;
    while ((at = xml.find("<ScalarVariable name=\"", at)) != std::string::npos) {
        at += 22;
        const std::string name = xml.substr(at, xml.find('"', at) - at);
        const size_t r = xml.find("valueReference=\"", at) + 16;
        v[name] = static_cast<unsigned>(std::stoul(xml.substr(r, xml.find('"', r) - r)));
    }
    return v;
}
std::string attribute(const std::string& xml, const std::string& name) {
    const size_t a = xml.find(name + "=\"");
    if (a == std::string::npos) return "";
    const size_t b = a + name.size() + 2;
    return xml.substr(b, xml.find('"', b) - b);
}

std::vector<std::vector<double>> readReference(const std::string& path) {
    std::vector<std::vector<double>> rows;
    std::ifstream f(path);
    std::string line;
    std::getline(f, line); // header
    while (std::getline(f, line)) {
        std::vector<double> r;
        std::stringstream s(line);
        std::string cell;
        while (std::getline(s, cell, ',')) r.push_back(std::stod(cell));
        rows.push_back(r);
    }
    return rows;
}
} // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: fmu_driver UNPACKED_FMU_DIR REFERENCE.csv\n");
        return 2;
    }
    const std::string dir = argv[1];
    const std::string xml = readFile(dir + "/modelDescription.xml");
    check(attribute(xml, "fmiVersion") == "2.0" && xml.find("<CoSimulation") != std::string::npos &&
              attribute(xml, "modelIdentifier") == "rotorsim",
          "modelDescription.xml: FMI 2.0, co-simulation, model identifier rotorsim");
    const auto vars = variables(xml);
    const std::string guid = attribute(xml, "guid");
    Api api;
    if (!load(dir, api)) return 1;
    using Instantiate = fmi2Component (*)(fmi2String, fmi2Type, fmi2String, fmi2String, const fmi2CallbackFunctions*, fmi2Boolean, fmi2Boolean);
    using Setup = fmi2Status (*)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real);
    using Mode = fmi2Status (*)(fmi2Component);
    using GetReal = fmi2Status (*)(fmi2Component, const fmi2ValueReference[], size_t, fmi2Real[]);
    using SetString = fmi2Status (*)(fmi2Component, const fmi2ValueReference[], size_t, const fmi2String[]);
    using DoStep = fmi2Status (*)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
    using GetState = fmi2Status (*)(fmi2Component, fmi2FMUstate*);
    using SetState = fmi2Status (*)(fmi2Component, fmi2FMUstate);
    using StateSize = fmi2Status (*)(fmi2Component, fmi2FMUstate, size_t*);
    using Serialize = fmi2Status (*)(fmi2Component, fmi2FMUstate, fmi2Byte[], size_t);
    using Deserialize = fmi2Status (*)(fmi2Component, const fmi2Byte[], size_t, fmi2FMUstate*);
    using Free = void (*)(fmi2Component);
    const auto instantiate = api.get<Instantiate>("fmi2Instantiate");
    const auto setup = api.get<Setup>("fmi2SetupExperiment");
    const auto enterInit = api.get<Mode>("fmi2EnterInitializationMode");
    const auto exitInit = api.get<Mode>("fmi2ExitInitializationMode");
    const auto terminate = api.get<Mode>("fmi2Terminate");
    const auto getReal = api.get<GetReal>("fmi2GetReal");
    const auto setString = api.get<SetString>("fmi2SetString");
    const auto doStep = api.get<DoStep>("fmi2DoStep");
    const auto getState = api.get<GetState>("fmi2GetFMUstate");
    const auto setState = api.get<SetState>("fmi2SetFMUstate");
    const auto freeState = api.get<GetState>("fmi2FreeFMUstate");
    const auto stateSize = api.get<StateSize>("fmi2SerializedFMUstateSize");
    const auto serialize = api.get<Serialize>("fmi2SerializeFMUstate");
    const auto deserialize = api.get<Deserialize>("fmi2DeSerializeFMUstate");
    const auto freeInstance = api.get<Free>("fmi2FreeInstance");

    fmi2CallbackFunctions cb{logger, nullptr, nullptr, nullptr, nullptr};
    const std::string resources = "file://" + dir + "/resources";
    int bad = 0;
    auto ok = [&](fmi2Status s, const char* what) {
        if (s != fmi2OK) {
            std::printf("  %s returned %d\n", what, static_cast<int>(s));
            ++bad;
        }
    };

    // the 10 s run against the library's reference
    const char* outNames[] = {"x", "y", "z", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r", "rotor_speed"};
    std::vector<fmi2ValueReference> vr;
    for (const char* n : outNames) vr.push_back(vars.at(n));
    const auto ref = readReference(argv[2]);
    fmi2Component c = instantiate("uh60a", fmi2CoSimulation, guid.c_str(), resources.c_str(), &cb, fmi2False, fmi2False);
    check(c != nullptr, "fmi2Instantiate");
    if (!c) return 1;
    ok(setup(c, fmi2False, 0, 0, fmi2True, 10), "fmi2SetupExperiment");
    ok(enterInit(c), "fmi2EnterInitializationMode");
    ok(exitInit(c), "fmi2ExitInitializationMode");
    double worst = 0, t = 0;
    std::vector<double> y(vr.size());
    fmi2FMUstate at5 = nullptr;
    std::vector<double> y6;
    for (int k = 1; k <= 600 && bad == 0; ++k) {
        ok(doStep(c, t, 1.0 / 60, fmi2True), "fmi2DoStep");
        t = k / 60.0;
        ok(getReal(c, vr.data(), vr.size(), y.data()), "fmi2GetReal");
        const auto& r = ref.at(static_cast<size_t>(k - 1));
        for (size_t i = 0; i < y.size(); ++i) worst = std::max(worst, std::fabs(y[i] - r[i + 1]) / std::max(std::fabs(r[i + 1]), 1e-3));
        if (k == 300) ok(getState(c, &at5), "fmi2GetFMUstate");
        if (k == 360) y6 = y;
    }
    check(bad == 0 && ref.size() == 600, "600 fmi2DoStep calls of 1/60 s, every status fmi2OK");
    check(worst <= 1e-12, "every output equals the library's run to 1e-12 relative (worst " + std::to_string(worst) + ")");

    // FMU state: back to 5 s through a serialized copy, and the next second again
    size_t n = 0;
    ok(stateSize(c, at5, &n), "fmi2SerializedFMUstateSize");
    std::vector<fmi2Byte> bytes(n);
    ok(serialize(c, at5, bytes.data(), n), "fmi2SerializeFMUstate");
    fmi2FMUstate back = nullptr;
    ok(deserialize(c, bytes.data(), n, &back), "fmi2DeSerializeFMUstate");
    ok(setState(c, back), "fmi2SetFMUstate");
    t = 5.0;
    for (int k = 301; k <= 360; ++k) {
        ok(doStep(c, t, 1.0 / 60, fmi2True), "fmi2DoStep");
        t = k / 60.0;
    }
    ok(getReal(c, vr.data(), vr.size(), y.data()), "fmi2GetReal");
    check(bad == 0 && y == y6, "a serialized FMU state (" + std::to_string(n) + " bytes) set back at 5 s repeats 5..6 s bit for bit");
    ok(freeState(c, &at5), "fmi2FreeFMUstate");
    ok(freeState(c, &back), "fmi2FreeFMUstate");
    ok(terminate(c), "fmi2Terminate");
    freeInstance(c);

    // a wrong model path
    fmi2Component w = instantiate("wrong", fmi2CoSimulation, guid.c_str(), resources.c_str(), &cb, fmi2False, fmi2False);
    const fmi2ValueReference mf = vars.at("model_file");
    const fmi2String path = "no_such_model.xml";
    ok(setString(w, &mf, 1, &path), "fmi2SetString");
    ok(enterInit(w), "fmi2EnterInitializationMode");
    g_lastLog.clear();
    const fmi2Status st = exitInit(w);
    check(st == fmi2Error && g_lastLog.find("no_such_model.xml") != std::string::npos,
          "a wrong model path: fmi2ExitInitializationMode returns fmi2Error and logs the path");
    check(doStep(w, 0, 1.0 / 60, fmi2True) == fmi2Error, "and fmi2DoStep after it is fmi2Error, not a crash");
    freeInstance(w);
    check(bad == 0, "every fmi2 call's status checked: all fmi2OK where expected");
    dlclose(api.lib);
    std::printf("fmu_driver: %d failure(s)\n", g_failures);
    return g_failures == 0 ? 0 : 1;
}
