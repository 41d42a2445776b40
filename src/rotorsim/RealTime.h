// rotorsim public API: pacing a simulation to the wall clock at a host frame rate. Plain C++
// (std::chrono's steady clock; no Simbody).
//
//   rotorsim::RealTimePacer pacer(60.0);       // frames of 1/60 s
//   pacer.start();                             // frame 1 starts now (load and start-up before this)
//   for (long k = 1; k <= n; ++k) {
//       sim.advance(pacer.getFramePeriod());   // frame k's work, at the model's own step
//       pacer.endFrame();                      // sleeps until frame k's deadline, or counts an overrun
//   }
//   auto s = pacer.getStats();                 // frames, overruns, worst lateness, wall time
//
// Frame k (from 1) is due at start + k * period: the deadlines are computed from the frame index,
// so no error accumulates and a late frame does not shift the schedule (the frames after it run
// back to back until the schedule is caught up). A frame overruns when its work ends after its
// deadline; its lateness is how much after. Waiting is std::this_thread::sleep_until (no busy-wait).
#pragma once
#include "rotorsim/Export.h"

#include <chrono>

namespace rotorsim {

struct RealTimeStats {
    long frames = 0;               ///< frames ended
    long overruns = 0;             ///< frames whose work ended after their deadline
    double worstLateness = 0;      ///< the latest an overrunning frame ended after its deadline [s]
    double totalLateness = 0;      ///< summed over the overrunning frames [s]
    double elapsed = 0;            ///< wall time from start() to the end of the last frame's wait [s]
};

class ROTORSIM_API RealTimePacer {
public:
    /// UsageError unless 0 < frameRate <= 10 kHz.
    explicit RealTimePacer(double frameRateHz);
    double getFrameRate() const { return m_rate; }
    double getFramePeriod() const { return 1.0 / m_rate; } ///< [s]
    /// Frame 1 starts now; the counters restart.
    void start();
    /// The current frame's work is done: record an overrun if it is past its deadline, else sleep
    /// until the deadline. The next frame starts.
    void endFrame();
    /// Frames ended so far (the index of the last one).
    long getFrameCount() const { return m_stats.frames; }
    /// Wall time since start() [s].
    double getElapsed() const;
    RealTimeStats getStats() const { return m_stats; }

private:
    using Clock = std::chrono::steady_clock;
    Clock::time_point deadline(long k) const;
    double m_rate;
    Clock::time_point m_start{};
    RealTimeStats m_stats;
};

} // namespace rotorsim
