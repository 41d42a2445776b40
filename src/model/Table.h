// CSV table reading for model files (no header row, comma separated, '#'
// comments allowed). Used for damper characteristics and blade properties.
#pragma once
#include <string>
#include <vector>

namespace rotorsim {

/// Read a numeric CSV file into rows. Throws ModelError naming the CSV file
/// and line on a non-numeric or non-finite cell; \p refFile/refLine name the model element
/// that referenced it. \p rowLines, if given, receives the file line of each row.
std::vector<std::vector<double>> readCsv(const std::string& path, const std::string& refFile,
                                         int refLine, const std::string& refElement,
                                         std::vector<int>* rowLines = nullptr);

} // namespace rotorsim
