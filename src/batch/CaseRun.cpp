#include "batch/CaseRun.h"

#include "cli/FlightTestCommands.h"
#include "cli/TrimCommands.h"

#include "rotorsim/Error.h"
#include "rotorsim/Model.h"
#include "rotorsim/Script.h"
#include "rotorsim/Simulation.h"
#include "rotorsim/Trim.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace batch {

namespace {

namespace fs = std::filesystem;
using rotorsim::UsageError;

std::string where(const CaseTable& t, const Case& c, size_t col) {
    return t.path + ":" + std::to_string(c.line) + ": column '" + t.columns[col].name + "'";
}

double number(const CaseTable& t, const Case& c, size_t col) {
    const std::string& s = c.cells[col];
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end || !std::isfinite(v)) throw UsageError(where(t, c, col) + ": '" + s + "' is not a finite number");
    return v;
}

/// The model file with the case's model-file columns (mass_kg@PART, turbulence_sigma_m_s, turbulence_seed).
rotorsim::ModelDesc caseModel(const CaseTable& t, const Case& c) {
    rotorsim::ModelDesc m = rotorsim::loadModel(c.model);
    for (ColumnKind pass : {ColumnKind::PartMass, ColumnKind::TurbulenceSigma, ColumnKind::TurbulenceSeed})
        for (size_t k = 0; k < t.columns.size(); ++k) {
            if (t.columns[k].kind != pass || c.cells[k].empty()) continue;
            const double v = number(t, c, k);
            if (pass == ColumnKind::PartMass) {
                rotorsim::PartDesc* p = m.updPart(t.columns[k].part);
                if (!p) throw UsageError(where(t, c, k) + ": the model " + c.model + " has no part '" + t.columns[k].part + "'");
                if (!(v > 0)) throw UsageError(where(t, c, k) + ": a part's mass must be > 0 kg, got " + c.cells[k]);
                p->mass.mass = v;
            } else if (pass == ColumnKind::TurbulenceSigma) {
                if (v < 0) throw UsageError(where(t, c, k) + ": an rms gust velocity must be >= 0 m/s, got " + c.cells[k]);
                m.atmosphere.turbulence = true;
                m.atmosphere.turbulenceSigma = {v, v, v};
            } else {
                if (v < 0 || v != std::floor(v) || v > 9007199254740992.0)
                    throw UsageError(where(t, c, k) + ": a seed is an integer >= 0, got " + c.cells[k]);
                if (!m.atmosphere.turbulence)
                    throw UsageError(where(t, c, k) + ": the model " + c.model + " has no <turbulence> (give turbulence_sigma_m_s too)");
                m.atmosphere.turbulenceSeed = static_cast<unsigned long long>(v);
            }
        }
    return m;
}

/// The property overrides, written at the start.
void applyProperties(const CaseTable& t, const Case& c, rotorsim::Simulation& sim) {
    for (size_t k = 0; k < t.columns.size(); ++k) {
        if (t.columns[k].kind != ColumnKind::Property || c.cells[k].empty()) continue;
        const double v = number(t, c, k);
        try {
            sim.setProperty(t.columns[k].name, v);
        } catch (const UsageError& e) {
            throw UsageError(where(t, c, k) + ": " + e.what());
        }
    }
}

/// The trim-condition cells given, into \p q; whether any was given. \p modelAltitude: an altitude
/// left NaN is the model's own (a script's trim).
bool trimRequest(const CaseTable& t, const Case& c, rotorsim::TrimRequest& q, bool modelAltitude) {
    bool any = false, climb = false, gamma = false;
    for (size_t k = 0; k < t.columns.size(); ++k) {
        if (t.columns[k].kind != ColumnKind::Trim || c.cells[k].empty()) continue;
        const std::string& n = t.columns[k].name;
        const double v = number(t, c, k);
        any = true;
        if (n == "speed_kt") q.speedKt = v;
        else if (n == "climb_fpm") { q.climbFpm = v; climb = true; }
        else if (n == "gamma_deg") { q.gammaDeg = v; gamma = true; }
        else if (n == "turn_rate_dps") q.turnRateDps = v;
        else if (n == "sideslip_deg") q.sideslipDeg = v;
        else if (n == "altitude_m") q.altitudeM = v;
        else if (n == "isa_dev_c") q.isaDevC = v;
    }
    if (climb && gamma) throw UsageError(t.path + ":" + std::to_string(c.line) + ": give climb_fpm or gamma_deg, not both");
    if (gamma) q.climbFpm = rotorsim::kScriptNaN;
    if (climb) q.gammaDeg = rotorsim::kScriptNaN;
    cli::checkTrimRequest(q, [&](const char* opt) {
        std::string col = opt;
        for (char& ch : col) ch = ch == '-' ? '_' : ch;
        return t.path + ":" + std::to_string(c.line) + ": column '" + col + "'";
    }, modelAltitude);
    return any;
}

