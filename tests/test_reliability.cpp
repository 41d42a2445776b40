// The error contract (docs/reliability.md, docs/model-format.md "Physical ranges" and "Limits"),
// checked on the findings of issue 14's mutation fuzz and of scripts/mutfuzz.py: each case is one
// edit of a shipped model, flown through the CLI, and must give exactly the documented outcome -
// exit 1 with one line `FILE:LINE: <element>: reason` for a model error, exit 2 with one line for a
// command-line or API error, within a bounded time (every run here is short or refused), never the
// multibody library's text. The expected lines are those of the edited element in the shipped model
// (found by the edit's text, not stored), the expected reasons the documented rules.
#include "TestUtil.h"
#include "rotorsim/Error.h"
#include "rotorsim/Model.h"
#include "rotorsim/Simulation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>
#include <sys/stat.h>

namespace fs = std::filesystem;

namespace {

/// A copy of models/ in a temporary directory (the models' tables resolve next to them).
const fs::path& modelsCopy() {
    static const fs::path dir = [] {
        const fs::path d = fs::temp_directory_path() / ("rotorsim_reliability_" + std::to_string(::getpid()));
        fs::create_directories(d);
        for (const auto& f : fs::directory_iterator(rt::sourcePath("models"))) fs::copy_file(f.path(), d / f.path().filename(), fs::copy_options::overwrite_existing);
        return d;
    }();
    return dir;
}

std::string readText(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

struct Case {
    std::string model;  ///< a shipped model (models/)
    std::string find;   ///< text replaced (its first occurrence)
    std::string with;
    std::string args;   ///< after "run FILE": default a 0.01 s run
    int exitCode;       ///< 1 model error, 2 command-line / API error
    std::string reason; ///< part of the message
    int lineOffset = 0; ///< the error's line relative to the edited one (exit 1)
};

struct Outcome {
    int exitCode;
    std::string err;
    std::string file;
    int line; ///< of the edit in the mutated file
};

Outcome runMutated(const Case& c, const std::string& command = "run") {
    const std::string text = readText(rt::sourcePath("models/" + c.model));
    const size_t at = text.find(c.find);
    EXPECT_NE(at, std::string::npos) << c.model << " has no '" << c.find << "'";
    std::string mutated = text;
    if (at != std::string::npos) mutated.replace(at, c.find.size(), c.with);
    const fs::path file = modelsCopy() / ("mutated_" + c.model);
    std::ofstream(file, std::ios::binary) << mutated;
    const int line = static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(std::min(at, text.size())), '\n')) + 1;
    const std::string out = (modelsCopy() / "out.csv").string();
    const std::string args = c.args.empty() ? "--duration 0.01 --out '" + out + "'" : c.args;
    const auto r = rt::runCommand("cd '" + modelsCopy().string() + "' && " + ROTORSIM_CLI + " " + command + " '" + file.string() + "' " + args);
    return {r.exitCode, r.out, file.string(), line};
}

/// The contract on one outcome: the exit code, one printable line, the reason, FILE:LINE for exit 1.
void expectContract(const Case& c, const Outcome& o) {
    SCOPED_TRACE(c.model + ": '" + c.find + "' -> '" + c.with + "' " + c.args);
    EXPECT_EQ(o.exitCode, c.exitCode) << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << "one line: " << o.err;
    for (char ch : o.err) EXPECT_TRUE(ch == '\n' || (static_cast<unsigned char>(ch) >= 0x20 && ch != 0x7f)) << "printable: " << o.err;
    EXPECT_LT(o.err.size(), 1200u) << o.err;
    EXPECT_NE(o.err.find(c.reason), std::string::npos) << o.err;
    EXPECT_EQ(o.err.find("SimTK"), std::string::npos) << o.err;
    if (c.exitCode == 1) {
        const std::string where = o.file + ":" + std::to_string(o.line + c.lineOffset) + ":";
        EXPECT_NE(o.err.find(where), std::string::npos) << "expected " << where << " in " << o.err;
    }
}

const char* const kDt = R"(<dt value="0.001" unit="s"/>)";

