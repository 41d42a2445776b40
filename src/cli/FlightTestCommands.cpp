// rotorsim fly MODEL SCRIPT --out DIR and rotorsim freqresp RUN.csv --input P --output P --out DIR
// (docs/scripts.md). Public API only; the plots are scripts/plot_run.py and scripts/plot_bode.py.
#include "cli/FlightTestCommands.h"

#include "rotorsim/Error.h"
#include "rotorsim/FrequencyResponse.h"
#include "rotorsim/Script.h"
#include "rotorsim/Trim.h"
#include "rotorsim/Simulation.h"
#include "rotorsim/plugin/Plugin.h"
#include "rotorsim/plugin/Xml.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace cli {

namespace fs = std::filesystem;
using nlohmann::json;
using rotorsim::UsageError;

namespace {

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

std::string prepareDir(const std::string& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (!fs::is_directory(dir)) throw UsageError("--out " + dir + ": cannot create the directory");
    return dir;
}

void writeFile(const fs::path& p, const std::string& text) {
    std::ofstream f(p);
    f << text;
    if (!f) throw UsageError(p.string() + ": cannot write");
}

json criterionJson(const rotorsim::CriterionResult& r) {
    const auto& c = r.criterion;
    return {{"name", c.name}, {"property", c.property}, {"line", c.line},
            {"bound", {{"min", number(c.min)}, {"max", number(c.max)}, {"from_s", c.from}, {"to_s", number(c.to)}, {"relative", c.relative}}},
            {"measured", {{"min", number(r.measuredMin)}, {"max", number(r.measuredMax)}, {"samples", r.samples}}},
            {"extreme", number(r.extreme)}, {"passed", r.passed}};
}

json resultJson(const rotorsim::ScriptDesc& s, const std::string& model, const rotorsim::ScriptResult& r, const std::string& csv) {
    json j = {{"script", s.name}, {"script_file", s.sourceFile}, {"model", model}, {"csv", csv}, {"end_s", r.endTime},
              {"passed", r.passed}, {"criteria", json::array()}, {"events", json::array()}, {"pilot", json::array()},
              {"warnings", r.warnings}, {"columns", r.columns}};
    for (const auto& c : r.criteria) j["criteria"].push_back(criterionJson(c));
    for (const auto& e : r.events) j["events"].push_back({{"name", e.name}, {"time_s", e.time}, {"line", e.line}});
    for (const auto& p : r.pilot)
        j["pilot"].push_back({{"attitude", p.attitude}, {"control", p.control}, {"max_deviation", p.maxDeviation},
                              {"mean_activity", p.meanActivity}, {"last_activity", p.lastActivity}});
    return j;
}

std::string boundText(const rotorsim::CriterionDesc& c) {
    const std::string x = c.relative ? "change" : "value";
    std::string s = (std::isfinite(c.min) ? rotorsim::xml::fmtNum(c.min) + " <= " : "") + x;
    if (std::isfinite(c.max)) s += " <= " + rotorsim::xml::fmtNum(c.max);
    return s + " over " + rotorsim::xml::fmtNum(c.from) + ".." + (std::isfinite(c.to) ? rotorsim::xml::fmtNum(c.to) : "end") + " s";
}

void printReport(const rotorsim::ScriptDesc& s, const std::string& model, const rotorsim::ScriptResult& r, const std::string& dir) {
    std::printf("script %s on %s: %.6g s flown; %zu columns in %s/run.csv\n", s.name.c_str(), model.c_str(), r.endTime, r.columns.size(), dir.c_str());
    for (const auto& e : r.events) std::printf("  event at %8.3f s: %s (line %d)\n", e.time, e.name.c_str(), e.line);
    for (const auto& p : r.pilot)
        std::printf("  pilot: %s by %s: max deviation %.4g, mean activity %.2f, at the end %.2f\n", p.attitude.c_str(), p.control.c_str(),
                    p.maxDeviation, p.meanActivity, p.lastActivity);
    for (const auto& w : r.warnings) std::printf("  warning: %s\n", w.c_str());
    int failed = 0;
    for (const auto& c : r.criteria) {
        failed += !c.passed;
        std::printf("  %-4s %-28s %-44s measured %.6g .. %.6g\n", c.passed ? "PASS" : "FAIL", c.criterion.name.c_str(),
                    boundText(c.criterion).c_str(), c.measuredMin, c.measuredMax);
    }
    std::printf("criteria: %d of %zu failed: %s\n", failed, r.criteria.size(), r.passed ? "PASS" : "FAIL");
}

} // namespace

