#include "sdgfrac/campaign/distribution.hpp"

#include <gsl/gsl_cdf.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace sdgfrac::campaign {

const char* distribution_name(DistributionKind kind) {
  switch (kind) {
    case DistributionKind::uniform: return "uniform";
    case DistributionKind::log_uniform: return "log_uniform";
    case DistributionKind::normal: return "normal";
    case DistributionKind::truncated_normal: return "truncated_normal";
    case DistributionKind::weibull: return "weibull";
  }
  return "?";
}

void check_distribution(const Distribution& d) {
  auto finite = [](double x) { return std::isfinite(x); };
  switch (d.kind) {
    case DistributionKind::uniform:
      if (!finite(d.low) || !finite(d.high) || !(d.low < d.high))
        throw std::invalid_argument("uniform needs finite low < high");
      return;
    case DistributionKind::log_uniform:
      if (!finite(d.low) || !finite(d.high) || !(d.low > 0) || !(d.low < d.high))
        throw std::invalid_argument("log_uniform needs 0 < low < high");
      return;
    case DistributionKind::normal:
      if (!finite(d.mean) || !finite(d.std_dev) || !(d.std_dev > 0))
        throw std::invalid_argument("normal needs a finite mean and std_dev > 0");
      return;
    case DistributionKind::truncated_normal:
      if (!finite(d.mean) || !finite(d.std_dev) || !(d.std_dev > 0))
        throw std::invalid_argument("truncated_normal needs a finite mean and std_dev > 0");
      if (!(d.low < d.high)) throw std::invalid_argument("truncated_normal needs low < high");
      if (gsl_cdf_ugaussian_P((d.high - d.mean) / d.std_dev) - gsl_cdf_ugaussian_P((d.low - d.mean) / d.std_dev) <=
          1e-12)
        throw std::invalid_argument("truncated_normal: [low, high] holds no probability mass");
      return;
    case DistributionKind::weibull:
      if (!finite(d.shape) || !(d.shape > 0) || !finite(d.scale) || !(d.scale > 0) || !finite(d.location))
        throw std::invalid_argument("weibull needs shape > 0, scale > 0 and a finite location");
      return;
  }
}

double quantile(const Distribution& d, double u) {
  switch (d.kind) {
    case DistributionKind::uniform: return d.low + u * (d.high - d.low);
    case DistributionKind::log_uniform: return std::exp(std::log(d.low) + u * (std::log(d.high) - std::log(d.low)));
    case DistributionKind::normal: return d.mean + d.std_dev * gsl_cdf_ugaussian_Pinv(u);
    case DistributionKind::truncated_normal: {
      // u mapped onto [Phi(a), Phi(b)], then the normal inverse CDF.
      const double pa = gsl_cdf_ugaussian_P((d.low - d.mean) / d.std_dev);
      const double pb = gsl_cdf_ugaussian_P((d.high - d.mean) / d.std_dev);
      const double x = d.mean + d.std_dev * gsl_cdf_ugaussian_Pinv(pa + u * (pb - pa));
      return std::min(std::max(x, d.low), d.high);  // rounding at the tails only
    }
    case DistributionKind::weibull:
      // F(x) = 1 - exp(-((x - location)/scale)^m)  =>  x = location + scale (-ln(1-u))^(1/m)
      return d.location + d.scale * std::pow(-std::log1p(-u), 1.0 / d.shape);
  }
  return std::nan("");
}

std::string describe(const Distribution& d) {
  char buf[256];
  switch (d.kind) {
    case DistributionKind::uniform:
    case DistributionKind::log_uniform:
      std::snprintf(buf, sizeof buf, "%s(low=%.17g, high=%.17g)", distribution_name(d.kind), d.low, d.high);
      break;
    case DistributionKind::normal:
      std::snprintf(buf, sizeof buf, "normal(mean=%.17g, std_dev=%.17g)", d.mean, d.std_dev);
      break;
    case DistributionKind::truncated_normal:
      std::snprintf(buf, sizeof buf, "truncated_normal(mean=%.17g, std_dev=%.17g, low=%.17g, high=%.17g)", d.mean,
                    d.std_dev, d.low, d.high);
      break;
    case DistributionKind::weibull:
      std::snprintf(buf, sizeof buf, "weibull(shape=%.17g, scale=%.17g, location=%.17g)", d.shape, d.scale, d.location);
      break;
  }
  return buf;
}

}  // namespace sdgfrac::campaign
