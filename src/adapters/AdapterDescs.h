// The adapters' model-file descriptions (docs/adapters.md), read by AdapterKinds.cpp. Internal.
#pragma once
#include "adapters/Adapters.h"
#include "rotorsim/Model.h"

#include <string>
#include <vector>

namespace rotorsim::adapters {

/// The type of a shared-memory variable (its code in the layout, SharedMemoryLayout.h).
enum class ShmType { F64 = 1, I32 = 2, Bool = 3 };
const char* toString(ShmType t);

struct ShmVariableDesc {
    std::string variable;  ///< the name in shared memory (MALF_TIPLOSS)
    std::string property;  ///< the property it mirrors (malfunction/blade_tip_loss)
    ShmType type = ShmType::F64;
    bool input = false;    ///< <read>: the simulation reads it; <publish>: the simulation writes it
    int line = 0;
};

struct SharedMemoryDesc : ComponentDesc {
    std::string segment = "/rotorsim"; ///< POSIX shared-memory object name
    bool keep = false;                 ///< leave the object after the run (else it is unlinked)
    std::vector<ShmVariableDesc> variables;
};

struct ConsoleDesc : ComponentDesc {};

/// "udp:HOST:PORT" split and checked (HOST resolved to an IPv4 address).
struct UdpAddress {
    std::string host;
    int port = 0;
    std::string text;
};
/// UsageError naming \p text and what was expected.
UdpAddress parseUdpAddress(const std::string& text);

struct FlightGearDesc : ComponentDesc {
    UdpAddress address;
    double rate = 60;             ///< packets per second [Hz]
    Geodetic origin = defaultOrigin();
    std::string rotor = "main";   ///< its speed goes to rpm[0]
    bool rotorGiven = false;      ///< @rotor given: the rotor must exist (else a model without "main" sends rpm 0)
};

} // namespace rotorsim::adapters
