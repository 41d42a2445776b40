// The console adapter (docs/adapters.md): typed commands on stdin while the simulation runs. A
// reader thread only collects lines into a queue (under a mutex); the simulation thread takes the
// queue before every frame, runs the commands and prints the answers, so the simulation is never
// touched from another thread.
#include "adapters/AdapterDescs.h"
#include "adapters/Adapters.h"

#include "rotorsim/Error.h"
#include "rotorsim/Simulation.h"

#include <poll.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <deque>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace rotorsim::adapters {

namespace {

constexpr const char* kHelp =
    "commands: get PROP | set PROP VALUE | malf NAME [SEVERITY] | list [GLOB] | time | help";

std::string num(double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.9g", v);
    return b;
}

/// One command line -> its answer (one line; errors start with "error: ").
std::string runCommand(Simulation& sim, const std::string& line) {
    std::istringstream in(line);
    std::string cmd, a, b, extra;
    in >> cmd >> a >> b >> extra;
    if (cmd.empty()) return "";
    auto value = [&](const std::string& text, double& v) {
        char* end = nullptr;
        v = std::strtod(text.c_str(), &end);
        return !text.empty() && !*end && std::isfinite(v);
    };
    auto unknown = [&](const std::string& p) { return "error: unknown property '" + p + "' (list GLOB shows them)"; };
    if (cmd == "help") return kHelp;
    if (cmd == "time") return "t = " + num(sim.getTime()) + " s";
    if (cmd == "get" && !a.empty() && b.empty()) {
        if (!sim.hasProperty(a)) return unknown(a);
        const auto& p = sim.getPropertyInfo(a);
        return a + " = " + num(sim.getProperty(a)) + (p.unit.empty() ? "" : " " + p.unit);
    }
    if ((cmd == "set" && !b.empty() && extra.empty()) || (cmd == "malf" && !a.empty() && extra.empty())) {
        const std::string prop = cmd == "malf" ? "malfunction/" + a : a;
        double v = 1;
        if (!b.empty() && !value(b, v)) return "error: '" + b + "' is not a finite number";
        if (!sim.hasProperty(prop)) return cmd == "malf" ? "error: no malfunction '" + a + "' (no property " + prop + ")" : unknown(prop);
        try {
            sim.setProperty(prop, v);
        } catch (const UsageError& e) {
            return std::string("error: ") + e.what();
        }
        return "ok " + prop + " = " + num(v);
    }
    if (cmd == "list" && b.empty()) {
        std::string out;
        for (const auto& p : sim.listProperties(a.empty() ? "*" : a))
            out += (out.empty() ? "" : "\n") + p.name + (p.access == PropertyAccess::ReadWrite ? " rw" : " r");
        return out.empty() ? "error: no property matches '" + a + "'" : out;
    }
    if (cmd == "get" || cmd == "set" || cmd == "malf" || cmd == "list") return std::string("error: usage: ") + kHelp;
    return "error: unknown command '" + cmd + "' (" + kHelp + ")";
}

class Console : public Adapter {
public:
    explicit Console(int fd) : m_fd(fd) {}
    ~Console() override { stop(); }
    void start(Simulation&) override {
        m_thread = std::thread([this] { readLoop(); });
    }
    void beforeFrame(Simulation& sim) override {
        std::deque<std::string> lines;
        {
            std::lock_guard<std::mutex> lock(m_mutex);
            lines.swap(m_lines);
        }
        for (const auto& l : lines) {
            const std::string answer = runCommand(sim, l);
            if (!answer.empty()) std::printf("%s\n", answer.c_str());
        }
        if (!lines.empty()) std::fflush(stdout);
    }
    void finish(Simulation& sim) override {
        beforeFrame(sim); // what arrived during the last frame
        stop();
    }

private:
    void readLoop() {
        std::string pending;
        char buf[4096];
        while (!m_stop.load()) {
            pollfd p{m_fd, POLLIN, 0};
            // wake up every 50 ms to see the stop flag (the thread is joined at the end of the run)
            const int r = ::poll(&p, 1, 50);
            if (r <= 0) continue;
            const ssize_t n = ::read(m_fd, buf, sizeof buf);
            if (n <= 0) { // end of input: the last line without its newline counts; the simulation runs on
                std::lock_guard<std::mutex> lock(m_mutex);
                if (!pending.empty()) m_lines.push_back(pending);
                break;
            }
            pending.append(buf, static_cast<size_t>(n));
            std::lock_guard<std::mutex> lock(m_mutex);
            for (size_t nl; (nl = pending.find('\n')) != std::string::npos; pending.erase(0, nl + 1))
                m_lines.push_back(pending.substr(0, nl));
        }
    }
    void stop() {
        m_stop.store(true);
        if (m_thread.joinable()) m_thread.join();
    }
    int m_fd;
    std::thread m_thread;
    std::atomic<bool> m_stop{false};
    std::mutex m_mutex;
    std::deque<std::string> m_lines;
};

} // namespace

std::unique_ptr<Adapter> makeConsole(const ConsoleDesc&, Simulation&) { return std::make_unique<Console>(STDIN_FILENO); }

} // namespace rotorsim::adapters
