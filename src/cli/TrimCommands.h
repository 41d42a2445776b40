// rotorsim trim, trim-sweep and linearize (docs/trim.md). Public API only.
#pragma once
#include "rotorsim/Trim.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <functional>

#include <string>
#include <vector>

namespace cli {

/// A number as an error message echoes it: %.6g (std::to_string writes 1e300 with 300 digits).
inline std::string numText(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", v);
    return b;
}

struct TrimArgs {
    std::string model, speeds, out;
    std::vector<std::string> plugins;
    double speedKt = 0, climbFpm = 0, gammaDeg = 0, turnRateDps = 0, sideslipDeg = 0, altitudeM = 0, isaDevC = 0;
    bool json = false, noCheck = false, fullOrder = false;
};

CLI::App* addTrimCommand(CLI::App& app, TrimArgs& a);
CLI::App* addTrimSweepCommand(CLI::App& app, TrimArgs& a);
CLI::App* addLinearizeCommand(CLI::App& app, TrimArgs& a);
/// Exit codes: 0 trimmed, 4 no trim (the constraint that ran out is printed); ModelError (1) and
/// UsageError (2) propagate to main, DivergenceError (3) too.
int cmdTrim(const CLI::App& sc, const TrimArgs& a);
int cmdTrimSweep(const CLI::App& sc, const TrimArgs& a);
int cmdLinearize(const CLI::App& sc, const TrimArgs& a);

/// The range checks of a trim condition (the trim commands' and the batch's): UsageError "NAME must
/// be ..., got V", NAME = \p name of the option's base name ("speed-kt", "climb-fpm", ...).
/// One of gamma and climb may be NaN (not given) when the other is finite; the altitude may be NaN
/// (the model's own, a script's default) when \p modelAltitude.
void checkTrimRequest(const rotorsim::TrimRequest& q, const std::function<std::string(const char*)>& name, bool modelAltitude);
/// What `rotorsim trim --json` prints for \p r (wall_s included).
nlohmann::ordered_json trimJson(const rotorsim::TrimResult& r);
/// What `rotorsim linearize --json` prints.
nlohmann::ordered_json linearizeJson(double speedKt, const rotorsim::Linearization& lin, const rotorsim::LinearizeOptions& lo,
                                     const rotorsim::TrimResult& r);

} // namespace cli
