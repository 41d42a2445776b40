// Every file in tests/malformed/ must fail to load with a ModelError naming
// the file, the line and the element the file's first-line comment expects:
//   <!-- expect: line=N element=NAME text="part of the message" -->
// and the CLI must print exactly one error line and exit with 1 or 2.
#include "TestUtil.h"
#include "rotorsim/Error.h"
#include "rotorsim/Model.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

namespace fs = std::filesystem;

namespace {

struct Expect {
    int line = -1;
    std::string element, text;
};

Expect readExpect(const fs::path& p) {
    std::ifstream in(p);
    std::string first;
    std::getline(in, first);
    std::smatch m;
    Expect e;
    static const std::regex re(R"re(expect: line=(\d+) element=(\S*) text="([^"]*)")re");
    if (std::regex_search(first, m, re)) {
        e.line = std::stoi(m[1]);
        e.element = m[2];
        e.text = m[3];
    }
    return e;
}

std::vector<fs::path> malformedFiles() {
    std::vector<fs::path> out;
    for (auto& f : fs::directory_iterator(rt::sourcePath("tests/malformed")))
        if (f.path().extension() == ".xml") out.push_back(f.path());
    std::sort(out.begin(), out.end());
    return out;
}

// The files are distinct cases: each has its expect comment, and no two expect the same element and
// reason (a copied file would add nothing); at least twelve of them.
TEST(Malformed, AtLeastTwelveDistinctCases) {
    std::set<std::pair<std::string, std::string>> seen;
    for (const auto& f : malformedFiles()) {
        const Expect ex = readExpect(f);
        EXPECT_GE(ex.line, 1) << f.filename() << ": missing or bad expect comment";
        EXPECT_FALSE(ex.text.empty()) << f.filename() << ": the expect comment names no reason";
        EXPECT_TRUE(seen.emplace(ex.element, ex.text).second) << f.filename() << " repeats another file's case";
    }
    EXPECT_GE(seen.size(), 12u);
}

TEST(Malformed, EachGivesFileLineElementAndReason) {
    for (const auto& f : malformedFiles()) {
        SCOPED_TRACE(f.filename().string());
        const Expect ex = readExpect(f);
        ASSERT_GE(ex.line, 0) << "missing expect comment";
        try {
            rotorsim::loadModel(f.string());
            ADD_FAILURE() << "loaded without error";
        } catch (const rotorsim::ModelError& e) {
            EXPECT_EQ(e.getLine(), ex.line) << e.what();
            EXPECT_EQ(e.getElement(), ex.element) << e.what();
            EXPECT_NE(std::string(e.what()).find(ex.text), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(f.filename().string()), std::string::npos) << e.what();
            EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line: " << e.what();
        }
    }
}

TEST(Malformed, CliPrintsOneLineAndExitsOneOrTwo) {
    const std::string out = (fs::temp_directory_path() / "rotorsim_malformed.csv").string();
    for (const auto& f : malformedFiles()) {
        SCOPED_TRACE(f.filename().string());
        const auto r = rt::runCommand(std::string(ROTORSIM_CLI) + " run '" + f.string() + "' --out '" + out + "'");
        EXPECT_TRUE(r.exitCode == 1 || r.exitCode == 2) << r.exitCode << ": " << r.out;
        EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
        const Expect ex = readExpect(f);
        EXPECT_NE(r.out.find(f.filename().string() + ":" + std::to_string(ex.line) + ":"), std::string::npos) << r.out;
    }
}

// A bad row in an airfoil table is reported at its line in the CSV file, with the model element
// that referenced the table: too many columns, a non-finite number, an (alpha, Mach) point given
// twice (all found by mutating models/naca0012_tn3361.csv; before, the first two were accepted or
// misreported as an empty cell and a repeated point silently replaced the earlier one).
TEST(Malformed, AirfoilTableRowsNamedByTheirCsvLine) {
    const fs::path dir = fs::temp_directory_path() / "rotorsim_bad_airfoil";
    fs::create_directories(dir);
    std::ifstream in(rt::sourcePath("models/naca0012_tn3361.csv"));
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    size_t row5 = 0;
    while (row5 < lines.size() && lines[row5].rfind("5,0,", 0) != 0) ++row5;
    ASSERT_LT(row5, lines.size());
    const std::string model = R"(<rotorsim name="a" version="1"><part name="f" parent="ground"><joint type="ground"/></part>
      <rotor name="m" parent="f" blades="2" direction="ccw"><location value="0 0 0"/><radius value="5"/><speed value="30"/>
        <hub><mass value="1"/><polar_inertia value="1"/></hub><hinge type="feather"><offset value="0.2"/></hinge>
        <blade><mass value="10"/><first_moment value="24"/><inertia value="80"/><torsion_inertia value="0.1"/></blade>
        <aerodynamics><airfoil name="x" file="bad.csv" alpha_unit="deg"/><chord value="0.3"/></aerodynamics>
      </rotor></rotorsim>)";
    {
        std::ofstream(dir / "m.xml") << model;
    }
    struct Case {
        std::string row, text;
        bool duplicate;
    };
    for (const Case& c : {Case{"5,0,0.5384,0.0093,0,7", "has 6 columns, expected 5", false},
                          Case{"5,0,nan,0.0093,0", "'nan' is not a finite number", false},
                          Case{"5,0,1e400,0.0093,0", "'1e400' is not a finite number", false},
                          Case{"5,-0.1,0.5384,0.0093,0", "Mach number -0.1 is negative", false},
                          Case{lines[row5 - 1], "is given twice (also on line " + std::to_string(row5) + ")", true},
                          // the +180 deg row (written in place of the 5 deg row: reported at its own line)
                          Case{"180,0,0.0000,0.0192,-0.03", "cm at +180 deg (-0.03) differs from its value at -180 deg", false}}) {
        SCOPED_TRACE(c.row);
        const bool wrapRow = c.row.rfind("180,", 0) == 0;
        {
            std::ofstream out(dir / "bad.csv");
            for (size_t i = 0; i < lines.size(); ++i) {
                if (wrapRow && lines[i].rfind("180,", 0) == 0) continue; // moved to the 5 deg row's place
                out << (i == row5 ? c.row : lines[i]) << "\n";
            }
        }
        try {
            rotorsim::loadModel((dir / "m.xml").string());
            ADD_FAILURE() << "loaded without error";
        } catch (const rotorsim::ModelError& e) {
            const std::string w = e.what();
            EXPECT_EQ(e.getLine(), static_cast<int>(row5 + 1)) << w;
            EXPECT_EQ(e.getElement(), "airfoil") << w;
            EXPECT_NE(w.find("bad.csv"), std::string::npos) << w;
            EXPECT_NE(w.find("m.xml:5"), std::string::npos) << w;
            EXPECT_NE(w.find(c.text), std::string::npos) << w;
        }
    }
    fs::remove_all(dir);
}

} // namespace

namespace {

// One-dimensional tables (chord, twist, damper, coefficient tables) name the CSV line too.
TEST(Malformed, OneDimensionalTableRowsNamedByTheirCsvLine) {
    const fs::path dir = fs::temp_directory_path() / "rotorsim_bad_table";
    fs::create_directories(dir);
    const std::string model = R"(<rotorsim name="a" version="1"><part name="f" parent="ground"><joint type="ground"/></part>
      <rotor name="m" parent="f" blades="2" direction="ccw"><location value="0 0 0"/><radius value="5"/><speed value="30"/>
        <hub><mass value="1"/><polar_inertia value="1"/></hub><hinge type="feather"><offset value="0.2"/></hinge>
        <blade><mass value="10"/><first_moment value="24"/><inertia value="80"/><torsion_inertia value="0.1"/></blade>
        <aerodynamics><airfoil name="x" form="equation"><lift_slope value="5.7"/><cd0 value="0.01"/></airfoil>
          <chord_table file="c.csv" y_unit="m"/></aerodynamics>
      </rotor></rotorsim>)";
    std::ofstream(dir / "m.xml") << model;
    struct Case {
        std::string csv, text;
        int line;
    };
    for (const Case& c : {Case{"# r/R, chord\n0,0.3\n0.6,0.3\n0.5,0.25\n1,0.2\n", "breakpoints must increase", 4},
                          Case{"0,0.3\n0.5,0.3\n0.5,0.25\n1,0.2\n", "repeats the previous row's breakpoint", 3},
                          Case{"0,0.3\n0.5\n1,0.2\n", "row has 1 columns, the table reads column 2", 2}}) {
        SCOPED_TRACE(c.csv);
        std::ofstream(dir / "c.csv") << c.csv;
        try {
            rotorsim::loadModel((dir / "m.xml").string());
            ADD_FAILURE() << "loaded without error";
        } catch (const rotorsim::ModelError& e) {
            const std::string w = e.what();
            EXPECT_EQ(e.getLine(), c.line) << w;
            EXPECT_EQ(e.getElement(), "chord_table") << w;
            EXPECT_NE(w.find("c.csv"), std::string::npos) << w;
            EXPECT_NE(w.find("m.xml:6"), std::string::npos) << w;
            EXPECT_NE(w.find(c.text), std::string::npos) << w;
        }
    }
    fs::remove_all(dir);
}

} // namespace
