// ISA against the ISO 2533 / ICAO table values (not our own output).
#include "aero/Atmosphere.h"

#include <gtest/gtest.h>

TEST(Atmosphere, IsaTableValues) {
    // ICAO standard atmosphere table: h [m], T [K], p [Pa], rho [kg/m^3]
    struct Row { double h, T, p, rho; };
    const Row rows[] = {{0, 288.15, 101325, 1.2250}, {1000, 281.65, 89874.6, 1.11164},
                        {5000, 255.65, 54019.9, 0.736116}, {11000, 216.65, 22632.1, 0.363918},
                        {15000, 216.65, 12044.6, 0.193674}};
    constexpr double kRelTol = 2e-4; // table printed to 5-6 digits
    for (const auto& r : rows) {
        const auto a = rotorsim::aero::calcIsa(r.h);
        EXPECT_NEAR(a.temperature / r.T, 1, kRelTol) << r.h;
        EXPECT_NEAR(a.pressure / r.p, 1, kRelTol) << r.h;
        EXPECT_NEAR(a.density / r.rho, 1, kRelTol) << r.h;
    }
    EXPECT_NEAR(rotorsim::aero::calcIsa(0).speedOfSound, 340.294, 0.01);
    // a temperature offset changes density at fixed pressure as 1/T
    const auto hot = rotorsim::aero::calcIsa(1000, 20);
    EXPECT_NEAR(hot.pressure, 89874.6, 20);
    EXPECT_NEAR(hot.density, 89874.6 / (287.05287 * 301.65), 1e-4);
}
