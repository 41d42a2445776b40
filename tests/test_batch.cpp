// rotorsim batch, batch-gen (docs/batch.md) through the command line as a user runs them, and the
// generator's draws. Oracles: a case's figures against `rotorsim fly` of the same script (the same
// thing done two ways); the property override against the flown record; serial against MPI runs
// (byte-identical results.csv); an interrupted MPI batch completed by --resume against the
// uninterrupted one; the draws' statistics against the distributions' closed forms.
#include "TestUtil.h"

#include "batch/BatchGen.h"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

namespace {

namespace fs = std::filesystem;
const std::string kCli = ROTORSIM_CLI;

std::string readAll(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> v;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) v.push_back(l);
    return v;
}

fs::path freshDir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("rotorsim_test_batch_" + name);
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

/// Six cheap fly cases in turbulence (heave rig, 1 s each), one with a collective override, one
/// bad override and one trim of a model that cannot trim (the rig is on a slider).
fs::path writeTable(const fs::path& dir) {
    const std::string model = rt::sourcePath("models/heave_rotor.xml"), fly = "fly " + rt::sourcePath("tests/batch/heave_doublet.xml");
    std::ofstream f(dir / "cases.csv");
    f << "# the batch test's cases\ncase,model,work,turbulence_sigma_m_s,turbulence_seed,rotor/main/theta0_rad,rotor/main/no_such_property\n";
    for (int k = 1; k <= 6; ++k) f << "g" << k << "," << model << "," << fly << ",1.5," << 100 + k << "," << (k == 2 ? "0.25" : "") << ",\n";
    f << "bad_override," << model << "," << fly << ",,,,1\n";
    f << "no_free_root," << model << ",trim,,,,\n";
    return dir / "cases.csv";
}

std::map<std::string, std::vector<std::string>> resultRows(const fs::path& csv) {
    std::map<std::string, std::vector<std::string>> rows;
    for (const auto& l : lines(readAll(csv))) {
        std::vector<std::string> cells;
        std::string c;
        bool quoted = false;
        for (char ch : l) {
            if (ch == '"') quoted = !quoted;
            else if (ch == ',' && !quoted) { cells.push_back(c); c.clear(); }
            else c += ch;
        }
        cells.push_back(c);
        rows[cells[0]] = cells;
    }
    return rows;
}

bool haveMpi() {
#ifdef ROTORSIM_TEST_MPIEXEC
    return true;
#else
    return false;
#endif
}

std::string mpirun(int np) {
#ifdef ROTORSIM_TEST_MPIEXEC
    // as root (CI) Open MPI needs --allow-run-as-root; --oversubscribe lets 2 ranks run on a machine
    // that Open MPI counts fewer slots on
    return std::string(ROTORSIM_TEST_MPIEXEC) + " --allow-run-as-root --oversubscribe -np " + std::to_string(np) + " ";
#else
    (void)np;
    return "";
#endif
}

TEST(Batch, FailedCasesAreRowsTheBatchGoesOnAndExitsFive) {
    const fs::path d = freshDir("serial");
    const fs::path cases = writeTable(d);
    const auto r = rt::runCommand(kCli + " batch " + cases.string() + " --out " + (d / "out").string());
    EXPECT_EQ(r.exitCode, 5) << r.out;
    EXPECT_NE(r.out.find("8 cases (0 from the journal), 2 failed"), std::string::npos) << r.out;
    auto rows = resultRows(d / "out" / "results.csv");
    ASSERT_EQ(rows.size(), 9u); // the header and 8 cases
    EXPECT_EQ(rows["bad_override"][1], "error");
    EXPECT_NE(rows["bad_override"][2].find("column 'rotor/main/no_such_property'"), std::string::npos) << rows["bad_override"][2];
    EXPECT_EQ(rows["no_free_root"][1], "error");
    EXPECT_NE(rows["no_free_root"][2].find("trim needs a free aircraft"), std::string::npos);
    for (int k = 1; k <= 6; ++k) EXPECT_EQ(rows["g" + std::to_string(k)][1], "ok");
    // the override reached the simulation: the recorded collective starts at it
    const std::string run = readAll(d / "out" / "g2" / "run.csv");
    EXPECT_NE(lines(run).at(1).find(",0.25"), std::string::npos) << lines(run).at(1);
    // each seed its own gusts: the flown records differ between cases
    EXPECT_NE(readAll(d / "out" / "g1" / "run.csv"), readAll(d / "out" / "g3" / "run.csv"));
}

