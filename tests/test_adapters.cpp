// The host-frame layer (docs/adapters.md): real-time pacing and the adapters, each checked from
// outside the simulation - a UDP listener decoding FlightGear's packets by its own reading of the
// published field list, the Python instructor tool as a separate process on the shared memory, a
// pipe typing console commands - against values the code did not produce (the model file's rotor
// speed, the values written, a WGS-84 conversion done the other way round, the wall clock).
#include "TestUtil.h"
#include "adapters/Geodetic.h"
#include "rotorsim/Error.h"
#include "rotorsim/RealTime.h"

#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
const double kDeg = rt::kPi / 180;

// --- a child process with its stdin and stdout (stderr joined to it) on pipes -------------------
struct Child {
    pid_t pid = -1;
    int in = -1, out = -1;
    std::string buffered;

    static Child spawn(const std::vector<std::string>& args, bool pipeStdin) {
        Child c;
        int inPipe[2] = {-1, -1}, outPipe[2];
        if (pipeStdin && pipe(inPipe) != 0) return c;
        if (pipe(outPipe) != 0) return c;
        posix_spawn_file_actions_t fa;
        posix_spawn_file_actions_init(&fa);
        if (pipeStdin) posix_spawn_file_actions_adddup2(&fa, inPipe[0], 0);
        else posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
        posix_spawn_file_actions_adddup2(&fa, outPipe[1], 1);
        posix_spawn_file_actions_adddup2(&fa, outPipe[1], 2);
        if (pipeStdin) posix_spawn_file_actions_addclose(&fa, inPipe[1]);
        posix_spawn_file_actions_addclose(&fa, outPipe[0]);
        std::vector<char*> argv;
        for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        if (posix_spawn(&c.pid, argv[0], &fa, nullptr, argv.data(), environ) != 0) c.pid = -1;
        posix_spawn_file_actions_destroy(&fa);
        if (pipeStdin) {
            close(inPipe[0]);
            c.in = inPipe[1];
        }
        close(outPipe[1]);
        c.out = outPipe[0];
        return c;
    }
    /// The next line of output, waiting at most \p timeout; "" with \p ok false when none came.
    std::string readLine(double timeout, bool& ok) {
        const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout));
        for (;;) {
            const auto nl = buffered.find('\n');
            if (nl != std::string::npos) {
                std::string line = buffered.substr(0, nl);
                buffered.erase(0, nl + 1);
                ok = true;
                return line;
            }
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - Clock::now()).count();
            pollfd p{out, POLLIN, 0};
            if (left <= 0 || poll(&p, 1, static_cast<int>(left)) <= 0) break;
            char buf[4096];
            const ssize_t n = read(out, buf, sizeof buf);
            if (n <= 0) break;
            buffered.append(buf, static_cast<size_t>(n));
        }
        ok = false;
        return "";
    }
    /// The first line starting with \p prefix (lines before it go to \p skipped).
    std::string expectLine(const std::string& prefix, double timeout, std::string* skipped = nullptr) {
        const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout));
        while (Clock::now() < end) {
            bool ok = false;
            const std::string l = readLine(std::chrono::duration<double>(end - Clock::now()).count(), ok);
            if (!ok) break;
            if (l.rfind(prefix, 0) == 0) return l;
            if (skipped) *skipped += l + "\n";
        }
        return "<no line starting with '" + prefix + "'>";
    }
    void send(const std::string& line) const {
        const std::string s = line + "\n";
        EXPECT_EQ(write(in, s.data(), s.size()), static_cast<ssize_t>(s.size()));
    }
    std::string drain() {
        std::string all = buffered;
        char buf[4096];
        for (ssize_t n; (n = read(out, buf, sizeof buf)) > 0;) all.append(buf, static_cast<size_t>(n));
        return all;
    }
    int wait() {
        int status = 0;
        if (in >= 0) close(in), in = -1;
        waitpid(pid, &status, 0);
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
};

