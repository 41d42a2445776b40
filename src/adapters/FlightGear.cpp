// FlightGear native-FDM output (docs/adapters.md): one FGNetFDM v24 packet over UDP at the start,
// at the end of the first frame at or after each multiple of 1/rate, and at the final state.
#include "adapters/AdapterDescs.h"
#include "adapters/Adapters.h"
#include "adapters/FgNetFdm.h"
#include "adapters/Geodetic.h"

#include "rotorsim/Error.h"
#include "rotorsim/Math.h"
#include "rotorsim/Simulation.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <ctime>
#include <iostream>
#include <memory>

namespace rotorsim::adapters {

static_assert(offsetof(FgNetFdm, longitude) == 8 && offsetof(FgNetFdm, agl) == 32, "FGNetFDM v24 field offsets");

void encodeNetworkOrder(const FgNetFdm& host, unsigned char out[sizeof(FgNetFdm)]) {
    std::memcpy(out, &host, sizeof host);
    // bytes 0..7: two 32-bit words; 8..31: three doubles; 32..407: 32-bit words (uint32, int32, float)
    auto swap32 = [&](size_t at) {
        uint32_t w;
        std::memcpy(&w, out + at, 4);
        w = htonl(w);
        std::memcpy(out + at, &w, 4);
    };
    for (size_t at = 0; at < 8; at += 4) swap32(at);
    for (size_t at = 8; at < 32; at += 8) {
        uint64_t w;
        std::memcpy(&w, out + at, 8);
        w = (static_cast<uint64_t>(htonl(static_cast<uint32_t>(w))) << 32) | htonl(static_cast<uint32_t>(w >> 32));
        std::memcpy(out + at, &w, 8);
    }
    for (size_t at = 32; at < sizeof(FgNetFdm); at += 4) swap32(at);
}

namespace {

float ft(double metres) { return static_cast<float>(metres / kFoot); }

/// The packet of the simulation's current state (docs/adapters.md lists the fields filled).
FgNetFdm makePacket(const RigidBodyState& s, const Geodetic& origin, bool rotor, double rotorSpeed) {
    FgNetFdm p{};
    p.version = kFgNetFdmVersion;
    const Geodetic g = groundToGeodetic(origin, s.p_GO_G);
    p.longitude = g.longitude;
    p.latitude = g.latitude;
    p.altitude = g.height;
    p.agl = static_cast<float>(-s.p_GO_G.z);
    const double phi = s.euler.x, theta = s.euler.y;
    p.phi = static_cast<float>(phi);
    p.theta = static_cast<float>(theta);
    p.psi = static_cast<float>(s.euler.z);
    p.alpha = static_cast<float>(s.alpha);
    p.beta = static_cast<float>(s.beta);
    // Euler angle rates from the body rates (3-2-1 kinematics; Padfield, Helicopter Flight Dynamics,
    // 2nd ed., eq. 3.9)
    const double P = s.w_GB_B.x, Q = s.w_GB_B.y, R = s.w_GB_B.z;
    const double qr = Q * std::sin(phi) + R * std::cos(phi);
    p.phidot = static_cast<float>(P + qr * std::tan(theta));
    p.thetadot = static_cast<float>(Q * std::cos(phi) - R * std::sin(phi));
    p.psidot = static_cast<float>(qr / std::cos(theta));
    p.vcas = static_cast<float>(s.airspeed / kKnot);
    p.climb_rate = ft(-s.v_GC_G.z);
    p.v_north = ft(s.v_GC_G.x);
    p.v_east = ft(s.v_GC_G.y);
    p.v_down = ft(s.v_GC_G.z);
    p.v_body_u = ft(s.v_GC_B.x);
    p.v_body_v = ft(s.v_GC_B.y);
    p.v_body_w = ft(s.v_GC_B.z);
    // specific force (what an accelerometer at C reads): a - g, g = g_n down in G, in body axes
    const double g_n = kStandardGravity;
    const Vec3 g_B{-std::sin(theta) * g_n, std::sin(phi) * std::cos(theta) * g_n, std::cos(phi) * std::cos(theta) * g_n};
    p.A_X_pilot = ft(s.a_GC_B.x - g_B.x);
    p.A_Y_pilot = ft(s.a_GC_B.y - g_B.y);
    p.A_Z_pilot = ft(s.a_GC_B.z - g_B.z);
    if (rotor) { // the rotor as FlightGear's engine 1 (a helicopter model's rotor animation reads rpm[0])
        p.num_engines = 1;
        p.eng_state[0] = 2;
        p.rpm[0] = static_cast<float>(rotorSpeed * kRadPerSecToRpm);
    }
    p.cur_time = static_cast<uint32_t>(std::time(nullptr));
    return p;
}

class FlightGearOutput : public Adapter {
public:
    FlightGearOutput(const FlightGearDesc& d, Simulation& sim) : m_d(d) {
        // a model file's <flightgear> is the model's error; --flightgear alone the command line's
        auto fail = [&](const std::string& why) {
            if (d.sourceLine > 0) throw ModelError(d.sourceFile, d.sourceLine, "flightgear", why);
            throw UsageError("--flightgear: " + why);
        };
        if (!sim.hasFreeRoot()) fail("the model's root part is fixed to ground: no flight to draw");
        const std::string prop = "rotor/" + d.rotor + "/omega_rad_s";
        if (sim.hasProperty(prop)) m_omega = sim.findProperty(prop);
        else if (d.rotorGiven) fail("no rotor '" + d.rotor + "' (no property " + prop + ")");
        m_to.sin_family = AF_INET;
        m_to.sin_port = htons(static_cast<uint16_t>(d.address.port));
        inet_pton(AF_INET, d.address.host.c_str(), &m_to.sin_addr);
    }
    ~FlightGearOutput() override {
        if (m_fd >= 0) ::close(m_fd);
    }
    void start(Simulation& sim) override {
        m_fd = ::socket(AF_INET, SOCK_DGRAM, 0);
        if (m_fd < 0) throw UsageError(std::string("flightgear: cannot open a UDP socket: ") + std::strerror(errno));
        m_t0 = sim.getTime();
        send(sim);
        m_next = 1;
    }
    void afterFrame(Simulation& sim) override {
        // the first frame ending at or after t0 + n / rate sends packet n (within half a step)
        const double due = m_t0 + static_cast<double>(m_next) / m_d.rate;
        if (sim.getTime() + 0.5 * sim.getStepSize() < due) return;
        send(sim);
        while (m_t0 + static_cast<double>(m_next) / m_d.rate <= sim.getTime() + 0.5 * sim.getStepSize()) ++m_next;
    }
    void finish(Simulation& sim) override {
        if (m_fd >= 0 && sim.getTime() != m_lastSent) send(sim);
    }

private:
    void send(Simulation& sim) {
        const bool rotor = m_omega.index >= 0;
        const FgNetFdm p = makePacket(sim.getRigidBodyState(), m_d.origin, rotor, rotor ? sim.getProperty(m_omega) : 0.0);
        unsigned char wire[sizeof(FgNetFdm)];
        encodeNetworkOrder(p, wire);
        // UDP: a packet nobody receives is not an error; a failure to send is reported once
        if (::sendto(m_fd, wire, sizeof wire, 0, reinterpret_cast<const sockaddr*>(&m_to), sizeof m_to) < 0 && !m_warned) {
            std::cerr << "rotorsim: warning: flightgear " << m_d.address.text << ": " << std::strerror(errno) << "\n";
            m_warned = true;
        }
        m_lastSent = sim.getTime();
    }
    FlightGearDesc m_d;
    Simulation::PropertyHandle m_omega;
    sockaddr_in m_to{};
    int m_fd = -1;
    double m_t0 = 0, m_lastSent = -1;
    long m_next = 1;
    bool m_warned = false;
};

} // namespace

std::unique_ptr<Adapter> makeFlightGearOutput(const FlightGearDesc& d, Simulation& sim) {
    return std::make_unique<FlightGearOutput>(d, sim);
}

} // namespace rotorsim::adapters