// Finding 1: NaN and inf after the unit; overflowing unit powers.
TEST(Reliability, NumbersAreCheckedAfterTheirUnit) {
    for (const Case& c : {
             Case{"bo105.xml", kDt, R"(<dt value="0.001" unit="s*km^400/km^400"/>)", "", 1, "power '400'"},
             Case{"bo105.xml", R"(<position value="0 0 -1.40" unit="m"/>)", R"(<position value="0 0 1" unit="m*km^9*km^9*km^9*km^9*km^9*km^9*km^9*km^9*km^9*km^9*km^9*km^9/km^9/km^9/km^9/km^9/km^9/km^9/km^9/km^9/km^9/km^9/km^9/km^9"/>)", "", 1, "does not convert to a finite positive SI scale"},
             Case{"bo105.xml", R"(<position value="0 0 -1.40" unit="m"/>)", R"(<velocity value="1e308" unit="km/s"/>)", "", 1, "not a finite number in SI"},
             Case{"bo105.xml", R"(<cl_max value="1.4"/>)", R"(<cl_max value="1e300"/>)", "", 1, "beyond the physical range"},
             Case{"bo105.xml", R"(<duration value="20" unit="s"/>)", R"(<duration value="1e308" unit="h"/>)", "--out /dev/null", 1, "not a finite number in SI"},
         })
        expectContract(c, runMutated(c));
}

// Finding 2: non-physical values that reached the multibody library.
TEST(Reliability, NonPhysicalMassAndGravityAreModelErrors) {
    for (const Case& c : {
             Case{"bo105.xml", kDt, std::string(kDt) + R"(<gravity value="-9.81"/>)", "", 1, "gravity must not be negative", -1},
             Case{"bo105.xml", R"(<mass value="1959.2" unit="kg"/>)", R"(<mass value="5e-324" unit="kg"/>)", "", 1, "nonzero value below 1e-30"},
             Case{"bo105.xml", R"(<mass value="1959.2" unit="kg"/>)", R"(<mass value="1e-9" unit="kg"/>)", "", 1, "below 1e-6 kg"},
             Case{"bo105.xml", R"(<inertia value="842 4381 4097 0 -628 0" unit="kg*m^2"/>)", R"(<inertia value="1e300 1e300 1e300 1e300 1e300 1e300" unit="kg*m^2"/>)", "", 1, "beyond the physical range"},
             Case{"bo105.xml", R"(<com value="0.0098 0 0.1817" unit="m"/>)", R"(<com value="1e300 0 0" unit="m"/>)", "", 1, "beyond the physical range"},
         })
        expectContract(c, runMutated(c));
}

// Finding 3: every run's step count is finite and bounded before it starts.
TEST(Reliability, StepsAreBoundedBeforeARunStarts) {
    const std::string out = "--out /dev/null";
    for (const Case& c : {
             Case{"bo105.xml", kDt, R"(<dt value="5e-324" unit="s"/>)", out, 1, "nonzero value below 1e-30"},
             Case{"bo105.xml", kDt, R"(<dt value="1e-9" unit="s"/>)", out, 1, "must be at least 1e-06 s", -1},
             // a denormal width of the tip element (found by scripts/mutfuzz.py: NaN inertia in Simbody)
             Case{"uh60a.xml", R"(<tip_width value="0.05"/>)", R"(<tip_width value="1e-20"/>)", out, 1, "0.001 <= tip_width", 0},
             Case{"bo105.xml", R"(<duration value="20" unit="s"/>)", R"(<duration value="2e6" unit="s"/>)", out, 1, "more than the limit of 1e+09 per run", -2},
             Case{"bo105.xml", kDt, kDt, "--dt 1e-300 --out /dev/null", 2, "below the smallest of 1e-06 s"},
             Case{"bo105.xml", kDt, kDt, "--duration 1e308 --out /dev/null", 2, "beyond the limit of 1e9 steps per run"},
             Case{"bo105.xml", R"(<hover_height value="15" unit="m"/>)", R"(<hover_height value="15" unit="m"/><pilot_interval value="1e-9" unit="s"/>)", out, 1, "pilot_interval", -3},
         })
        expectContract(c, runMutated(c));
    // a pilot interval shorter than the step would advance no step at all: refused when the scenario starts
    const Case pilot{"bo105.xml", R"(<hover_height value="15" unit="m"/>)", R"(<hover_height value="15" unit="m"/><pilot_interval value="1e-4" unit="s"/>)",
                     "--out /dev/null", 1, "is shorter than the step", -3};
    expectContract(pilot, runMutated(pilot, "liftoff"));
    const Case warm{"bo105.xml", kDt, kDt, "--warmup 1e308 --duration 0.01", 2, "beyond the limit of 1e9 steps per run"};
    expectContract(warm, runMutated(warm, "bench"));
    const Case rpmLow{"caradonna_tung.xml", "<", "<", "--collective-deg 8 --rpm 1e-300 --json", 2, "outside the limits"};
    expectContract(rpmLow, runMutated(rpmLow, "rotor"));
    const Case rpmHigh{"caradonna_tung.xml", "<", "<", "--collective-deg 8 --rpm 1e308 --json", 2, "outside the limits"};
    expectContract(rpmHigh, runMutated(rpmHigh, "rotor"));
    const Case dtTiny{"caradonna_tung.xml", "<", "<", "--collective-deg 8 --dt 1e-300 --json", 2, "outside [1e-6 s"};
    expectContract(dtTiny, runMutated(dtTiny, "rotor"));
}

