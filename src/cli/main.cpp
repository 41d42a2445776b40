// rotorsim command line. Uses only the public API (and the extension API's plugin loader).
#include <chrono>
#include <unistd.h>
#include "cli/BatchCommands.h"
#include "cli/FlightTestCommands.h"
#include "cli/RealTimeRun.h"
#include "cli/TrimCommands.h"
#include "rotorsim/Error.h"
#include "rotorsim/Math.h"
#include "rotorsim/Model.h"
#include "rotorsim/RotorTest.h"
#include "rotorsim/Scenario.h"
#include "rotorsim/Simulation.h"
#include "rotorsim/plugin/Plugin.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace {

using rotorsim::UsageError;

std::string fmtSeconds(const char* format, double a, double b) {
    char buf[200];
    std::snprintf(buf, sizeof buf, format, a, b);
    return buf;
}

std::vector<double> parseNumbers(const std::string& s, const std::string& context) {
    std::vector<double> v;
    std::stringstream cs(s);
    std::string c;
    while (std::getline(cs, c, ',')) {
        char* end = nullptr;
        const double x = std::strtod(c.c_str(), &end);
        if (c.empty() || *end || !std::isfinite(x)) throw UsageError(context + ": '" + c + "' is not a finite number");
        v.push_back(x);
    }
    if (v.empty()) throw UsageError(context + ": a number is missing");
    return v;
}

// "T:PART:MASS[:CX,CY,CZ[:IXX,IYY,IZZ[,IXY,IXZ,IYZ]]]" in SI units
rotorsim::MassChange parseMassChange(const std::string& text) {
    std::vector<std::string> f;
    std::stringstream ss(text);
    std::string tok;
    while (std::getline(ss, tok, ':')) f.push_back(tok);
    const std::string ctx = "--mass-change '" + text + "'";
    if (f.size() < 3 || f.size() > 5) throw UsageError(ctx + ": expected T:PART:MASS[:CX,CY,CZ[:IXX,IYY,IZZ]]");
    rotorsim::MassChange m;
    m.time = parseNumbers(f[0], ctx).at(0);
    m.part = f[1];
    m.mass.mass = parseNumbers(f[2], ctx).at(0);
    if (m.time < 0) throw UsageError(ctx + ": the time must be >= 0");
    if (m.mass.mass < 0) throw UsageError(ctx + ": the mass must be >= 0");
    if (f.size() > 3) {
        auto c = parseNumbers(f[3], ctx);
        if (c.size() != 3) throw UsageError("--mass-change: centre of mass needs 3 numbers");
        m.mass.com = {c[0], c[1], c[2]};
    }
    if (f.size() > 4) {
        auto i = parseNumbers(f[4], ctx);
        if (i.size() != 3 && i.size() != 6) throw UsageError("--mass-change: inertia needs 3 or 6 numbers");
        m.mass.Ixx = i[0]; m.mass.Iyy = i[1]; m.mass.Izz = i[2];
        if (i.size() == 6) { m.mass.Ixy = i[3]; m.mass.Ixz = i[4]; m.mass.Iyz = i[5]; }
        if (m.mass.Ixx < 0 || m.mass.Iyy < 0 || m.mass.Izz < 0) throw UsageError(ctx + ": moments of inertia must be >= 0");
    }
    return m;
}

/// --set PROP=VALUE[@TIME]
struct PropertyWrite {
    std::string name;
    double value = 0, time = 0;
    bool timed = false;
};
PropertyWrite parseSet(const std::string& text) {
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0) throw UsageError("--set '" + text + "': expected PROPERTY=VALUE or PROPERTY=VALUE@TIME");
    PropertyWrite w;
    w.name = text.substr(0, eq);
    std::string rest = text.substr(eq + 1);
    const auto at = rest.find('@');
    if (at != std::string::npos) {
        w.timed = true;
        w.time = parseNumbers(rest.substr(at + 1), "--set '" + text + "' time").at(0);
        rest = rest.substr(0, at);
    }
    w.value = parseNumbers(rest, "--set '" + text + "' value").at(0);
    return w;
}

