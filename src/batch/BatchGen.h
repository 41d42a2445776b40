// rotorsim batch-gen: a case table from a spec of constants, grids and distributions (docs/batch.md,
// "The spec"). Reproducible: the same spec and seed give the same table on every platform that has
// IEEE double and the C library's log, cos and sqrt correctly rounded to %.10g.
#pragma once
#include <cstdint>
#include <random>
#include <string>

namespace batch {

/// The case table (CSV text) of the spec \p specText (JSON; \p specName names it in errors: ModelError
/// "SPEC: column 'x': reason"), drawn with std::mt19937_64 seeded with \p seed.
std::string generateCases(const std::string& specText, const std::string& specName, std::uint64_t seed);

/// The draws of batch-gen, from one std::mt19937_64 (its output is fixed by the C++ standard; the
/// transformations are ours, not std::*_distribution, whose output is implementation-defined).
class Draws {
public:
    explicit Draws(std::uint64_t seed);
    double uniform01();                        ///< [0, 1): the top 53 bits of one 64-bit output, times 2^-53
    double uniform(double a, double b);        ///< a + (b - a) u
    /// Box-Muller [G. E. P. Box, M. E. Muller, "A Note on the Generation of Random Normal Deviates",
    /// Ann. Math. Statist. 29(2), 1958, eq. (1)]: two outputs u1, u2 (in that order),
    /// z = sqrt(-2 ln(1 - u1)) cos(2 pi u2); the sine partner is not used.
    double normal(double mean, double sd);
    long long integer(long long a, long long b); ///< a + floor(u (b - a + 1)), uniform on a..b
    std::size_t choice(std::size_t n);          ///< floor(u n), uniform on 0..n-1

private:
    std::mt19937_64 m_gen;
};

} // namespace batch
