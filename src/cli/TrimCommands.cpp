// rotorsim trim, trim-sweep and linearize. Progress on stderr only when it is a terminal and the
// output is not JSON.
#include "cli/TrimCommands.h"

#include "cli/FlightTestCommands.h"

#include "rotorsim/Error.h"
#include "rotorsim/Math.h"
#include "rotorsim/Simulation.h"
#include "rotorsim/Trim.h"
#include "rotorsim/plugin/Plugin.h"

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace cli {

namespace {

using rotorsim::UsageError;

void addCondition(CLI::App* c, TrimArgs& a) {
    c->add_option("model", a.model, "model file (XML)")->required();
    c->add_option("--plugin", a.plugins, "load an extension library before the model (repeatable)");
    auto* climb = c->add_option("--climb-fpm", a.climbFpm, "rate of climb [ft/min] (descent negative)");
    auto* gamma = c->add_option("--gamma-deg", a.gammaDeg, "flight-path angle [deg] (climb positive)");
    climb->excludes(gamma);
    c->add_option("--turn-rate-dps", a.turnRateDps, "steady coordinated turn [deg/s], right positive");
    c->add_option("--sideslip-deg", a.sideslipDeg, "sideslip [deg] (wind from the right positive)");
    c->add_option("--altitude-m", a.altitudeM, "ISA altitude [m] (default: the model's <atmosphere> altitude)");
    c->add_option("--isa-dev-c", a.isaDevC, "temperature offset from ISA [deg C] (default: the model's <atmosphere> offset)");
    c->add_flag("--json", a.json, "print one JSON object");
}

bool showProgress(const TrimArgs& a) { return !a.json && isatty(2); }

/// Whether the subcommand has option \p opt and it was given (trim-sweep has no --speed-kt).
bool given(const CLI::App& sc, const char* opt) {
    const CLI::Option* o = sc.get_option_no_throw(opt);
    return o && o->count() > 0;
}

rotorsim::TrimCondition condition(const CLI::App& sc, const TrimArgs& a, double speedKt, const rotorsim::Simulation& sim) {
    rotorsim::TrimRequest q;
    q.speedKt = speedKt;
    q.climbFpm = a.climbFpm;
    if (given(sc, "--gamma-deg")) {
        q.gammaDeg = a.gammaDeg;
        if (!std::isfinite(a.gammaDeg)) throw UsageError("--gamma-deg must be a flight-path angle within +-60 deg, got " + std::to_string(a.gammaDeg));
    }
    q.turnRateDps = a.turnRateDps;
    q.sideslipDeg = a.sideslipDeg;
    q.altitudeM = a.altitudeM;
    q.isaDevC = a.isaDevC;
    checkTrimRequest(q, [](const char* name) { return "--" + std::string(name); }, false);
    rotorsim::TrimCondition c = rotorsim::trimCondition(q);
    // without the options, the model's own air (its <atmosphere> altitude and temperature offset)
    if (!given(sc, "--altitude-m") && sim.hasProperty("atmosphere/altitude_m")) c.altitude = sim.getProperty("atmosphere/altitude_m");
    if (!given(sc, "--isa-dev-c") && sim.hasProperty("atmosphere/temperature_offset_K"))
        c.isaDeviation = sim.getProperty("atmosphere/temperature_offset_K");
    return c;
}

rotorsim::ModelDesc airborneModel(const TrimArgs& a) {
    for (const auto& p : a.plugins) rotorsim::plugin::loadPlugin(p);
    return rotorsim::makeAirborne(rotorsim::loadModel(a.model));
}

void printTrim(const rotorsim::TrimResult& r, bool json) {
    if (json) {
        std::cout << trimJson(r).dump(2) << "\n";
        return;
    }
    const auto j = trimJson(r); // items() refers to j: it must outlive the loop
    for (const auto& [k, v] : j.items()) std::cout << k << " = " << (v.is_string() ? v.get<std::string>() : v.dump()) << "\n";
}

rotorsim::TrimOptions trimOptions(bool progress) {
    rotorsim::TrimOptions o;
    if (progress) o.progress = [](int it, double res) { std::fprintf(stderr, "\rtrim: iteration %d, residual %.3g x tolerance   ", it, res); };
    return o;
}

std::vector<double> parseSpeeds(const std::string& s) {
    double a = 0, b = 0, c = 0;
    char x = 0, y = 0, rest = 0;
    if (std::sscanf(s.c_str(), "%lf%c%lf%c%lf%c", &a, &x, &b, &y, &c, &rest) != 5 || x != ':' || y != ':' || !(b > 0) || c < a || a < 0 || c >= 400)
        throw UsageError("--speeds '" + s + "': expected START:STEP:STOP in knots (0 <= START <= STOP < 400, STEP > 0)");
    std::vector<double> v;
    for (int k = 0; a + k * b <= c + 1e-9; ++k) v.push_back(a + k * b);
    return v;
}


} // namespace

void checkTrimRequest(const rotorsim::TrimRequest& q, const std::function<std::string(const char*)>& name, bool modelAltitude) {
    auto check = [&](const char* opt, double v, bool ok, const char* what) {
        if (!ok) throw UsageError(name(opt) + " must be " + what + ", got " + numText(v));
    };
    check("speed-kt", q.speedKt, std::isfinite(q.speedKt) && q.speedKt >= 0 && q.speedKt < 400, "an airspeed in knots in [0, 400)");
    check("gamma-deg", q.gammaDeg, std::isnan(q.gammaDeg) ? std::isfinite(q.climbFpm) : std::fabs(q.gammaDeg) < 60, "a flight-path angle within +-60 deg");
    check("turn-rate-dps", q.turnRateDps, std::fabs(q.turnRateDps) <= 30, "a turn rate within +-30 deg/s");
    check("sideslip-deg", q.sideslipDeg, std::fabs(q.sideslipDeg) < 60, "a sideslip within +-60 deg");
    check("altitude-m", q.altitudeM, (modelAltitude && std::isnan(q.altitudeM)) || (q.altitudeM >= -1000 && q.altitudeM <= 20000),
          "an altitude in [-1000, 20000] m");
    check("isa-dev-c", q.isaDevC, std::fabs(q.isaDevC) <= 100, "a temperature offset within +-100 deg C");
    check("climb-fpm", q.climbFpm, std::isnan(q.climbFpm) ? std::isfinite(q.gammaDeg) : std::isfinite(q.climbFpm), "finite");
}

nlohmann::ordered_json trimJson(const rotorsim::TrimResult& r) {
    nlohmann::ordered_json j;
    j["converged"] = r.converged;
    j["iterations"] = r.iterations;
    j["residual"] = std::max(r.residualAccel / rotorsim::kStandardGravity, r.residualAngular);
    for (const auto& kv : r.values) j[kv.first] = kv.second;
    j["evaluations"] = r.evaluations;
    if (!r.converged) j["limit"] = r.limit;
    return j;
}

nlohmann::ordered_json linearizeJson(double speedKt, const rotorsim::Linearization& lin, const rotorsim::LinearizeOptions& lo,
                                     const rotorsim::TrimResult& r) {
    nlohmann::ordered_json j;
    j["speed_kt"] = speedKt;
    j["states"] = lin.states;
    j["controls"] = lin.controls;
    j["A"] = lin.A;
    j["B"] = lin.B;
    j["eigenvalues"] = nlohmann::json::array();
    for (const auto& e : lin.eigenvalues) j["eigenvalues"].push_back({e[0], e[1]});
    j["modes"] = nlohmann::json::array();
    for (const auto& m : lin.modes)
        j["modes"].push_back({{"name", m.name}, {"eigenvalue", {m.re, m.im}}, {"frequency_rad_s", m.frequency}, {"damping", m.damping}, {"shape", m.shape}});
    j["state_steps"] = lin.stateSteps;
    j["control_steps"] = lin.controlSteps;
    if (lo.checkSteps) j["step_check"] = lin.stepCheck;
    j["control_properties"] = lin.controlProperties;
    if (!lin.gearing.empty()) j["gearing"] = lin.gearing;
    if (lo.fullOrder)
        j["full_order"] = {{"period_s", lin.full.period}, {"steps", lin.full.steps}, {"Phi", lin.full.Phi}, {"Gamma", lin.full.Gamma}, {"C", lin.full.C}};
    j["trim"] = trimJson(r);
    j["wall_s"] = lin.wallSeconds;
    return j;
}

CLI::App* addTrimCommand(CLI::App& app, TrimArgs& a) {
    auto* c = app.add_subcommand("trim", "trim the free aircraft: controls, attitude, power and flapping (exit 4: no trim)");
    addCondition(c, a);
    c->add_option("--speed-kt", a.speedKt, "true airspeed [kt] (default 0: hover)");
    return c;
}

CLI::App* addTrimSweepCommand(CLI::App& app, TrimArgs& a) {
    auto* c = app.add_subcommand("trim-sweep", "trims across speed: writes DIR/trim.csv and DIR/trim.png");
    addCondition(c, a);
    c->add_option("--speeds", a.speeds, "START:STEP:STOP [kt], e.g. 0:10:140")->required();
    c->add_option("--out", a.out, "output directory")->required();
    return c;
}

CLI::App* addLinearizeCommand(CLI::App& app, TrimArgs& a) {
    auto* c = app.add_subcommand("linearize", "8-state linear model (A, B, eigenvalues, modes) about a trim");
    addCondition(c, a);
    c->add_option("--speed-kt", a.speedKt, "true airspeed [kt] (default 0: hover)");
    c->add_flag("--no-step-check", a.noCheck, "skip the second pass with half steps");
    c->add_flag("--full-order", a.fullOrder, "also the full-order model (all states, once per revolution: Phi, Gamma, C)");
    return c;
}

int cmdTrim(const CLI::App& sc, const TrimArgs& a) {
    rotorsim::Simulation sim(airborneModel(a));
    rotorsim::Trimmer t(sim, trimOptions(showProgress(a)));
    const rotorsim::TrimResult r = t.trim(condition(sc, a, a.speedKt, sim));
    if (showProgress(a)) std::fprintf(stderr, "\n");
    printTrim(r, a.json);
    if (!r.converged) std::cerr << "rotorsim: no trim: " << r.limit << "\n";
    return r.converged ? 0 : 4;
}

int cmdTrimSweep(const CLI::App& sc, const TrimArgs& a) {
    const auto speeds = parseSpeeds(a.speeds);
    rotorsim::Simulation sim(airborneModel(a));
    rotorsim::Trimmer t(sim);
    std::filesystem::create_directories(a.out);
    const std::string csv = a.out + "/trim.csv";
    std::ofstream f(csv);
    if (!f) throw UsageError("cannot write " + csv);
    const auto w0 = std::chrono::steady_clock::now();
    int failed = 0;
    bool header = false;
    for (size_t k = 0; k < speeds.size(); ++k) {
        const rotorsim::TrimResult r = t.trim(condition(sc, a, speeds[k], sim));
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
        if (showProgress(a))
            std::fprintf(stderr, "trim-sweep: %g kt (%zu of %zu) %s, %.0f s, about %.0f s left\n", speeds[k], k + 1, speeds.size(),
                         r.converged ? "trimmed" : "no trim", el, el / double(k + 1) * double(speeds.size() - k - 1));
        const auto j = trimJson(r);
        if (!header) {
            f << "speed_kt";
            for (const auto& [key, v] : j.items())
                if (!v.is_string()) f << "," << key;
            f << "\n";
            header = true;
        }
        if (!r.converged) {
            std::cerr << "rotorsim: no trim at " << speeds[k] << " kt: " << r.limit << "\n";
            ++failed;
            break; // beyond power or travel: faster points are beyond it too
        }
        f << speeds[k];
        for (const auto& [key, v] : j.items())
            if (!v.is_string()) f << "," << (v.is_boolean() ? (v.get<bool>() ? "1" : "0") : v.dump());
        f << "\n";
    }
    f.close();
    if (!runPlot("plot_trim.py", {csv, a.out + "/trim.png", std::filesystem::path(a.model).filename().string()}))
        throw UsageError("plotting " + a.out + "/trim.png failed: plot_trim.py needs /usr/bin/python3 with matplotlib");
    if (!a.json) std::cout << "wrote " << csv << " and " << a.out << "/trim.png\n";
    return failed ? 4 : 0;
}

int cmdLinearize(const CLI::App& sc, const TrimArgs& a) {
    rotorsim::Simulation sim(airborneModel(a));
    rotorsim::Trimmer t(sim, trimOptions(showProgress(a)));
    const rotorsim::TrimResult r = t.trim(condition(sc, a, a.speedKt, sim));
    if (!r.converged) {
        std::cerr << "rotorsim: no trim: " << r.limit << "\n";
        return 4;
    }
    rotorsim::LinearizeOptions lo;
    lo.checkSteps = !a.noCheck;
    lo.fullOrder = a.fullOrder;
    if (showProgress(a)) lo.progress = [](int d, int n) { std::fprintf(stderr, "\rlinearize: %d of %d evaluations   ", d, n); };
    const rotorsim::Linearization lin = rotorsim::linearize(t, lo);
    if (showProgress(a)) std::fprintf(stderr, "\n");
    const nlohmann::ordered_json j = linearizeJson(a.speedKt, lin, lo, r);
    if (a.json) {
        std::cout << j.dump(2) << "\n";
        return 0;
    }
    for (size_t k = 0; k < lin.modes.size(); ++k)
        std::printf("%-40s %10.4f %+10.4fi  (%.3f rad/s, zeta %.3f)\n", lin.modes[k].name.c_str(), lin.modes[k].re, lin.modes[k].im,
                    lin.modes[k].frequency, lin.modes[k].damping);
    if (lo.checkSteps) std::printf("step check: columns change by at most %.2f %% with half steps\n", 100 * lin.stepCheck);
    if (lo.fullOrder) std::printf("full-order model: %zu states sampled every %.4f s (--json prints Phi, Gamma, C)\n", lin.full.Phi.size(), lin.full.period);
    return 0;
}

} // namespace cli
