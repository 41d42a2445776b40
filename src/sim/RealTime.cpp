// Real-time pacing (rotorsim/RealTime.h).
#include "rotorsim/RealTime.h"

#include "rotorsim/Error.h"

#include <cmath>
#include <string>
#include <thread>

namespace rotorsim {

namespace {
// the fastest host frame accepted: 0.1 ms frames are below the steady clock's sleep resolution on a
// general-purpose kernel (timer slack 50 us) and no host runs a flight loop faster
constexpr double kMaxFrameRate = 10000; // [Hz]
} // namespace

RealTimePacer::RealTimePacer(double frameRateHz) : m_rate(frameRateHz) {
    if (!(std::isfinite(frameRateHz) && frameRateHz > 0 && frameRateHz <= kMaxFrameRate))
        throw UsageError("real-time frame rate must be in (0, 10000] Hz, got " + std::to_string(frameRateHz));
}

void RealTimePacer::start() {
    m_stats = {};
    m_start = Clock::now();
}

RealTimePacer::Clock::time_point RealTimePacer::deadline(long k) const {
    // from the frame index: start + k / rate, rounded once to the clock's tick
    const std::chrono::duration<double> offset(static_cast<double>(k) / m_rate);
    return m_start + std::chrono::duration_cast<Clock::duration>(offset);
}

void RealTimePacer::endFrame() {
    const long k = ++m_stats.frames;
    const auto due = deadline(k);
    const auto now = Clock::now();
    if (now > due) {
        const double late = std::chrono::duration<double>(now - due).count();
        ++m_stats.overruns;
        m_stats.totalLateness += late;
        if (late > m_stats.worstLateness) m_stats.worstLateness = late;
    } else {
        std::this_thread::sleep_until(due);
    }
    m_stats.elapsed = getElapsed();
}

double RealTimePacer::getElapsed() const { return std::chrono::duration<double>(Clock::now() - m_start).count(); }

} // namespace rotorsim