struct Csv {
    std::vector<std::string> names;
    std::vector<std::vector<double>> rows;
    size_t col(const std::string& n) const {
        for (size_t i = 0; i < names.size(); ++i)
            if (names[i] == n) return i;
        ADD_FAILURE() << "no CSV column " << n;
        return 0;
    }
};
Csv readCsv(const std::string& path) {
    Csv c;
    std::ifstream in(path);
    std::string line, cell;
    std::getline(in, line);
    std::stringstream hs(line);
    while (std::getline(hs, cell, ',')) c.names.push_back(cell);
    while (std::getline(in, line)) {
        std::stringstream ls(line);
        std::vector<double> r;
        while (std::getline(ls, cell, ',')) r.push_back(std::stod(cell));
        c.rows.push_back(r);
    }
    return c;
}

fs::path tempDir() {
    const fs::path d = fs::temp_directory_path() / ("rotorsim_adapters_" + std::to_string(getpid()));
    fs::create_directories(d);
    return d;
}

std::string readText(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
    for (size_t i = s.find(from); i != std::string::npos; i = s.find(from, i + to.size())) s.replace(i, from.size(), to);
    return s;
}

/// examples/adapters/uh60a_instructor.xml in a temporary directory, its tables found from there and
/// its shared memory under a name of this test's own (tests may run side by side).
std::string instructorModel(const std::string& segment) {
    std::string xml = readText(rt::sourcePath("examples/adapters/uh60a_instructor.xml"));
    xml = replaceAll(xml, "../host_sim/", rt::sourcePath("examples/host_sim/"));
    xml = replaceAll(xml, "name=\"/rotorsim_instructor\"", "name=\"" + segment + "\"");
    const fs::path p = tempDir() / (segment.substr(1) + ".xml");
    std::ofstream(p) << xml;
    return p.string();
}

// --- FGNetFDM v24 as a listener reads it: big-endian fields at the offsets of the published list ---
uint32_t be32(const unsigned char* p) {
    return (uint32_t(p[0]) << 24) | (uint32_t(p[1]) << 16) | (uint32_t(p[2]) << 8) | uint32_t(p[3]);
}
float beFloat(const unsigned char* p) {
    const uint32_t w = be32(p);
    float f;
    std::memcpy(&f, &w, 4);
    return f;
}
double beDouble(const unsigned char* p) {
    const uint64_t w = (uint64_t(be32(p)) << 32) | be32(p + 4);
    double d;
    std::memcpy(&d, &w, 8);
    return d;
}
// version 0, padding 4, longitude 8, latitude 16, altitude 24 (doubles), then 4-byte fields: agl 32,
// phi 36, theta 40, psi 44, alpha 48, beta 52, phidot 56, thetadot 60, psidot 64, vcas 68,
// climb_rate 72, v_north 76, v_east 80, v_down 84, v_body_u/v/w 88..96, A_X/Y/Z_pilot 100..108,
// stall_warning 112, slip_deg 116, num_engines 120, eng_state[4] 124, rpm[4] 140
struct Packet {
    size_t size = 0;
    Clock::time_point arrival;
    std::vector<unsigned char> bytes;
};

struct UdpListener {
    int fd = -1;
    int port = 0;
    UdpListener() {
        fd = socket(AF_INET, SOCK_DGRAM, 0);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_port = 0; // any free port
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
        socklen_t len = sizeof a;
        getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
        port = ntohs(a.sin_port);
    }
    ~UdpListener() { close(fd); }
    /// Every packet until \p child exits and nothing more arrives.
    std::vector<Packet> receiveUntilExit(Child& child, int& exitCode) {
        std::vector<Packet> got;
        bool exited = false;
        for (int idle = 0; idle < 5;) {
            pollfd p{fd, POLLIN, 0};
            if (poll(&p, 1, 100) > 0) {
                Packet k;
                k.bytes.resize(2048);
                const ssize_t n = recv(fd, k.bytes.data(), k.bytes.size(), 0);
                k.arrival = Clock::now();
                k.size = n > 0 ? static_cast<size_t>(n) : 0;
                got.push_back(k);
                idle = 0;
                continue;
            }
            int status = 0;
            if (!exited && waitpid(child.pid, &status, WNOHANG) == child.pid) {
                exited = true;
                exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
            }
            if (exited) ++idle;
        }
        return got;
    }
};

