// CSV reading and writing for the batch tables (RFC 4180 fields: comma-separated, a field with a
// comma, a quote or leading/trailing spaces is double-quoted and its quotes doubled). Lines that
// start with '#' and blank lines are skipped; a quoted field may not span lines.
#pragma once
#include <string>
#include <vector>

namespace batch {

struct CsvRow {
    int line = 0;                   ///< 1-based line in the file
    std::string text;               ///< the line as written (without the line end)
    std::vector<std::string> cells; ///< unquoted; unquoted cells are trimmed of spaces
};

/// The rows of \p text (the header first). ModelError "SOURCE:LINE: reason" for an unterminated
/// quote or text after a closing quote.
std::vector<CsvRow> parseCsv(const std::string& text, const std::string& sourceName);
/// \p s as one CSV field (quoted when it must be).
std::string csvField(const std::string& s);
/// The whole text of a regular file of at most \p maxBytes (a case table, a spec), read once: a
/// directory, a device (/dev/zero), a FIFO or a larger file is a ModelError "PATH:1: reason",
/// nothing blocks or reads without bound (as the model reader's files, docs/model-format.md
/// "Limits"); a file that cannot be opened is a UsageError.
std::string readBoundedText(const std::string& path, size_t maxBytes, const std::string& what);
/// A number as the batch tables write it: %.10g ("nan", "inf", "-inf" for the non-finite).
std::string fmtValue(double v);

} // namespace batch
