// CSV writer for named channels (units in every header). No Simbody.
#pragma once
#include <fstream>
#include <string>
#include <vector>

namespace rotorsim {

class Recorder {
public:
    Recorder() = default;
    /// Open \p path and write the header. Throws UsageError if it cannot.
    void open(const std::string& path, const std::vector<std::string>& names);
    bool isOpen() const { return m_out.is_open(); }
    /// Write a row; UsageError when the file can no longer be written (a full disk, /dev/full).
    void write(const std::vector<double>& row);
    /// Flush; UsageError on a write error unless \p quiet (the destructor's flush).
    void flush(bool quiet = false);
    void close();

private:
    [[noreturn]] void failed();
    std::ofstream m_out;
    std::string m_path;
};

} // namespace rotorsim