/// ECEF of a geodetic point, written here from the WGS-84 definition (a = 6378137 m,
/// 1/f = 298.257223563; NIMA TR8350.2 table 3.1): the direction opposite to the adapter's.
std::array<double, 3> ecef(double lat, double lon, double h) {
    const double a = 6378137.0, f = 1 / 298.257223563, e2 = f * (2 - f);
    const double N = a / std::sqrt(1 - e2 * std::sin(lat) * std::sin(lat));
    return {(N + h) * std::cos(lat) * std::cos(lon), (N + h) * std::cos(lat) * std::sin(lon), (N * (1 - e2) + h) * std::sin(lat)};
}

/// The ECEF point of NED offset (n, e, d) from a geodetic origin (the local tangent frame's unit vectors).
std::array<double, 3> ecefOfNed(double lat, double lon, double h, double n, double e, double d) {
    auto o = ecef(lat, lon, h);
    const double N[3] = {-std::sin(lat) * std::cos(lon), -std::sin(lat) * std::sin(lon), std::cos(lat)};
    const double E[3] = {-std::sin(lon), std::cos(lon), 0};
    const double D[3] = {-std::cos(lat) * std::cos(lon), -std::cos(lat) * std::sin(lon), -std::sin(lat)};
    for (int i = 0; i < 3; ++i) o[i] += n * N[i] + e * E[i] + d * D[i];
    return o;
}

/// Removes the temporary directory when the tests are done.
class TempCleanup : public ::testing::Environment {
public:
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(tempDir(), ec);
    }
};
const auto* const kCleanup = ::testing::AddGlobalTestEnvironment(new TempCleanup);

// float precision: a float carries 24 bits (2^-23 relative spacing; half of it is the rounding)
constexpr double kFloatEps = 1.0 / (1 << 23);

} // namespace

// --- pacing --------------------------------------------------------------------------------------

TEST(RealTimePacer, FramesEndOnTheirDeadlinesFromTheFrameIndex) {
    // 50 empty frames at 100 Hz take 0.5 s by the wall clock: not less (every frame waits for its
    // deadline), and no more than the last wake-up's latency (the deadlines come from the frame
    // index, so the earlier wake-ups' latencies do not add up). Allowance for that one latency:
    // 60 ms, a descheduled thread on this project's loaded 2-core machine
    rotorsim::RealTimePacer pacer(100);
    const auto t0 = Clock::now();
    pacer.start();
    for (int k = 0; k < 50; ++k) pacer.endFrame();
    const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
    const auto s = pacer.getStats();
    EXPECT_EQ(s.frames, 50);
    EXPECT_GE(wall, 0.5);
    EXPECT_LT(wall, 0.56);
    EXPECT_GE(s.elapsed, 0.5);
}

TEST(RealTimePacer, AFrameWorkingPastItsDeadlineIsAnOverrunByItsLateness) {
    // frame 3 works 35 ms in 10 ms frames: it starts at 20 ms at the earliest and ends at 55 ms at
    // the earliest, at least 25 ms after its deadline (30 ms). Frames 4 and 5 (deadlines 40 and
    // 50 ms) then end late too, back to back, catching up; frame 6 (60 ms) is on time unless a
    // wake-up came more than 5 ms late. Upper bounds: 30 ms of scheduling allowance (loaded machine).
    rotorsim::RealTimePacer pacer(100);
    pacer.start();
    for (int k = 1; k <= 10; ++k) {
        if (k == 3) std::this_thread::sleep_for(std::chrono::milliseconds(35));
        pacer.endFrame();
    }
    const auto s = pacer.getStats();
    EXPECT_EQ(s.frames, 10);
    EXPECT_GE(s.overruns, 3);
    EXPECT_LE(s.overruns, 5);
    EXPECT_GE(s.worstLateness, 0.025);
    EXPECT_LT(s.worstLateness, 0.025 + 0.030);
    EXPECT_GE(s.elapsed, 0.1);
}

TEST(RealTimePacer, RefusesARateThatIsNotPositive) {
    EXPECT_THROW(rotorsim::RealTimePacer(0), rotorsim::UsageError);
    EXPECT_THROW(rotorsim::RealTimePacer(-60), rotorsim::UsageError);
    EXPECT_THROW(rotorsim::RealTimePacer(NAN), rotorsim::UsageError);
}

// --- WGS-84 --------------------------------------------------------------------------------------

