// Weibull strength (12): Kolmogorov-Smirnov test of the sampler, the
// weakest-link strength of the 4 m^2 domain against the paper's figures
// (mean 2.9 MPa, standard deviation 683 kPa), determinism and the constant model.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "sdgfrac/common/errors.hpp"
#include "sdgfrac/fracture/strength.hpp"

using namespace sdgfrac;
using namespace sdgfrac::fracture;

namespace {

// CDF (12) written out again from the paper.
double paper_cdf(double s, double A, double m, double s0, double smin, double A0) {
  if (s <= smin) return 0.0;
  return 1.0 - std::exp(-(A / A0) * std::pow((s - smin) / s0, m));
}

// Kolmogorov distribution tail: P(sqrt(n) D_n > x) = 2 sum_k (-1)^{k-1} exp(-2 k^2 x^2).
double kolmogorov_tail(double x) {
  double sum = 0.0;
  for (int k = 1; k <= 100; ++k) sum += (k % 2 ? 2.0 : -2.0) * std::exp(-2.0 * k * k * x * x);
  return sum;
}

double ks_statistic(std::vector<double> sample, double A, const Nucleation& law) {
  std::sort(sample.begin(), sample.end());
  const double n = static_cast<double>(sample.size());
  double d = 0.0;
  for (std::size_t i = 0; i < sample.size(); ++i) {
    const double F =
        paper_cdf(sample[i], A, law.weibull_modulus, law.weibull_scale, law.weibull_min, law.weibull_reference_area);
    d = std::max({d, (i + 1) / n - F, F - i / n});
  }
  return d;
}

}  // namespace

TEST(Weibull, AnalyticMomentsForTheDomainAreThePapersFigures) {
  const Nucleation law;  // m = 4, s0 = 3.8 MPa, s_min = 500 kPa, A0 = 1 m^2
  // Paper §3: A = 4 m^2 gives E = 2.9 MPa and SDV = 683 kPa (as printed, rounded).
  EXPECT_NEAR(weibull_mean(4.0, law), 2.9e6, 0.05e6);
  EXPECT_NEAR(weibull_standard_deviation(4.0, law), 683e3, 0.5e3);
  // And the Gamma-function values themselves: Gamma(1.25) = 0.906402477, Gamma(1.5) = sqrt(pi)/2.
  const double scale = 3.8e6 * std::pow(0.25, 0.25);
  EXPECT_NEAR(weibull_mean(4.0, law), 0.5e6 + scale * 0.9064024771, 1.0);
  EXPECT_NEAR(weibull_standard_deviation(4.0, law),
              scale * std::sqrt(std::sqrt(M_PI) / 2 - 0.9064024771 * 0.9064024771), 1.0);
}

TEST(Weibull, SamplerPassesKolmogorovSmirnovAtOnePercent) {
  const Nucleation law;
  const double A = 0.01;  // a typical vertex patch
  std::mt19937_64 stream(20261213);
  std::vector<double> sample(100000);
  for (double& s : sample) s = weibull_quantile(uniform_open01(stream), A, law);
  const double d = ks_statistic(sample, A, law);
  const double p_value = kolmogorov_tail(std::sqrt(static_cast<double>(sample.size())) * d);
  RecordProperty("ks_statistic", std::to_string(d));
  RecordProperty("ks_p_value", std::to_string(p_value));
  std::printf("KS statistic D = %.6f over 1e5 samples, p = %.3f (1%% critical D = %.6f)\n", d, p_value,
              1.6276 / std::sqrt(1e5));
  EXPECT_GT(p_value, 0.01);
  // The test can fail: samples from a 10% larger area are rejected.
  EXPECT_LT(kolmogorov_tail(std::sqrt(1e5) * ks_statistic(sample, 1.1 * A, law)), 0.01);
}

TEST(Weibull, CdfAndQuantileAreInverse) {
  const Nucleation law;
  for (double u : {1e-9, 0.01, 0.5, 0.99, 1 - 1e-9})
    EXPECT_NEAR(weibull_cdf(weibull_quantile(u, 0.3, law), 0.3, law), u, 1e-12);
  EXPECT_EQ(weibull_cdf(0.4e6, 0.3, law), 0.0);  // below s_min
}

