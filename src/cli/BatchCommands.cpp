// rotorsim batch CASES --out DIR [--resume], batch-gen SPEC --seed N --out CASES, batch-plot DIR.
#include "cli/BatchCommands.h"

#include "batch/BatchGen.h"
#include "batch/Csv.h"
#include "batch/CaseRun.h"
#include "batch/CaseTable.h"
#include "batch/Journal.h"
#include "batch/Parallel.h"
#include "cli/FlightTestCommands.h"

#include "rotorsim/Error.h"
#include "rotorsim/plugin/Plugin.h"

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace cli {

namespace {

namespace fs = std::filesystem;
using rotorsim::UsageError;

double secondsSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Rank 0's part before the cases run: DIR, the journal's finished cases (--resume), DIR/cases.csv.
/// Returns the cases still to run; \p records gets the resumed ones.
std::vector<int> prepare(const BatchArgs& a, const batch::CaseTable& t, std::vector<batch::Record>& records) {
    std::error_code ec;
    fs::create_directories(a.out, ec);
    if (!fs::is_directory(a.out)) throw UsageError("--out " + a.out + ": cannot create the directory");
    const std::string journal = (fs::path(a.out) / "journal").string();
    if (fs::exists(journal) && !a.resume)
        throw UsageError(journal + " exists (an earlier batch): --resume to run only its missing cases, or another --out");
    const auto done = a.resume ? batch::readJournal(journal) : std::map<std::string, batch::Record>{};
    std::vector<int> todo;
    for (const auto& c : t.cases) {
        const auto it = done.find(c.id);
        if (it != done.end() && it->second.row == c.row) {
            records[static_cast<size_t>(c.index)] = it->second;
            records[static_cast<size_t>(c.index)].resumed = true;
        } else
            todo.push_back(c.index);
    }
    const fs::path copy = fs::path(a.out) / "cases.csv";
    if (!(fs::exists(copy) && fs::equivalent(t.path, copy, ec))) fs::copy_file(t.path, copy, fs::copy_options::overwrite_existing, ec);
    if (ec) throw UsageError((fs::path(a.out) / "cases.csv").string() + ": cannot write: " + ec.message());
    return todo;
}

/// Rank 0's part after: results.csv, timings.csv, the summary line; the exit code.
int finish(const BatchArgs& a, const std::vector<batch::Record>& records, size_t resumed, int ranks, double wall) {
    batch::writeResults((fs::path(a.out) / "results.csv").string(), records);
    batch::writeTimings((fs::path(a.out) / "timings.csv").string(), records);
    int failed = 0;
    for (const auto& r : records) failed += r.result.status != "ok";
    std::printf("batch: %zu cases (%zu from the journal), %d failed; %d rank%s, %.1f s wall; %s/results.csv\n", records.size(), resumed, failed,
                ranks, ranks == 1 ? "" : "s", wall, a.out.c_str());
    return failed ? 5 : 0;
}

int runBatch(const BatchArgs& a, const batch::Parallel& p, const batch::CaseTable& t) {
    const auto w0 = std::chrono::steady_clock::now();
    std::vector<batch::Record> records(t.cases.size());
    std::vector<int> todo;
    std::string error;
    int code = 0;
    if (p.rank == 0) try {
            todo = prepare(a, t, records);
        } catch (const UsageError& e) {
            error = e.what(); // the other ranks are told to stop: todo is empty
            code = 2;
        }
    std::unique_ptr<batch::JournalWriter> journal;
    if (p.rank == 0 && error.empty()) journal = std::make_unique<batch::JournalWriter>((fs::path(a.out) / "journal").string());
    const auto run = [&](int i) {
        const auto c0 = std::chrono::steady_clock::now();
        const batch::Case& c = t.cases[static_cast<size_t>(i)];
        batch::Record r;
        r.id = c.id;
        r.row = c.row;
        r.result = batch::runCase(t, c, (fs::path(a.out) / c.id).string());
        r.rank = p.rank;
        r.wallSeconds = secondsSince(c0);
        return r;
    };
    size_t finished = t.cases.size() - todo.size();
    const auto done = [&](int i, const batch::Record& r) {
        journal->append(r);
        records[static_cast<size_t>(i)] = r;
        ++finished;
        std::printf("case %s: %s%s%s (rank %d, %.1f s; %zu of %zu)\n", r.id.c_str(), r.result.status.c_str(), r.result.message.empty() ? "" : ": ",
                    r.result.message.c_str(), r.rank, r.wallSeconds, finished, t.cases.size());
        std::fflush(stdout);
    };
    batch::distribute(p, todo, run, done);
    if (p.rank != 0) return 0;
    if (!error.empty()) {
        std::cerr << "rotorsim: error: " << error << "\n";
        return code;
    }
    return finish(a, records, t.cases.size() - todo.size(), p.size, secondsSince(w0));
}

} // namespace

CLI::App* addBatchCommand(CLI::App& app, BatchArgs& a) {
    auto* c = app.add_subcommand("batch", "run a case table (trim, linearize, fly SCRIPT per row; docs/batch.md), serially or over the "
                                          "ranks of mpirun: DIR/results.csv, DIR/timings.csv, DIR/CASE/; exit 5 when a case failed");
    c->add_option("cases", a.cases, "case table (CSV)")->required();
    c->add_option("--out", a.out, "output directory")->required();
    c->add_flag("--resume", a.resume, "run only the cases DIR/journal has no result for (an interrupted batch)");
    c->add_option("--plugin", a.plugins, "load an extension library before the models (repeatable)");
    return c;
}

CLI::App* addBatchGenCommand(CLI::App& app, BatchArgs& a) {
    auto* c = app.add_subcommand("batch-gen", "write a case table from a spec of constants, grids and seeded distributions (docs/batch.md)");
    c->add_option("spec", a.spec, "spec file (JSON)")->required();
    c->add_option("--seed", a.seedText, "seed of the random draws (std::mt19937_64): an integer 0 .. 18446744073709551615")->required();
    c->add_option("--out", a.out, "case table to write (CSV)")->required();
    return c;
}

CLI::App* addBatchPlotCommand(CLI::App& app, BatchArgs& a) {
    auto* c = app.add_subcommand("batch-plot", "plot a batch's results against its case table: DIR/results.png (scripts/plot_batch.py)");
    c->add_option("dir", a.dir, "the batch's output directory")->required();
    c->add_option("--x", a.plotX, "the case-table column on the x axis (default: the first numeric one that varies)");
    c->add_option("--y", a.plotY, "result columns, comma-separated (default: up to 6 numeric ones that vary)");
    c->add_flag("--hist", a.hist, "histograms of the --y columns instead (a Monte-Carlo study)");
    c->add_option("--out", a.plotOut, "the plot file (default DIR/results.png)");
    return c;
}

int cmdBatch(const BatchArgs& a) {
    const batch::Parallel p = batch::startParallel();
    int code = 0;
    std::string error;
    batch::CaseTable table;
    try {
        for (const auto& f : a.plugins) rotorsim::plugin::loadPlugin(f);
        table = batch::readCaseTable(a.cases);
    } catch (const rotorsim::ModelError& e) {
        error = e.what();
        code = 1;
    } catch (const std::exception& e) {
        error = e.what();
        code = 2;
    }
    if (!batch::allRanks(p, code == 0)) { // every rank reads the table: all go on, or none
        if (p.rank == 0) std::cerr << "rotorsim: error: " << (error.empty() ? "another rank could not read " + a.cases : error) << "\n";
        return batch::stopParallel(p, code ? code : 1);
    }
    try {
        code = runBatch(a, p, table);
    } catch (const std::exception& e) {
        batch::abortParallel(p, e.what());
    }
    return batch::stopParallel(p, code);
}

/// A decimal integer 0 .. 2^64 - 1, refused beyond (CLI11 wraps "-1" and saturates an overflow).
static std::uint64_t parseSeed(const std::string& text) {
    errno = 0;
    char* end = nullptr;
    const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
    if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || errno == ERANGE || *end)
        throw UsageError("--seed must be an integer 0 .. 18446744073709551615, got '" + text.substr(0, 40) + "'");
    return v;
}

int cmdBatchGen(const BatchArgs& a) {
    const std::string table = batch::generateCases(batch::readBoundedText(a.spec, 16u << 20, "spec"), a.spec, parseSeed(a.seedText)); // 16 MiB: a model file's limit
    std::ofstream o(a.out, std::ios::binary);
    o << table;
    if (!o) throw UsageError("--out " + a.out + ": cannot write");
    return 0;
}

int cmdBatchPlot(const BatchArgs& a) {
    std::vector<std::string> args{a.dir};
    if (!a.plotX.empty()) args.insert(args.end(), {"--x", a.plotX});
    if (!a.plotY.empty()) args.insert(args.end(), {"--y", a.plotY});
    if (a.hist) args.push_back("--hist");
    if (!a.plotOut.empty()) args.insert(args.end(), {"--out", a.plotOut});
    if (!runPlot("plot_batch.py", args)) throw UsageError("plotting " + a.dir + " failed: plot_batch.py needs /usr/bin/python3 with matplotlib");
    return 0;
}

} // namespace cli