/// Options shared by the subcommands that load a model.
struct Common {
    std::string model, out, integrator;
    double duration = -1, dt = 0, outInterval = -1, warmup = 0.05;
    std::vector<std::string> massChanges, sets, channels, plugins;
    bool json = false;
};

void addModelOptions(CLI::App* c, Common& o) {
    c->add_option("model", o.model, "model file (XML)")->required();
    c->add_option("--plugin", o.plugins, "load an extension library before the model (repeatable)");
}

void addRunOptions(CLI::App* c, Common& o) {
    c->add_option("--dt", o.dt, "fixed step [s] (default: the model's, else 0.001)");
    c->add_option("--integrator", o.integrator, "rk4, kutta3, rk3x, heun2, ros2, rk3, see2 (semi-explicit Euler 2) or rkmerson");
    c->add_option("--output-interval", o.outInterval, "CSV row spacing [s] (default: the model's, 0 = every step)");
    c->add_option("--set", o.sets, "write a property: PROP=VALUE (at the start) or PROP=VALUE@TIME; repeatable");
    c->add_option("--channels", o.channels, "CSV columns: property globs, e.g. 'fuselage/*,rotor/main/*' (repeatable)");
}

rotorsim::ModelDesc loadModel(const Common& o) {
    for (const auto& p : o.plugins) rotorsim::plugin::loadPlugin(p);
    rotorsim::ModelDesc desc = rotorsim::loadModel(o.model);
    for (const auto& m : o.massChanges) {
        auto mc = parseMassChange(m);
        if (!desc.findPart(mc.part)) throw UsageError("--mass-change: unknown part '" + mc.part + "'");
        desc.massChanges.push_back(mc);
        // the checks a model file's <mass_change> gets (finite, physical, no massless free root)
        try {
            rotorsim::checkModel(desc);
        } catch (const rotorsim::ModelError& e) {
            throw UsageError("--mass-change '" + m + "': " + e.getMessage());
        }
    }
    return desc;
}

rotorsim::SimulationOptions simOptions(const Common& o) {
    rotorsim::SimulationOptions opts;
    opts.dt = o.dt;
    opts.outputInterval = o.outInterval;
    opts.channels = o.channels;
    if (!o.integrator.empty()) {
        opts.useModelIntegrator = false;
        opts.integrator = rotorsim::integratorFromString(o.integrator);
    }
    return opts;
}

void applySets(rotorsim::Simulation& sim, const Common& o) {
    for (const auto& s : o.sets) {
        const PropertyWrite w = parseSet(s);
        if (w.timed) sim.schedulePropertyWrite(w.name, w.value, w.time);
        else sim.setProperty(w.name, w.value);
    }
}

void printWarnings(const rotorsim::Simulation& sim) {
    for (const auto& w : sim.getWarnings()) std::cerr << "rotorsim: warning: " << w << "\n";
}

int diverged(rotorsim::Simulation& sim, const rotorsim::DivergenceError& e, const std::string& csv) {
    sim.flush();
    std::cerr << "rotorsim: " << e.what() << (csv.empty() ? "" : "; output so far kept in " + csv) << "\n";
    return 3;
}

int cmdRun(const Common& o, const rotorsim::cli::RealTimeArgs& rt) {
    rotorsim::ModelDesc desc = loadModel(o);
    const double span = o.duration >= 0 ? o.duration : desc.settings.duration;
    const double step = o.dt > 0 ? o.dt : desc.settings.dt;
    if (span > 0 && step > span)
        throw UsageError(fmtSeconds("the step (%g s) is longer than the duration (%g s): no step would be taken", step, span));
    auto opts = simOptions(o);
    opts.csvPath = o.out.empty() ? desc.name + ".csv" : o.out;
    rotorsim::Simulation sim(desc, opts);
    printWarnings(sim);
    applySets(sim, o);
    try {
        // host frames only for --realtime and the adapters: a plain run steps straight to the end
        if (!rotorsim::cli::runsInFrames(rt, desc)) sim.advanceTo(span);
        else if (!rotorsim::cli::runFrames(sim, desc, span, rt)) {
            sim.flush();
            std::cerr << "rotorsim: interrupted at t = " << sim.getTime() << " s; output so far kept in " << opts.csvPath << "\n";
            return 130;
        }
    } catch (const rotorsim::DivergenceError& e) {
        return diverged(sim, e, opts.csvPath);
    }
    sim.flush();
    std::cout << "rotorsim: " << desc.name << ": " << sim.getStepCount() << " steps of " << sim.getStepSize() << " s to t = " << sim.getTime()
              << " s; " << sim.getChannelNames().size() << " channels in " << opts.csvPath << "\n";
    return 0;
}

