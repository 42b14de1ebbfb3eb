#pragma once
// Distributions of sampled campaign parameters. A sample is the inverse CDF
// of one uniform number u in (0, 1), which itself comes from the
// realisation's "sample" stream and the parameter's name (seeds.hpp): the
// draw of one parameter does not depend on the other parameters.
#include <string>

namespace sdgfrac::campaign {

enum class DistributionKind { uniform, log_uniform, normal, truncated_normal, weibull };

const char* distribution_name(DistributionKind kind);

/// Parameters in SI. Which ones are used depends on the kind:
/// uniform, log_uniform: low, high;  normal: mean, std_dev;
/// truncated_normal: mean, std_dev, low, high;  weibull: shape (modulus m),
/// scale, location (F(x) = 1 - exp(-((x - location)/scale)^m), x >= location).
struct Distribution {
  DistributionKind kind = DistributionKind::uniform;
  double low = 0, high = 0;
  double mean = 0, std_dev = 0;
  double shape = 0, scale = 0, location = 0;
};

/// Throws std::invalid_argument with the reason when the parameters are
/// impossible (low >= high, std_dev <= 0, log-uniform bound <= 0, ...).
void check_distribution(const Distribution& d);

/// Inverse CDF at u in (0, 1).
double quantile(const Distribution& d, double u);

/// Canonical one-line text ("uniform(low=1, high=2)"), for hashes and labels.
std::string describe(const Distribution& d);

}  // namespace sdgfrac::campaign
