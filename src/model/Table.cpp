#include "model/Table.h"

#include "model/BoundedRead.h"
#include "rotorsim/Math.h"

#include "rotorsim/Error.h"
#include "rotorsim/Model.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>


namespace rotorsim {

double Table1::eval(double xq) const { return interpolateLinear(x, y, xq); }

std::string readBoundedFile(const std::string& path, size_t maxBytes, const std::string& what, const std::string& refFile,
                            int refLine, const std::string& refElement) {
    auto fail = [&](const std::string& why) -> void {
        if (refFile.empty()) throw ModelError(path, 1, "", why);
        throw ModelError(refFile, refLine, refElement, what + " '" + path + "': " + why);
    };
    BoundedRead r = readBoundedRegularFile(path, maxBytes, what, "cannot read " + what);
    if (!r.opened) fail("cannot open " + what);
    if (!r.why.empty()) fail(r.why);
    return std::move(r.text);
}

std::vector<std::vector<double>> readCsv(const std::string& path, const std::string& refFile,
                                         int refLine, const std::string& refElement, std::vector<int>* rowLines) {
    std::istringstream in(readBoundedFile(path, kMaxTableFileBytes, "table file", refFile, refLine, refElement));
    std::vector<std::vector<double>> rows;
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line)) {
        if (rows.size() >= kMaxTableRows)
            throw ModelError(path, lineNo + 1, refElement, "more than " + std::to_string(kMaxTableRows) + " rows (table referenced from " +
                                                                 refFile + ":" + std::to_string(refLine) + ")");
        ++lineNo;
        const auto hash = line.find('#');
        if (hash != std::string::npos) line.erase(hash);
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        std::vector<double> row;
        std::stringstream ss(line);
        std::string cell;
        while (std::getline(ss, cell, ',')) {
            if (row.size() >= kMaxTableColumns)
                throw ModelError(path, lineNo, refElement, "more than " + std::to_string(kMaxTableColumns) + " cells in a row (table referenced from " +
                                                               refFile + ":" + std::to_string(refLine) + ")");
            const auto b = cell.find_first_not_of(" \t\r");
            if (b == std::string::npos) {
                row.push_back(std::numeric_limits<double>::quiet_NaN());
                continue;
            }
            cell = cell.substr(b, cell.find_last_not_of(" \t\r") - b + 1);
            char* end = nullptr;
            const double v = std::strtod(cell.c_str(), &end);
            if (*end != '\0')
                throw ModelError(path, lineNo, refElement,
                                 "non-numeric cell '" + cell + "' (table referenced from " +
                                     refFile + ":" + std::to_string(refLine) + ")");
            if (!std::isfinite(v))
                throw ModelError(path, lineNo, refElement,
                                 "cell '" + cell + "' is not a finite number (table referenced from " +
                                     refFile + ":" + std::to_string(refLine) + ")");
            row.push_back(v);
        }
        rows.push_back(row);
        if (rowLines) rowLines->push_back(lineNo);
    }
    if (rows.empty())
        throw ModelError(refFile, refLine, refElement, "table file '" + path + "' has no rows");
    return rows;
}

} // namespace rotorsim
