// The one explicit list of the built-in component kinds (no self-registering statics: a static
// library would drop them). Adding a kind: its own file defining `plugin::ComponentKind fooKind()`
// (or an InflowKind), one line here, one entry in the source list. The order is the build order:
// it fixes which component initializes and steps first (the flight controls before the swashplates
// they drive).
#include "rotorsim/plugin/Registry.h"

#define ROTORSIM_KIND(fn)                                                                                    \
    do {                                                                                                     \
        plugin::ComponentKind fn(void);                                                                          \
        r.add(fn());                                                                                         \
    } while (0)
#define ROTORSIM_INFLOW(fn)                                                                                  \
    do {                                                                                                     \
        plugin::InflowKind fn(void);                                                                             \
        r.add(fn());                                                                                         \
    } while (0)

namespace rotorsim::components {
using namespace rotorsim;

void registerBuiltinKinds(plugin::Registry& r) {
    ROTORSIM_KIND(simulationKind);
    ROTORSIM_KIND(liftoffKind);
    ROTORSIM_KIND(atmosphereKind);
    ROTORSIM_KIND(gravityKind);
    ROTORSIM_KIND(structureKind);
    ROTORSIM_KIND(hingeSpringsKind);
    ROTORSIM_KIND(prescribedDriveKind);
    ROTORSIM_KIND(torqueDriveKind);
    ROTORSIM_KIND(governorDriveKind);
    ROTORSIM_KIND(freeDriveKind);
    ROTORSIM_KIND(gearedDriveKind);
    ROTORSIM_KIND(turboshaftDriveKind);
    ROTORSIM_KIND(pistonDriveKind);
    ROTORSIM_KIND(bladeElementRotorKind);
    ROTORSIM_KIND(baileyRotorKind);
    ROTORSIM_KIND(airframeSurfaceKind);
    ROTORSIM_KIND(groundContactKind);
    ROTORSIM_KIND(flightControlsKind);
    ROTORSIM_KIND(swashplateKind);
    ROTORSIM_KIND(stabilatorKind);
    ROTORSIM_KIND(massChangeKind);
    ROTORSIM_INFLOW(noInflowKind);
    ROTORSIM_INFLOW(uniformInflowKind);
    ROTORSIM_INFLOW(manglerSquireInflowKind);
    ROTORSIM_INFLOW(pittPetersInflowKind);
    ROTORSIM_INFLOW(annulusInflowKind);
}

} // namespace rotorsim::components

namespace rotorsim::plugin {
void registerBuiltinKinds(Registry& r) { components::registerBuiltinKinds(r); }
} // namespace rotorsim::plugin
