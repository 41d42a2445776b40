// One case of a batch: the model with the case's model-file columns, the property overrides, then
// the trim, the linear model or the script, through the same library entry points (and CLI helpers)
// as `rotorsim trim`, `linearize` and `fly`. Plain C++ on the public API.
#pragma once
#include "batch/CaseTable.h"

#include <string>
#include <vector>

namespace batch {

/// What a case produced. Values are formatted (fmtValue) where they are computed, so that a result
/// read back from the journal is the same text.
struct CaseResult {
    std::string status = "ok"; ///< ok, no_trim, diverged, criterion_failed, error (docs/batch.md)
    std::string message;       ///< why, when not ok (one line)
    std::vector<std::string> columns, values;
};

/// Runs case \p c of \p table; its own outputs go to CASEDIR (created). Never throws for a fault of
/// the case: the fault is the result's status and message.
CaseResult runCase(const CaseTable& table, const Case& c, const std::string& caseDir);

} // namespace batch
