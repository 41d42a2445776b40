#include "batch/CaseTable.h"

#include "rotorsim/Error.h"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

namespace batch {

namespace {

using rotorsim::ModelError;

Column classify(const std::string& name, const std::string& file, int line) {
    Column c{name, ColumnKind::Property, ""};
    const auto& trims = trimColumnNames();
    if (name == "case") c.kind = ColumnKind::Id;
    else if (name == "model") c.kind = ColumnKind::Model;
    else if (name == "work") c.kind = ColumnKind::Work;
    else if (std::find(trims.begin(), trims.end(), name) != trims.end()) c.kind = ColumnKind::Trim;
    else if (name.rfind("mass_kg@", 0) == 0 && name.size() > 8) {
        c.kind = ColumnKind::PartMass;
        c.part = name.substr(8);
    } else if (name == "turbulence_seed") c.kind = ColumnKind::TurbulenceSeed;
    else if (name == "turbulence_sigma_m_s") c.kind = ColumnKind::TurbulenceSigma;
    else if (name.find('/') == std::string::npos)
        throw ModelError(file, line, "", "column '" + name + "': not a known column (case, model, work, a trim condition, mass_kg@PART, "
                                         "turbulence_seed, turbulence_sigma_m_s) nor a property path (it has no '/')");
    return c;
}

bool validId(const std::string& id) {
    if (id.empty() || id == "." || id == "..") return false;
    return std::all_of(id.begin(), id.end(), [](char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.'; });
}

void readWork(Case& c, const std::string& text, const std::string& file) {
    if (text == "trim") c.work = Work::Trim;
    else if (text == "linearize") c.work = Work::Linearize;
    else if (text.rfind("fly ", 0) == 0 && text.find_first_not_of(' ', 4) != std::string::npos) {
        c.work = Work::Fly;
        c.script = text.substr(text.find_first_not_of(' ', 4));
    } else
        throw ModelError(file, c.line, "", "column 'work': '" + text + "' is not trim, linearize or 'fly SCRIPT'");
}

int columnOf(const std::vector<Column>& cols, ColumnKind k) {
    for (size_t i = 0; i < cols.size(); ++i)
        if (cols[i].kind == k) return static_cast<int>(i);
    return -1;
}

} // namespace

const std::vector<std::string>& trimColumnNames() {
    static const std::vector<std::string> names{"speed_kt", "climb_fpm", "gamma_deg", "turn_rate_dps", "sideslip_deg", "altitude_m", "isa_dev_c"};
    return names;
}

CaseTable parseCaseTable(const std::string& text, const std::string& file) {
    const auto rows = parseCsv(text, file);
    if (rows.empty()) throw ModelError(file, 0, "", "no header row (expected at least the columns case, model, work)");
    CaseTable t;
    t.path = file;
    std::set<std::string> seen;
    for (const auto& name : rows[0].cells) {
        if (name.empty()) throw ModelError(file, rows[0].line, "", "a column has no name");
        if (!seen.insert(name).second) throw ModelError(file, rows[0].line, "", "column '" + name + "' appears twice");
        t.columns.push_back(classify(name, file, rows[0].line));
    }
    const int id = columnOf(t.columns, ColumnKind::Id), model = columnOf(t.columns, ColumnKind::Model), work = columnOf(t.columns, ColumnKind::Work);
    for (const char* req : {"case", "model", "work"})
        if (!seen.count(req)) throw ModelError(file, rows[0].line, "", std::string("the header has no column '") + req + "'");
    std::set<std::string> ids;
    for (size_t r = 1; r < rows.size(); ++r) {
        Case c;
        c.index = static_cast<int>(t.cases.size());
        c.line = rows[r].line;
        c.row = rows[r].text;
        c.cells = rows[r].cells;
        if (c.cells.size() != t.columns.size())
            throw ModelError(file, c.line, "", std::to_string(c.cells.size()) + " cells, the header has " + std::to_string(t.columns.size()) + " columns");
        c.id = c.cells[id];
        if (!validId(c.id)) throw ModelError(file, c.line, "", "column 'case': '" + c.id + "' is not a case id (letters, digits, '_', '-', '.'; it names the case's directory)");
        if (!ids.insert(c.id).second) throw ModelError(file, c.line, "", "column 'case': '" + c.id + "' appears twice");
        c.model = c.cells[model];
        if (c.model.empty()) throw ModelError(file, c.line, "", "column 'model': empty (expected a model file)");
        readWork(c, c.cells[work], file);
        t.cases.push_back(std::move(c));
    }
    if (t.cases.empty()) throw ModelError(file, rows[0].line, "", "no cases below the header");
    return t;
}

CaseTable readCaseTable(const std::string& path) {
    return parseCaseTable(readBoundedText(path, 64u << 20, "case table"), path); // 64 MiB: a CSV table's limit
}

} // namespace batch