// Finding 4: integers and unit powers are range-checked, never wrapped.
TEST(Reliability, IntegersDoNotWrap) {
    for (const Case& c : {
             Case{"bo105.xml", R"(blades="4" direction="ccw">)", R"(blades="4294967298" direction="ccw">)", "", 1, "out of range"},
             Case{"bo105.xml", R"(y_column="2"/>)", R"(y_column="4294967298"/>)", "", 1, "out of range"},
             Case{"bo105.xml", R"(<rotorsim name="bo105" version="1">)", R"(<rotorsim name="bo105" version="4294967297">)", "", 1, "out of range"},
             Case{"bo105.xml", R"(<stations count="10")", R"(<stations count="4294967306")", "", 1, "out of range"},
             Case{"bo105.xml", R"(<mass value="1959.2" unit="kg"/>)", R"(<mass value="1959.2" unit="kg^4294967297"/>)", "", 1, "out of range"},
         })
        expectContract(c, runMutated(c));
}

// Finding 5: no negative absolute temperature.
TEST(Reliability, TemperatureOffsetWithinIsaBounds) {
    const Case c{"bo105.xml", kDt, std::string(kDt) + "</simulation><atmosphere><temperature_offset value=\"-400\" unit=\"K\"/></atmosphere><simulation>",
                 "", 1, "temperature_offset must be within -150 .. 150 K"};
    // the edit closes <simulation> and opens a second one: the atmosphere's line is the edited one
    const Outcome o = runMutated(c);
    EXPECT_EQ(o.exitCode, 1) << o.err;
    EXPECT_NE(o.err.find("temperature_offset must be within"), std::string::npos) << o.err;
}

// Finding 6: names unique per kind.
TEST(Reliability, DuplicateNamesAreModelErrors) {
    const std::string skid = R"(<contact name="skid_rf" type="skid">)";
    for (const Case& c : {
             Case{"bo105.xml", skid, R"(<contact name="skid_lf" type="skid">)", "", 1, "duplicate contact name 'skid_lf'"},
             Case{"uh60a.xml", R"(<aero_body name="tailplane">)", R"(<aero_body name="fuselage">)", "", 1, "duplicate"},
             Case{"uh60a.xml", R"(<engine name="e2">)", R"(<engine name="e1">)", "", 1, "duplicate engine name 'e1'"},
         })
        expectContract(c, runMutated(c));
}

// Finding 7: references are non-empty and resolved alike by `run` and `rotor`.
TEST(Reliability, ReferencesResolvedAlikeByEverySubcommand) {
    const Case wash{"uh60a.xml", R"(<rotor_wash rotor="main">)", R"(<rotor_wash rotor="nosuch">)", "", 1, "rotor_wash names"};
    const Outcome run = runMutated(wash);
    EXPECT_EQ(run.exitCode, 1) << run.err;
    const Outcome stand = runMutated(Case{wash.model, wash.find, wash.with, "--collective-deg 8 --json", 1, ""}, "rotor");
    EXPECT_EQ(stand.exitCode, 1) << stand.err;
    EXPECT_EQ(stand.err, run.err) << "rotor and run give the same error";
    const Case empty{"uh60a.xml", R"(<rotor_wash rotor="main">)", R"(<rotor_wash rotor="">)", "", 1, "is empty"};
    expectContract(empty, runMutated(empty));
}

