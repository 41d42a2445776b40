// libFuzzer target: the CSV table reader (xml::readTable through readCsv). The input is written to
// a file and read as the table of an element `<table file=... x_unit="deg"/>` (an angle table, so
// the +-180 deg rule runs too). The contract: a table of increasing finite breakpoints, or a
// ModelError that is one printable bounded line naming the CSV file or the element and a line.
#include "rotorsim/Error.h"
#include "rotorsim/plugin/Xml.h"

#include <tinyxml2.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <unistd.h>

#include "fuzz/Contract.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const std::string dir = [] {
        char tmpl[] = "/tmp/rotorsim_fuzz_table_XXXXXX";
        const char* d = mkdtemp(tmpl);
        return std::string(d ? d : "/tmp");
    }();
    const std::string path = dir + "/t.csv";
    if (FILE* f = std::fopen(path.c_str(), "wb")) {
        std::fwrite(data, 1, size, f);
        std::fclose(f);
    }
    tinyxml2::XMLDocument doc;
    doc.Parse(R"(<table file="t.csv" x_unit="deg" y_column="2"/>)");
    const rotorsim::xml::Ctx ctx{"fuzz.xml", dir, ""};
    rotorsim::xml::Elem e(doc.RootElement(), ctx);
    try {
        const rotorsim::Table1 t = rotorsim::xml::readTable(e, rotorsim::units::kAngle, rotorsim::units::kDimless);
        if (t.x.size() < 2 || t.x.size() != t.y.size()) fuzz::fail("a table of fewer than two rows or unequal columns");
        for (size_t i = 0; i < t.x.size(); ++i) {
            if (!std::isfinite(t.x[i]) || !std::isfinite(t.y[i])) fuzz::fail("a non-finite table value");
            if (i && !(t.x[i] > t.x[i - 1])) fuzz::fail("breakpoints that do not increase");
        }
    } catch (const rotorsim::ModelError& e) {
        fuzz::checkModelError(e, "");
    }
    return 0;
}
