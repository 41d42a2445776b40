// A linear model to compare a measured frequency response with (rotorsim/FrequencyResponse.h): a
// transfer function or the state space of `rotorsim linearize --json`, evaluated at s = j 2 pi f
// [Tischler & Remple, "Aircraft and Rotorcraft System Identification", 2nd ed. 2012: transfer-function
// and state-space model identification, where a model's response is overlaid on the identified one].
#include "model/JsonLocate.h"
#include "model/Table.h"
#include "rotorsim/Error.h"
#include "rotorsim/FrequencyResponse.h"

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>

namespace rotorsim {

namespace {
constexpr double kPi = 3.14159265358979323846;
using nlohmann::json;

/// The file's text and name: every error names the file and the line of the value it is about.
struct Source {
    std::string path, text;
};
/// The keys (objects) and 0-based indices (arrays, written "[i]") from the document to a value.
using JsonPath = jsonloc::Path;

/// Bounds of what the evaluation does per frequency (an LU of the state matrix).
constexpr size_t kMaxStates = 1000;

[[noreturn]] void fail(const Source& s, const JsonPath& at, const std::string& why) {
    std::string name;
    for (const auto& step : at) name += step.front() == '[' ? step : (name.empty() ? "" : "/") + step;
    throw ModelError(s.path, jsonloc::lineOf(s.text, at), name, why);
}

JsonPath operator+(JsonPath p, const std::string& step) {
    p.push_back(step);
    return p;
}
std::string item(size_t i) { return "[" + std::to_string(i) + "]"; }

const json& member(const Source& s, const json& j, const JsonPath& at, const std::string& key) {
    if (!j.contains(key)) fail(s, at, "no '" + key + "'");
    return j[key];
}

double finite(const Source& s, const json& x, const JsonPath& at) {
    if (!x.is_number()) fail(s, at, "expected a number, got " + x.dump().substr(0, 40));
    const double v = x.get<double>();
    if (!std::isfinite(v) || std::fabs(v) > 1e300) fail(s, at, "is not a finite number within +-1e300");
    return v;
}

std::vector<double> numbers(const Source& s, const json& j, const JsonPath& at) {
    if (!j.is_array()) fail(s, at, "must be a list of numbers");
    std::vector<double> v;
    for (size_t i = 0; i < j.size(); ++i) v.push_back(finite(s, j[i], at + item(i)));
    return v;
}

/// The list of rows \p key of \p j: \p rows rows of \p cols numbers.
std::vector<std::vector<double>> matrix(const Source& s, const json& j, const JsonPath& at, size_t rows, size_t cols) {
    const json& m = member(s, j, JsonPath(at.begin(), at.end() - 1), at.back());
    if (!m.is_array()) fail(s, at, "must be a list of rows (lists of numbers)");
    if (m.size() != rows) fail(s, at, "has " + std::to_string(m.size()) + " rows, expected " + std::to_string(rows));
    std::vector<std::vector<double>> out;
    for (size_t i = 0; i < m.size(); ++i) {
        out.push_back(numbers(s, m[i], at + item(i)));
        if (out.back().size() != cols)
            fail(s, at + item(i), "row " + std::to_string(i + 1) + " has " + std::to_string(out.back().size()) + " numbers, expected " + std::to_string(cols));
    }
    return out;
}

std::vector<std::string> names(const Source& s, const json& j, const JsonPath& at) {
    const json& v = member(s, j, JsonPath(at.begin(), at.end() - 1), at.back());
    if (!v.is_array()) fail(s, at, "must be a list of names");
    if (v.size() > kMaxStates) fail(s, at, "more than " + std::to_string(kMaxStates) + " names");
    std::vector<std::string> out;
    for (size_t i = 0; i < v.size(); ++i) {
        if (!v[i].is_string()) fail(s, at + item(i), "must be a name (a string)");
        out.push_back(v[i].get<std::string>());
    }
    return out;
}

size_t indexOf(const Source& s, const std::vector<std::string>& names, const std::string& key, const std::string& name) {
    std::string all;
    for (size_t i = 0; i < names.size(); ++i) {
        if (names[i] == name) return i;
        all += (all.empty() ? "" : ", ") + names[i];
    }
    throw UsageError(s.path + ": no '" + name + "' in " + key + " (" + all + ")");
}

/// The state space's column of B for \p input and row of C (or the state) for \p output.
void readStateSpace(const Source& s, const json& j, const std::string& input, const std::string& output, LinearModel& m) {
    const auto states = names(s, j, {"states"}), controls = names(s, j, {"controls"});
    const size_t n = states.size(), nu = controls.size();
    m.A = matrix(s, j, {"A"}, n, n);
    const auto B = matrix(s, j, {"B"}, n, nu);
    const size_t iu = indexOf(s, controls, "controls", input);
    for (const auto& row : B) m.b.push_back(row[iu]);
    if (j.contains("outputs") && j.contains("C")) {
        const auto outputs = names(s, j, {"outputs"});
        const size_t iy = indexOf(s, outputs, "outputs", output);
        m.c = matrix(s, j, {"C"}, outputs.size(), n).at(iy);
        if (j.contains("D")) m.d = matrix(s, j, {"D"}, outputs.size(), nu).at(iy).at(iu);
    } else {
        m.c.assign(n, 0.0);
        m.c[indexOf(s, states, "states", output)] = 1;
    }
    m.description = "state space: " + output + " / " + input;
}

/// d(blade angle k)/d(input): 1 for a blade angle of "controls", or a pilot's control of
/// "control_properties" through the "gearing".
std::vector<double> inputWeights(const Source& s, const json& j, const std::vector<std::string>& controls, const std::string& input) {
    std::vector<double> weights(controls.size(), 0.0);
    const auto props = j.contains("control_properties") ? names(s, j, {"control_properties"}) : std::vector<std::string>{};
    if (std::find(props.begin(), props.end(), input) != props.end()) {
        const size_t ip = indexOf(s, props, "control_properties", input);
        const auto gear = matrix(s, j, {"gearing"}, controls.size(), props.size());
        for (size_t k = 0; k < controls.size(); ++k) weights[k] = gear[k][ip];
    } else {
        weights[indexOf(s, controls, "controls", input)] = 1;
    }
    return weights;
}

/// The sampled full-order model: Phi, the Gamma column of \p input, the C row of \p output.
void readFullOrder(const Source& s, const json& j, const std::string& input, const std::string& output, LinearModel& m) {
    const json& f = j["full_order"];
    const JsonPath at{"full_order"};
    if (!f.is_object()) fail(s, at, "must be an object (Phi, Gamma, C, period_s)");
    const auto states = names(s, j, {"states"}), controls = names(s, j, {"controls"});
    const json& phi = member(s, f, at, "Phi");
    const size_t n = phi.is_array() ? phi.size() : 0;
    if (n > kMaxStates) fail(s, at + "Phi", "more than " + std::to_string(kMaxStates) + " states");
    m.A = matrix(s, f, at + "Phi", n, n);
    const auto G = matrix(s, f, at + "Gamma", n, controls.size()), C = matrix(s, f, at + "C", states.size(), n);
    const auto weights = inputWeights(s, j, controls, input);
    m.b.assign(n, 0.0);
    for (size_t i = 0; i < n; ++i)
        for (size_t k = 0; k < controls.size(); ++k) m.b[i] += G[i][k] * weights[k];
    m.c = C[indexOf(s, states, "states", output)];
    m.periodS = finite(s, member(s, f, at, "period_s"), at + "period_s");
    if (!(m.periodS > 0)) fail(s, at + "period_s", "must be positive");
    m.description = "full-order sampled model: " + output + " / " + input;
}

/// The parsed document; a syntax error at its line (jsonloc::errorLine).
json parseSource(const Source& s) {
    try {
        return json::parse(s.text);
    } catch (const json::exception& e) {
        std::string why;
        const int line = jsonloc::errorLine(s.text, e, why);
        throw ModelError(s.path, line, "", "not JSON: " + why);
    }
}

void readTransferFunction(const Source& s, const json& j, LinearModel& m) {
    m.numerator = numbers(s, j["numerator"], {"numerator"});
    m.denominator = numbers(s, member(s, j, {"numerator"}, "denominator"), {"denominator"});
    if (m.numerator.empty()) fail(s, {"numerator"}, "a transfer function needs a non-empty numerator");
    if (m.denominator.empty() || m.denominator.front() == 0)
        fail(s, {"denominator"}, "a transfer function needs a denominator with a non-zero leading coefficient");
    m.description = "transfer function";
}
/// Phi, b, c at z: c (zI - Phi)^-1 b, with the zero-order hold's lag taken out.
std::complex<double> evaluateSampled(const LinearModel& m, double f) {
    const double wT = 2 * kPi * f * m.periodS;
    const std::complex<double> z = std::exp(std::complex<double>(0, wT));
    const Eigen::Index n = static_cast<Eigen::Index>(m.A.size());
    Eigen::MatrixXcd M(n, n);
    Eigen::VectorXcd b(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        for (Eigen::Index k = 0; k < n; ++k) M(i, k) = (i == k ? z : 0.0) - m.A[size_t(i)][size_t(k)];
        b(i) = m.b[size_t(i)];
    }
    const Eigen::VectorXcd x = M.partialPivLu().solve(b);
    std::complex<double> y = 0;
    for (Eigen::Index i = 0; i < n; ++i) y += m.c[size_t(i)] * x(i);
    const std::complex<double> hold = wT > 1e-9 ? std::complex<double>(0, wT) / (1.0 - std::exp(std::complex<double>(0, -wT))) : 1.0;
    return y * hold;
}
} // namespace

LinearModel loadLinearModel(const std::string& path, const std::string& input, const std::string& output) {
    const Source s{path, readBoundedFile(path, kMaxModelFileBytes, "linear-model file")};
    const json j = parseSource(s);
    if (!j.is_object()) fail(s, {}, "expected a JSON object: a transfer function (numerator, denominator) or a state space (states, controls, A, B)");
    LinearModel m;
    if (j.contains("delay_s")) m.delayS = finite(s, j["delay_s"], {"delay_s"});
    if (!(m.delayS >= 0)) fail(s, {"delay_s"}, "must not be negative");
    if (j.contains("numerator")) {
        readTransferFunction(s, j, m);
        return m;
    }
    if (!j.contains("A") || !j.contains("states") || !j.contains("controls"))
        fail(s, {}, "expected a transfer function (numerator, denominator) or a state space (states, controls, A, B)");
    if (j.contains("full_order")) readFullOrder(s, j, input, output, m);
    else readStateSpace(s, j, input, output, m);
    return m;
}

std::complex<double> evaluateLinearModel(const LinearModel& m, double f) {
    const std::complex<double> s(0, 2 * kPi * f);
    const std::complex<double> delay = std::exp(-s * m.delayS) * m.scale;
    if (m.periodS > 0) return evaluateSampled(m, f) * delay;
    if (m.A.empty()) {
        auto poly = [&](const std::vector<double>& c) {
            std::complex<double> v = 0;
            for (double a : c) v = v * s + a;
            return v;
        };
        return poly(m.numerator) / poly(m.denominator) * delay;
    }
    const Eigen::Index n = static_cast<Eigen::Index>(m.A.size());
    Eigen::MatrixXcd M(n, n);
    Eigen::VectorXcd b(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        for (Eigen::Index k = 0; k < n; ++k) M(i, k) = (i == k ? s : 0.0) - m.A[i][k];
        b(i) = m.b[i];
    }
    const Eigen::VectorXcd x = M.partialPivLu().solve(b);
    std::complex<double> y = m.d;
    for (Eigen::Index i = 0; i < n; ++i) y += m.c[i] * x(i);
    return y * delay;
}

ModelComparison compareWithModel(const FrequencyResponse& r, const LinearModel& m, double minCoherence) {
    ModelComparison c;
    std::vector<double> wrapped;
    for (double f : r.frequencyHz) {
        const auto h = evaluateLinearModel(m, f);
        if (!std::isfinite(std::abs(h)) || std::abs(h) == 0)
            throw UsageError("the linear model's response at " + std::to_string(f) + " Hz is " + (std::abs(h) == 0 ? "zero" : "not finite") +
                             " (a pole or a zero on the imaginary axis, or coefficients beyond double's range)");
        c.magnitudeDb.push_back(20 * std::log10(std::abs(h)));
        wrapped.push_back(std::arg(h) * 180 / kPi);
    }
    c.phaseDeg = unwrapPhaseDeg(wrapped);
    for (size_t i = 0; i < r.frequencyHz.size(); ++i) {
        if (r.coherence[i] < minCoherence) continue;
        if (c.points++ == 0) c.fLowHz = r.frequencyHz[i];
        c.fHighHz = r.frequencyHz[i];
        c.maxMagnitudeErrorDb = std::max(c.maxMagnitudeErrorDb, std::abs(r.magnitudeDb[i] - c.magnitudeDb[i]));
        c.maxPhaseErrorDeg = std::max(c.maxPhaseErrorDeg, std::abs(std::remainder(r.phaseDeg[i] - c.phaseDeg[i], 360.0)));
    }
    return c;
}

} // namespace rotorsim
