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

TEST(Malformed, AtLeastTwelveDistinctCases) { EXPECT_GE(malformedFiles().size(), 12u); }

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

} // namespace
