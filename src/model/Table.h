// CSV table reading for model files (no header row, comma separated, '#'
// comments allowed). Used for damper characteristics and blade properties.
#pragma once
#include <string>
#include <vector>

namespace rotorsim {

/// Read a numeric CSV file into rows. Throws ModelError naming the CSV file
/// and line on a non-numeric cell; \p refFile/refLine name the model element
/// that referenced it.
std::vector<std::vector<double>> readCsv(const std::string& path, const std::string& refFile,
                                         int refLine, const std::string& refElement);

} // namespace rotorsim
