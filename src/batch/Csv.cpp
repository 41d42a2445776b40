#include "batch/Csv.h"

#include "model/BoundedRead.h"
#include "rotorsim/Error.h"

#include <cmath>
#include <cstdio>
#include <sstream>


namespace batch {

namespace {

std::string trim(const std::string& s) {
    const auto a = s.find_first_not_of(" \t");
    if (a == std::string::npos) return "";
    return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

std::vector<std::string> splitLine(const std::string& line, const std::string& file, int lineNo) {
    std::vector<std::string> cells;
    size_t i = 0;
    for (;;) {
        std::string cell;
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        if (i < line.size() && line[i] == '"') {
            for (++i;; ++i) {
                if (i >= line.size()) throw rotorsim::ModelError(file, lineNo, "", "a quoted field has no closing quote");
                if (line[i] == '"' && i + 1 < line.size() && line[i + 1] == '"') cell += line[i++];
                else if (line[i] == '"') break;
                else cell += line[i];
            }
            ++i;
            while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
            if (i < line.size() && line[i] != ',') throw rotorsim::ModelError(file, lineNo, "", "text after a closing quote (expected a comma)");
        } else {
            const size_t e = line.find(',', i);
            cell = trim(line.substr(i, e == std::string::npos ? std::string::npos : e - i));
            i = e == std::string::npos ? line.size() : e;
        }
        cells.push_back(cell);
        if (i >= line.size()) return cells;
        ++i; // the comma
    }
}

} // namespace

std::vector<CsvRow> parseCsv(const std::string& text, const std::string& sourceName) {
    std::vector<CsvRow> rows;
    std::istringstream in(text);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        const std::string t = trim(line);
        if (t.empty() || t[0] == '#') continue;
        rows.push_back({n, line, splitLine(line, sourceName, n)});
    }
    return rows;
}

std::string csvField(const std::string& s) {
    const bool quote = s.find_first_of(",\"\n\r") != std::string::npos || (!s.empty() && (s.front() == ' ' || s.back() == ' '));
    if (!quote) return s;
    std::string q = "\"";
    for (char c : s) {
        if (c == '"') q += '"';
        q += (c == '\n' || c == '\r') ? ' ' : c;
    }
    return q + "\"";
}

std::string fmtValue(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v < 0 ? "-inf" : "inf";
    char b[40];
    std::snprintf(b, sizeof b, "%.10g", v);
    return b;
}

std::string readBoundedText(const std::string& path, size_t maxBytes, const std::string& what) {
    rotorsim::BoundedRead r = rotorsim::readBoundedRegularFile(path, maxBytes, what, "cannot read the " + what);
    if (!r.opened) throw rotorsim::UsageError(path + ": cannot read the " + what);
    if (!r.why.empty()) throw rotorsim::ModelError(path, 1, "", r.why);
    return std::move(r.text);
}

} // namespace batch
