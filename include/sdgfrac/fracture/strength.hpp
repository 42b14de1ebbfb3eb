#pragma once
// Fracture strength s_bar of (10a) per vertex (paper §2.2): Weibull samples of
// (12) with the vertex patch areas, or one constant strength (deterministic
// model). Randomness only from the explicitly seeded stream passed in.
#include <cstdint>
#include <random>
#include <vector>

#include "sdgfrac/fracture/fracture_model.hpp"
#include "sdgfrac/mesh/mesh.hpp"

namespace sdgfrac::fracture {

/// A uniform number in the open interval (0, 1) from the top 53 bits of one
/// 64-bit draw: (k + 1/2) 2^-53. Portable: std::mt19937_64 is bit-exact on
/// every conforming implementation, and this map avoids the unspecified
/// algorithm of std::uniform_real_distribution.
double uniform_open01(std::mt19937_64& stream);

/// Weibull CDF (12) for a sample of area A: P(s) = 1 - exp(-(A/A0) ((s - s_min)/s0)^m), 0 below s_min.
double weibull_cdf(double strength, double area, const Nucleation& law);

/// Inverse of (12) at probability u in (0, 1): s_min + s0 ((A0/A)(-ln(1 - u)))^{1/m}.
double weibull_quantile(double u, double area, const Nucleation& law);

/// Mean of (12) for area A: s_min + s0 (A0/A)^{1/m} Gamma(1 + 1/m).
double weibull_mean(double area, const Nucleation& law);

/// Standard deviation of (12) for area A: s0 (A0/A)^{1/m} sqrt(Gamma(1 + 2/m) - Gamma(1 + 1/m)^2).
double weibull_standard_deviation(double area, const Nucleation& law);

/// One strength per vertex of the mesh: Weibull samples with the vertex patch
/// areas (Mesh::patch_area), drawn in vertex order from std::mt19937_64
/// seeded with `seed` (Seeds::strength); or deterministic_strength everywhere.
/// A vertex of zero patch area (in no triangle) gets +infinity: it can never
/// nucleate. Throws InputError for an invalid law.
std::vector<double> sample_strength_field(const mesh::Mesh& mesh, const Nucleation& law, std::uint64_t seed);

/// Checks the law's parameters; throws InputError naming the key ("nucleation.weibull_modulus", ...).
void validate(const Nucleation& law);

}  // namespace sdgfrac::fracture
