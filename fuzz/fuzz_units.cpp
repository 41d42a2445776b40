// libFuzzer target: the unit parser (rotorsim/plugin/Units.h). The contract: it returns true with a
// finite positive scale and exponents within +-9, or false with a one-line printable reason.
#include "rotorsim/plugin/Units.h"

#include <cmath>
#include <cstdint>
#include <string>

#include "fuzz/Contract.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string unit(reinterpret_cast<const char*>(data), size);
    rotorsim::units::Parsed p;
    std::string why;
    if (rotorsim::units::parseUnit(unit, p, why)) {
        if (!std::isfinite(p.scale) || !(p.scale > 0)) fuzz::fail("a unit parsed to a non-finite or non-positive scale");
        for (int e : p.dim.e)
            if (e < -9 || e > 9) fuzz::fail("a unit parsed to an exponent beyond 9");
        (void)rotorsim::units::describe(p.dim);
    } else {
        fuzz::checkLine(why);
    }
    return 0;
}
