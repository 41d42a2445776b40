// End-to-end: the rotorsim command line.
#include "TestUtil.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace fs = std::filesystem;

namespace {

std::string cli() { return ROTORSIM_CLI; }
std::string tmp(const std::string& name) { return (fs::temp_directory_path() / name).string(); }

std::vector<std::string> readLines(const std::string& path) {
    std::ifstream in(path);
    std::vector<std::string> out;
    std::string l;
    while (std::getline(in, l)) out.push_back(l);
    return out;
}

TEST(Cli, HelpListsCommands) {
    const auto r = rt::runCommand(cli() + " --help");
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_NE(r.out.find("run"), std::string::npos);
    EXPECT_NE(r.out.find("bench"), std::string::npos);
    EXPECT_EQ(rt::runCommand(cli() + " run --help").exitCode, 0);
}

TEST(Cli, RunWritesCsvWithUnits) {
    const std::string out = tmp("rotorsim_cli_run.csv");
    fs::remove(out);
    const auto r = rt::runCommand(cli() + " run " + rt::sourcePath("models/uh60a_articulated.xml") +
                                  " --duration 0.2 --out " + out);
    ASSERT_EQ(r.exitCode, 0) << r.out;
    const auto lines = readLines(out);
    ASSERT_GE(lines.size(), 21u); // header + t = 0, 0.01 ... 0.2
    EXPECT_EQ(lines[0].rfind("simulation/time_s,fuselage/x_m,fuselage/y_m,fuselage/z_m", 0), 0u) << lines[0];
    EXPECT_NE(lines[0].find("rotor/main/blade[4]/lag_deg"), std::string::npos);
}

TEST(Cli, BenchPrintsJson) {
    const auto r = rt::runCommand(cli() + " bench " + rt::sourcePath("models/teeter2.xml") + " --duration 0.2 --json");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    for (const char* k : {"\"wall_s\"", "\"sim_s\"", "\"rtf\"", "\"us_per_step\"", "\"p99_us_per_step\""})
        EXPECT_NE(r.out.find(k), std::string::npos) << k << " in " << r.out;
}

TEST(Cli, DivergenceStopsWithTimeAndVariableAndKeepsCsv) {
    const std::string out = tmp("rotorsim_cli_div.csv");
    fs::remove(out);
    // the elastic rotor at 3.4x its step (1/840 s with rk3x, whose blade modes stay bounded to 1.5 ms)
    const auto r = rt::runCommand(cli() + " run " + rt::sourcePath("models/bo105_hingeless.xml") +
                                  " --dt 0.004 --duration 2 --output-interval 0 --out " + out);
    EXPECT_EQ(r.exitCode, 3) << r.out;
    EXPECT_NE(r.out.find("diverged at t = "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("state variable '"), std::string::npos) << r.out;
    const auto lines = readLines(out);
    EXPECT_GE(lines.size(), 3u) << "rows before the blow-up are kept";
}

TEST(Cli, MassChangeOptionAppliesWhileRunning) {
    const std::string out = tmp("rotorsim_cli_mass.csv");
    const std::string model = rt::sourcePath("models/uh60a_articulated.xml");
    auto r = rt::runCommand(cli() + " run " + model + " --duration 0.3 --out " + out +
                            " --mass-change 0.1:main_b1_pitch:114.53:3.36,0,0:2.7,789,791.7");
    EXPECT_EQ(r.exitCode, 0) << r.out;
    r = rt::runCommand(cli() + " run " + model + " --duration 0.3 --out " + out + " --mass-change 0.1:nope:1");
    EXPECT_EQ(r.exitCode, 2) << r.out;
    r = rt::runCommand(cli() + " run " + model + " --duration 0.3 --out " + out + " --mass-change garbage");
    EXPECT_EQ(r.exitCode, 2) << r.out;
}

TEST(Cli, MissingFileAndBadOptions) {
    auto r = rt::runCommand(cli() + " run /nonexistent/model.xml");
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_NE(r.out.find("/nonexistent/model.xml"), std::string::npos);
    r = rt::runCommand(cli() + " run " + rt::sourcePath("models/teeter2.xml") + " --integrator euler");
    EXPECT_EQ(r.exitCode, 2) << r.out;
    r = rt::runCommand(cli() + " frobnicate");
    EXPECT_EQ(r.exitCode, 2) << r.out;
    r = rt::runCommand(cli() + " run " + rt::sourcePath("models")); // a directory, not a file
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_NE(r.out.find("is a directory"), std::string::npos) << r.out;
}

// Numeric options the user gives are checked, never replaced by the default: a zero or negative
// step, duration or interval, NaN, a negative mass change (each used to run with the default).
TEST(Cli, BadNumericOptionsAreErrorsNotDefaults) {
    const std::string m = rt::sourcePath("models/teeter2.xml"), out = " --out " + tmp("rotorsim_badopt.csv");
    for (const char* bad : {" --dt -1", " --dt 0", " --dt nan", " --duration -2", " --output-interval -1",
                            " --mass-change 0.5:hub:-5", " --mass-change -1:hub:5"}) {
        const auto r = rt::runCommand(cli() + " run " + m + out + bad);
        EXPECT_EQ(r.exitCode, 2) << bad << ": " << r.out;
        EXPECT_NE(r.out.find("must be"), std::string::npos) << bad << ": " << r.out;
    }
    auto r = rt::runCommand(cli() + " bench " + m + " --warmup -1");
    EXPECT_EQ(r.exitCode, 2) << r.out;
    r = rt::runCommand(cli() + " rotor " + rt::sourcePath("models/caradonna_tung.xml") + " --collective-deg 8 --height-m 0");
    EXPECT_EQ(r.exitCode, 2) << r.out;
}

// An analytic <bailey_rotor> named with --rotor goes on the stand through its closed forms; what
// it does not model (ground effect, blade weight, other inflow models) is refused, not ignored.
TEST(Cli, BaileyRotorOnTheStand) {
    const std::string m = rt::sourcePath("models/uh60a.xml");
    auto r = rt::runCommand(cli() + " rotor " + m + " --rotor tail --collective-deg 20 --json");
    EXPECT_EQ(r.exitCode, 0) << r.out;
    EXPECT_NE(r.out.find("\"closed_form\":true"), std::string::npos) << r.out;
    for (const char* bad : {" --height-m 3", " --gravity", " --inflow pitt_peters"}) {
        r = rt::runCommand(cli() + " rotor " + m + " --rotor tail --collective-deg 20" + bad);
        EXPECT_EQ(r.exitCode, 2) << bad << ": " << r.out;
        EXPECT_NE(r.out.find("is a <bailey_rotor>"), std::string::npos) << r.out;
    }
}

// A hub height on the stand only means something to a rotor with a ground-effect model.
TEST(Cli, HubHeightNeedsAGroundEffectModel) {
    const auto r = rt::runCommand(cli() + " rotor " + rt::sourcePath("models/caradonna_tung.xml") +
                                  " --collective-deg 8 --height-m 2");
    EXPECT_EQ(r.exitCode, 2) << r.out;
    EXPECT_NE(r.out.find("has no <ground_effect>"), std::string::npos) << r.out;
}

// Figure of merit: |C_T|^1.5 / (sqrt(2) C_P) (said to be a hover measure when the tunnel runs), the
// same for negative thrust (was a silent 0).
TEST(Cli, FigureOfMeritWhereDefined) {
    const std::string ct = rt::sourcePath("models/caradonna_tung.xml");
    const auto up = rt::runCommand(cli() + " rotor " + ct + " --collective-deg 8 --json");
    ASSERT_EQ(up.exitCode, 0) << up.out;
    const auto number = [](const std::string& out, const std::string& key) {
        const size_t i = out.find("\"" + key + "\":");
        return i == std::string::npos ? std::nan("") : std::stod(out.substr(i + key.size() + 3));
    };
    // the definition, computed here from the printed CT and CP (the same quantity two ways)...
    const double CT = number(up.out, "ct"), CP = number(up.out, "cp"), FM = number(up.out, "figure_of_merit");
    EXPECT_NEAR(FM, std::pow(CT, 1.5) / (std::sqrt(2.0) * CP), 1e-9) << up.out;
    // ...and within what rotors reach in hover: 0.6 to 0.8 [Leishman, Principles of Helicopter
    // Aerodynamics, 2nd ed. 2006, 2.8 (figure of merit)]; below 1 by momentum theory
    EXPECT_GT(FM, 0.6) << up.out;
    EXPECT_LT(FM, 0.8) << up.out;
    auto r = rt::runCommand(cli() + " rotor " + ct + " --collective-deg 8 --speed-ms 20");
    EXPECT_NE(r.out.find("(a hover measure)"), std::string::npos) << r.out;
    const auto fm = [](const std::string& out) {
        const size_t i = out.find("\"figure_of_merit\":");
        return i == std::string::npos ? std::string() : out.substr(i, 30);
    };
    r = rt::runCommand(cli() + " rotor " + ct + " --collective-deg -8 --json");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_EQ(fm(r.out).substr(0, 25), fm(up.out).substr(0, 25)) << r.out; // the NACA 0012 rotor is symmetric
}

// The rotor stand needs a positive rotor speed: a zero or negative --rpm, or a model whose rotor has
// no rated speed and no --rpm, stops with a message instead of running a still rotor to NaN flapping.
TEST(Cli, RotorStandNeedsAPositiveSpeed) {
    const std::string ct = rt::sourcePath("models/caradonna_tung.xml");
    for (const char* rpm : {"0", "-3"}) {
        const auto r = rt::runCommand(cli() + " rotor " + ct + " --collective-deg 8 --rpm " + rpm);
        EXPECT_EQ(r.exitCode, 2) << r.out;
        EXPECT_NE(r.out.find("--rpm must be a positive rotor speed"), std::string::npos) << r.out;
    }
    std::ifstream in(ct);
    std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string from = R"(<speed value="1250" unit="rpm"/>)";
    ASSERT_NE(xml.find(from), std::string::npos);
    xml.replace(xml.find(from), from.size(), R"(<speed value="0" unit="rpm"/>)");
    const std::string still = tmp("rotorsim_still_rotor.xml");
    {
        std::ofstream out(still);
        out << xml;
    }
    fs::copy_file(rt::sourcePath("models/naca0012_tn3361.csv"), tmp("naca0012_tn3361.csv"),
                  fs::copy_options::overwrite_existing);
    const auto r = rt::runCommand(cli() + " rotor " + still + " --collective-deg 8");
    EXPECT_EQ(r.exitCode, 2) << r.out;
    EXPECT_NE(r.out.find("has no rated speed"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(still), std::string::npos) << r.out;
}

} // namespace
