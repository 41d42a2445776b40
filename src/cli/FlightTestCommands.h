// rotorsim fly and rotorsim freqresp: the flight-test subcommands (docs/scripts.md). Public API only.
#pragma once
#include "rotorsim/Model.h"
#include "rotorsim/Script.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <functional>

#include <string>
#include <vector>

namespace cli {

struct FlyArgs {
    std::string model, script, out;
    std::vector<std::string> plugins;
    bool json = false;
};

struct FreqrespArgs {
    std::string csv, input, output, out, model, modelInput, modelOutput, detrend = "linear";
    double windowS = 0, overlap = 0.5, from = -1, to = -1, fMin = 0, fMax = 0, coherenceMin = 0.8, modelScale = 1;
    bool json = false;
};

/// Where the plotting scripts are: $ROTORSIM_SCRIPTS, else the source tree's scripts/.
std::string plotScriptsDir();
/// Runs /usr/bin/python3 SCRIPT ARGS... (each argument quoted); false when it fails.
bool runPlot(const std::string& script, const std::vector<std::string>& args);

CLI::App* addFlyCommand(CLI::App& app, FlyArgs& a);
CLI::App* addFreqrespCommand(CLI::App& app, FreqrespArgs& a);
/// Exit codes: 0 every criterion passed, 7 a criterion failed, 4 the script needs a trim and none is available,
/// 3 diverged; ModelError (1) and UsageError (2) propagate to main.
int cmdFly(const FlyArgs& a);

/// What `rotorsim fly` does, without printing or plotting: flies \p script on \p fileModel (built
/// airborne when the script starts from a trim), \p setup (may be empty) called on the simulation
/// before the script runs; writes DIR/run.csv and DIR/criteria.json (the report). NoTrimError,
/// DivergenceError, UsageError propagate.
struct FlyOutcome {
    rotorsim::ScriptResult result;
    nlohmann::json report; ///< what criteria.json holds
};
FlyOutcome flyScript(const rotorsim::ModelDesc& fileModel, const rotorsim::ScriptDesc& script, const std::string& dir,
                     const std::function<void(rotorsim::Simulation&)>& setup, std::function<void(double, double)> progress);
int cmdFreqresp(const FreqrespArgs& a);

} // namespace cli