TEST(Batch, AFlyCaseReportsWhatRotorsimFlyMeasures) {
    const fs::path d = freshDir("fly");
    const std::string model = rt::sourcePath("models/heave_rotor.xml"), script = rt::sourcePath("tests/batch/heave_doublet.xml");
    std::ofstream(d / "cases.csv") << "case,model,work\none," << model << ",fly " << script << "\n";
    const auto b = rt::runCommand(kCli + " batch " + (d / "cases.csv").string() + " --out " + (d / "out").string());
    ASSERT_EQ(b.exitCode, 0) << b.out;
    const auto f = rt::runCommand(kCli + " fly " + model + " " + script + " --out " + (d / "fly").string() + " --json");
    ASSERT_EQ(f.exitCode, 0) << f.out;
    // the same run: the same CSV, and the batch row's figures are the criterion's (%.10g of them)
    EXPECT_EQ(readAll(d / "out" / "one" / "run.csv"), readAll(d / "fly" / "run.csv"));
    const std::string crit = readAll(d / "fly" / "criteria.json");
    const auto rows = resultRows(d / "out" / "results.csv");
    const double minBatch = std::stod(rows.at("one").at(6));
    const auto at = crit.find("\"min\"", crit.find("\"measured\""));
    const double minFly = std::stod(crit.substr(crit.find(':', at) + 1));
    EXPECT_NEAR(minBatch, minFly, 1e-9 * std::fabs(minFly)); // %.10g: 10 significant digits
}

TEST(Batch, MalformedTableNamesFileAndLineAndExitsOne) {
    const fs::path d = freshDir("malformed");
    std::ofstream(d / "dup.csv") << "case,model,work\na,m.xml,trim\na,m.xml,trim\n";
    auto r = rt::runCommand(kCli + " batch " + (d / "dup.csv").string() + " --out " + (d / "o").string());
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.out.find("dup.csv:3: column 'case': 'a' appears twice"), std::string::npos) << r.out;
    std::ofstream(d / "work.csv") << "case,model,work\na,m.xml,hover\n";
    r = rt::runCommand(kCli + " batch " + (d / "work.csv").string() + " --out " + (d / "o").string());
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.out.find("work.csv:2: column 'work': 'hover' is not trim, linearize or 'fly SCRIPT'"), std::string::npos) << r.out;
    std::ofstream(d / "col.csv") << "case,model,work,speed\na,m.xml,trim,3\n";
    r = rt::runCommand(kCli + " batch " + (d / "col.csv").string() + " --out " + (d / "o").string());
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.out.find("col.csv:1: column 'speed': not a known column"), std::string::npos) << r.out;
}

TEST(Batch, BadTrimConditionsFailTheirCaseNamingTheColumn) {
    const fs::path d = freshDir("condition");
    const std::string model = rt::sourcePath("models/bo105.xml");
    std::ofstream(d / "cases.csv") << "case,model,work,speed_kt,climb_fpm,gamma_deg,altitude_m,mass_kg@rotor\nfast," << model
                                   << ",trim,500,,,,\nboth," << model << ",trim,0,100,3,,\nword," << model << ",trim,0,,,high,\nnopart," << model
                                   << ",trim,0,,,,10\n";
    const auto r = rt::runCommand(kCli + " batch " + (d / "cases.csv").string() + " --out " + (d / "out").string());
    EXPECT_EQ(r.exitCode, 5) << r.out;
    auto rows = resultRows(d / "out" / "results.csv");
    const std::string table = (d / "cases.csv").string();
    EXPECT_EQ(rows["fast"][2], table + ":2: column 'speed_kt' must be an airspeed in knots in [0, 400), got 500");
    EXPECT_EQ(rows["both"][2], table + ":3: give climb_fpm or gamma_deg, not both");
    EXPECT_EQ(rows["word"][2], table + ":4: column 'altitude_m': 'high' is not a finite number");
    EXPECT_EQ(rows["nopart"][2], table + ":5: column 'mass_kg@rotor': the model " + model + " has no part 'rotor'");
}

TEST(Batch, MpiRunIsByteIdenticalToSerialAndUsesBothRanks) {
    if (!haveMpi()) GTEST_SKIP() << "built without MPI";
    const fs::path d = freshDir("mpi");
    const fs::path cases = writeTable(d);
    const auto s = rt::runCommand(kCli + " batch " + cases.string() + " --out " + (d / "serial").string());
    ASSERT_EQ(s.exitCode, 5) << s.out;
    const auto m = rt::runCommand(mpirun(2) + kCli + " batch " + cases.string() + " --out " + (d / "mpi").string());
    EXPECT_NE(m.exitCode, 0) << m.out; // mpirun passes on a non-zero exit (5)
    EXPECT_NE(m.out.find("8 cases (0 from the journal), 2 failed; 2 ranks"), std::string::npos) << m.out;
    EXPECT_EQ(readAll(d / "serial" / "results.csv"), readAll(d / "mpi" / "results.csv"));
    std::set<std::string> ranks;
    for (const auto& l : lines(readAll(d / "mpi" / "timings.csv"))) ranks.insert(l.substr(l.find(',') + 1, 1));
    EXPECT_TRUE(ranks.count("0") && ranks.count("1")) << readAll(d / "mpi" / "timings.csv");
}

