// rotorsim run in host frames (RealTimeRun.h): frame k ends at t0 + k / rate (from the frame index,
// no accumulated error); the adapters run between frames on this thread.
#include "cli/RealTimeRun.h"

#include "adapters/Adapters.h"
#include "rotorsim/Error.h"
#include "rotorsim/Math.h"
#include "rotorsim/RealTime.h"
#include "rotorsim/Simulation.h"
#include "rotorsim/plugin/Registry.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <sstream>

namespace rotorsim::cli {

namespace {

volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void onInterrupt(int) { g_interrupted = 1; }

/// SIGINT and SIGTERM end the run after the current frame (the adapters close: the shared memory is
/// unlinked, the console's thread joined); the previous handlers come back at the end.
class InterruptGuard {
public:
    InterruptGuard() {
        g_interrupted = 0;
        m_int = std::signal(SIGINT, onInterrupt);
        m_term = std::signal(SIGTERM, onInterrupt);
    }
    ~InterruptGuard() {
        std::signal(SIGINT, m_int);
        std::signal(SIGTERM, m_term);
    }
    bool interrupted() const { return g_interrupted != 0; }

private:
    void (*m_int)(int);
    void (*m_term)(int);
};

adapters::Geodetic parseOrigin(const std::string& text) {
    std::vector<double> v;
    std::stringstream ss(text);
    std::string c;
    while (std::getline(ss, c, ',')) {
        char* end = nullptr;
        const double x = std::strtod(c.c_str(), &end);
        if (c.empty() || *end || !std::isfinite(x)) v.clear(), v.push_back(NAN);
        else v.push_back(x);
    }
    if (v.size() != 3 || !(std::fabs(v[0]) <= 90) || !(std::fabs(v[1]) <= 180) || !std::isfinite(v[2]))
        throw UsageError("--flightgear-origin '" + text + "': expected LAT_DEG,LON_DEG,HEIGHT_M (latitude -90..90, longitude -180..180)");
    return {v[0] * kDegToRad, v[1] * kDegToRad, v[2]};
}

adapters::AdapterOverrides overrides(const RealTimeArgs& a) {
    adapters::AdapterOverrides o;
    o.flightgearAddress = a.flightgear;
    if (!std::isnan(a.flightgearRate)) o.flightgearRate = a.flightgearRate;
    if (!a.origin.empty()) o.origin = parseOrigin(a.origin);
    return o;
}

void report(const RealTimeStats& s, double rate, double simulated) {
    std::printf("rotorsim: real time: %ld frames at %g Hz, %ld overruns (%.2f %%), worst lateness %.3f ms; "
                "wall %.4f s for %.4f s simulated (start-up excluded)\n",
                s.frames, rate, s.overruns, s.frames ? 100.0 * s.overruns / s.frames : 0.0, 1e3 * s.worstLateness, s.elapsed,
                simulated);
}

} // namespace

void addRealTimeOptions(CLI::App* run, RealTimeArgs& a) {
    run->add_flag("--realtime", a.realtime, "pace the run to the wall clock in host frames; report frame overruns at the end");
    run->add_option("--frame-rate", a.frameRate, "host frame rate [Hz] (default 60): --realtime pacing and the adapters");
    run->add_option("--flightgear", a.flightgear, "send FlightGear native-FDM packets (FGNetFDM v24) to udp:HOST:PORT");
    run->add_option("--flightgear-rate", a.flightgearRate, "FlightGear packets per second [Hz] (default 60, at most the frame rate)");
    run->add_option("--flightgear-origin", a.origin,
                    "WGS-84 position of the ground frame's origin: LAT_DEG,LON_DEG,HEIGHT_M (default 37.6189,-122.375,0: KSFO)");
}

void registerAdapters() { adapters::registerAdapterKinds(plugin::Registry::global()); }

bool runsInFrames(const RealTimeArgs& a, const ModelDesc& model) {
    if (a.realtime || !a.flightgear.empty() || !std::isnan(a.flightgearRate) || !a.origin.empty()) return true;
    for (const auto& c : model.components)
        if (c->kind == "shared_memory" || c->kind == "console" || c->kind == "flightgear") return true;
    return false;
}

bool runFrames(Simulation& sim, const ModelDesc& model, double endTime, const RealTimeArgs& a) {
    RealTimePacer pacer(a.frameRate);
    const double rate = std::isnan(a.flightgearRate) ? 60 : a.flightgearRate;
    if ((!a.flightgear.empty() || !std::isnan(a.flightgearRate)) && rate > a.frameRate * (1 + 1e-12))
        throw UsageError("--flightgear-rate (" + std::to_string(rate) + " Hz) is above the frame rate (" + std::to_string(a.frameRate) +
                         " Hz): at most one packet per frame");
    auto set = adapters::AdapterSet::create(model, sim, overrides(a));
    const double t0 = sim.getTime(), frame = pacer.getFramePeriod();
    // frames of 1/rate; the last one ends at endTime (shorter when the duration is not a whole number of frames)
    const long n = std::max(0L, static_cast<long>(std::ceil((endTime - t0) / frame - 1e-9)));
    InterruptGuard interrupt;
    set.start(sim);
    pacer.start();
    for (long k = 1; k <= n && !interrupt.interrupted(); ++k) {
        set.beforeFrame(sim);
        sim.advanceTo(std::min(t0 + static_cast<double>(k) * frame, endTime));
        set.afterFrame(sim);
        if (a.realtime) pacer.endFrame();
    }
    set.finish(sim);
    if (a.realtime) report(pacer.getStats(), a.frameRate, sim.getTime() - t0);
    return !interrupt.interrupted();
}

} // namespace rotorsim::cli
