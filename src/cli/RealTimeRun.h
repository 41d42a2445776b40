// rotorsim run in host frames: --realtime pacing and the adapters (docs/adapters.md).
#pragma once
#include <cmath>
#include <string>

namespace CLI {
class App;
}
namespace rotorsim {
class Simulation;
struct ModelDesc;
} // namespace rotorsim

namespace rotorsim::cli {

struct RealTimeArgs {
    bool realtime = false;
    double frameRate = 60;        ///< [Hz]
    std::string flightgear;       ///< udp:HOST:PORT
    double flightgearRate = NAN;  ///< NaN: not given
    std::string origin;           ///< LAT_DEG,LON_DEG,HEIGHT_M
};

void addRealTimeOptions(CLI::App* run, RealTimeArgs& a);
/// Registers the adapters' model-file elements (before any model is read).
void registerAdapters();
/// True when the run goes frame by frame: --realtime, --flightgear or an adapter in the model.
bool runsInFrames(const RealTimeArgs& a, const ModelDesc& model);
/// Fly to \p endTime in frames of 1/frameRate (paced with --realtime), the adapters between frames;
/// prints the real-time report. False when SIGINT or SIGTERM ended the run early (after a whole
/// frame, the adapters closed). Throws what the simulation throws (DivergenceError ...).
bool runFrames(Simulation& sim, const ModelDesc& model, double endTime, const RealTimeArgs& a);

} // namespace rotorsim::cli
