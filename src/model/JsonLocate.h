// Where a value is in a JSON file's text, for error lines (the linear-model file of
// `freqresp --model`, the batch-gen spec): nlohmann's DOM keeps no positions, so the path to a value
// (object keys, array indices written "[i]") is walked again over the text, which the parser has
// accepted. Header-only: the library and the batch tool use it.
#pragma once
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <string>
#include <vector>

namespace rotorsim::jsonloc {

/// The keys (objects) and 0-based indices (arrays, written "[i]") from the document to a value.
using Path = std::vector<std::string>;

inline int lineAt(const std::string& text, size_t offset) {
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(std::min(offset, text.size())), '\n'));
}

inline size_t skipSpace(const std::string& t, size_t p) {
    while (p < t.size() && std::isspace(static_cast<unsigned char>(t[p]))) ++p;
    return p;
}

/// After the value starting at \p p (the text is valid JSON: nlohmann parsed it).
inline size_t skipValue(const std::string& t, size_t p) {
    int depth = 0;
    for (bool inString = false; p < t.size(); ++p) {
        const char c = t[p];
        if (inString) {
            if (c == '\\') ++p;
            else if (c == '"') inString = false;
            if (!inString && depth == 0) return p + 1;
            continue;
        }
        if (c == '"') inString = true;
        else if (c == '[' || c == '{') ++depth;
        else if (c == ']' || c == '}') {
            if (depth == 0) return p; // the end of a scalar at the end of its container
            if (--depth == 0) return p + 1;
        } else if (depth == 0 && (c == ',' || std::isspace(static_cast<unsigned char>(c)))) return p;
    }
    return p;
}

/// The start of the member \p step of the container at \p p (the last of equal keys, as nlohmann
/// keeps it), or npos.
inline size_t child(const std::string& t, size_t p, const std::string& step) {
    if (p >= t.size() || (t[p] != '{' && t[p] != '[')) return std::string::npos;
    const bool array = t[p] == '[';
    const long want = array && step.size() > 2 && step.front() == '[' ? std::atol(step.c_str() + 1) : -1;
    size_t found = std::string::npos;
    p = skipSpace(t, p + 1);
    for (long i = 0; p < t.size() && t[p] != ']' && t[p] != '}'; ++i) {
        bool match = array && i == want;
        if (!array) {
            const size_t keyEnd = skipValue(t, p);
            match = keyEnd >= p + 2 && t.compare(p + 1, keyEnd - p - 2, step) == 0;
            p = skipSpace(t, skipSpace(t, keyEnd) + 1); // past the ':'
        }
        if (match) found = p;
        p = skipSpace(t, skipValue(t, p));
        if (p < t.size() && t[p] == ',') p = skipSpace(t, p + 1);
    }
    return found;
}

/// The line of the value at \p at (of the deepest step found).
inline int lineOf(const std::string& text, const Path& at) {
    size_t p = skipSpace(text, 0);
    for (const auto& step : at) {
        const size_t c = child(text, p, step);
        if (c == std::string::npos) break;
        p = c;
    }
    return lineAt(text, p);
}

/// The line of a parse error (\p e.byte: the parser's position) or of a number beyond double's
/// range (out_of_range 406 quotes the number: its first place in the text); \p why the reason
/// without nlohmann's prefix.
inline int errorLine(const std::string& text, const nlohmann::json::exception& e, std::string& why) {
    why = e.what();
    if (const auto* pe = dynamic_cast<const nlohmann::json::parse_error*>(&e)) {
        const size_t col = why.find("column ");
        if (col != std::string::npos && why.find(": ", col) != std::string::npos) why = why.substr(why.find(": ", col) + 2);
        return lineAt(text, pe->byte > 0 ? pe->byte - 1 : 0);
    }
    const size_t q = why.find('\''), r = why.rfind('\'');
    const size_t at = q != std::string::npos && r > q ? text.find(why.substr(q + 1, r - q - 1)) : std::string::npos;
    if (why.find("] ") != std::string::npos) why = why.substr(why.find("] ") + 2);
    return lineAt(text, at == std::string::npos ? 0 : at);
}

} // namespace rotorsim::jsonloc