TEST(Geodetic, KnownPointsAndTheInverse) {
    using namespace rotorsim::adapters;
    // the equator at Greenwich is at (a, 0, 0); the pole at (0, 0, b), b = a (1 - f) = 6356752.3142 m
    // (NIMA TR8350.2 table 3.3, the polar semi-minor axis)
    const auto eq = geodeticToEcef({0, 0, 0});
    EXPECT_NEAR(eq.x, 6378137.0, 1e-6);
    EXPECT_NEAR(eq.y, 0, 1e-6);
    EXPECT_NEAR(eq.z, 0, 1e-6);
    const auto pole = geodeticToEcef({rt::kPi / 2, 0, 0});
    EXPECT_NEAR(pole.z, 6356752.3142, 1e-4);
    // the inverse returns every point to 1e-9 m (nanometres: well inside double precision at 6.4e6 m)
    for (double lat : {-80.0, -33.9, 0.0, 37.6189, 47.5, 85.0})
        for (double h : {-100.0, 0.0, 4.0, 3000.0}) {
            const Geodetic g{lat * kDeg, (lat * 2 - 20) * kDeg, h};
            const Geodetic back = ecefToGeodetic(geodeticToEcef(g));
            EXPECT_NEAR(back.latitude, g.latitude, 1e-9 / 6.4e6);
            EXPECT_NEAR(back.longitude, g.longitude, 1e-9 / 6.4e6);
            EXPECT_NEAR(back.height, g.height, 1e-8);
        }
}

// --- FlightGear output ------------------------------------------------------------------------------

TEST(FlightGearOutput, PacketsOnLoopbackAtTheRequestedRateDecodeToTheFinalState) {
    // the bare fuselage of models/fuselage_only.xml falls at 20 m/s forward, spinning about all
    // three axes: 2 s in real time, 30 packets per second, from an origin of the command line
    UdpListener udp;
    const std::string csv = (tempDir() / "fg.csv").string();
    const double lat0 = 47.5, lon0 = 8.5, h0 = 400, rate = 30, duration = 2;
    Child c = Child::spawn({ROTORSIM_CLI, "run", rt::sourcePath("models/fuselage_only.xml"), "--realtime", "--duration", "2",
                            "--flightgear", "udp:127.0.0.1:" + std::to_string(udp.port), "--flightgear-rate", "30",
                            "--flightgear-origin", "47.5,8.5,400", "--out", csv, "--output-interval", "0", "--channels",
                            "fuselage/x_m,fuselage/y_m,fuselage/z_m,fuselage/phi_deg,fuselage/theta_deg,fuselage/psi_deg"},
                           false);
    ASSERT_GT(c.pid, 0);
    int rc = -1;
    const auto packets = udp.receiveUntilExit(c, rc);
    const std::string out = c.drain();
    ASSERT_EQ(rc, 0) << out;
    // one packet at the start and one per 1/30 s of simulated time
    ASSERT_EQ(packets.size(), static_cast<size_t>(duration * rate + 1)) << out;
    for (const auto& p : packets) {
        ASSERT_EQ(p.size, 408u);
        EXPECT_EQ(be32(p.bytes.data()), 24u);
    }
    // paced to the wall clock: 60 intervals of 1/30 s arrive over 2 s, the median interval 1/30 s
    // (10 %: a loaded machine delays single frames; the median and the mean stay)
    const double span = std::chrono::duration<double>(packets.back().arrival - packets.front().arrival).count();
    std::vector<double> gaps;
    for (size_t i = 1; i < packets.size(); ++i) gaps.push_back(std::chrono::duration<double>(packets[i].arrival - packets[i - 1].arrival).count());
    std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
    EXPECT_NEAR(static_cast<double>(packets.size() - 1) / span, rate, 0.1 * rate) << "span " << span << " s";
    EXPECT_NEAR(gaps[gaps.size() / 2], 1 / rate, 0.1 / rate);
    std::printf("%zu packets over %.4f s: %.3f per second, median interval %.4f s\n", packets.size(), span,
                (packets.size() - 1) / span, gaps[gaps.size() / 2]);
    // the last packet against the CSV's last row (the final state; %.9g there)
    const Csv t = readCsv(csv);
    ASSERT_FALSE(t.rows.empty());
    const auto& last = t.rows.back();
    const unsigned char* b = packets.back().bytes.data();
    const double lon = beDouble(b + 8), lat = beDouble(b + 16), alt = beDouble(b + 24);
    const auto want = ecefOfNed(lat0 * kDeg, lon0 * kDeg, h0, last[t.col("fuselage/x_m")], last[t.col("fuselage/y_m")],
                                last[t.col("fuselage/z_m")]);
    const auto got = ecef(lat, lon, alt);
    // doubles on the wire: the point to 1 mm (the CSV's 9 digits of ~100 m are 1e-6 m; the
    // adapter's inverse iteration 1e-14 rad = 6e-8 m)
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], 1e-3) << "ECEF axis " << i;
    EXPECT_GT(std::fabs(last[t.col("fuselage/x_m")]), 30.0); // it did fly: 20 m/s for 2 s
    // floats on the wire: the angles to float precision (half a unit in the last place, and the
    // CSV's 9 digits)
    const char* names[3] = {"fuselage/phi_deg", "fuselage/theta_deg", "fuselage/psi_deg"};
    for (int i = 0; i < 3; ++i) {
        const double want_rad = last[t.col(names[i])] * kDeg;
        EXPECT_NEAR(beFloat(b + 36 + 4 * i), want_rad, kFloatEps * std::fabs(want_rad) + 1e-8) << names[i];
    }
    EXPECT_GT(std::fabs(last[t.col("fuselage/phi_deg")]), 5.0); // 10 deg/s of roll for 2 s
}