int cmdBench(const Common& o) {
    rotorsim::ModelDesc desc = loadModel(o);
    rotorsim::Simulation sim(desc, simOptions(o));
    printWarnings(sim);
    const double T = o.duration > 0 ? o.duration : 2.0;
    if (sim.getStepSize() > T)
        throw UsageError(fmtSeconds("the step (%g s) is longer than the timed duration (%g s): no step would be timed", sim.getStepSize(), T));
    sim.advanceTo(o.warmup > 0 ? o.warmup : 0.0); // warm-up (not timed)
    const auto r = sim.runTimed(sim.getTime() + T);
    const double rtf = r.simSeconds / r.wallSeconds;
    const double us = 1e6 * r.wallSeconds / std::max<long>(1, r.steps);
    if (o.json) {
        nlohmann::json j = {{"model", desc.name},  {"bodies", sim.getNumBodies()}, {"mobilities", sim.getNumMobilities()},
                            {"dt_s", sim.getStepSize()}, {"steps", r.steps}, {"wall_s", r.wallSeconds},
                            {"sim_s", r.simSeconds}, {"rtf", rtf}, {"us_per_step", us}, {"p99_us_per_step", r.p99StepMicroseconds}};
        std::cout << j.dump() << "\n";
        return 0;
    }
    std::printf("model %s: %d bodies, %d mobilities, dt %.6g s\n", desc.name.c_str(), sim.getNumBodies(), sim.getNumMobilities(),
                sim.getStepSize());
    std::printf("wall_s %.4f\nsim_s %.4f\nrtf %.2f\nus_per_step %.2f\np99_us_per_step %.2f\n", r.wallSeconds, r.simSeconds, rtf, us,
                r.p99StepMicroseconds);
    return 0;
}

std::string accessName(const rotorsim::PropertyInfo& p) { return p.access == rotorsim::PropertyAccess::ReadWrite ? "rw" : "r"; }

std::string rangeText(const rotorsim::PropertyInfo& p) {
    if (p.access != rotorsim::PropertyAccess::ReadWrite) return "";
    auto num = [](double v) {
        if (std::fabs(v) >= 1e299) return std::string(v < 0 ? "-inf" : "inf");
        char b[32];
        std::snprintf(b, sizeof b, "%g", v);
        return std::string(b);
    };
    return num(p.min) + " .. " + num(p.max);
}

/// The property table of docs/properties.md: generated from what the components bind.
void printMarkdown(const std::vector<rotorsim::PropertyInfo>& props) {
    std::printf("| property | unit | access | range | description | old name |\n|---|---|---|---|---|---|\n");
    for (const auto& p : props) {
        std::string aliases;
        for (const auto& a : p.aliases) aliases += (aliases.empty() ? "`" : ", `") + a + "`";
        std::printf("| `%s` | %s | %s | %s | %s | %s |\n", p.name.c_str(), p.unit.empty() ? "-" : p.unit.c_str(), accessName(p).c_str(),
                    rangeText(p).c_str(), p.description.c_str(), aliases.c_str());
    }
}

