// The batch's case table (docs/batch.md, "The case table"): one row a case; the columns `case`,
// `model`, `work` (trim, linearize or "fly SCRIPT"), trim-condition columns, model-file columns and
// property overrides (any column whose name has a '/': a property path, `rotorsim props MODEL`).
// Structural faults are ModelError "FILE:LINE: reason" (the batch exits 1); a cell's value is read
// when its case runs, so a bad value fails only that case.
#pragma once
#include "batch/Csv.h"

#include <string>
#include <vector>

namespace batch {

enum class Work { Trim, Linearize, Fly };

/// What a column of the table is.
enum class ColumnKind {
    Id, Model, Work,
    Trim,          ///< a trim condition: speed_kt, climb_fpm, gamma_deg, turn_rate_dps, sideslip_deg, altitude_m, isa_dev_c
    PartMass,      ///< mass_kg@PART: the part's mass [kg] (its centre of mass and inertia as in the file)
    TurbulenceSeed,///< turbulence_seed: the <turbulence> seed (integer >= 0)
    TurbulenceSigma, ///< turbulence_sigma_m_s: Dryden turbulence with this rms on u, v and w [m/s]
    Property       ///< a property path, written at the start of the case
};

struct Column {
    std::string name;
    ColumnKind kind = ColumnKind::Property;
    std::string part; ///< PartMass
};

struct Case {
    int index = 0;        ///< 0-based, in table order
    int line = 0;         ///< in the table file
    std::string id, model, script, row; ///< row: the line as written (the journal's fingerprint)
    Work work = Work::Trim;
    std::vector<std::string> cells; ///< the table's columns' order
};

struct CaseTable {
    std::string path;
    std::vector<Column> columns;
    std::vector<Case> cases;
};

CaseTable readCaseTable(const std::string& path);
CaseTable parseCaseTable(const std::string& text, const std::string& sourceName);

/// The trim-condition column names (the `trim` command's options without the dashes, '-' as '_').
const std::vector<std::string>& trimColumnNames();

} // namespace batch