TEST(FlightGearOutput, TheRotorSpeedGoesInRpm0) {
    // models/teeter2.xml (governed rotor at 32.4 rad/s), 0.5 s as fast as it runs: packets are
    // scheduled on simulated time, so 0.5 s at the default 60 Hz is 31 packets without pacing
    UdpListener udp;
    const std::string csv = (tempDir() / "fg_rotor.csv").string();
    Child c = Child::spawn({ROTORSIM_CLI, "run", rt::sourcePath("models/teeter2.xml"), "--duration", "0.5", "--flightgear",
                            "udp:127.0.0.1:" + std::to_string(udp.port), "--out", csv, "--output-interval", "0", "--channels",
                            "rotor/main/omega_rad_s"},
                           false);
    ASSERT_GT(c.pid, 0);
    int rc = -1;
    const auto packets = udp.receiveUntilExit(c, rc);
    const std::string out = c.drain();
    ASSERT_EQ(rc, 0) << out;
    ASSERT_EQ(packets.size(), 31u) << out;
    const Csv t = readCsv(csv);
    const double omega = t.rows.back()[t.col("rotor/main/omega_rad_s")];
    const double rpm = omega * 60 / (2 * rt::kPi);
    const unsigned char* b = packets.back().bytes.data();
    EXPECT_EQ(be32(b + 120), 1u); // num_engines
    EXPECT_EQ(be32(b + 124), 2u); // eng_state[0]: running
    EXPECT_NEAR(beFloat(b + 140), rpm, kFloatEps * rpm + 1e-6);
    EXPECT_NEAR(rpm, 32.4 * 60 / (2 * rt::kPi), 0.05 * rpm); // about the governed speed of the model file
}

// --- shared memory --------------------------------------------------------------------------------

namespace {
std::map<std::string, double> jsonNumbers(const std::string& json) {
    // the tool's one-line JSON: "key": number pairs, enough for what these tests read
    std::map<std::string, double> m;
    for (size_t q = json.find('"'); q != std::string::npos; q = json.find('"', q + 1)) {
        const size_t e = json.find('"', q + 1);
        if (e == std::string::npos) break;
        const std::string key = json.substr(q + 1, e - q - 1);
        size_t v = e + 1;
        while (v < json.size() && (json[v] == ':' || json[v] == ' ')) ++v;
        char* end = nullptr;
        const double x = std::strtod(json.c_str() + v, &end);
        if (end != json.c_str() + v && json[e + 1] == ':') m[key] = x;
        q = e;
    }
    return m;
}
std::string shmTool(const std::string& segment, const std::string& args) {
    const auto r = rt::runCommand("/usr/bin/python3 " + rt::sourcePath("scripts/rotorsim_shm.py") + " --name " + segment + " " + args);
    EXPECT_EQ(r.exitCode, 0) << args << ": " << r.out;
    return r.out;
}
} // namespace

