// Geometry checks and the size field of the wellbore domain (paper Fig. 3).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "sdgfrac/common/errors.hpp"
#include "sdgfrac/mesh/wellbore_mesh.hpp"

namespace sdgfrac::mesh {

namespace {

std::string text(double x) {
  std::ostringstream s;
  s.precision(10);
  s << x;
  return s.str();
}

[[noreturn]] void refuse(const std::string& key, double value, const std::string& problem) {
  throw InputError("", key, text(value), problem);
}

/// Distance from x to the nearest refinement feature: the wall and the tips.
double feature_distance(const WellboreGeometry& g, const Point& x) {
  double d = std::abs(x.norm() - g.wellbore_radius);
  for (int k = 0; k < g.perforation_count; ++k) {
    Point tip = (g.wellbore_radius + g.perforation_length) * perforation_direction(g, k);
    d = std::min(d, (x - tip).norm());
  }
  return d;
}

}  // namespace

Point perforation_direction(const WellboreGeometry& g, int k) {
  double angle = g.perforation_angle + 2.0 * std::numbers::pi * k / std::max(g.perforation_count, 1);
  return {std::cos(angle), std::sin(angle)};
}

void validate(const WellboreGeometry& g, const MeshOptions& m) {
  const double half = g.domain_size / 2;
  if (!(g.domain_size > 0)) refuse("geometry.domain_size", g.domain_size, "must be positive");
  if (!(g.wellbore_radius > 0)) refuse("geometry.wellbore_radius", g.wellbore_radius, "must be positive");
  if (!(g.wellbore_radius < half))
    refuse("geometry.wellbore_radius", g.wellbore_radius,
           "the wellbore must fit inside the domain (radius < domain_size / 2 = " + text(half) + ")");
  if (g.perforation_count < 0 || g.perforation_count > 64)
    refuse("geometry.perforation_count", g.perforation_count, "must be between 0 and 64");
  if (g.perforation_count > 0) {
    if (!(g.perforation_length > 0))
      refuse("geometry.perforation_length", g.perforation_length, "must be positive");
    // The tip must stay inside the square with room for at least one element.
    for (int k = 0; k < g.perforation_count; ++k) {
      Point tip = (g.wellbore_radius + g.perforation_length) * perforation_direction(g, k);
      if (!(std::max(std::abs(tip.x()), std::abs(tip.y())) + m.h_min < half))
        refuse("geometry.perforation_length", g.perforation_length,
               "perforation " + std::to_string(k) + " reaches the outer boundary");
    }
    if (!std::isfinite(g.perforation_angle))
      refuse("geometry.perforation_angle", g.perforation_angle, "must be finite");
  }
  if (!(m.h_min > 0)) refuse("mesh.h_min", m.h_min, "must be positive");
  if (!(m.h_max > 0)) refuse("mesh.h_max", m.h_max, "must be positive");
  if (m.h_min > m.h_max) refuse("mesh.h_min", m.h_min, "must not exceed mesh.h_max = " + text(m.h_max));
  if (m.h_max > g.domain_size / 2) refuse("mesh.h_max", m.h_max, "must not exceed half the domain size");
  if (2 * std::numbers::pi * g.wellbore_radius / m.h_min < 8)
    refuse("mesh.h_min", m.h_min, "too coarse to resolve the wellbore (need 2 pi radius / h_min >= 8)");
  if (g.perforation_count > 0) {
    double spacing = 2 * std::numbers::pi * g.wellbore_radius / g.perforation_count;
    if (spacing < 2 * m.h_min)
      refuse("geometry.perforation_count", g.perforation_count,
             "perforations overlap: roots closer than 2 h_min on the wall");
  }
  if (!(m.grading_length >= 0)) refuse("mesh.grading_length", m.grading_length, "must be >= 0");
  if (!(m.min_angle_deg > 0 && m.min_angle_deg <= 30))
    refuse("mesh.min_angle", m.min_angle_deg, "must be in (0, 30] degrees (refinement terminates up to ~30)");
  if (!(m.perturbation_density >= 0 && m.perturbation_density <= 2))
    refuse("mesh.perturbation_density", m.perturbation_density, "must be in [0, 2]");
}

double target_edge_length(const WellboreGeometry& g, const MeshOptions& m, const Point& x) {
  double grading = m.grading_length > 0 ? m.grading_length : g.domain_size / 2 - g.wellbore_radius;
  double slope = (m.h_max - m.h_min) / grading;
  return std::min(m.h_max, m.h_min + slope * feature_distance(g, x));
}

}  // namespace sdgfrac::mesh
