// The adapters (docs/adapters.md): a running simulation talking to the outside between host
// frames - a shared-memory connector, a console on stdin and a FlightGear native-FDM UDP output.
// Plain C++ on the public API (rotorsim/Simulation.h) and the registry (rotorsim/plugin/Registry.h):
// library rotorsim_adapters, kept out of the core dynamics. A model file chooses them with
// <shared_memory>, <console> and <flightgear>; the kinds exist only where registerAdapterKinds()
// ran (the rotorsim command line does it at start-up).
//
//   rotorsim::adapters::registerAdapterKinds(rotorsim::plugin::Registry::global());
//   auto model = rotorsim::loadModel("instructor.xml");
//   rotorsim::Simulation sim(model);
//   auto adapters = rotorsim::adapters::AdapterSet::create(model, sim, {});
//   adapters.start(sim);
//   for (long k = 1; k <= n; ++k) {
//       adapters.beforeFrame(sim);         // console commands, shared-memory inputs
//       sim.advanceTo(k * frameDt);
//       adapters.afterFrame(sim);          // shared-memory outputs, FlightGear packets
//   }
//   adapters.finish(sim);
//
// Every call runs on the thread that steps the simulation (the console's reader thread only
// queues lines). Nothing runs inside a step: a simulation without adapters costs nothing more.
#pragma once
#include "rotorsim/Model.h"
#include "rotorsim/plugin/Registry.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rotorsim {
class Simulation;
}

namespace rotorsim::adapters {

/// Registers <shared_memory>, <console> and <flightgear> (origin "rotorsim_adapters"). Once per process.
void registerAdapterKinds(plugin::Registry& r);

/// A point on the WGS-84 ellipsoid: geodetic latitude and longitude [rad], height above the ellipsoid [m].
struct Geodetic {
    double latitude = 0, longitude = 0, height = 0;
};
/// The default origin of the ground frame G (docs/adapters.md): KSFO's aerodrome reference point,
/// 37.6189 deg N, 122.3750 deg W, at sea level (G's origin is at z = 0, sea level).
Geodetic defaultOrigin();

/// Settings from the command line; they override or add to the model file's.
struct AdapterOverrides {
    std::string flightgearAddress;        ///< "udp:HOST:PORT": a FlightGear output ("" none from the CLI)
    std::optional<double> flightgearRate; ///< packets per second
    std::optional<Geodetic> origin;       ///< of G, for the FlightGear position
};

class Adapter {
public:
    virtual ~Adapter() = default;
    virtual void start(Simulation&) {}
    virtual void beforeFrame(Simulation&) {}
    virtual void afterFrame(Simulation&) {}
    virtual void finish(Simulation&) {}
};

class AdapterSet {
public:
    AdapterSet();
    ~AdapterSet();
    AdapterSet(AdapterSet&&) noexcept;
    AdapterSet& operator=(AdapterSet&&) noexcept;
    /// The model's adapters and the command line's. ModelError (file, line, element) for a setting
    /// of the model file that does not fit the simulation (an unknown property, a read-only one
    /// read from outside, a bad type or address); UsageError for a bad command-line setting.
    static AdapterSet create(const ModelDesc& model, Simulation& sim, const AdapterOverrides& cli);
    bool empty() const { return m_adapters.empty(); }
    /// Open what the adapters talk to (shared memory, sockets, the console's reader thread) and
    /// publish the state the run starts from.
    void start(Simulation& sim);
    void beforeFrame(Simulation& sim);
    void afterFrame(Simulation& sim);
    /// Close everything (also done by the destructor).
    void finish(Simulation& sim);

private:
    std::vector<std::unique_ptr<Adapter>> m_adapters;
    bool m_started = false;
};

} // namespace rotorsim::adapters
