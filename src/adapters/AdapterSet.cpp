// The adapters of one run (Adapters.h): made from the model's descriptions and the command line.
#include "adapters/AdapterDescs.h"
#include "adapters/Adapters.h"

#include "rotorsim/Error.h"
#include "rotorsim/Simulation.h"

#include <memory>

namespace rotorsim::adapters {

std::unique_ptr<Adapter> makeSharedMemoryConnector(const SharedMemoryDesc& d, Simulation& sim);
std::unique_ptr<Adapter> makeConsole(const ConsoleDesc& d, Simulation& sim);
std::unique_ptr<Adapter> makeFlightGearOutput(const FlightGearDesc& d, Simulation& sim);

AdapterSet::AdapterSet() = default;
AdapterSet::~AdapterSet() = default; // each adapter closes what it opened
AdapterSet::AdapterSet(AdapterSet&&) noexcept = default;
AdapterSet& AdapterSet::operator=(AdapterSet&&) noexcept = default;

namespace {

/// The model's <flightgear> with the command line's settings over it (or the command line's alone).
std::shared_ptr<const FlightGearDesc> flightGear(const ModelDesc& model, const AdapterOverrides& cli) {
    std::shared_ptr<const FlightGearDesc> file;
    for (const auto& c : model.components)
        if (auto d = std::dynamic_pointer_cast<const FlightGearDesc>(c)) {
            if (file) throw ModelError(d->sourceFile, d->sourceLine, "flightgear", "a second <flightgear> output");
            file = d;
        }
    const bool any = !cli.flightgearAddress.empty() || cli.flightgearRate || cli.origin;
    if (!any) return file;
    if (!file && cli.flightgearAddress.empty())
        throw UsageError("--flightgear-rate and --flightgear-origin need --flightgear udp:HOST:PORT (or a <flightgear> in the model)");
    auto d = std::make_shared<FlightGearDesc>(file ? *file : FlightGearDesc{});
    if (!file) d->kind = "flightgear";
    if (!cli.flightgearAddress.empty()) try {
            d->address = parseUdpAddress(cli.flightgearAddress);
        } catch (const UsageError& e) {
            throw UsageError(std::string("--flightgear: ") + e.what());
        }
    if (cli.flightgearRate) {
        if (!(*cli.flightgearRate > 0 && *cli.flightgearRate <= 1000)) throw UsageError("--flightgear-rate must be in (0, 1000] Hz");
        d->rate = *cli.flightgearRate;
    }
    if (cli.origin) d->origin = *cli.origin;
    return d;
}

} // namespace

AdapterSet AdapterSet::create(const ModelDesc& model, Simulation& sim, const AdapterOverrides& cli) {
    AdapterSet set;
    for (const auto& c : model.components) {
        if (auto d = std::dynamic_pointer_cast<const SharedMemoryDesc>(c)) set.m_adapters.push_back(makeSharedMemoryConnector(*d, sim));
        if (auto d = std::dynamic_pointer_cast<const ConsoleDesc>(c)) set.m_adapters.push_back(makeConsole(*d, sim));
    }
    if (auto fg = flightGear(model, cli)) set.m_adapters.push_back(makeFlightGearOutput(*fg, sim));
    return set;
}

void AdapterSet::start(Simulation& sim) {
    for (auto& a : m_adapters) a->start(sim);
    m_started = true;
}

void AdapterSet::beforeFrame(Simulation& sim) {
    for (auto& a : m_adapters) a->beforeFrame(sim);
}

void AdapterSet::afterFrame(Simulation& sim) {
    for (auto& a : m_adapters) a->afterFrame(sim);
}

void AdapterSet::finish(Simulation& sim) {
    if (m_started)
        for (auto& a : m_adapters) a->finish(sim);
    m_adapters.clear();
    m_started = false;
}

} // namespace rotorsim::adapters
