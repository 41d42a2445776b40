// Unit strings convert once to SI and radians; dimensions are checked.
#include "model/Units.h"

#include <gtest/gtest.h>

using namespace rotorsim::units;

namespace {
double si(const std::string& u, Dim* d = nullptr) {
    Parsed p;
    std::string why;
    EXPECT_TRUE(parseUnit(u, p, why)) << u << ": " << why;
    if (d) *d = p.dim;
    return p.scale;
}
} // namespace

TEST(Units, ExactConversionFactors) {
    // exact by definition (NIST SP 811)
    EXPECT_DOUBLE_EQ(si("ft"), 0.3048);
    EXPECT_DOUBLE_EQ(si("in"), 0.0254);
    EXPECT_DOUBLE_EQ(si("lb"), 0.45359237);
    EXPECT_DOUBLE_EQ(si("lbf"), 4.4482216152605);
    EXPECT_DOUBLE_EQ(si("kt"), 1852.0 / 3600.0);
    EXPECT_NEAR(si("deg"), 3.14159265358979323846 / 180, 1e-16);
    EXPECT_NEAR(si("rpm"), 2 * 3.14159265358979323846 / 60, 1e-15);
}

TEST(Units, CompoundUnitsAndDimensions) {
    Dim d;
    EXPECT_NEAR(si("slug*ft^2", &d), 14.5939029372 * 0.3048 * 0.3048, 1e-9);
    EXPECT_EQ(d, kInertia);
    EXPECT_NEAR(si("ft*lbf", &d), 0.3048 * 4.4482216152605, 1e-12);
    EXPECT_EQ(d, kTorque);
    EXPECT_DOUBLE_EQ(si("N*m/rad", &d), 1.0);
    EXPECT_EQ(d, kRotStiffness);
    EXPECT_NEAR(si("N*m*s/deg", &d), 180 / 3.14159265358979323846, 1e-12);
    EXPECT_EQ(d, kRotDamping);
    EXPECT_NEAR(si("deg/s", &d), 3.14159265358979323846 / 180, 1e-16);
    EXPECT_EQ(d, kAngularRate);
    EXPECT_DOUBLE_EQ(si("m/s^2", &d), 1.0);
    EXPECT_EQ(d, kAccel);
    EXPECT_DOUBLE_EQ(si("kg/m", &d), 1.0);
    EXPECT_EQ(d, kMassPerLength);
}

TEST(Units, RejectsUnknownOrMalformed) {
    Parsed p;
    std::string why;
    EXPECT_FALSE(parseUnit("furlong", p, why));
    EXPECT_NE(why.find("furlong"), std::string::npos);
    EXPECT_FALSE(parseUnit("m/", p, why));
    EXPECT_FALSE(parseUnit("m^x", p, why));
    EXPECT_FALSE(parseUnit("", p, why));
}
