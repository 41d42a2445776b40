// rotorsim public API: error types. Plain C++.
#pragma once
#include "rotorsim/Export.h"
#include <stdexcept>
#include <string>

namespace rotorsim {

/// An error message as one printable line of bounded length: control characters (a newline in a
/// unit, binary bytes of a table cell) become '?', and text beyond \p maxChars is cut with "...".
/// Every rotorsim error passes through it, so what() is always safe to print on one line.
inline std::string oneLine(const std::string& s, size_t maxChars = 600) {
    std::string out;
    out.reserve(s.size() < maxChars ? s.size() : maxChars + 3);
    for (char c : s) {
        if (out.size() >= maxChars) {
            out += "...";
            break;
        }
        const unsigned char u = static_cast<unsigned char>(c);
        out += (u < 0x20 || u == 0x7f || u >= 0x80) ? '?' : c;
    }
    return out;
}

/// A model file (or a description built in C++) is malformed. what() is one
/// line: "FILE:LINE: <element>: what was wrong and what was expected".
class ROTORSIM_API ModelError : public std::runtime_error {
public:
    ModelError(const std::string& file, int line, const std::string& element,
               const std::string& message)
        : std::runtime_error(format(file, line, element, message)),
          m_file(file), m_line(line), m_element(element), m_message(oneLine(message)) {}
    const std::string& getFile() const { return m_file; }
    int getLine() const { return m_line; }
    const std::string& getElement() const { return m_element; }
    const std::string& getMessage() const { return m_message; }

private:
    static std::string format(const std::string& file, int line,
                              const std::string& element, const std::string& msg) {
        std::string s = file.empty() ? std::string("<model>") : oneLine(file, 300);
        if (line > 0) s += ":" + std::to_string(line);
        s += ": ";
        if (!element.empty()) s += "<" + oneLine(element, 80) + ">: ";
        return s + oneLine(msg);
    }
    std::string m_file;
    int m_line;
    std::string m_element;
    std::string m_message;
};

/// The simulation became non-finite. what() names the time and the state
/// variable that blew up.
class ROTORSIM_API DivergenceError : public std::runtime_error {
public:
    DivergenceError(double time, const std::string& variable, const std::string& detail)
        : std::runtime_error(oneLine("simulation diverged at t = " + std::to_string(time) +
                                     " s: state variable '" + variable + "' " + detail)),
          m_time(time), m_variable(variable) {}
    double getTime() const { return m_time; }
    const std::string& getVariable() const { return m_variable; }

private:
    double m_time;
    std::string m_variable;
};

/// A request that does not fit the running simulation (unknown channel,
/// unknown part, bad value).
class ROTORSIM_API UsageError : public std::runtime_error {
public:
    explicit UsageError(const std::string& what) : std::runtime_error(oneLine(what)) {}
    explicit UsageError(const char* what) : std::runtime_error(oneLine(what)) {}
};

} // namespace rotorsim
