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

double estimated_triangle_count(const WellboreGeometry& g, const MeshOptions& m) {
  const double half = g.domain_size / 2;
  const double grading = m.grading_length > 0 ? m.grading_length : half - g.wellbore_radius;
  const double slope = std::max(0.0, (m.h_max - m.h_min) / grading);
  auto h = [&](double d) { return std::min(m.h_max, m.h_min + slope * d); };
  // Triangles per h^2: 4 / sqrt(3) for equilateral triangles of side h; the
  // mesher bounds the longest edge by h, and its meshes hold about 2.2 times
  // that (measured, tests/mesh/test_mesh_limits.cpp).
  const double per_area = 2.2 * 4 / std::sqrt(3.0);
  // Integral of w(d) / h(d)^2 over d in [0, d_max] on a geometric grid (h varies on the scale of d).
  auto integral = [&](double d_max, auto weight) {
    const int n = 400;
    const double d0 = std::min(m.h_min, d_max) * 1e-3;
    double sum = weight(0.0) / (m.h_min * m.h_min) * d0, previous = d0;
    const double ratio = std::pow(d_max / d0, 1.0 / n);
    double d = d0;
    for (int k = 1; k <= n; ++k) {
      d *= ratio;
      const double mid = 0.5 * (d + previous);
      sum += weight(mid) / (h(mid) * h(mid)) * (d - previous);
      previous = d;
    }
    return sum;
  };
  const double corner = half * std::numbers::sqrt2;
  // Rings around the wall: circumference 2 pi r, the part inside the square.
  const double rings = integral(corner - g.wellbore_radius, [&](double d) {
    const double r = g.wellbore_radius + d;
    const double inside =
        r <= half ? 1.0 : std::max(0.0, 1 - 4 / std::numbers::pi * std::acos(std::min(1.0, half / r)));
    return 2 * std::numbers::pi * r * inside;
  });
  // Discs around the tips: what their refinement adds to the background
  // h_max, 1/h^2 - 1/h_max^2 (overlapping the rings near the wall).
  const double disc = integral(2 * corner, [&](double d) {
    const double hd = h(d);
    return 2 * std::numbers::pi * d * (1 - hd * hd / (m.h_max * m.h_max));
  });
  // The tip discs overlap the wall's rings and each other: weighted 0.2 (measured as above).
  return per_area * (rings + 0.2 * disc * g.perforation_count);
}

void validate(const WellboreGeometry& g, const MeshOptions& m) {
  const double half = g.domain_size / 2;
  // Magnitudes first: every length in [min_length, max_length] (0 allowed
  // where 0 means "none"), so that later products and quotients stay finite.
  auto length = [](const char* key, double v, bool zero_allowed) {
    if (zero_allowed && v == 0) return;
    if (!(v >= min_length && v <= max_length))
      refuse(key, v, "must be between " + text(min_length) + " m and " + text(max_length) + " m");
  };
  length("geometry.domain_size", g.domain_size, false);
  length("geometry.wellbore_radius", g.wellbore_radius, false);
  length("geometry.perforation_length", g.perforation_length, g.perforation_count == 0);
  length("mesh.h_min", m.h_min, false);
  length("mesh.h_max", m.h_max, false);
  length("mesh.grading_length", m.grading_length, true);
  if (!(std::abs(g.perforation_angle) <= 2 * std::numbers::pi))
    refuse("geometry.perforation_angle", g.perforation_angle, "must be between -360 deg and 360 deg");
  if (!(g.domain_size > 0)) refuse("geometry.domain_size", g.domain_size, "must be positive");
  if (!(g.wellbore_radius > 0)) refuse("geometry.wellbore_radius", g.wellbore_radius, "must be positive");
  if (!(g.wellbore_radius < half))
    refuse("geometry.wellbore_radius", g.wellbore_radius,
           "the wellbore must fit inside the domain (radius < domain_size / 2 = " + text(half) + ")");
  if (g.perforation_count < 0 || g.perforation_count > 64)
    refuse("geometry.perforation_count", g.perforation_count, "must be between 0 and 64");
  if (g.perforation_count > 0) {
    if (!(g.perforation_length > 0)) refuse("geometry.perforation_length", g.perforation_length, "must be positive");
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
  // The mesher's work and memory: bounded before it starts.
  const double triangles = estimated_triangle_count(g, m);
  if (!(triangles <= max_triangles))
    refuse("mesh.h_min", m.h_min,
           "the mesh would have about " + text(std::round(triangles)) + " triangles (more than " + text(max_triangles) +
               "): raise mesh.h_min / mesh.h_max or shrink geometry.domain_size = " + text(g.domain_size) + " m");
}

double target_edge_length(const WellboreGeometry& g, const MeshOptions& m, const Point& x) {
  if (m.size_field) return m.size_field(x);
  double grading = m.grading_length > 0 ? m.grading_length : g.domain_size / 2 - g.wellbore_radius;
  double slope = (m.h_max - m.h_min) / grading;
  return std::min(m.h_max, m.h_min + slope * feature_distance(g, x));
}

}  // namespace sdgfrac::mesh
