// The batch's files in DIR (docs/batch.md): the journal (one JSON line per finished case, appended
// and flushed as each result arrives, so a batch that dies keeps what it finished), results.csv (one
// row per case in table order: depends on the cases alone) and timings.csv (rank and wall time).
#pragma once
#include "batch/CaseRun.h"
#include "batch/CaseTable.h"

#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace batch {

struct Record {
    std::string id, row;  ///< the case and its table row as written (a changed row is run again)
    CaseResult result;
    int rank = 0;
    double wallSeconds = 0;
    bool resumed = false; ///< read from the journal, not run by this invocation
};

std::string encodeRecord(const Record& r);
/// false when \p line is not a whole record (the last line of a journal whose writer died)
bool decodeRecord(const std::string& line, Record& r);

/// The journal's records by case id (a later record of an id replaces an earlier one).
std::map<std::string, Record> readJournal(const std::string& path);

class JournalWriter {
public:
    /// Appends to \p path (created when missing); UsageError when it cannot be opened.
    explicit JournalWriter(const std::string& path);
    ~JournalWriter();
    JournalWriter(const JournalWriter&) = delete;
    JournalWriter& operator=(const JournalWriter&) = delete;
    /// One line, flushed and synced to the disc before it returns.
    void append(const Record& r);

private:
    std::FILE* m_f = nullptr;
    std::string m_path;
};

/// DIR/results.csv: case, status, message, then every result column in the order the cases (in
/// table order) first name them; \p records in table order, one per case.
void writeResults(const std::string& path, const std::vector<Record>& records);
/// DIR/timings.csv: case, rank, wall_s, resumed.
void writeTimings(const std::string& path, const std::vector<Record>& records);

} // namespace batch
