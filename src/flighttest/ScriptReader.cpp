// Reading a manoeuvre script file (docs/scripts.md): <script> with <initial>, <run>, <event>s,
// <output> and <criterion>s. The layout follows JSBSim's run scripts [Berndt, "JSBSim: An Open
// Source Flight Dynamics Model in C++", AIAA 2004-4923, section "Scripting"]; the reader is the model
// reader's strict kind: an unknown element or attribute, a missing one, a bad number is an error
// "FILE:LINE: <element>: reason".
#include "flighttest/ScriptXml.h"
#include "model/Table.h"
#include "rotorsim/Simulation.h"

#include <tinyxml2.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace rotorsim {

namespace script {
namespace {

void readTrim(Elem& t, ScriptDesc& s) {
    TrimRequest& r = s.trimRequest;
    r.speedKt = numAttr(t, "speed_kt", 0.0);
    const bool climb = t.optAttr("climb_fpm").has_value(), gamma = t.optAttr("gamma_deg").has_value();
    if (climb && gamma) t.fail("give climb_fpm or gamma_deg, not both");
    r.climbFpm = gamma ? kScriptNaN : numAttr(t, "climb_fpm", 0.0);
    r.gammaDeg = gamma ? numAttr(t, "gamma_deg", std::nullopt) : kScriptNaN;
    r.turnRateDps = numAttr(t, "turn_rate_dps", 0.0);
    r.sideslipDeg = numAttr(t, "sideslip_deg", 0.0);
    r.altitudeM = numAttr(t, "altitude_m", kScriptNaN);
    r.isaDevC = numAttr(t, "isa_dev_c", 0.0);
    if (r.speedKt < 0) t.fail("speed_kt must be >= 0");
    s.trim = true;
    t.finish();
}

/// <initial>: <set>s, at most one <trim> or <liftoff>; a <set> after it is written once it is reached.
void readInitial(Elem& e, ScriptDesc& s) {
    for (auto& c : e.allChildren()) {
        const std::string tag = c.name();
        if ((tag == "trim" || tag == "liftoff") && (s.trim || s.liftoff)) c.fail("<initial> takes one <trim> or <liftoff>");
        InputDesc in;
        if (tag == "trim") readTrim(c, s);
        else if (tag == "liftoff") {
            s.liftoff = true;
            c.finish();
        } else if (tag == "set" && readInput(c, in)) (s.trim || s.liftoff ? s.initialSetsAfter : s.initialSets).push_back(in);
        else c.fail("unknown element inside <initial>; expected one of: <set>, <trim>, <liftoff>");
    }
    e.finish();
}

void readRun(Elem& e, ScriptDesc& s) {
    s.duration = positiveAttr(e, "duration", std::nullopt);
    s.dt = positiveAttr(e, "dt", 0.0, true);
    if (s.dt > s.duration) e.fail("dt (" + xml::fmtNum(s.dt) + " s) is longer than the duration (" + xml::fmtNum(s.duration) + " s)");
    e.finish();
}

void readOutput(Elem& e, ScriptDesc& s) {
    s.outputGlobs = e.nameAttr("properties");
    s.outputRateHz = positiveAttr(e, "rate_hz", 100.0);
    e.finish();
}

void readCriterion(Elem& e, ScriptDesc& s) {
    CriterionDesc c;
    c.line = e.line();
    c.property = propertyAttr(e, "property");
    c.name = e.optAttr("name").value_or(c.property);
    c.min = numAttr(e, "min", -kScriptInf);
    c.max = numAttr(e, "max", kScriptInf);
    c.from = positiveAttr(e, "from", 0.0, true);
    c.to = positiveAttr(e, "to", kScriptInf);
    c.relative = e.boolAttr("relative", false);
    if (!e.optAttr("min") && !e.optAttr("max")) e.fail("a criterion needs min, max or both");
    if (c.min > c.max) e.fail("min (" + xml::fmtNum(c.min) + ") is above max (" + xml::fmtNum(c.max) + ")");
    if (c.to <= c.from) e.fail("the window's end (to = " + xml::fmtNum(c.to) + " s) is not after its start (from = " + xml::fmtNum(c.from) + " s)");
    e.finish();
    s.criteria.push_back(c);
}

void readEventTrigger(Elem& e, EventDesc& ev) {
    const auto when = e.optAttr("when");
    const bool timed = e.optAttr("time").has_value();
    if (timed == when.has_value()) e.fail("an event needs exactly one of time=\"SECONDS\" and when=\"PROPERTY OP VALUE\"");
    ev.timed = timed;
    if (timed) ev.time = positiveAttr(e, "time", std::nullopt, true);
    else ev.when = parseCondition(e, *when);
    ev.persistent = e.boolAttr("persistent", false);
    ev.hysteresis = positiveAttr(e, "hysteresis", 0.0, true);
    if (timed && (ev.persistent || ev.hysteresis > 0)) e.fail("persistent and hysteresis belong to an event on a condition (when=)");
    if (ev.hysteresis > 0 && !ev.persistent) e.fail("hysteresis needs persistent=\"true\" (it delays re-arming)");
}

void readEvent(Elem& e, ScriptDesc& s) {
    EventDesc ev;
    ev.line = e.line();
    ev.name = e.optAttr("name").value_or("event at line " + std::to_string(e.line()));
    readEventTrigger(e, ev);
    for (auto& c : e.allChildren()) {
        InputDesc in;
        if (c.name() == "pilot") ev.pilots.push_back(readPilot(c));
        else if (readInput(c, in)) ev.inputs.push_back(in);
        else c.fail("unknown element inside <event>; expected one of: <set>, <step>, <ramp>, <doublet>, <input3211>, <sweep>, <pilot>");
    }
    e.finish();
    s.events.push_back(ev);
}

ScriptDesc readDocument(const tinyxml2::XMLElement* root, const xml::Ctx& ctx) {
    if (std::string(root->Name()) != "script") throw ModelError(ctx.file, root->GetLineNum(), root->Name(), "root element must be <script>");
    Elem e(root, ctx);
    ScriptDesc s;
    s.sourceFile = ctx.file;
    s.name = e.nameAttr("name");
    s.model = e.optAttr("model").value_or("");
    if (auto i = e.child("initial")) readInitial(*i, s);
    Elem run = e.requireChild("run", "duration=\"SECONDS\" [dt=\"SECONDS\"]");
    readRun(run, s);
    for (auto& ev : e.children("event")) readEvent(ev, s);
    if (auto o = e.child("output")) readOutput(*o, s);
    for (auto& c : e.children("criterion")) readCriterion(c, s);
    e.finish();
    return s;
}

/// The element a syntax error sits in: the last tag opened at or before the error line.
std::string elementNear(const std::string& text, int line) {
    size_t end = 0;
    for (int l = 1; l <= line && end != std::string::npos; ++l) end = text.find('\n', end + (l > 1));
    const std::string head = text.substr(0, end == std::string::npos ? text.size() : end);
    for (size_t i = head.size(); i-- > 0;) {
        if (head[i] != '<' || i + 1 >= head.size() || !std::isalpha(static_cast<unsigned char>(head[i + 1]))) continue;
        size_t j = i + 1;
        while (j < head.size() && (std::isalnum(static_cast<unsigned char>(head[j])) || head[j] == '_')) ++j;
        return head.substr(i + 1, j - i - 1);
    }
    return "";
}

ScriptDesc parse(const std::string& text, const xml::Ctx& ctx) {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
        const int line = std::max(1, doc.ErrorLineNum()); // an empty document: tinyxml2 says line 0
        throw ModelError(ctx.file, line, elementNear(text, line), std::string("XML syntax error: ") + doc.ErrorName());
    }
    if (!doc.RootElement()) throw ModelError(ctx.file, 1, "", "no root element; expected <script>");
    return readDocument(doc.RootElement(), ctx);
}

} // namespace
} // namespace script

namespace fs = std::filesystem;

ScriptDesc loadScript(const std::string& path) {
    const std::string text = readBoundedFile(path, kMaxModelFileBytes, "script file");
    const std::string dir = fs::path(path).parent_path().string();
    return script::parse(text, xml::Ctx{path, dir, ""});
}

ScriptDesc loadScriptFromString(const std::string& text, const std::string& sourceName) {
    return script::parse(text, xml::Ctx{sourceName, fs::current_path().string(), ""});
}

SimulationOptions scriptSimulationOptions(const ScriptDesc& s) {
    SimulationOptions o;
    o.dt = s.dt;
    return o;
}

} // namespace rotorsim