int cmdProps(const Common& o, const std::string& glob, bool markdown) {
    rotorsim::ModelDesc desc = loadModel(o);
    rotorsim::Simulation sim(desc, {});
    const auto props = sim.listProperties(glob.empty() ? "*" : glob);
    if (markdown) {
        printMarkdown(props);
        return 0;
    }
    if (o.json) {
        nlohmann::json j = nlohmann::json::array();
        for (const auto& p : props) {
            nlohmann::json e = {{"name", p.name}, {"unit", p.unit}, {"access", p.access == rotorsim::PropertyAccess::ReadWrite ? "rw" : "r"},
                                {"kind", p.kind == rotorsim::PropertyKind::Output ? "output" : p.kind == rotorsim::PropertyKind::Input ? "input" : "parameter"},
                                {"description", p.description}, {"csv_default", p.csvDefault}};
            if (!p.aliases.empty()) e["aliases"] = p.aliases;
            if (p.access == rotorsim::PropertyAccess::ReadWrite) {
                e["min"] = p.min;
                e["max"] = p.max;
            }
            j.push_back(e);
        }
        std::cout << j.dump(1) << "\n";
        return 0;
    }
    for (const auto& p : props)
        std::printf("%-48s %-10s %-2s %s\n", p.name.c_str(), p.unit.empty() ? "-" : p.unit.c_str(),
                    p.access == rotorsim::PropertyAccess::ReadWrite ? "rw" : "r", p.description.c_str());
    return 0;
}

/// The rotor stand's options, in the units their flags name.
struct StandArgs {
    std::string rotor, inflow;
    double collDeg = 0, cycSDeg = 0, cycCDeg = 0, rpm = -1, speedMs = 0, shaftDeg = 0, heightM = -1;
    bool gravity = false;
};

void addStandOptions(CLI::App* c, StandArgs& a, Common& o) {
    c->add_option("--rotor", a.rotor, "rotor name (default: the first with <aerodynamics>)");
    c->add_option("--collective-deg", a.collDeg, "collective pitch theta0 [deg], where the twist table is zero (the root for a twist table starting at 0)")->required();
    c->add_option("--cyclic-s-deg", a.cycSDeg, "theta1s [deg]");
    c->add_option("--cyclic-c-deg", a.cycCDeg, "theta1c [deg]");
    c->add_option("--rpm", a.rpm, "rotor speed [rpm] (default: rated)");
    c->add_option("--speed-ms", a.speedMs, "tunnel speed [m/s]");
    c->add_option("--shaft-angle-deg", a.shaftDeg, "shaft angle of attack, aft tilt positive [deg]");
    c->add_option("--inflow", a.inflow, "an inflow model: none, uniform, mangler_squire, pitt_peters, annulus or a plugin's (default: the model's)");
    c->add_option("--dt", o.dt, "step [s] (default: the model's, at most 2 deg of azimuth)");
    c->add_flag("--gravity", a.gravity, "apply gravity to the blades");
    c->add_option("--height-m", a.heightM, "hub height above the ground [m] (default: out of ground effect)");
    c->add_flag("--json", o.json, "print one JSON object");
}

void checkStandNumbers(CLI::App* sc, const StandArgs& a) {
    auto check = [&](const char* opt, double v, bool ok, const char* what) {
        if (sc->count(opt) && !(std::isfinite(v) && ok)) throw UsageError(std::string(opt) + " must be " + what + ", got " + cli::numText(v));
    };
    check("--collective-deg", a.collDeg, true, "a finite angle");
    check("--cyclic-s-deg", a.cycSDeg, true, "a finite angle");
    check("--cyclic-c-deg", a.cycCDeg, true, "a finite angle");
    check("--speed-ms", a.speedMs, true, "a finite speed");
    check("--shaft-angle-deg", a.shaftDeg, true, "a finite angle");
    check("--height-m", a.heightM, a.heightM > 0, "a positive height above the ground [m]");
    check("--rpm", a.rpm, a.rpm > 0, "a positive rotor speed");
}