TEST(SharedMemoryAdapter, TheInstructorToolWritesAMalfunctionAndAControlAndReadsTheRotorSpeed) {
    const std::string segment = "/rotorsim_test_shm_" + std::to_string(getpid());
    const std::string model = instructorModel(segment);
    const std::string csv = (tempDir() / "shm.csv").string();
    Child c = Child::spawn({ROTORSIM_CLI, "run", model, "--realtime", "--duration", "4", "--out", csv, "--output-interval", "0",
                            "--channels", "simulation/time_s,malfunction/*,rotor/main/theta0_rad"},
                           false);
    ASSERT_GT(c.pid, 0);
    // the published rotor speed: the stand's prescribed 27 rad/s of the model file
    const auto speed = jsonNumbers(shmTool(segment, "--wait-open 30 --json get ROTOR_SPEED"));
    EXPECT_NEAR(speed.at("ROTOR_SPEED"), 27.0, 1e-12);
    // the instructor writes the malfunction and the collective while the rotor runs
    const auto w = jsonNumbers(shmTool(segment, "--json set MALF_TIPLOSS=1 COLLECTIVE=0.15"));
    const double tWrite = w.at("time_s"), tSeenAfter = w.at("time_after_s");
    EXPECT_LT(tWrite, 3.0) << "written while running";
    // the simulation's answer comes back through shared memory
    shmTool(segment, "--timeout 5 wait 'TIPLOSS_APPLIED>=1'");
    shmTool(segment, "--timeout 5 wait 'THETA0==0.15'");
    const int rc = c.wait();
    const std::string out = c.drain();
    ASSERT_EQ(rc, 0) << out;
    EXPECT_FALSE(fs::exists("/dev/shm" + segment)) << "unlinked at the end";
    // within one frame: the values written while frame F was the last published (at t_F) are
    // taken at the start of the first frame that begins after the write - frame F+1, starting at
    // t_F, or F+2, starting at t_F + 1/60 when the write came after F+1 had started - and applied
    // by its first step. The tool saw frames F_a (t_a) just before and F_b (t_b) just after its
    // write: t_a <= t_F <= t_b. The CSV (every step) shows when: after t_a, and no later than
    // t_b + 1/60 s + one 1 ms step + half a step: a frame starts at the model's time, which is
    // within half a step of the host's clock (docs/embedding.md; 1/60 s is not a whole number of
    // 1 ms steps: the frame from 0.05 s ends at model time 0.067 s, not 0.0667 s).
    const Csv t = readCsv(csv);
    const size_t cT = t.col("simulation/time_s"), cA = t.col("malfunction/blade_tip_loss_applied"), cC = t.col("rotor/main/theta0_rad");
    double tApplied = -1, tCollective = -1;
    for (const auto& r : t.rows) {
        if (tApplied < 0 && r[cA] >= 1) tApplied = r[cT];
        if (tCollective < 0 && r[cC] == 0.15) tCollective = r[cT];
    }
    const double frame = 1.0 / 60, step = 0.001, slack = 1e-9;
    std::printf("written after t_F = %.4f s; malfunction applied at %.4f s, collective at %.4f s\n", tWrite, tApplied, tCollective);
    EXPECT_GT(tApplied, tWrite - slack);
    EXPECT_LE(tApplied, tSeenAfter + frame + 1.5 * step + slack) << "t_a " << tWrite << ", t_b " << tSeenAfter;
    EXPECT_GT(tCollective, tWrite - slack);
    EXPECT_LE(tCollective, tSeenAfter + frame + 1.5 * step + slack);
}

