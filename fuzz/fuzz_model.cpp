// libFuzzer target: the model reader from a string (docs/reliability.md). The contract: every
// input either loads or throws rotorsim::ModelError whose what() is one printable bounded line
// naming the source and a line; anything else (another exception, a crash, a leak, a sanitizer
// report) is a finding. Plugin loading is compiled out of the fuzz build (ROTORSIM_FUZZING).
#include "rotorsim/Error.h"
#include "rotorsim/Model.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz/Contract.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        rotorsim::loadModelFromString(text, "fuzz.xml");
    } catch (const rotorsim::ModelError& e) {
        fuzz::checkModelError(e, "fuzz.xml");
    } catch (const rotorsim::UsageError& e) {
        fuzz::checkLine(e.what()); // a reference to a kind's run-time check (none expected here)
    }
    return 0;
}