int cmdRotor(const Common& o, const StandArgs& a) {
    const rotorsim::ModelDesc desc = loadModel(o);
    rotorsim::RotorTestOptions t;
    t.rotor = a.rotor;
    t.collective = a.collDeg * rotorsim::kDegToRad;
    t.cyclicSine = a.cycSDeg * rotorsim::kDegToRad;
    t.cyclicCosine = a.cycCDeg * rotorsim::kDegToRad;
    t.rotorSpeed = a.rpm > 0 ? a.rpm / rotorsim::kRadPerSecToRpm : -1;
    t.windSpeed = a.speedMs;
    t.shaftAngle = a.shaftDeg * rotorsim::kDegToRad;
    t.gravity = a.gravity;
    t.height = a.heightM;
    t.dt = o.dt;
    t.inflow = a.inflow;
    const auto r = rotorsim::runRotorTest(desc, t);
    const double d = rotorsim::kRadToDeg;
    if (o.json) {
        nlohmann::json j = {{"model", desc.name}, {"converged", r.converged}, {"revolutions", r.revolutions}, {"closed_form", r.closedForm},
                            {"ct", r.CT}, {"cq", r.CQ}, {"cp", r.CP}, {"ch", r.CH}, {"cy", r.CY},
                            {"cmx", r.CMx}, {"cmy", r.CMy}, {"hub_roll_N_m", r.hubRoll}, {"hub_pitch_N_m", r.hubPitch},
                            {"beta0_deg", r.beta0 * d}, {"beta1c_deg", r.beta1c * d}, {"beta1s_deg", r.beta1s * d},
                            {"lambda_i", r.lambdaInduced}, {"lambda", r.lambdaTotal}, {"mu", r.mu},
                            {"figure_of_merit", r.figureOfMerit}, {"thrust_N", r.thrust}, {"torque_N_m", r.torque},
                            {"power_W", r.power}};
        std::cout << j.dump() << "\n";
        if (!r.converged) std::cerr << "rotorsim: rotor test stand: not periodic after " << r.revolutions << " revolutions\n";
        return r.converged ? 0 : 3;
    }
    if (r.closedForm) std::printf("rotor test stand, %s: analytic rotor, closed-form revolution averages\n", desc.name.c_str());
    else std::printf("rotor test stand, %s: %s after %d revolutions\n", desc.name.c_str(), r.converged ? "periodic" : "NOT periodic", r.revolutions);
    std::printf("CT %.6f  CQ %.7f  CP %.7f  CH %.7f  CY %.7f\n", r.CT, r.CQ, r.CP, r.CH, r.CY);
    std::printf("hub roll %.1f N m  hub pitch %.1f N m (shaft axes)\n", r.hubRoll, r.hubPitch);
    std::printf("beta0 %.4f deg  beta1c %.4f deg  beta1s %.4f deg\n", r.beta0 * d, r.beta1c * d, r.beta1s * d);
    std::printf("lambda_i %.6f  lambda %.6f  mu %.4f  ", r.lambdaInduced, r.lambdaTotal, r.mu);
    if (std::isnan(r.figureOfMerit)) std::printf("FM n/a (needs thrust and absorbed power)\n");
    else std::printf("FM %.4f%s\n", r.figureOfMerit, t.windSpeed != 0 ? " (a hover measure)" : "");
    std::printf("thrust %.1f N  torque %.1f N m  power %.1f W\n", r.thrust, r.torque, r.power);
    if (!r.converged) std::cerr << "rotorsim: rotor test stand: not periodic after " << r.revolutions << " revolutions\n";
    return r.converged ? 0 : 3;
}

/// Every registered component kind (built-in and from loaded plugins).
int cmdKinds(const Common& o) {
    for (const auto& p : o.plugins) rotorsim::plugin::loadPlugin(p);
    const auto& reg = rotorsim::plugin::Registry::global();
    nlohmann::json j = nlohmann::json::array();
    auto settings = [](const std::vector<rotorsim::plugin::SettingDoc>& v) {
        nlohmann::json a = nlohmann::json::array();
        for (const auto& d : v)
            a.push_back({{"element", d.element}, {"unit", d.unit}, {"default", d.defaultValue}, {"range", d.range}, {"meaning", d.meaning}});
        return a;
    };
    for (const auto& k : reg.list())
        j.push_back({{"scope", rotorsim::plugin::toString(k.scope)}, {"tag", k.tag}, {"summary", k.summary}, {"snippet", k.snippet},
                     {"settings", settings(k.settings)}, {"origin", k.origin}, {"implicit", k.read == nullptr}});
    for (const auto& k : reg.listInflow())
        j.push_back({{"scope", "inflow"}, {"tag", k.name}, {"summary", k.summary}, {"snippet", ""}, {"settings", settings(k.settings)},
                     {"origin", k.origin}, {"implicit", false}});
    if (o.json) {
        std::cout << j.dump(1) << "\n";
        return 0;
    }
    for (const auto& k : j)
        std::printf("%-7s %-22s %s\n", k["scope"].get<std::string>().c_str(), k["tag"].get<std::string>().c_str(),
                    k["summary"].get<std::string>().c_str());
    return 0;
}

