#include "batch/Journal.h"

#include "rotorsim/Error.h"

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <fstream>
#include <set>

namespace batch {

using rotorsim::UsageError;

std::string encodeRecord(const Record& r) {
    nlohmann::ordered_json j = {{"case", r.id}, {"row", r.row}, {"status", r.result.status}, {"message", r.result.message},
                                {"columns", r.result.columns}, {"values", r.result.values}, {"rank", r.rank}, {"wall_s", r.wallSeconds}};
    return j.dump();
}

bool decodeRecord(const std::string& line, Record& r) {
    try {
        const auto j = nlohmann::json::parse(line);
        r.id = j.at("case").get<std::string>();
        r.row = j.at("row").get<std::string>();
        r.result.status = j.at("status").get<std::string>();
        r.result.message = j.at("message").get<std::string>();
        r.result.columns = j.at("columns").get<std::vector<std::string>>();
        r.result.values = j.at("values").get<std::vector<std::string>>();
        r.rank = j.at("rank").get<int>();
        r.wallSeconds = j.at("wall_s").get<double>();
        return r.result.columns.size() == r.result.values.size();
    } catch (const nlohmann::json::exception&) {
        return false;
    }
}

std::map<std::string, Record> readJournal(const std::string& path) {
    std::map<std::string, Record> out;
    std::ifstream f(path);
    std::string line;
    while (std::getline(f, line)) {
        Record r;
        if (decodeRecord(line, r)) out[r.id] = r;
    }
    return out;
}

JournalWriter::JournalWriter(const std::string& path) : m_path(path) {
    bool cut = false; // a last line cut short by a crash: the next record starts on a line of its own
    if (std::FILE* r = std::fopen(path.c_str(), "rb")) {
        cut = std::fseek(r, -1, SEEK_END) == 0 && std::fgetc(r) != '\n';
        std::fclose(r);
    }
    m_f = std::fopen(path.c_str(), "a");
    if (!m_f) throw UsageError(path + ": cannot open the journal for appending");
    if (cut) std::fputc('\n', m_f);
}

JournalWriter::~JournalWriter() {
    if (m_f) std::fclose(m_f);
}

void JournalWriter::append(const Record& r) {
    const std::string line = encodeRecord(r) + "\n";
    if (std::fwrite(line.data(), 1, line.size(), m_f) != line.size() || std::fflush(m_f) != 0)
        throw UsageError(m_path + ": cannot write the journal");
    fsync(fileno(m_f));
}

void writeResults(const std::string& path, const std::vector<Record>& records) {
    std::vector<std::string> columns;
    std::set<std::string> seen;
    for (const auto& r : records)
        for (const auto& c : r.result.columns)
            if (seen.insert(c).second) columns.push_back(c);
    std::ofstream f(path, std::ios::binary);
    f << "case,status,message";
    for (const auto& c : columns) f << "," << csvField(c);
    f << "\n";
    for (const auto& r : records) {
        f << csvField(r.id) << "," << csvField(r.result.status) << "," << csvField(r.result.message);
        std::map<std::string, const std::string*> byName;
        for (size_t k = 0; k < r.result.columns.size(); ++k) byName[r.result.columns[k]] = &r.result.values[k];
        for (const auto& c : columns) {
            const auto it = byName.find(c);
            f << "," << (it == byName.end() ? std::string() : csvField(*it->second));
        }
        f << "\n";
    }
    if (!f) throw UsageError(path + ": cannot write");
}

void writeTimings(const std::string& path, const std::vector<Record>& records) {
    std::ofstream f(path, std::ios::binary);
    f << "case,rank,wall_s,resumed\n";
    for (const auto& r : records) f << csvField(r.id) << "," << r.rank << "," << fmtValue(r.wallSeconds) << "," << (r.resumed ? 1 : 0) << "\n";
    if (!f) throw UsageError(path + ": cannot write");
}

} // namespace batch