// Finding 8: one printable bounded line whatever the input echoes.
TEST(Reliability, MessagesArePrintableBoundedLines) {
    for (const Case& c : {
             Case{"bo105.xml", kDt, "<dt value=\"0.001\" unit=\"s&#10;rad\"/>", "", 1, "unknown unit"},
             Case{"bo105.xml", kDt, "<dt value=\"0.001\" unit=\"s\x01\"/>", "", 1, "unknown unit"},
             Case{"bo105.xml", kDt, "<dt value=\"" + std::string(1000000, '7') + "x\" unit=\"s\"/>", "", 1, "is not a finite number"},
             // a hexadecimal number (strtod reads 0x10 as 16; found by scripts/mutfuzz.py)
             Case{"heave_rotor.xml", R"(<radius value="4.91" unit="m"/>)", R"(<radius value="0x10" unit="m"/>)", "", 1, "is not a finite number"},
         })
        expectContract(c, runMutated(c));
    const Case noParts{"fuselage_only.xml", "<part", "<notapart", "", 1, "unknown element"};
    const Outcome o = runMutated(noParts);
    EXPECT_EQ(o.exitCode, 1) << o.err;
}

// Finding 9: the command line; output write errors; files that cannot be read in bounded time.
TEST(Reliability, CommandLineAndFilesAreChecked) {
    const std::string cli = ROTORSIM_CLI;
    const std::string model = rt::sourcePath("models/fuselage_only.xml");
    struct Cli {
        std::string args, reason;
        int exitCode;
    };
    for (const Cli& c : {Cli{"run '" + model + "' --duration 0.01 --mass-change ::::: --out /dev/null", "--mass-change", 2},
                         Cli{"run '" + model + "' --duration 0.01 --mass-change 0.001:fuselage:nan --out /dev/null", "not a finite number", 2},
                         Cli{"run '" + model + "' --duration 0.01 --mass-change 0.001:fuselage:100:1e300,0,0 --out /dev/null", "--mass-change", 2},
                         Cli{"run '" + model + "' --duration 0.01 --mass-change 0.001:fuselage:0 --out /dev/null", "massless", 2},
                         Cli{"run '" + model + "' --duration 0.01 --out /dev/full", "cannot write output file '/dev/full'", 2},
                         Cli{"run '" + model + "' --duration 0.01 --out ''", "--out needs a file name", 2},
                         Cli{"run /dev/zero --duration 0.01 --out /dev/null", "not a regular file", 1},
                         Cli{"run /tmp --duration 0.01 --out /dev/null", "is a directory", 1},
                         // the command-line parser's own errors: one line too (found by scripts/sweepfuzz.py)
                         Cli{"run '" + model + "' --dt abc --out /dev/null", "Could not convert: --dt = abc", 2},
                         Cli{"run '" + model + "' --duration 1 --duration 2 --out /dev/null", "--duration", 2},
                         Cli{"rotor '" + model + "' --rpm", "--rpm", 2}}) {
        SCOPED_TRACE(c.args);
        const auto r = rt::runCommand(cli + " " + c.args);
        EXPECT_EQ(r.exitCode, c.exitCode) << r.out;
        EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
        EXPECT_NE(r.out.find(c.reason), std::string::npos) << r.out;
        EXPECT_EQ(r.out.find("range_check"), std::string::npos) << r.out;
    }
    // a FIFO with no writer: refused at once, not a blocked read
    const fs::path fifo = modelsCopy() / "fifo.xml";
    fs::remove(fifo);
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const auto r = rt::runCommand("timeout 20 " + cli + " run '" + fifo.string() + "' --out /dev/null");
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_NE(r.out.find("not a regular file"), std::string::npos) << r.out;
    fs::remove(fifo);
}

