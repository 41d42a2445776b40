#include "batch/BatchGen.h"

#include "batch/Csv.h"

#include "model/JsonLocate.h"
#include "rotorsim/Error.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>

namespace batch {

Draws::Draws(std::uint64_t seed) : m_gen(seed) {}

double Draws::uniform01() { return static_cast<double>(m_gen() >> 11) * 0x1.0p-53; }

double Draws::uniform(double a, double b) { return a + (b - a) * uniform01(); }

double Draws::normal(double mean, double sd) {
    const double u1 = uniform01(), u2 = uniform01();
    return mean + sd * std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
}

long long Draws::integer(long long a, long long b) {
    const long long k = a + static_cast<long long>(std::floor(uniform01() * (static_cast<double>(b - a) + 1.0)));
    return k > b ? b : k;
}

std::size_t Draws::choice(std::size_t n) {
    const auto k = static_cast<std::size_t>(std::floor(uniform01() * static_cast<double>(n)));
    return k >= n ? n - 1 : k;
}

namespace {

using nlohmann::ordered_json;

/// An error's place: the spec's file and text, the path to the value, what it is ("column 'x'").
struct Where {
    const std::string& spec;
    const std::string& text;
    rotorsim::jsonloc::Path path;
    std::string what;
};

[[noreturn]] void fail(const Where& w, const std::string& why) {
    throw rotorsim::ModelError(w.spec, rotorsim::jsonloc::lineOf(w.text, w.path), "", (w.what.empty() ? "" : w.what + ": ") + why);
}

/// One column of the spec: a constant, a grid (its values) or a distribution.
struct SpecColumn {
    std::string name, dist; ///< dist: constant, grid, uniform, normal, integer, choice
    std::vector<std::string> values; ///< constant (one), grid, choice: the values as written
    double a = 0, b = 0;
};

std::string cellText(const ordered_json& v, const Where& where) {
    if (v.is_string()) return v.get<std::string>();
    if (v.is_number_integer()) return std::to_string(v.get<long long>());
    if (v.is_number()) return fmtValue(v.get<double>());
    fail(where, "expected a number or a string, got " + v.dump());
}

std::pair<double, double> pair2(const ordered_json& v, const Where& where, const char* what) {
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
        fail(where, std::string("expected [") + what + "], got " + v.dump());
    return {v[0].get<double>(), v[1].get<double>()};
}

std::vector<std::string> gridValues(const ordered_json& g, const Where& where) {
    std::vector<std::string> out;
    if (g.is_array()) {
        for (const auto& v : g) out.push_back(cellText(v, where));
    } else if (g.is_object() && g.contains("from") && g.contains("to") && g.contains("step") && g.size() == 3) {
        if (!g["from"].is_number() || !g["to"].is_number() || !g["step"].is_number()) fail(where, "a grid's from, to and step are numbers");
        const double a = g["from"].get<double>(), b = g["to"].get<double>(), s = g["step"].get<double>();
        if (!(s > 0) || b < a || (b - a) / s > 1e6) fail(where, "a grid needs from <= to and step > 0");
        for (long k = 0; a + k * s <= b + 1e-9 * s; ++k) out.push_back(fmtValue(a + k * s));
    } else
        fail(where, "a grid is a list of values or {\"from\", \"to\", \"step\"}");
    if (out.empty()) fail(where, "a grid has no values");
    return out;
}

SpecColumn readColumn(const std::string& name, const ordered_json& v, const std::string& spec, const std::string& text) {
    const Where where{spec, text, {"columns", name}, "column '" + name + "'"};
    SpecColumn c{name, "constant", {}, 0, 0};
    if (!v.is_object()) {
        c.values = {cellText(v, where)};
        return c;
    }
    if (v.size() != 1) fail(where, "expected one of grid, uniform, normal, integer, choice");
    c.dist = v.begin().key();
    const ordered_json& arg = v.begin().value();
    if (c.dist == "grid") c.values = gridValues(arg, where);
    else if (c.dist == "choice") {
        if (!arg.is_array() || arg.empty()) fail(where, "choice needs a non-empty list");
        for (const auto& x : arg) c.values.push_back(cellText(x, where));
    } else if (c.dist == "uniform" || c.dist == "normal" || c.dist == "integer") {
        std::tie(c.a, c.b) = pair2(arg, where, c.dist == "normal" ? "mean, standard deviation" : "low, high");
        if (c.dist == "normal" ? c.b < 0 : c.b < c.a) fail(where, c.dist == "normal" ? "the standard deviation must be >= 0" : "needs low <= high");
        if (c.dist == "integer" && (c.a != std::floor(c.a) || c.b != std::floor(c.b) || std::fabs(c.a) > 1e15 || std::fabs(c.b) > 1e15))
            fail(where, "integer needs whole numbers within +-1e15");
    } else
        fail(where, "'" + c.dist + "' is not grid, uniform, normal, integer or choice");
    return c;
}

std::string draw(const SpecColumn& c, Draws& d) {
    if (c.dist == "uniform") return fmtValue(d.uniform(c.a, c.b));
    if (c.dist == "normal") return fmtValue(d.normal(c.a, c.b));
    if (c.dist == "integer") return std::to_string(d.integer(static_cast<long long>(c.a), static_cast<long long>(c.b)));
    return c.values[d.choice(c.values.size())]; // choice
}

std::vector<SpecColumn> readSpec(const ordered_json& j, const std::string& spec, const std::string& text, long& samples, std::string& prefix) {
    auto at = [&](const char* key) { return Where{spec, text, {key}, ""}; };
    for (const auto& [k, v] : j.items())
        if (k != "samples" && k != "id_prefix" && k != "columns") fail(Where{spec, text, {k}, ""}, "unknown key '" + k + "' (expected samples, id_prefix, columns)");
    if (j.contains("samples") && !j["samples"].is_number_integer()) fail(at("samples"), "samples must be a whole number");
    if (j.contains("id_prefix") && !j["id_prefix"].is_string()) fail(at("id_prefix"), "id_prefix must be a string");
    samples = j.value("samples", 1L);
    prefix = j.value("id_prefix", std::string("case"));
    if (samples < 1 || samples > 10000000) fail(at("samples"), "samples must be in 1 .. 1e7");
    if (!j.contains("columns") || !j["columns"].is_object()) fail(at("columns"), "expected an object 'columns'");
    std::vector<SpecColumn> cols;
    for (const auto& [k, v] : j["columns"].items()) cols.push_back(readColumn(k, v, spec, text));
    for (const char* req : {"model", "work"}) {
        bool found = false;
        for (const auto& c : cols) found = found || c.name == req;
        if (!found) fail(at("columns"), std::string("columns: no '") + req + "' (a case table needs model and work)");
    }
    for (const auto& c : cols)
        if (c.name == "case") fail(Where{spec, text, {"columns", "case"}, ""}, "columns: 'case' is generated (id_prefix and the case number)");
    return cols;
}

} // namespace

std::string generateCases(const std::string& specText, const std::string& spec, std::uint64_t seed) {
    ordered_json j;
    try {
        j = ordered_json::parse(specText);
    } catch (const nlohmann::json::exception& e) {
        std::string why;
        const int line = rotorsim::jsonloc::errorLine(specText, e, why);
        throw rotorsim::ModelError(spec, line, "", "not JSON: " + why);
    }
    if (!j.is_object()) fail(Where{spec, specText, {}, ""}, "expected a JSON object");
    long samples = 1;
    std::string prefix;
    const std::vector<SpecColumn> cols = readSpec(j, spec, specText, samples, prefix);
    long points = 1;
    for (const auto& c : cols)
        if (c.dist == "grid") points *= static_cast<long>(c.values.size());
    const long total = points * samples;
    if (total > 10000000) fail(Where{spec, specText, {"columns"}, ""}, "more than 1e7 cases");
    const int width = static_cast<int>(std::to_string(total).size());
    std::ostringstream out;
    out << "case";
    for (const auto& c : cols) out << "," << csvField(c.name);
    out << "\n";
    Draws d(seed);
    for (long n = 0; n < total; ++n) {
        std::string id = std::to_string(n + 1);
        out << csvField(prefix + std::string(static_cast<size_t>(width) - id.size(), '0') + id);
        long rest = n / samples; // the grid point: the first grid column varies slowest
        std::vector<size_t> at(cols.size(), 0);
        for (size_t k = cols.size(); k-- > 0;)
            if (cols[k].dist == "grid") {
                at[k] = static_cast<size_t>(rest % static_cast<long>(cols[k].values.size()));
                rest /= static_cast<long>(cols[k].values.size());
            }
        for (size_t k = 0; k < cols.size(); ++k) {
            const auto& c = cols[k];
            out << "," << csvField(c.dist == "constant" ? c.values[0] : c.dist == "grid" ? c.values[at[k]] : draw(c, d));
        }
        out << "\n";
    }
    return out.str();
}

} // namespace batch
