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
    void write(const std::vector<double>& row);
    void flush();
    void close();

private:
    std::ofstream m_out;
    std::string m_path;
};

} // namespace rotorsim