TEST(Weibull, UniformDrawsLieStrictlyInsideUnitInterval) {
  std::mt19937_64 stream(7);
  double lo = 1, hi = 0, sum = 0;
  for (int i = 0; i < 100000; ++i) {
    const double u = uniform_open01(stream);
    lo = std::min(lo, u), hi = std::max(hi, u), sum += u;
  }
  EXPECT_GT(lo, 0.0);
  EXPECT_LT(hi, 1.0);
  EXPECT_NEAR(sum / 1e5, 0.5, 4 * std::sqrt(1.0 / 12 / 1e5));
}

TEST(Weibull, WeakestVertexOfTheDomainHasThePapersMeanAndDeviation) {
  // 2 m x 2 m structured mesh: patch areas sum to 4 m^2, so the minimum over
  // vertices is Weibull (12) with A = 4 m^2.
  const mesh::Mesh mesh = mesh::structured_rectangle(-1, -1, 2, 2, 16, 16);
  ASSERT_NEAR(std::accumulate(mesh.patch_area.begin(), mesh.patch_area.end(), 0.0), 4.0, 1e-12);
  const Nucleation law;
  const int realisations = 4000;
  std::vector<double> weakest(realisations);
  for (int r = 0; r < realisations; ++r) {
    const auto field = sample_strength_field(mesh, law, 1000 + r);
    weakest[r] = *std::min_element(field.begin(), field.end());
  }
  const double n = realisations;
  const double mean = std::accumulate(weakest.begin(), weakest.end(), 0.0) / n;
  double m2 = 0, m4 = 0;
  for (double s : weakest) m2 += (s - mean) * (s - mean), m4 += std::pow(s - mean, 4);
  m2 /= n - 1, m4 /= n;
  const double sd = std::sqrt(m2);
  const double se_mean = sd / std::sqrt(n);
  const double se_sd = std::sqrt((m4 / (m2 * m2) - 1) / (4 * n)) * sd;  // delta method
  std::printf("weakest-vertex strength over %d realisations: mean %.4f MPa (+- %.4f), sd %.1f kPa (+- %.1f)\n",
              realisations, mean / 1e6, se_mean / 1e6, sd / 1e3, se_sd / 1e3);
  // Against the analytic law of the domain (A = 4 m^2), within 4 standard errors...
  EXPECT_NEAR(mean, weibull_mean(4.0, law), 4 * se_mean);
  EXPECT_NEAR(sd, weibull_standard_deviation(4.0, law), 4 * se_sd);
  // ...and against the paper's printed figures, within their rounding plus 4 standard errors.
  EXPECT_NEAR(mean, 2.9e6, 0.05e6 + 4 * se_mean);
  EXPECT_NEAR(sd, 683e3, 0.5e3 + 4 * se_sd);
}

TEST(Weibull, SameSeedSameFieldOtherSeedOtherField) {
  const mesh::Mesh mesh = mesh::structured_rectangle(0, 0, 1, 1, 4, 4);
  const Nucleation law;
  EXPECT_EQ(sample_strength_field(mesh, law, 42), sample_strength_field(mesh, law, 42));
  EXPECT_NE(sample_strength_field(mesh, law, 42), sample_strength_field(mesh, law, 43));
  // Independent re-derivation of the first vertex from the documented recipe.
  std::mt19937_64 stream(42);
  const double u = (static_cast<double>(stream() >> 11) + 0.5) / 9007199254740992.0;
  const double expected = 0.5e6 + 3.8e6 * std::pow(-std::log(1 - u) / mesh.patch_area[0], 0.25);
  EXPECT_NEAR(sample_strength_field(mesh, law, 42)[0], expected, 1e-6);
}

TEST(Weibull, DeterministicModelIsConstantStrength) {
  const mesh::Mesh mesh = mesh::structured_rectangle(0, 0, 1, 1, 3, 3);
  Nucleation law;
  law.model = NucleationModel::deterministic;
  const auto field = sample_strength_field(mesh, law, 5);
  ASSERT_EQ(field.size(), mesh.vertex_count());
  for (double s : field) EXPECT_EQ(s, 2.9e6);
}

TEST(Weibull, InvalidLawThrowsInputErrorNamingTheKey) {
  Nucleation law;
  law.weibull_modulus = -1;
  try {
    validate(law);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "nucleation.weibull_modulus");
  }
}
