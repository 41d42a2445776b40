// The error contract the fuzz targets check (docs/reliability.md): a message is one printable line
// of bounded length; a ModelError names a file and a line. A break aborts, so libFuzzer keeps the input.
#pragma once
#include "rotorsim/Error.h"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace fuzz {

[[noreturn]] inline void fail(const std::string& why) {
    std::fprintf(stderr, "contract break: %s\n", why.c_str());
    std::abort();
}

/// One printable line of at most 2000 characters.
inline void checkLine(const std::string& s) {
    if (s.empty()) fail("an empty message");
    if (s.size() > 2000) fail("a message of " + std::to_string(s.size()) + " characters");
    for (char c : s) {
        const unsigned char u = static_cast<unsigned char>(c);
        if (u < 0x20 || u == 0x7f) fail("a control character in the message: " + s.substr(0, 200));
    }
}

/// \p file: the source name the error must carry ("" = any non-empty file).
inline void checkModelError(const rotorsim::ModelError& e, const std::string& file) {
    checkLine(e.what());
    if (e.getLine() < 1) fail(std::string("a ModelError without a line: ") + e.what());
    if (e.getFile().empty()) fail(std::string("a ModelError without a file: ") + e.what());
    if (!file.empty() && e.getFile() != file && std::string(e.what()).find(file) == std::string::npos)
        fail(std::string("a ModelError not naming ") + file + ": " + e.what());
}

} // namespace fuzz