TEST(SharedMemoryAdapter, TheToolChecksTypesAndDirections) {
    const std::string segment = "/rotorsim_test_types_" + std::to_string(getpid());
    const std::string model = instructorModel(segment);
    Child c = Child::spawn({ROTORSIM_CLI, "run", model, "--realtime", "--duration", "3", "--out", (tempDir() / "types.csv").string()},
                           false);
    ASSERT_GT(c.pid, 0);
    const std::string tool = "/usr/bin/python3 " + rt::sourcePath("scripts/rotorsim_shm.py") + " --name " + segment + " --wait-open 30 ";
    auto r = rt::runCommand(tool + "set MALF_TIPLOSS=abc");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.out.find("MALF_TIPLOSS is f64: 'abc' is not a number"), std::string::npos) << r.out;
    r = rt::runCommand(tool + "set ROTOR_SPEED=30");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.out.find("published by the simulation"), std::string::npos) << r.out;
    r = rt::runCommand(tool + "set NO_SUCH=1");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.out.find("unknown variable 'NO_SUCH'"), std::string::npos) << r.out;
    // a value the property refuses (severity above 1) is reported by the simulation, which runs on
    r = rt::runCommand(tool + "set MALF_TIPLOSS=2");
    EXPECT_EQ(r.exitCode, 0) << r.out;
    EXPECT_EQ(c.wait(), 0);
    const std::string out = c.drain();
    EXPECT_NE(out.find("MALF_TIPLOSS refused"), std::string::npos) << out;
}

// --- console ----------------------------------------------------------------------------------------

TEST(ConsoleAdapter, SetGetMalfunctionAndAnUnknownPropertyThroughAPipeWhileRunning) {
    const std::string segment = "/rotorsim_test_console_" + std::to_string(getpid());
    const std::string model = instructorModel(segment);
    Child c = Child::spawn({ROTORSIM_CLI, "run", model, "--realtime", "--duration", "3", "--out", (tempDir() / "console.csv").string()},
                           true);
    ASSERT_GT(c.pid, 0);
    const double wait = 30; // model load and start-up on a loaded machine
    c.send("get rotor/main/omega_rad_s");
    EXPECT_EQ(c.expectLine("rotor/main/omega_rad_s", wait), "rotor/main/omega_rad_s = 27 rad/s");
    c.send("set rotor/main/theta0_rad 0.2");
    EXPECT_EQ(c.expectLine("ok", wait), "ok rotor/main/theta0_rad = 0.2");
    c.send("get rotor/main/theta0_rad");
    EXPECT_EQ(c.expectLine("rotor/main/theta0_rad", wait), "rotor/main/theta0_rad = 0.2 rad");
    c.send("time");
    const std::string t1 = c.expectLine("t = ", wait);
    c.send("malf blade_tip_loss 1");
    EXPECT_EQ(c.expectLine("ok", wait), "ok malfunction/blade_tip_loss = 1");
    c.send("get malfunction/blade_tip_loss_applied"); // a frame later: the malfunction's own output
    EXPECT_EQ(c.expectLine("malfunction/blade_tip_loss_applied", wait), "malfunction/blade_tip_loss_applied = 1");
    c.send("get no/such_property");
    EXPECT_EQ(c.expectLine("error", wait), "error: unknown property 'no/such_property' (list GLOB shows them)");
    c.send("malf no_such_failure");
    EXPECT_EQ(c.expectLine("error", wait), "error: no malfunction 'no_such_failure' (no property malfunction/no_such_failure)");
    c.send("set rotor/main/theta0_rad many");
    EXPECT_EQ(c.expectLine("error", wait), "error: 'many' is not a finite number");
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    c.send("time"); // the simulation kept running through the errors
    const std::string t2 = c.expectLine("t = ", wait);
    ASSERT_EQ(t1.rfind("t = ", 0), 0u);
    ASSERT_EQ(t2.rfind("t = ", 0), 0u);
    EXPECT_GT(std::stod(t2.substr(4)), std::stod(t1.substr(4)) + 0.1);
    std::string rest;
    const std::string report = c.expectLine("rotorsim: real time:", wait, &rest);
    EXPECT_NE(report.find("180 frames at 60 Hz"), std::string::npos) << report << "\n" << rest;
    EXPECT_EQ(c.wait(), 0);
}

// --- bad settings ----------------------------------------------------------------------------------

