// CSV table reading for model files (no header row, comma separated, '#'
// comments allowed). Used for damper characteristics and blade properties.
#pragma once
#include <string>
#include <vector>

namespace rotorsim {

/// Resource limits of the files a model reads (docs/model-format.md, "Limits").
inline constexpr size_t kMaxModelFileBytes = 16u << 20;   ///< a model or script file: 16 MiB
inline constexpr size_t kMaxTableFileBytes = 64u << 20;   ///< a CSV table: 64 MiB
inline constexpr size_t kMaxTableRows = 1000000;          ///< rows of one CSV table
inline constexpr size_t kMaxTableColumns = 1000;          ///< cells of one CSV row

/// The whole text of a regular file of at most \p maxBytes, read once. A directory, a device
/// (/dev/zero), a FIFO or a larger file is a ModelError naming \p path (line 1) or, when
/// \p refFile is given, the element that referenced it; nothing blocks or reads without bound.
std::string readBoundedFile(const std::string& path, size_t maxBytes, const std::string& what,
                            const std::string& refFile = "", int refLine = 0, const std::string& refElement = "");

/// Read a numeric CSV file into rows. Throws ModelError naming the CSV file
/// and line on a non-numeric or non-finite cell; \p refFile/refLine name the model element
/// that referenced it. \p rowLines, if given, receives the file line of each row.
std::vector<std::vector<double>> readCsv(const std::string& path, const std::string& refFile,
                                         int refLine, const std::string& refElement,
                                         std::vector<int>* rowLines = nullptr);

} // namespace rotorsim
