#include "sim/Recorder.h"

#include "rotorsim/Error.h"

#include <cstdio>

namespace rotorsim {

void Recorder::open(const std::string& path, const std::vector<std::string>& names) {
    m_out.open(path);
    if (!m_out) throw UsageError("cannot write output file '" + path + "'");
    m_path = path;
    for (size_t i = 0; i < names.size(); ++i) m_out << (i ? "," : "") << names[i];
    m_out << '\n';
    if (!m_out) failed();
}

void Recorder::write(const std::vector<double>& row) {
    char buf[32];
    for (size_t i = 0; i < row.size(); ++i) {
        std::snprintf(buf, sizeof buf, "%.9g", row[i]);
        if (i) m_out << ',';
        m_out << buf;
    }
    m_out << '\n';
    if (!m_out) failed();
}

void Recorder::failed() {
    m_out.close();
    const std::string path = m_path;
    m_path.clear();
    throw UsageError("cannot write output file '" + path + "': the write failed (disk full or not writable)");
}

void Recorder::flush(bool quiet) {
    if (!m_out.is_open()) return;
    m_out.flush();
    if (!m_out) {
        if (quiet) m_out.close();
        else failed();
    }
}

void Recorder::close() {
    if (m_out.is_open()) m_out.close();
}

} // namespace rotorsim