void put(CaseResult& r, const std::string& column, const std::string& value) {
    r.columns.push_back(column);
    r.values.push_back(value);
}

/// The trim's report columns: what `rotorsim trim --json` prints but wall_s (timings.csv has it) and
/// the limit (the message).
void putTrim(CaseResult& out, const nlohmann::ordered_json& j) {
    for (const auto& [key, v] : j.items()) {
        if (key == "wall_s" || v.is_string()) continue;
        put(out, key, v.is_boolean() ? (v.get<bool>() ? "1" : "0") : fmtValue(v.get<double>()));
    }
}

void writeJson(const fs::path& p, const nlohmann::ordered_json& j) {
    std::ofstream f(p);
    f << j.dump(1) << "\n";
    if (!f) throw UsageError(p.string() + ": cannot write");
}

void runTrimCase(const CaseTable& t, const Case& c, const fs::path& dir, CaseResult& out) {
    rotorsim::TrimRequest q;
    q.altitudeM = 0; // as `rotorsim trim`: ISA sea level unless given
    trimRequest(t, c, q, false);
    rotorsim::Simulation sim(rotorsim::makeAirborne(caseModel(t, c)));
    applyProperties(t, c, sim);
    rotorsim::Trimmer trimmer(sim);
    const rotorsim::TrimResult r = trimmer.trim(rotorsim::trimCondition(q));
    const auto j = cli::trimJson(r);
    if (!r.converged) {
        out.status = "no_trim";
        out.message = r.limit;
    }
    if (c.work == Work::Trim || !r.converged) {
        writeJson(dir / "trim.json", j);
        putTrim(out, j);
        return;
    }
    rotorsim::LinearizeOptions lo;
    const rotorsim::Linearization lin = rotorsim::linearize(trimmer, lo);
    writeJson(dir / "linearize.json", cli::linearizeJson(q.speedKt, lin, lo, r));
    putTrim(out, j);
    put(out, "step_check", fmtValue(lin.stepCheck));
    for (size_t k = 0; k < lin.modes.size(); ++k) {
        const auto& m = lin.modes[k];
        const std::string p = "mode[" + std::to_string(k + 1) + "]/";
        put(out, p + "name", m.name);
        put(out, p + "re_1_s", fmtValue(m.re));
        put(out, p + "im_1_s", fmtValue(m.im));
        put(out, p + "frequency_rad_s", fmtValue(m.frequency));
        put(out, p + "damping", fmtValue(m.damping));
    }
}

void runFlyCase(const CaseTable& t, const Case& c, const fs::path& dir, CaseResult& out) {
    rotorsim::ScriptDesc script = rotorsim::loadScript(c.script);
    rotorsim::TrimRequest q = script.trimRequest;
    if (trimRequest(t, c, q, true)) {
        if (!script.trim) throw UsageError(t.path + ":" + std::to_string(c.line) + ": trim-condition columns given, but " + c.script + " has no <trim>");
        script.trimRequest = q;
    }
    const auto o = cli::flyScript(caseModel(t, c), script, dir.string(), [&](rotorsim::Simulation& sim) { applyProperties(t, c, sim); }, {});
    put(out, "passed", o.result.passed ? "1" : "0");
    put(out, "end_s", fmtValue(o.result.endTime));
    put(out, "events", std::to_string(o.result.events.size()));
    for (size_t k = 0; k < o.result.criteria.size(); ++k) {
        const auto& cr = o.result.criteria[k];
        const std::string p = "criterion[" + std::to_string(k + 1) + "]/";
        put(out, p + "min", fmtValue(cr.measuredMin));
        put(out, p + "max", fmtValue(cr.measuredMax));
        put(out, p + "passed", cr.passed ? "1" : "0");
        if (!cr.passed && out.status == "ok") {
            out.status = "criterion_failed";
            out.message = "criterion '" + cr.criterion.name + "' failed";
        }
    }
}

std::string oneLine(std::string s) {
    for (char& ch : s)
        if (ch == '\n' || ch == '\r') ch = ' ';
    return s;
}

} // namespace

CaseResult runCase(const CaseTable& table, const Case& c, const std::string& caseDir) {
    CaseResult out;
    auto fail = [&](const char* status, const std::string& msg) {
        out = CaseResult{};
        out.status = status;
        out.message = oneLine(msg);
    };
    try {
        std::error_code ec;
        fs::create_directories(caseDir, ec);
        if (!fs::is_directory(caseDir)) throw UsageError(caseDir + ": cannot create the case's directory");
        if (c.work == Work::Fly) runFlyCase(table, c, caseDir, out);
        else runTrimCase(table, c, caseDir, out);
    } catch (const rotorsim::NoTrimError& e) {
        fail("no_trim", e.what());
    } catch (const rotorsim::DivergenceError& e) {
        fail("diverged", e.what());
    } catch (const std::exception& e) { // ModelError, UsageError and the rest: the case's fault, named
        fail("error", e.what());
    }
    return out;
}

} // namespace batch