// Found by the runs by hand beside scripts/sweepfuzz.py: the batch files are read bounded (/dev/zero hung `batch` and
// `batch-gen`), batch-gen's seed is range-checked (CLI11 wrapped -1 to 2^64 - 1 and saturated an
// overflow, exit 0), an echoed option value is short (%g, not 300 digits).
TEST(Reliability, BatchFilesSeedsAndEchoedOptions) {
    const std::string cli = "timeout 20 " + std::string(ROTORSIM_CLI);
    const std::string spec = rt::sourcePath("examples/batch/bo105_envelope.json"), out = (modelsCopy() / "cases.csv").string();
    struct Cli {
        std::string args, reason;
        int exitCode;
    };
    for (const Cli& c : {Cli{"batch /dev/zero --out '" + (modelsCopy() / "b").string() + "'", "/dev/zero:1: is not a regular file", 1},
                         Cli{"batch-gen /dev/zero --seed 1 --out '" + out + "'", "/dev/zero:1: is not a regular file", 1},
                         Cli{"batch-gen '" + spec + "' --seed -1 --out '" + out + "'", "--seed must be an integer", 2},
                         Cli{"batch-gen '" + spec + "' --seed 18446744073709551616 --out '" + out + "'", "--seed must be an integer", 2},
                         Cli{"trim '" + rt::sourcePath("models/bo105.xml") + "' --turn-rate-dps 1e300", "got 1e+300", 2}}) {
        SCOPED_TRACE(c.args);
        const auto r = rt::runCommand(cli + " " + c.args);
        EXPECT_EQ(r.exitCode, c.exitCode) << r.out;
        EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
        EXPECT_NE(r.out.find(c.reason), std::string::npos) << r.out;
        EXPECT_LT(r.out.size(), 200u) << r.out;
    }
    const auto r = rt::runCommand(cli + " batch-gen '" + spec + "' --seed 18446744073709551615 --out '" + out + "'");
    EXPECT_EQ(r.exitCode, 0) << r.out; // the largest seed is one
}

// The batch-gen spec's errors name its line too (they were at line 0, no `:LINE`), and a wrong
// type is an error of the spec, not an internal one (nlohmann's type_error).
TEST(Reliability, BatchSpecErrorsNameTheirLine) {
    const std::string head = "{\n\"columns\": {\n \"model\": \"m.xml\",\n \"work\": \"trim\",\n";
    for (const auto& [text, reason] : std::vector<std::pair<std::string, std::string>>{
             {head + "@ \"speed_kt\": {\"grid\": {\"from\": 0, \"to\": \"x\", \"step\": 1}}\n}\n}", "a grid's from, to and step are numbers"},
             {"{\n@\"samples\": \"x\",\n\"columns\": {}}", "samples must be a whole number"},
             {head + "@ \"altitude_m\": [1, {}]\n}\n}", "expected a number or a string"},
             {head + " \"altitude_m\": {\"normal\": [0,\n@ 1e999]}\n}\n}", "not JSON: number overflow"},
             {"{\n\"columns\":\n@[1,,2]}", "not JSON: syntax error"},
             {"{\n\"columns\": {},\n@\"nosuch\": 1}", "unknown key 'nosuch'"},
         }) {
        std::string t = text;
        const size_t at = t.find('@');
        const int line = int(std::count(t.begin(), t.begin() + long(at), '\n')) + 1;
        t.erase(at, 1);
        SCOPED_TRACE(t);
        const fs::path spec = modelsCopy() / "spec.json";
        std::ofstream(spec, std::ios::trunc) << t;
        const auto r = rt::runCommand(std::string(ROTORSIM_CLI) + " batch-gen '" + spec.string() + "' --seed 1 --out '" + (modelsCopy() / "cases.csv").string() + "'");
        EXPECT_EQ(r.exitCode, 1) << r.out;
        EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
        EXPECT_NE(r.out.find(spec.string() + ":" + std::to_string(line) + ":"), std::string::npos) << "expected line " << line << ": " << r.out;
        EXPECT_NE(r.out.find(reason), std::string::npos) << r.out;
    }
}

// Finding 10: API misuse throws UsageError.
TEST(Reliability, ApiMisuseThrowsUsageError) {
    rotorsim::Simulation sim(rotorsim::loadModel(rt::sourcePath("models/bo105.xml")));
    EXPECT_THROW(sim.setControl("fcs.collective", 7), rotorsim::UsageError);   // the lever's travel is [0, 1]
    EXPECT_THROW(sim.setControl("fcs.collective", -0.1), rotorsim::UsageError);
    sim.setControl("fcs.collective", 0.5);
    EXPECT_EQ(sim.getControl("fcs.collective"), 0.5);
    sim.advanceTo(0.01);
    EXPECT_THROW(sim.advanceTo(0.0), rotorsim::UsageError);                    // the past
    EXPECT_THROW(sim.advanceTo(1e308), rotorsim::UsageError);                  // beyond 1e9 steps
    // every name getControlNames gives is settable (to the value it has)
    for (const auto& n : sim.getControlNames()) {
        SCOPED_TRACE(n);
        EXPECT_NO_THROW(sim.setControl(n, sim.getControl(n)));
    }
    // the swashplate the flight controls own is not among them
    const auto names = sim.getControlNames();
    EXPECT_EQ(std::find(names.begin(), names.end(), "rotor/main/theta0_rad"), names.end());
    EXPECT_NE(std::find(names.begin(), names.end(), "fcs/collective"), names.end());
}

