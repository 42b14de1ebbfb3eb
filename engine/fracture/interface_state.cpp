// Interface point update over a swept facet interval (docs/design.md, "Formulation").
#include "sdgfrac/fracture/interface_state.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sdgfrac/fracture/damage.hpp"

namespace sdgfrac::fracture {

EdgeQuadrature gauss_legendre(int n) {
  // Nodes and weights on [-1, 1], mapped to [0, 1].
  static const double x1[] = {0.0}, w1[] = {2.0};
  static const double x2[] = {-0.57735026918962576451, 0.57735026918962576451}, w2[] = {1.0, 1.0};
  static const double x3[] = {-0.77459666924148337704, 0.0, 0.77459666924148337704},
                      w3[] = {0.55555555555555555556, 0.88888888888888888889, 0.55555555555555555556};
  static const double x4[] = {-0.86113631159405257522, -0.33998104358485626480, 0.33998104358485626480,
                              0.86113631159405257522},
                      w4[] = {0.34785484513745385737, 0.65214515486254614263, 0.65214515486254614263,
                              0.34785484513745385737};
  static const double x5[] = {-0.90617984593866399280, -0.53846931010568309104, 0.0, 0.53846931010568309104,
                              0.90617984593866399280},
                      w5[] = {0.23692688505618908751, 0.47862867049936646804, 0.56888888888888888889,
                              0.47862867049936646804, 0.23692688505618908751};
  const double* xs[] = {nullptr, x1, x2, x3, x4, x5};
  const double* ws[] = {nullptr, w1, w2, w3, w4, w5};
  if (n < 1 || n > 5) throw std::invalid_argument("gauss_legendre: 1 to 5 points, not " + std::to_string(n));
  EdgeQuadrature rule;
  for (int i = 0; i < n; ++i) {
    rule.points.push_back(0.5 * (xs[n][i] + 1.0));
    rule.weights.push_back(0.5 * ws[n][i]);
  }
  return rule;
}

InterfacePoint advance_point(const InterfacePoint& p, const InterfaceTargets& start, const InterfaceTargets& end,
                             double t_end, const DamageModel& model, double strength, DamageTargetRule rule) {
  const double dt = t_end - p.time;
  if (dt < 0) throw std::invalid_argument("advance_point: t_end before the point's time");
  InterfacePoint q = p;
  q.time = t_end;
  q.jump = p.jump + 0.5 * dt * (start.jump_rate() + end.jump_rate());             // delta = integral of v*- - v*+
  double target = target_damage(start.bonded.traction, p.jump, model, strength);  // D_t, eq. (11)
  if (rule == DamageTargetRule::trapezoidal)
    target = 0.5 * (target + target_damage(end.bonded.traction, q.jump, model, strength));
  q.damage = advance_damage(p.damage, target, dt, model.relaxation_time, model.h_decay);  // eq. (6), exact
  const InterfacePower e = interval_energy(interface_power(start), interface_power(end), dt);
  q.dissipated += e.dissipation;
  q.fluid_work += e.fluid_work;
  return q;
}

double corrector_damage(double before, double predicted) { return 0.5 * (before + predicted); }

SweptInterval swept_interval(double s, double t_bottom, double t_top, double far_time) {
  return {(1 - s) * t_bottom + s * far_time, (1 - s) * t_top + s * far_time};
}

namespace {

template <class DamageOf>
double interpolate(const EdgeQuadrature& rule, DamageOf damage, double xi) {
  const std::size_t n = rule.points.size();
  // Written relative to the first value so that a constant profile (D = 1 on
  // a perforation) comes out exactly, not within rounding of the basis sum.
  const double base = damage(0);
  double value = base;
  for (std::size_t i = 1; i < n; ++i) {
    double basis = 1;
    for (std::size_t j = 0; j < n; ++j)
      if (j != i) basis *= (xi - rule.points[j]) / (rule.points[i] - rule.points[j]);
    value += basis * (damage(i) - base);
  }
  return std::clamp(value, 0.0, 1.0);
}

}  // namespace

double interpolate_damage(const EdgeQuadrature& rule, const std::vector<InterfacePoint>& points, double xi) {
  return interpolate(
      rule, [&points](std::size_t i) { return points[i].damage; }, xi);
}

double interpolate_damage(const EdgeQuadrature& rule, const std::vector<double>& damage, double xi) {
  return interpolate(
      rule, [&damage](std::size_t i) { return damage[i]; }, xi);
}

InterfacePoint extrapolate_point(const InterfacePoint& a, const InterfacePoint& b, double t, double work_ratio) {
  const double span = b.time - a.time;
  if (!(span > 0) || t < b.time) throw std::invalid_argument("extrapolate_point: needs a.time < b.time <= t");
  const double f = (t - b.time) / span;
  InterfacePoint p = b;
  p.time = t;
  p.damage = std::clamp(b.damage + f * (b.damage - a.damage), b.damage, 1.0);
  p.jump = b.jump + f * (b.jump - a.jump);
  p.dissipated = b.dissipated + f * (b.dissipated - a.dissipated);
  p.fluid_work = b.fluid_work + work_ratio * (b.fluid_work - a.fluid_work);
  return p;
}

}  // namespace sdgfrac::fracture