int cmdLiftoff(const Common& o) {
    rotorsim::ModelDesc desc = loadModel(o);
    auto opts = simOptions(o);
    opts.csvPath = o.out.empty() ? desc.name + "_liftoff.csv" : o.out;
    rotorsim::Simulation sim(desc, opts);
    printWarnings(sim);
    applySets(sim, o);
    rotorsim::LiftoffResult r;
    try {
        rotorsim::ScenarioProgress progress;
        if (!o.json && isatty(2)) // a terminal: the phase, the simulated time, the time left when known
            progress = [w0 = std::chrono::steady_clock::now(), t0 = sim.getTime()](const std::string& phase, double t, double end) {
                const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
                const double left = std::isfinite(end) && t > t0 ? (end - t) * wall / (t - t0) : NAN;
                std::fprintf(stderr, "\rlift-off: %-8s t = %6.1f s, %5.0f s wall%s   ", phase.c_str(), t, wall,
                             std::isfinite(left) ? (", about " + std::to_string(int(left + 0.5)) + " s left").c_str() : "");
            };
        r = rotorsim::runLiftoff(sim, progress);
        if (progress) std::fprintf(stderr, "\n");
    } catch (const rotorsim::DivergenceError& e) {
        return diverged(sim, e, opts.csvPath);
    } catch (const UsageError&) {
        sim.flush();
        throw;
    }
    sim.flush();
    const double d = rotorsim::kRadToDeg;
    const auto criteria = rotorsim::judgeLiftoff(r);
    bool passed = true;
    for (const auto& c : criteria) passed = passed && c.passed;
    if (o.json) {
        nlohmann::json j = {{"model", desc.name}, {"csv", opts.csvPath}, {"governed_s", r.governedTime},
                            {"liftoff_s", r.liftoffTime}, {"liftoff_collective", r.liftoffCollective},
                            {"hover_start_s", r.hoverStart}, {"hover_end_s", r.hoverEnd},
                            {"height_ref_m", r.heightRef}, {"max_height_error_m", r.maxHeightError},
                            {"mean_phi_deg", r.meanPhi * d}, {"mean_theta_deg", r.meanTheta * d},
                            {"mean_psi_deg", r.meanPsi * d}, {"max_phi_dev_deg", r.maxPhiDev * d},
                            {"max_theta_dev_deg", r.maxThetaDev * d}, {"max_psi_dev_deg", r.maxPsiDev * d},
                            {"max_ground_speed_m_s", r.maxGroundSpeed}, {"weight_N", r.weight},
                            {"main_thrust_N", r.mainThrust}, {"main_power_W", r.mainPower},
                            {"main_ct", r.mainCT}, {"main_omega_rad_s", r.mainOmega},
                            {"tail_thrust_N", r.tailThrust}, {"tail_power_W", r.tailPower},
                            {"main_ideal_power_W", r.mainIdealPower}, {"power_ratio", r.powerRatio}};
        j["criteria"] = nlohmann::json::array();
        for (const auto& c : criteria) j["criteria"].push_back({{"name", c.name}, {"measured", c.measured}, {"limit", c.limit}, {"passed", c.passed}});
        j["passed"] = passed;
        std::cout << j.dump() << "\n";
        return passed ? 0 : 7;
    }
    std::printf("lift-off scenario, %s (CSV %s)\n", desc.name.c_str(), opts.csvPath.c_str());
    std::printf("rotor governed at %.2f s; lift-off at %.2f s, collective %.3f\n", r.governedTime, r.liftoffTime, r.liftoffCollective);
    std::printf("hover %.2f .. %.2f s at %.2f m: max height error %.3f m\n", r.hoverStart, r.hoverEnd, r.heightRef, r.maxHeightError);
    std::printf("attitude mean phi %.2f theta %.2f psi %.2f deg; max deviation %.2f %.2f %.2f deg; max ground speed %.2f m/s\n",
                r.meanPhi * d, r.meanTheta * d, r.meanPsi * d, r.maxPhiDev * d, r.maxThetaDev * d, r.maxPsiDev * d, r.maxGroundSpeed);
    std::printf("main thrust %.0f N (weight %.0f N), CT %.5f, power %.0f W; tail thrust %.0f N, power %.0f W\n", r.mainThrust,
                r.weight, r.mainCT, r.mainPower, r.tailThrust, r.tailPower);
    std::printf("momentum ideal power %.0f W; (main + tail) / (ideal/0.7 + tail) = %.3f\n", r.mainIdealPower, r.powerRatio);
    for (const auto& c : criteria) std::printf("  %-4s %-44s measured %.4g (limit %.4g)\n", c.passed ? "PASS" : "FAIL", c.name.c_str(), c.measured, c.limit);
    std::printf("hover limits: %s\n", passed ? "PASS" : "FAIL");
    return passed ? 0 : 7;
}