// The earlier findings (issue 14, "Also fix").
TEST(Reliability, EarlierFindings) {
    for (const Case& c : {
             // a drive that does not use a torque or a gain refuses them (they would do nothing)
             Case{"caradonna_tung.xml", R"(<drive mode="prescribed"/>)", R"(<drive mode="prescribed"><torque value="5"/></drive>)", "", 1, "unknown element inside <drive>"},
             // a geared drive on its own rotor
             Case{"uh60a_bladed_tail.xml", R"(<drive mode="geared" rotor="main">)", R"(<drive mode="geared" rotor="tail">)", "", 1, "cannot be geared to itself"},
             // negative shaft stiffness / damping: an error, not "automatic"
             Case{"uh60a_bladed_tail.xml", R"(<gear_ratio value="4.6156"/>)", R"(<gear_ratio value="4.6156"/><shaft_stiffness value="-5"/>)", "", 1, "shaft_stiffness must be positive", 0},
             Case{"uh60a_bladed_tail.xml", R"(<gear_ratio value="4.6156"/>)", R"(<gear_ratio value="4.6156"/><shaft_damping value="-5"/>)", "", 1, "shaft_damping must not be negative", 0},
             Case{"uh60a.xml", R"(<gear_ratio value="81.0"/>)", R"(<gear_ratio value="81.0"/><flight_idle_fuel value="7"/>)", "", 1, "flight_idle_fuel", -1},
             // a pilot position outside its travel, at the <pilot> element's line
             Case{"bo105.xml", R"(<pilot><collective value="0"/></pilot>)", R"(<pilot><collective value="7"/></pilot>)", "", 1, "outside the lever's travel"},
             // a second dynamic_pressure_ratio of one variable
             Case{"uh60a.xml", R"(<dynamic_pressure_ratio variable="alpha" file="uh60_stab_h_press_loss.csv" x_unit="deg"/>)",
                  R"(<dynamic_pressure_ratio variable="alpha" file="uh60_stab_h_press_loss.csv" x_unit="deg"/><dynamic_pressure_ratio variable="alpha" file="uh60_stab_h_press_loss.csv" x_unit="deg"/>)",
                  "", 1, "a second dynamic_pressure_ratio"},
             // a tip-loss factor for the Prandtl model (which would ignore it)
             Case{"caradonna_tung.xml", R"(<tip_loss model="prandtl"/>)", R"(<tip_loss model="prandtl"><factor value="0.9"/></tip_loss>)", "", 1, "unknown element inside <tip_loss>"},
             // a rotor the flight controls fly keeps no <controls> of its own
             Case{"bo105.xml", R"(<rotor name="main" parent="fuselage" blades="4" direction="ccw">)",
                  R"(<rotor name="main" parent="fuselage" blades="4" direction="ccw"><controls><theta0 value="0.1"/></controls>)", "", 1, "is flown by <flight_controls>"},
         })
        expectContract(c, runMutated(c));
}

