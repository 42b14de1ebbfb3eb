// Weibull strength field, paper eq. (12), and the deterministic model.
#include "sdgfrac/fracture/strength.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "sdgfrac/common/errors.hpp"

namespace sdgfrac::fracture {

namespace {
std::string str(double x) { return std::to_string(x); }
}  // namespace

double uniform_open01(std::mt19937_64& stream) {
  const std::uint64_t k = stream() >> 11;             // 53 random bits
  return (static_cast<double>(k) + 0.5) * 0x1.0p-53;  // in (0, 1), never 0 or 1
}

double weibull_cdf(double strength, double area, const Nucleation& law) {
  if (strength <= law.weibull_min) return 0.0;
  const double x = (strength - law.weibull_min) / law.weibull_scale;
  return -std::expm1(-(area / law.weibull_reference_area) * std::pow(x, law.weibull_modulus));  // eq. (12)
}

double weibull_quantile(double u, double area, const Nucleation& law) {
  const double e = -std::log1p(-u);  // -ln(1 - u) > 0
  return law.weibull_min +
         law.weibull_scale * std::pow(law.weibull_reference_area / area * e, 1.0 / law.weibull_modulus);
}

double weibull_mean(double area, const Nucleation& law) {
  const double m = law.weibull_modulus;
  return law.weibull_min +
         law.weibull_scale * std::pow(law.weibull_reference_area / area, 1.0 / m) * std::tgamma(1.0 + 1.0 / m);
}

double weibull_standard_deviation(double area, const Nucleation& law) {
  const double m = law.weibull_modulus;
  const double g1 = std::tgamma(1.0 + 1.0 / m), g2 = std::tgamma(1.0 + 2.0 / m);
  return law.weibull_scale * std::pow(law.weibull_reference_area / area, 1.0 / m) * std::sqrt(g2 - g1 * g1);
}

void validate(const Nucleation& law) {
  const std::string src = "nucleation model";
  if (!(law.deterministic_strength > 0))
    throw InputError(src, "nucleation.deterministic_strength", str(law.deterministic_strength), "must be > 0");
  if (!(law.weibull_modulus > 0))
    throw InputError(src, "nucleation.weibull_modulus", str(law.weibull_modulus), "must be > 0");
  if (!(law.weibull_scale > 0))
    throw InputError(src, "nucleation.weibull_scale", str(law.weibull_scale), "must be > 0");
  if (!(law.weibull_min >= 0)) throw InputError(src, "nucleation.weibull_min", str(law.weibull_min), "must be >= 0");
  if (!(law.weibull_reference_area > 0))
    throw InputError(src, "nucleation.weibull_reference_area", str(law.weibull_reference_area), "must be > 0");
}

std::vector<double> sample_strength_field(const mesh::Mesh& mesh, const Nucleation& law, std::uint64_t seed) {
  validate(law);
  const std::size_t n = mesh.vertex_count();
  if (law.model == NucleationModel::deterministic) return std::vector<double>(n, law.deterministic_strength);
  if (mesh.patch_area.size() != n)
    throw std::invalid_argument("sample_strength_field: mesh has no patch areas (call build_topology)");
  std::mt19937_64 stream(seed);
  std::vector<double> strength(n);
  for (std::size_t v = 0; v < n; ++v) {
    const double u = uniform_open01(stream);  // drawn for every vertex: the stream stays aligned
    const double area = mesh.patch_area[v];
    strength[v] = area > 0 ? weibull_quantile(u, area, law) : std::numeric_limits<double>::infinity();
  }
  return strength;
}

}  // namespace sdgfrac::fracture
