// rotorsim batch, batch-gen and batch-plot (docs/batch.md). The batch code is src/batch/.
#pragma once
#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace cli {

struct BatchArgs {
    std::string cases, out, spec, dir;
    std::vector<std::string> plugins;
    std::string plotX, plotY, plotOut; ///< batch-plot
    bool hist = false;
    std::string seedText; ///< batch-gen --seed, checked by parseSeed
    bool resume = false;
};

CLI::App* addBatchCommand(CLI::App& app, BatchArgs& a);
CLI::App* addBatchGenCommand(CLI::App& app, BatchArgs& a);
CLI::App* addBatchPlotCommand(CLI::App& app, BatchArgs& a);
/// Exit codes: 0 every case ok, 5 a case failed (its row says why), 1 a malformed case table,
/// 2 a bad command line (a journal in DIR without --resume). Under MPI every rank returns rank 0's code.
int cmdBatch(const BatchArgs& a);
int cmdBatchGen(const BatchArgs& a);
int cmdBatchPlot(const BatchArgs& a);

} // namespace cli