// The linear-model file of `freqresp --model` (issue 14's "line 0"): every error names the file and
// the line of the value it is about (a syntax error's line from the parser's byte, a field's from
// its place in the text), exit 1; a model whose response is not finite or zero, exit 2.
TEST(Reliability, LinearModelFileErrorsNameTheirLine) {
    const fs::path d = modelsCopy() / "linear";
    fs::create_directories(d);
    {
        std::ofstream csv(d / "sweep.csv");
        csv << "simulation/time_s,u,y\n";
        for (int i = 0; i < 200; ++i) csv << i * 0.01 << "," << std::sin(i * 0.37) << "," << std::cos(i * 0.29) << "\n";
    }
    struct JsonCase {
        std::string text;   ///< the file; the error's line is that of the text's first '@' (removed)
        std::string reason; ///< part of the message
        int exitCode = 1;
    };
    const std::string ss = R"("states": ["x1", "x2"], "controls": ["u"],)";
    for (const JsonCase& c : {
             JsonCase{"{\n\"numerator\": [1,\n@ 2,,]\n}", "not JSON: syntax error"},
             JsonCase{"{\n\"numerator\": [1],\n@\"denominator\": [1, 1e309]\n}", "number overflow"},
             JsonCase{"{\n\"numerator\": [1],\n@\"denominator\": [1, \"x\"]\n}", "expected a number"},
             JsonCase{"{\n\"numerator\": [1],\n@\"denominator\": [0, 1]\n}", "non-zero leading coefficient"},
             JsonCase{"{\n@\"numerator\": [1]\n}", "no 'denominator'"},
             JsonCase{"{\n\"numerator\": [1], \"denominator\": [1, 1],\n@\"delay_s\": -1\n}", "must not be negative"},
             JsonCase{"@[1, 2]", "expected a JSON object"},
             JsonCase{"{\n" + ss + "\n\"A\": [[0, 1],\n@ [-5]],\n\"B\": [[0], [1]]\n}", "row 2 has 1 numbers, expected 2"},
             JsonCase{"{\n" + ss + "\n\"A\": [[0, 1], [-5, -3]],\n@\"B\": [[0]]\n}", "has 1 rows, expected 2"},
             JsonCase{"{\n\"states\": [\"x1\",\n@ 7], \"controls\": [\"u\"], \"A\": [[0]], \"B\": [[1]]\n}", "must be a name"},
             JsonCase{"{\n" + ss + "\n\"A\": [[0, 1], [-5, -3]], \"B\": [[0], [1]],\n\"full_order\": {\"Phi\": [[1, 0], [0, 1]], \"Gamma\": [[0], [1]],\n"
                      "\"C\": [[1, 0], [0, 1]],\n@\"period_s\": -0.1}\n}", "must be positive"},
             JsonCase{"{\n" + ss + "\n\"A\": [[0, 1], [-5, -3]], \"B\": [[0], [1]],\n@\"full_order\": {\"Phi\": [[1, 0], [0, 1]],\n\"C\": [[1, 0], [0, 1]]}\n}", "no 'Gamma'"},
             JsonCase{"{\"numerator\": [0], \"denominator\": [1, 1]}", "response at", 2},
         }) {
        std::string text = c.text;
        const size_t at = text.find('@');
        const int line = at == std::string::npos ? 0 : int(std::count(text.begin(), text.begin() + long(at), '\n')) + 1;
        if (at != std::string::npos) text.erase(at, 1);
        SCOPED_TRACE(text);
        std::ofstream(d / "model.json", std::ios::trunc) << text;
        const auto r = rt::runCommand(std::string(ROTORSIM_CLI) + " freqresp '" + (d / "sweep.csv").string() + "' --input u --output y --out '" +
                                      (d / "out").string() + "' --model '" + (d / "model.json").string() + "' --model-output x1");
        EXPECT_EQ(r.exitCode, c.exitCode) << r.out;
        EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
        EXPECT_NE(r.out.find(c.reason), std::string::npos) << r.out;
        if (c.exitCode == 1) {
            const std::string where = (d / "model.json").string() + ":" + std::to_string(line) + ":";
            EXPECT_NE(r.out.find(where), std::string::npos) << "expected " << where << " in " << r.out;
        }
    }
    // a device as the model file: refused at once, line 1
    const auto r = rt::runCommand(std::string(ROTORSIM_CLI) + " freqresp '" + (d / "sweep.csv").string() + "' --input u --output y --out '" +
                                  (d / "out").string() + "' --model /dev/zero");
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_NE(r.out.find("/dev/zero:1: "), std::string::npos) << r.out;
}

// The C++-built model: checkModel catches a pin with a zero axis; the free-root message for a slider.
TEST(Reliability, CheckModelCatchesAZeroPinAxis) {
    rotorsim::ModelDesc m = rotorsim::loadModel(rt::sourcePath("models/teeter2.xml"));
    bool found = false;
    for (auto& p : m.parts)
        if (p.joint.type == rotorsim::JointType::Pin && !found) {
            p.joint.axis = {0, 0, 0};
            found = true;
        }
    ASSERT_TRUE(found);
    try {
        rotorsim::checkModel(m);
        ADD_FAILURE() << "a zero pin axis passed checkModel";
    } catch (const rotorsim::ModelError& e) {
        EXPECT_NE(std::string(e.what()).find("zero or non-finite axis"), std::string::npos) << e.what();
    }
}

} // namespace