std::string plotScriptsDir() {
    if (const char* e = std::getenv("ROTORSIM_SCRIPTS")) return e;
    return ROTORSIM_SCRIPTS_DIR;
}

bool runPlot(const std::string& script, const std::vector<std::string>& args) {
    std::string cmd = "/usr/bin/python3 '" + plotScriptsDir() + "/" + script + "'";
    for (const auto& a : args) cmd += " '" + a + "'";
    return std::system(cmd.c_str()) == 0;
}

CLI::App* addFlyCommand(CLI::App& app, FlyArgs& a) {
    auto* c = app.add_subcommand("fly", "fly a manoeuvre script (docs/scripts.md): writes DIR/run.csv and DIR/criteria.json; "
                                        "exit 7 when a criterion fails, 4 when the trim it starts from does not exist, 3 when it diverges");
    c->add_option("model", a.model, "model file (XML)")->required();
    c->add_option("script", a.script, "script file (XML)")->required();
    c->add_option("--out", a.out, "output directory")->required();
    c->add_option("--plugin", a.plugins, "load an extension library before the model (repeatable)");
    c->add_flag("--json", a.json, "print the criteria report as JSON (what DIR/criteria.json holds)");
    return c;
}

FlyOutcome flyScript(const rotorsim::ModelDesc& fileModel, const rotorsim::ScriptDesc& script, const std::string& dir,
                     const std::function<void(rotorsim::Simulation&)>& setup, std::function<void(double, double)> progress) {
    // a script that starts from a trim flies the model airborne (rotorsim/Trim.h makeAirborne)
    const rotorsim::ModelDesc model = script.trim ? rotorsim::makeAirborne(fileModel) : fileModel;
    prepareDir(dir);
    rotorsim::Simulation sim(model, rotorsim::scriptSimulationOptions(script));
    for (const auto& w : sim.getWarnings()) std::cerr << "rotorsim: warning: " << w << "\n";
    if (setup) setup(sim);
    rotorsim::ScriptOptions opts;
    opts.csvPath = (fs::path(dir) / "run.csv").string();
    opts.trim = rotorsim::scriptTrimFunction();
    opts.progress = std::move(progress);
    FlyOutcome o;
    o.result = rotorsim::runScript(sim, script, opts);
    o.report = resultJson(script, model.name, o.result, opts.csvPath);
    writeFile(fs::path(dir) / "criteria.json", o.report.dump(1) + "\n");
    return o;
}

int cmdFly(const FlyArgs& a) {
    for (const auto& p : a.plugins) rotorsim::plugin::loadPlugin(p);
    const rotorsim::ScriptDesc script = rotorsim::loadScript(a.script);
    const rotorsim::ModelDesc model = rotorsim::loadModel(a.model);
    const std::string dir = a.out;
    std::function<void(double, double)> progress;
    if (!a.json && isatty(2)) // a terminal: how far, and the time left at the rate so far
        progress = [w0 = std::chrono::steady_clock::now()](double t, double duration) mutable {
            if (t == 0) w0 = std::chrono::steady_clock::now(); // the run starts after the trim
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
            std::fprintf(stderr, "\rfly: %6.1f of %g s, about %.0f s left   ", t, duration, t > 0 ? (duration - t) * wall / t : 0.0);
            if (t + 1.0 > duration) std::fprintf(stderr, "\n");
        };
    FlyOutcome o;
    try {
        o = flyScript(model, script, dir, {}, progress);
    } catch (const rotorsim::NoTrimError& e) {
        std::cerr << "rotorsim: " << a.script << ": " << e.what() << "\n";
        return 4;
    } catch (const rotorsim::DivergenceError& e) {
        std::cerr << "rotorsim: " << e.what() << "; output so far kept in " << (fs::path(dir) / "run.csv").string() << "\n";
        return 3;
    }
    if (!runPlot("plot_run.py", {dir})) // DIR/run.png: the recorded properties and the criteria's bounds
        std::cerr << "rotorsim: warning: " << dir << "/run.png not written (plot_run.py failed: needs /usr/bin/python3 with matplotlib)\n";
    if (a.json) std::cout << o.report.dump() << "\n";
    else printReport(script, o.report["model"].get<std::string>(), o.result, dir);
    return o.result.passed ? 0 : 7;
}

} // namespace cli
