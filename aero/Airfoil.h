// Section aerodynamic coefficients cl, cd, cm as functions of angle of
// attack and Mach number. Plain C++ (no Simbody).
//
// Table form: a rectangular grid over alpha (must span the full -180..180 deg)
// and Mach, bilinear interpolation. Alpha is wrapped into [-pi, pi) first, so
// the table is continuous across +/-180 deg (the +180 and -180 rows must then
// agree); Mach is clamped to the first and last columns (no extrapolation).
// Equation form: linear lift a0 (alpha - alpha0) up to +/-cl_max, a flat-plate
// normal-force model beyond stall (cl = cl_fp sin 2a / 2 style), drag
// cd0 + cd1 |alpha| + cd2 alpha^2 (attached) and a flat plate beyond stall,
// constant cm. Both are interchangeable from the model file.
#pragma once
#include <memory>
#include <string>
#include <vector>

namespace rotorsim::aero {

struct SectionCoefficients {
    double cl = 0, cd = 0, cm = 0;
};

class Airfoil {
public:
    virtual ~Airfoil() = default;
    /// alpha [rad], any value (wrapped); mach [-]
    virtual SectionCoefficients calc(double alpha, double mach) const = 0;
    virtual std::string describe() const = 0;
};

/// Wrap an angle into [-pi, pi).
double wrapAngle(double a);

class TableAirfoil : public Airfoil {
public:
    /// alpha [rad] ascending, from -pi to pi; mach ascending; cl/cd/cm[m][a].
    /// Throws std::invalid_argument with the reason on a bad grid.
    TableAirfoil(std::vector<double> alpha, std::vector<double> mach, std::vector<std::vector<double>> cl,
                 std::vector<std::vector<double>> cd, std::vector<std::vector<double>> cm, std::string name);
    SectionCoefficients calc(double alpha, double mach) const override;
    std::string describe() const override { return "table " + m_name; }
    const std::vector<double>& getAlpha() const { return m_alpha; }
    const std::vector<double>& getMach() const { return m_mach; }

private:
    void bracketAlpha(double a, size_t& i, double& f) const;

    std::vector<double> m_alpha, m_mach;
    std::vector<std::vector<double>> m_cl, m_cd, m_cm;
    std::string m_name;
    /// Uniform bins over the angle range, each the index of the last table angle at or below the
    /// bin's lower edge: the bracket is a short scan from there instead of a binary search.
    std::vector<unsigned> m_alphaBin;
    double m_binScale = 0; ///< bins per radian
};

struct LinearAirfoilParams {
    double liftSlope = 6.2832;   ///< a0 [1/rad]
    double alphaZeroLift = 0;    ///< [rad]
    double clMax = 1e9;          ///< stall: |cl| limit of the linear range
    double cd0 = 0.01, cd1 = 0, cd2 = 0; ///< cd = cd0 + cd1 |a| + cd2 a^2 in the attached range
    double cm0 = 0;
    double flatPlateCd = 2.0;    ///< beyond stall: cl = cdfp sin a cos a, cd = cd0 + cdfp sin^2 a
};

class LinearAirfoil : public Airfoil {
public:
    explicit LinearAirfoil(const LinearAirfoilParams& p) : m_p(p) {}
    SectionCoefficients calc(double alpha, double mach) const override;
    std::string describe() const override { return "linear"; }
    const LinearAirfoilParams& getParams() const { return m_p; }

private:
    LinearAirfoilParams m_p;
};

} // namespace rotorsim::aero
