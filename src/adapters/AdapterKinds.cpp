// The adapters' model-file elements (docs/adapters.md): <shared_memory>, <console>, <flightgear>.
// They are registry kinds whose descriptions the adapter set reads after the simulation is built;
// they add no component to the dynamics.
#include "adapters/AdapterDescs.h"

#include "rotorsim/Error.h"
#include "rotorsim/Math.h"
#include "rotorsim/plugin/Xml.h"

#include <arpa/inet.h>
#include <netdb.h>

#include <cctype>
#include <cmath>
#include <cstring>
#include <memory>
#include <set>

namespace rotorsim::adapters {

namespace {

using plugin::ComponentKind;
using plugin::ReadContext;
using plugin::Scope;
using plugin::SettingDoc;

const units::Dim kFrequency = units::dim(0, 0, -1, 0);
// a variable's name field in the layout holds 39 characters and the terminating NUL
constexpr size_t kMaxVariableName = 39;

bool isVariableName(const std::string& s) {
    if (s.empty() || s.size() > kMaxVariableName || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
    for (char c : s)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
    return true;
}

ShmVariableDesc readVariable(xml::Elem& v, std::set<std::string>& seen) {
    ShmVariableDesc d;
    d.input = v.name() == "read";
    d.line = v.line();
    d.variable = v.nameAttr("variable");
    if (!isVariableName(d.variable))
        v.fail("variable '" + d.variable + "': expected 1 to 39 letters, digits or '_', not starting with a digit");
    if (!seen.insert(d.variable).second) v.fail("variable '" + d.variable + "' appears twice");
    d.property = v.nameAttr("property");
    const std::string type = v.choice("type", {"f64", "i32", "bool"}, std::string("f64"));
    d.type = type == "f64" ? ShmType::F64 : type == "i32" ? ShmType::I32 : ShmType::Bool;
    v.finish();
    return d;
}

void readSharedMemory(xml::Elem& e, ReadContext& ctx) {
    auto d = std::make_shared<SharedMemoryDesc>();
    d->kind = "shared_memory";
    d->sourceFile = e.ctx().file;
    d->sourceLine = e.line();
    d->segment = e.optAttr("name").value_or("/rotorsim");
    if (d->segment.size() < 2 || d->segment.size() > 255 || d->segment[0] != '/' || d->segment.find('/', 1) != std::string::npos)
        e.fail("name '" + d->segment + "': expected a POSIX shared-memory name, '/' then 1 to 254 characters without '/'");
    d->keep = e.boolAttr("keep", false);
    std::set<std::string> seen;
    for (auto& v : e.allChildren()) {
        if (v.name() != "publish" && v.name() != "read") v.fail("expected <publish> or <read> inside <shared_memory>");
        d->variables.push_back(readVariable(v, seen));
    }
    if (d->variables.empty()) e.fail("no <publish> or <read> variable");
    e.finish();
    ctx.model.components.push_back(d);
}

void readConsole(xml::Elem& e, ReadContext& ctx) {
    for (const auto& c : ctx.model.components)
        if (std::dynamic_pointer_cast<const ConsoleDesc>(c)) e.fail("a second <console> (stdin has one reader)");
    auto d = std::make_shared<ConsoleDesc>();
    d->kind = "console";
    d->sourceFile = e.ctx().file;
    d->sourceLine = e.line();
    e.finish();
    ctx.model.components.push_back(d);
}

Geodetic readOrigin(xml::Elem& e) {
    const Geodetic def = defaultOrigin();
    Geodetic g;
    g.latitude = e.quantity("origin_latitude", units::kAngle, def.latitude, "geodetic latitude of G's origin");
    g.longitude = e.quantity("origin_longitude", units::kAngle, def.longitude, "longitude of G's origin");
    g.height = e.quantity("origin_height", units::kLength, def.height, "height of G's origin above the WGS-84 ellipsoid");
    if (!(std::fabs(g.latitude) <= kPi / 2)) e.fail("origin_latitude must be within -90 .. 90 deg");
    if (!(std::fabs(g.longitude) <= kPi)) e.fail("origin_longitude must be within -180 .. 180 deg");
    return g;
}

void readFlightGear(xml::Elem& e, ReadContext& ctx) {
    auto d = std::make_shared<FlightGearDesc>();
    d->kind = "flightgear";
    d->sourceFile = e.ctx().file;
    d->sourceLine = e.line();
    try {
        d->address = parseUdpAddress(e.attr("address"));
    } catch (const UsageError& err) {
        e.fail(err.what());
    }
    d->rate = e.quantity("rate", kFrequency, 60.0, "packets per second");
    if (!(d->rate > 0 && d->rate <= 1000)) e.fail("rate must be in (0, 1000] Hz");
    d->origin = readOrigin(e);
    if (auto r = e.optAttr("rotor")) {
        d->rotor = *r;
        d->rotorGiven = true;
    }
    e.finish();
    ctx.model.components.push_back(d);
}

ComponentKind sharedMemoryKind() {
    ComponentKind k;
    k.scope = Scope::Model;
    k.tag = "shared_memory";
    k.summary = "adapter: publishes properties to and reads properties from POSIX shared memory between host frames";
    k.snippet = "<shared_memory name=\"/rotorsim\">\n"
                "  <publish variable=\"ROTOR_SPEED\" property=\"rotor/main/omega_rad_s\" type=\"f64\"/>\n"
                "  <read variable=\"MALF_TIPLOSS\" property=\"malfunction/blade_tip_loss\" type=\"f64\"/>\n"
                "</shared_memory>";
    k.settings = {{"@name", "", "/rotorsim", "'/' then 1..254 characters, no '/'", "POSIX shared-memory object"},
                  {"@keep", "", "false", "true, false", "leave the object after the run"},
                  {"publish", "", "", "@variable, @property, @type", "a property the simulation writes every frame"},
                  {"read", "", "", "@variable, @property, @type", "a settable property the simulation reads every frame"},
                  {"@type", "", "f64", "f64, i32, bool", "the variable's type in shared memory"}};
    k.read = readSharedMemory;
    return k;
}

ComponentKind consoleKind() {
    ComponentKind k;
    k.scope = Scope::Model;
    k.tag = "console";
    k.summary = "adapter: typed commands on stdin (set, get, malf, list, time, help) applied between host frames";
    k.snippet = "<console/>";
    k.read = readConsole;
    return k;
}

ComponentKind flightGearKind() {
    ComponentKind k;
    k.scope = Scope::Model;
    k.tag = "flightgear";
    k.summary = "adapter: FlightGear native-FDM packets (FGNetFDM version 24) over UDP";
    k.snippet = "<flightgear address=\"udp:127.0.0.1:5500\">\n"
                "  <rate value=\"60\" unit=\"Hz\"/>\n"
                "  <origin_latitude value=\"37.6189\" unit=\"deg\"/>\n"
                "  <origin_longitude value=\"-122.375\" unit=\"deg\"/>\n"
                "  <origin_height value=\"0\" unit=\"m\"/>\n"
                "</flightgear>";
    k.settings = {{"@address", "", "required", "udp:HOST:PORT", "where the packets go"},
                  {"rate", "Hz", "60", "(0, 1000]", "packets per second"},
                  {"origin_latitude", "rad", "0.656574 (37.6189 deg)", "-pi/2 .. pi/2", "geodetic latitude of G's origin"},
                  {"origin_longitude", "rad", "-2.13585 (-122.375 deg)", "-pi .. pi", "longitude of G's origin"},
                  {"origin_height", "m", "0", "", "height of G's origin above the WGS-84 ellipsoid"},
                  {"@rotor", "", "main", "a rotor", "whose speed is sent in rpm[0] (no rotor main: none sent)"}};
    k.read = readFlightGear;
    return k;
}

} // namespace

const char* toString(ShmType t) {
    switch (t) {
    case ShmType::F64: return "f64";
    case ShmType::I32: return "i32";
    case ShmType::Bool: return "bool";
    }
    return "?";
}

Geodetic defaultOrigin() { return {37.6189 * kDegToRad, -122.3750 * kDegToRad, 0.0}; }

UdpAddress parseUdpAddress(const std::string& text) {
    const std::string expected = "address '" + text + "': expected udp:HOST:PORT (an IPv4 address or host name, a port 1..65535)";
    if (text.rfind("udp:", 0) != 0) throw UsageError(expected);
    const std::string rest = text.substr(4);
    const auto colon = rest.rfind(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == rest.size()) throw UsageError(expected);
    UdpAddress a;
    a.text = text;
    a.host = rest.substr(0, colon);
    const std::string port = rest.substr(colon + 1);
    char* end = nullptr;
    const long p = std::strtol(port.c_str(), &end, 10);
    if (*end || p < 1 || p > 65535) throw UsageError(expected);
    a.port = static_cast<int>(p);
    // a dotted number is an address or an error (never a name to look up)
    if (a.host.find_first_not_of("0123456789.") == std::string::npos) {
        in_addr ip{};
        if (inet_pton(AF_INET, a.host.c_str(), &ip) != 1)
            throw UsageError("address '" + text + "': host '" + a.host + "' is not an IPv4 address or a known host name");
        return a;
    }
    addrinfo hints{};
    hints.ai_family = AF_INET;
    hints.ai_socktype = SOCK_DGRAM;
    addrinfo* res = nullptr;
    if (getaddrinfo(a.host.c_str(), nullptr, &hints, &res) != 0 || !res)
        throw UsageError("address '" + text + "': host '" + a.host + "' is not an IPv4 address or a known host name");
    char buf[INET_ADDRSTRLEN] = {};
    inet_ntop(AF_INET, &reinterpret_cast<sockaddr_in*>(res->ai_addr)->sin_addr, buf, sizeof buf);
    freeaddrinfo(res);
    a.host = buf;
    return a;
}

void registerAdapterKinds(plugin::Registry& r) {
    r.setOrigin("rotorsim_adapters");
    r.add(sharedMemoryKind());
    r.add(consoleKind());
    r.add(flightGearKind());
    r.setOrigin("built-in");
}

} // namespace rotorsim::adapters