namespace {
/// models/fuselage_only.xml with \p adapter before </rotorsim>, run by the CLI: exit code and output.
rt::CommandResult runWithAdapter(const std::string& name, const std::string& adapter) {
    std::string xml = readText(rt::sourcePath("models/fuselage_only.xml"));
    xml = replaceAll(xml, "</rotorsim>", adapter + "\n</rotorsim>");
    const fs::path p = tempDir() / (name + ".xml");
    std::ofstream(p) << xml;
    return rt::runCommand(std::string(ROTORSIM_CLI) + " run " + p.string() + " --duration 0.01 --out " + (tempDir() / "bad.csv").string());
}
int lineOf(const std::string& file, const std::string& text) {
    std::ifstream in(file);
    std::string l;
    for (int n = 1; std::getline(in, l); ++n)
        if (l.find(text) != std::string::npos) return n;
    return -1;
}
} // namespace

TEST(AdapterErrors, BadSettingsAreOneLineNamingFileLineAndElement) {
    struct Case {
        const char* name;
        const char* xml;
        const char* marker;  // text on the offending line
        const char* element;
        const char* reason;
    };
    const Case cases[] = {
        {"unknown_property", "<shared_memory name=\"/rotorsim_bad\">\n  <read variable=\"X\" property=\"fuselage/nope\"/>\n</shared_memory>",
         "fuselage/nope", "read", "X: unknown property 'fuselage/nope'"},
        {"read_only", "<shared_memory name=\"/rotorsim_bad\">\n  <read variable=\"X\" property=\"fuselage/x_m\"/>\n</shared_memory>",
         "fuselage/x_m", "read", "X: property 'fuselage/x_m' is read-only"},
        {"bad_type", "<shared_memory name=\"/rotorsim_bad\">\n  <publish variable=\"X\" property=\"fuselage/x_m\" type=\"f32\"/>\n</shared_memory>",
         "f32", "publish", "type"},
        {"bad_name", "<shared_memory name=\"rotorsim\">\n  <publish variable=\"X\" property=\"fuselage/x_m\"/>\n</shared_memory>",
         "<shared_memory", "shared_memory", "expected a POSIX shared-memory name"},
        {"bad_port", "<flightgear address=\"udp:127.0.0.1:99999\"/>", "99999", "flightgear", "expected udp:HOST:PORT"},
        {"bad_scheme", "<flightgear address=\"tcp:127.0.0.1:5500\"/>", "tcp:", "flightgear", "expected udp:HOST:PORT"},
        {"bad_host", "<flightgear address=\"udp:300.1.2.3:5500\"/>", "300.1.2.3", "flightgear", "is not an IPv4 address"},
        {"bad_rotor", "<flightgear address=\"udp:127.0.0.1:5500\" rotor=\"tail\"/>", "rotor=", "flightgear", "no rotor 'tail'"},
    };
    for (const auto& k : cases) {
        const auto r = runWithAdapter(k.name, k.xml);
        const std::string file = (tempDir() / (std::string(k.name) + ".xml")).string();
        EXPECT_EQ(r.exitCode, 1) << k.name << ": " << r.out;
        const std::string where = file + ":" + std::to_string(lineOf(file, k.marker)) + ": <" + k.element + ">: ";
        EXPECT_NE(r.out.find(where), std::string::npos) << k.name << ": expected '" << where << "' in " << r.out;
        EXPECT_NE(r.out.find(k.reason), std::string::npos) << k.name << ": " << r.out;
        EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << k.name << ": one line: " << r.out;
    }
}

TEST(AdapterErrors, BadCommandLineSettingsExitTwo) {
    const std::string model = rt::sourcePath("models/fuselage_only.xml");
    const std::string run = std::string(ROTORSIM_CLI) + " run " + model + " --duration 0.01 --out " + (tempDir() / "cli.csv").string();
    for (const char* args : {" --flightgear udp:127.0.0.1", " --flightgear udp:127.0.0.1:5500 --flightgear-rate 120",
                             " --flightgear udp:127.0.0.1:5500 --flightgear-rate 0", " --flightgear-rate 30",
                             " --flightgear udp:127.0.0.1:5500 --flightgear-origin 95,0,0", " --realtime --frame-rate 0"}) {
        const auto r = rt::runCommand(run + args);
        EXPECT_EQ(r.exitCode, 2) << args << ": " << r.out;
        EXPECT_NE(r.out.find("rotorsim: error: "), std::string::npos) << args << ": " << r.out;
    }
}