// Numeric options the user gave must make sense: never a silent fall-back to the default.
void checkNumbers(CLI::App* sc, const Common& o) {
    auto check = [&](const char* opt, double v, bool ok, const char* what) {
        if (sc->get_option_no_throw(opt) && sc->count(opt) && !(std::isfinite(v) && ok))
            throw UsageError(std::string(opt) + " must be " + what + ", got " + cli::numText(v));
    };
    check("--dt", o.dt, o.dt > 0, "a positive step [s]");
    check("--duration", o.duration, o.duration > 0, "a positive time [s]");
    check("--output-interval", o.outInterval, o.outInterval >= 0, "0 (every step) or a positive interval [s]");
    check("--warmup", o.warmup, o.warmup >= 0, "a time >= 0 [s]");
}

} // namespace

/// Run a subcommand: rotorsim's errors become one line on stderr and their exit code (README).
template <class F>
int withExitCodes(F&& f) {
    try {
        return f();
    } catch (const rotorsim::ModelError& e) {
        std::cerr << "rotorsim: error: " << e.what() << "\n";
        return 1;
    } catch (const rotorsim::UsageError& e) {
        std::cerr << "rotorsim: error: " << e.what() << "\n";
        return 2;
    } catch (const rotorsim::DivergenceError& e) {
        std::cerr << "rotorsim: " << e.what() << "\n";
        return 3;
    } catch (const std::bad_alloc&) {
        std::cerr << "rotorsim: error: out of memory\n";
        return 2;
    } catch (const std::exception&) {
        // not one of rotorsim's errors: a check is missing before the multibody library (whose
        // multi-line text is no message for a user); one line, never the library's text
        std::cerr << "rotorsim: error: internal error: the model or request reached the solver unchecked (please report it with the "
                     "model file)\n";
        return 2;
    }
}