/// The pid of the batch's rank \p rank writing to \p out (Open MPI puts the rank in the environment).
int rankPid(const fs::path& out, int rank) {
    for (const auto& e : fs::directory_iterator("/proc")) {
        const std::string name = e.path().filename().string();
        if (name.find_first_not_of("0123456789") != std::string::npos) continue;
        std::string cmd = readAll(e.path() / "cmdline"), env = readAll(e.path() / "environ");
        for (char& c : cmd) c = c ? c : ' ';
        if (cmd.find(" batch ") == std::string::npos || cmd.find(out.string()) == std::string::npos) continue;
        if (env.find(std::string("OMPI_COMM_WORLD_RANK=") + std::to_string(rank) + '\0') != std::string::npos) return std::stoi(name);
    }
    return -1;
}

TEST(Batch, KilledWorkerRankThenResumeCompletesWithoutRedoingFinishedCases) {
    if (!haveMpi()) GTEST_SKIP() << "built without MPI";
    const fs::path d = freshDir("kill");
    const fs::path cases = writeTable(d), out = d / "out";
    const auto ref = rt::runCommand(kCli + " batch " + cases.string() + " --out " + (d / "ref").string());
    ASSERT_EQ(ref.exitCode, 5) << ref.out;
    std::thread job([&] { rt::runCommand(mpirun(2) + kCli + " batch " + cases.string() + " --out " + out.string()); });
    // wait for the first finished case, then kill rank 1 in the middle of the table
    int pid = -1;
    for (int k = 0; k < 600 && (pid < 0 || lines(readAll(out / "journal")).size() < 1); ++k) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        if (pid < 0) pid = rankPid(out, 1);
    }
    ASSERT_GT(pid, 0) << "rank 1 not found";
    ::kill(pid, SIGKILL);
    job.join();
    const size_t before = lines(readAll(out / "journal")).size();
    ASSERT_GE(before, 1u);
    ASSERT_LT(before, 8u) << "the batch finished before rank 1 was killed: the test proves nothing";
    EXPECT_FALSE(fs::exists(out / "results.csv"));
    const auto again = rt::runCommand(kCli + " batch " + cases.string() + " --out " + out.string());
    EXPECT_EQ(again.exitCode, 2) << again.out; // a journal and no --resume
    const auto r = rt::runCommand(mpirun(2) + kCli + " batch " + cases.string() + " --out " + out.string() + " --resume");
    EXPECT_NE(r.out.find("8 cases (" + std::to_string(before) + " from the journal), 2 failed"), std::string::npos) << r.out;
    EXPECT_EQ(readAll(out / "results.csv"), readAll(d / "ref" / "results.csv"));
    // every case once in the journal: none of the finished ones was run again
    std::map<std::string, int> count;
    for (const auto& l : lines(readAll(out / "journal"))) ++count[l.substr(9, l.find('"', 9) - 9)];
    EXPECT_EQ(count.size(), 8u);
    for (const auto& [id, n] : count) EXPECT_EQ(n, 1) << id;
    int resumed = 0;
    for (const auto& l : lines(readAll(out / "timings.csv"))) resumed += l.back() == '1';
    EXPECT_EQ(resumed, static_cast<int>(before));
}

// A journal whose writer died in the middle of a line (a crash of rank 0 or of the machine): --resume
// ignores the cut line, runs that case again, and the journal's next record starts on a line of its own.
TEST(Batch, ResumeAfterACutJournalLineRunsThatCaseAgain) {
    const fs::path d = freshDir("cut");
    const std::string model = rt::sourcePath("models/heave_rotor.xml"), fly = "fly " + rt::sourcePath("tests/batch/heave_doublet.xml");
    std::ofstream(d / "cases.csv") << "case,model,work,rotor/main/theta0_rad\na," << model << "," << fly << ",0.24\nb," << model << "," << fly
                                   << ",0.25\nc," << model << "," << fly << ",0.26\n";
    const auto full = rt::runCommand(kCli + " batch " + (d / "cases.csv").string() + " --out " + (d / "full").string());
    ASSERT_EQ(full.exitCode, 0) << full.out;
    fs::create_directories(d / "cut");
    const auto journal = lines(readAll(d / "full" / "journal"));
    ASSERT_EQ(journal.size(), 3u);
    std::ofstream(d / "cut" / "journal") << journal[0] << "\n" << journal[1] << "\n" << journal[2].substr(0, journal[2].size() / 2);
    const auto r = rt::runCommand(kCli + " batch " + (d / "cases.csv").string() + " --out " + (d / "cut").string() + " --resume");
    EXPECT_EQ(r.exitCode, 0) << r.out;
    EXPECT_NE(r.out.find("3 cases (2 from the journal), 0 failed"), std::string::npos) << r.out;
    EXPECT_EQ(readAll(d / "cut" / "results.csv"), readAll(d / "full" / "results.csv"));
    const auto after = lines(readAll(d / "cut" / "journal"));
    ASSERT_EQ(after.size(), 4u); // the two whole records, the cut one, the case run again
    EXPECT_EQ(after[3].substr(0, 11), "{\"case\":\"c\"");
}

