// Helpers for the verification tests: frequency from a free response,
// DFT peak search, running the CLI. No Simbody.
#pragma once
#include "rotorsim/Simulation.h"

#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>
#include <vector>

namespace rt {

constexpr double kPi = 3.14159265358979323846;

/// Angular frequency [rad/s] of a sampled free response from its upward
/// crossings of the mean, linearly interpolated between samples. Timing
/// crossings of one direction only cancels any offset of the crossing level
/// (the mean of a record that is not a whole number of periods).
inline double zeroCrossingFrequency(const std::vector<double>& t, const std::vector<double>& y) {
    double mean = 0;
    for (double v : y) mean += v;
    mean /= y.size();
    std::vector<double> tc;
    for (size_t i = 1; i < y.size(); ++i) {
        const double a = y[i - 1] - mean, b = y[i] - mean;
        if (a < 0 && b >= 0) tc.push_back(t[i - 1] + (t[i] - t[i - 1]) * a / (a - b));
    }
    if (tc.size() < 2) return 0;
    return 2 * kPi * static_cast<double>(tc.size() - 1) / (tc.back() - tc.front());
}

/// Hann-windowed DFT magnitude of y (mean removed) at angular frequency w.
inline double dftMagnitude(const std::vector<double>& t, const std::vector<double>& y, double w) {
    const size_t n = y.size();
    double mean = 0;
    for (double v : y) mean += v;
    mean /= n;
    const double T = t.back() - t.front();
    std::complex<double> s = 0;
    double wsum = 0;
    for (size_t i = 0; i < n; ++i) {
        const double win = 0.5 - 0.5 * std::cos(2 * kPi * (t[i] - t.front()) / T);
        s += win * (y[i] - mean) * std::exp(std::complex<double>(0, -w * t[i]));
        wsum += win;
    }
    return 2 * std::abs(s) / wsum;
}

/// Frequency [rad/s] of the largest Hann-windowed DFT magnitude of y(t)
/// (mean removed) on a fine grid in [wLo, wHi]; also returns that magnitude
/// (amplitude of a pure sinusoid of that frequency).
inline double dftPeak(const std::vector<double>& t, const std::vector<double>& y, double wLo, double wHi,
                      double* amplitude = nullptr, int gridPoints = 4000) {
    double best = -1, bestW = wLo;
    for (int g = 0; g <= gridPoints; ++g) {
        const double w = wLo + (wHi - wLo) * g / gridPoints;
        const double mag = dftMagnitude(t, y, w);
        if (mag > best) { best = mag; bestW = w; }
    }
    if (amplitude) *amplitude = best;
    return bestW;
}

/// Peak of the windowed DFT in [wLo, wHi]: coarse grid, then golden-section
/// refinement to a relative 1e-7. Insensitive to well-separated higher modes.
inline double refinedDftPeak(const std::vector<double>& t, const std::vector<double>& y, double wLo, double wHi) {
    const int grid = 400;
    double bestW = wLo, best = -1;
    for (int g = 0; g <= grid; ++g) {
        const double w = wLo + (wHi - wLo) * g / grid;
        const double m = dftMagnitude(t, y, w);
        if (m > best) { best = m; bestW = w; }
    }
    const double step = (wHi - wLo) / grid;
    double a = bestW - step, b = bestW + step;
    const double gr = 0.6180339887498949;
    double c = b - gr * (b - a), d = a + gr * (b - a);
    double fc = dftMagnitude(t, y, c), fd = dftMagnitude(t, y, d);
    while (b - a > 1e-7 * bestW) {
        if (fc > fd) { b = d; d = c; fd = fc; c = b - gr * (b - a); fc = dftMagnitude(t, y, c); }
        else { a = c; c = d; fc = fd; d = a + gr * (b - a); fd = dftMagnitude(t, y, d); }
    }
    return 0.5 * (a + b);
}

struct CommandResult {
    int exitCode = -1;
    std::string out; // stdout and stderr together
};

inline CommandResult runCommand(const std::string& cmd) {
    CommandResult r;
    FILE* p = popen((cmd + " 2>&1").c_str(), "r");
    if (!p) return r;
    std::array<char, 4096> buf{};
    while (fgets(buf.data(), buf.size(), p)) r.out += buf.data();
    const int status = pclose(p);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

inline std::string sourcePath(const std::string& rel) { return std::string(ROTORSIM_SOURCE_DIR) + "/" + rel; }

/// Record channels while stepping to t_end.
inline void record(rotorsim::Simulation& sim, double tEnd, const std::vector<std::string>& names,
                   std::vector<double>& t, std::vector<std::vector<double>>& out) {
    out.assign(names.size(), {});
    while (sim.getTime() + 0.5 * sim.getStepSize() < tEnd) {
        sim.step();
        t.push_back(sim.getTime());
        for (size_t i = 0; i < names.size(); ++i) out[i].push_back(sim.getChannel(names[i]));
    }
}

} // namespace rt