int main(int argc, char** argv) {
    // the adapters' model-file elements (<shared_memory>, <console>, <flightgear>) for every subcommand
    rotorsim::cli::registerAdapters();
    CLI::App app{"rotorsim: blade-element rotorcraft flight mechanics on a Simbody multibody tree"};
    app.require_subcommand(1);
    Common o;
    std::string glob;
    StandArgs stand;
    auto* run = app.add_subcommand("run", "fly a model file and write a CSV of named properties");
    addModelOptions(run, o);
    addRunOptions(run, o);
    run->add_option("--duration", o.duration, "simulated time [s] (default: the model's)");
    run->add_option("--out", o.out, "CSV output file (default: MODELNAME.csv)");
    run->add_option("--mass-change", o.massChanges,
                    "change a part's mass while running: T:PART:MASS[:CX,CY,CZ[:IXX,IYY,IZZ]] (SI, part frame); repeatable");
    rotorsim::cli::RealTimeArgs realTime;
    rotorsim::cli::addRealTimeOptions(run, realTime);
    auto* bench = app.add_subcommand("bench", "time a fixed-step run: wall_s, sim_s, rtf, us_per_step, p99_us_per_step");
    addModelOptions(bench, o);
    bench->add_option("--duration", o.duration, "simulated time [s] (default 2)");
    bench->add_option("--dt", o.dt, "fixed step [s]");
    bench->add_option("--integrator", o.integrator, "rk4, kutta3, rk3x, heun2, ros2, rk3, see2 or rkmerson");
    bench->add_option("--warmup", o.warmup, "simulated time run before timing starts [s] (default 0.05; e.g. 30 to time a "
                                            "helicopter that starts on the ground after its rotor run-up)");
    bench->add_flag("--json", o.json, "print one JSON object");
    auto* rotor = app.add_subcommand("rotor", "isolated rotor on a fixed test stand: run until periodic, report revolution-averaged coefficients");
    addModelOptions(rotor, o);
    addStandOptions(rotor, stand, o);
    auto* liftoff = app.add_subcommand("liftoff", "scenario: engine start and rotor run-up on the ground, lift-off, climb and a held "
                                                  "hover; writes a CSV, prints what it measured");
    addModelOptions(liftoff, o);
    addRunOptions(liftoff, o);
    liftoff->add_option("--out", o.out, "CSV output file (default: MODELNAME_liftoff.csv)");
    liftoff->add_flag("--json", o.json, "print one JSON object");
    auto* props = app.add_subcommand("props", "list every property of a model: name, unit, access (r or rw), description");
    addModelOptions(props, o);
    props->add_option("--glob", glob, "only the properties matching these globs ('rotor/main/*,fcs/*')");
    props->add_flag("--json", o.json, "print a JSON list of {name, unit, access, kind, description}");
    bool markdown = false;
    props->add_flag("--markdown", markdown, "print a Markdown table (docs/properties.md is generated with it)");
    auto* kinds = app.add_subcommand("kinds", "list the registered component kinds (built-in and from --plugin libraries)");
    kinds->add_option("--plugin", o.plugins, "load an extension library first (repeatable)");
    kinds->add_flag("--json", o.json, "print a JSON list of {scope, tag, summary, snippet, settings, origin}");
    cli::FlyArgs flyArgs;
    cli::FreqrespArgs freqArgs;
    auto* fly = cli::addFlyCommand(app, flyArgs);
    auto* freqresp = cli::addFreqrespCommand(app, freqArgs);
    cli::TrimArgs trimArgs;
    auto* trim = cli::addTrimCommand(app, trimArgs);
    auto* trimSweep = cli::addTrimSweepCommand(app, trimArgs);
    auto* linearize = cli::addLinearizeCommand(app, trimArgs);
    cli::BatchArgs batchArgs;
    auto* batch = cli::addBatchCommand(app, batchArgs);
    auto* batchGen = cli::addBatchGenCommand(app, batchArgs);
    auto* batchPlot = cli::addBatchPlotCommand(app, batchArgs);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e); // --help: the help text, exit 0
        // one line, as every other error (CLI11's own adds a second "Run with --help" line)
        std::cerr << "rotorsim: error: " << rotorsim::oneLine(e.what()) << " (--help lists the options)\n";
        return 2;
    }
    return withExitCodes([&] {
        CLI::App* sc = app.get_subcommands().front();
        checkNumbers(sc, o);
        // run and liftoff write o.out (fly and freqresp have an output directory of their own)
        if ((sc == run || sc == liftoff) && sc->count("--out") && o.out.empty()) throw UsageError("--out needs a file name (it is empty)");
        if (run->parsed()) return cmdRun(o, realTime);
        if (bench->parsed()) return cmdBench(o);
        if (liftoff->parsed()) return cmdLiftoff(o);
        if (props->parsed()) return cmdProps(o, glob, markdown);
        if (kinds->parsed()) return cmdKinds(o);
        if (fly->parsed()) return cli::cmdFly(flyArgs);
        if (freqresp->parsed()) return cli::cmdFreqresp(freqArgs);
        if (trim->parsed()) return cli::cmdTrim(*trim, trimArgs);
        if (trimSweep->parsed()) return cli::cmdTrimSweep(*trimSweep, trimArgs);
        if (linearize->parsed()) return cli::cmdLinearize(*linearize, trimArgs);
        if (batch->parsed()) return cli::cmdBatch(batchArgs);
        if (batchGen->parsed()) return cli::cmdBatchGen(batchArgs);
        if (batchPlot->parsed()) return cli::cmdBatchPlot(batchArgs);
        checkStandNumbers(rotor, stand);
        return cmdRotor(o, stand);
    });
}