TEST(BatchGen, SameSeedSameTableAnotherSeedAnother) {
    const fs::path d = freshDir("gen");
    const std::string spec = rt::sourcePath("examples/batch/heave_turbulence.json");
    for (const char* run : {"a 1", "b 1", "c 2"}) {
        std::istringstream in(run);
        std::string name, seed;
        in >> name >> seed;
        const auto r = rt::runCommand(kCli + " batch-gen " + spec + " --seed " + seed + " --out " + (d / (name + ".csv")).string());
        ASSERT_EQ(r.exitCode, 0) << r.out;
    }
    const std::string a = readAll(d / "a.csv"), b = readAll(d / "b.csv"), c = readAll(d / "c.csv");
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
    EXPECT_EQ(lines(a).size(), 101u); // the header and the spec's 100 samples
    EXPECT_EQ(lines(a).at(1).substr(0, 8), "seed001,");
}

TEST(BatchGen, GridIsTheCartesianProductFirstColumnSlowest) {
    const std::string t = batch::generateCases(R"({"columns": {"model": "m.xml", "work": "trim", "a": {"grid": [1, 2]},
        "b": {"grid": {"from": 0, "to": 1, "step": 0.5}}}})", "spec", 7);
    EXPECT_EQ(t, "case,model,work,a,b\ncase1,m.xml,trim,1,0\ncase2,m.xml,trim,1,0.5\ncase3,m.xml,trim,1,1\n"
                 "case4,m.xml,trim,2,0\ncase5,m.xml,trim,2,0.5\ncase6,m.xml,trim,2,1\n");
    try {
        batch::generateCases(R"({"columns": {"model": "m", "work": "trim", "x": {"gauss": [0, 1]}}})", "s.json", 1);
        FAIL();
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("s.json:1: column 'x': 'gauss' is not grid"), std::string::npos) << e.what();
    }
}

// The draws against their distributions: n = 200000, tolerances 5 standard errors of each estimate
// (a false failure about once in 3.5 million runs; the seed is fixed, so the test is deterministic).
TEST(BatchGen, DrawsHaveTheirDistributionsMoments) {
    batch::Draws d(12345);
    const int n = 200000;
    double su = 0, suu = 0, sn = 0, snn = 0, within1 = 0;
    std::vector<int> counts(5, 0);
    for (int k = 0; k < n; ++k) {
        const double u = d.uniform(2, 4), z = d.normal(1, 3);
        su += u; suu += u * u; sn += z; snn += z * z;
        within1 += std::fabs(z - 1) < 3;
        ++counts[static_cast<size_t>(d.integer(-2, 2) + 2)];
    }
    const double mu = su / n, vu = suu / n - mu * mu, mn = sn / n, vn = snn / n - mn * mn;
    EXPECT_NEAR(mu, 3, 5 * std::sqrt(1.0 / 3 / n));      // U(2,4): mean 3, variance 1/3
    EXPECT_NEAR(vu, 1.0 / 3, 5 * std::sqrt(4.0 / 45 / n)); // variance of (u-3)^2 for U(2,4): 4/45
    EXPECT_NEAR(mn, 1, 5 * 3 / std::sqrt(n));            // N(1, 3^2)
    EXPECT_NEAR(vn, 9, 5 * 9 * std::sqrt(2.0 / n));       // the sample variance's standard error: sigma^2 sqrt(2/n)
    const double p1 = 0.6826894921370859;                 // P(|z| < 1) = erf(1/sqrt 2)
    EXPECT_NEAR(within1 / n, p1, 5 * std::sqrt(p1 * (1 - p1) / n));
    for (int c : counts) EXPECT_NEAR(c / double(n), 0.2, 5 * std::sqrt(0.2 * 0.8 / n)); // uniform on -2..2
}

} // namespace
