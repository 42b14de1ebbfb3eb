// Nucleation: effective stress over plane orientations (Fig. 2) and edge choice.
#include "sdgfrac/fracture/nucleation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sdgfrac/fracture/damage.hpp"

namespace sdgfrac::fracture {

namespace {

constexpr double pi = 3.14159265358979323846;

double wrap_pi(double a) {  // into [0, pi)
  a = std::fmod(a, pi);
  if (a < 0) a += pi;
  if (a >= pi) a -= pi;
  return a;
}

// Maximum of a unimodal f on [a, b] by golden-section search.
template <class F>
double golden_max(F f, double a, double b) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = f(c), fd = f(d);
  for (int it = 0; it < 80 && b - a > 1e-13; ++it) {
    if (fc >= fd) {
      b = d, d = c, fd = fc, c = b - g * (b - a), fc = f(c);
    } else {
      a = c, c = d, fc = fd, d = a + g * (b - a), fd = f(d);
    }
  }
  return 0.5 * (a + b);
}

// Planes where s(theta) can have a smooth extremum or a kink, from
// d(s^2)/dtheta = 4 s_t ((1 - beta^2) s_n + beta^2 m) on the tensile branch
// and 4 beta^2 s_t (m - s_n) on the compressive one (s_n = m + R cos(2theta - phi),
// s_t = -R sin(2theta - phi)): principal planes (s_t = 0), maximum-shear planes
// (s_n = m), s_n = beta^2 m / (beta^2 - 1), and the kinks s_n = 0. The
// frictional drive beta (R |sin psi| + mu (m + R cos psi)) on the compressive
// branch (psi = 2theta - phi) is stationary at tan psi = +-1/mu: the Coulomb
// planes, added when the criterion is frictional.
std::vector<double> candidate_planes(double m, double r, double sxy, const ShearCriterion& criterion) {
  const double beta_s = criterion.beta_s;
  std::vector<double> out;
  const double R = std::hypot(r, sxy);
  if (!(R > 0)) return out;
  const double phi = std::atan2(sxy, r);
  auto add = [&](double two_theta) { out.push_back(wrap_pi(0.5 * two_theta)); };
  add(phi), add(phi + pi), add(phi + pi / 2), add(phi - pi / 2);
  auto level = [&](double value) {  // s_n = value
    const double c = (value - m) / R;
    if (std::abs(c) <= 1) add(phi + std::acos(c)), add(phi - std::acos(c));
  };
  level(0.0);
  const double b2 = beta_s * beta_s;
  if (std::abs(b2 - 1) > 1e-12) level(b2 * m / (b2 - 1));
  if (criterion.drive == ShearDrive::frictional) {
    const double coulomb = std::atan2(1.0, criterion.mu_s);  // tan psi = 1/mu
    add(phi + coulomb), add(phi - coulomb);
  }
  return out;
}

}  // namespace

Eigen::Vector2d plane_normal(double theta) { return {std::cos(theta), std::sin(theta)}; }

Eigen::Vector2d plane_traction(const Eigen::Matrix2d& stress, double theta) {
  const Eigen::Vector2d n = plane_normal(theta), t(-n[1], n[0]);
  const Eigen::Vector2d s = stress * n;  // s_B = sigma n in intact material
  return {n.dot(s), t.dot(s)};
}

double plane_effective_stress(const Eigen::Matrix2d& stress, double theta, const ShearCriterion& criterion) {
  return effective_stress(plane_traction(stress, theta), criterion);  // eq. (8)
}

std::vector<EffectiveStressMaximum> effective_stress_maxima(const Eigen::Matrix2d& stress,
                                                            const ShearCriterion& criterion, int samples) {
  if (samples < 8) throw std::invalid_argument("effective_stress_maxima: needs at least 8 samples");
  const int n = samples;
  const double h = pi / n;
  // Samples by the double-angle forms s_n = m + r cos 2theta + sigma_xy sin 2theta,
  // s_t = -r sin 2theta + sigma_xy cos 2theta (m, r: mean and half difference of
  // the normal stresses), rotating (cos 2theta, sin 2theta) by 2h each step.
  const double m = 0.5 * (stress(0, 0) + stress(1, 1)), r = 0.5 * (stress(0, 0) - stress(1, 1));
  const double sxy = 0.5 * (stress(0, 1) + stress(1, 0));
  const double cr = std::cos(2 * h), sr = std::sin(2 * h);
  std::vector<double> f(n);
  double c2 = 1.0, s2 = 0.0;
  for (int k = 0; k < n; ++k) {
    f[k] = effective_stress({m + r * c2 + sxy * s2, -r * s2 + sxy * c2}, criterion);
    const double c = c2 * cr - s2 * sr;
    s2 = s2 * cr + c2 * sr, c2 = c;
  }
  const double fmax = *std::max_element(f.begin(), f.end());
  const double fmin = *std::min_element(f.begin(), f.end());
  std::vector<EffectiveStressMaximum> maxima;
  // No tensile or shear traction on any plane (up to rounding of the stress scale): nothing drives damage.
  if (!(fmax > 1e-12 * stress.norm())) return maxima;
  const double tol = 1e-9 * fmax;
  auto make = [&](double theta, double width) {
    theta = wrap_pi(theta);
    return EffectiveStressMaximum{theta, wrap_pi(theta + pi / 2), plane_effective_stress(stress, theta, criterion),
                                  width};
  };
  if (fmax - fmin <= tol) {
    maxima.push_back(make(0.0, pi));
    return maxima;
  }
  // Runs of (nearly) equal neighbouring samples, around the circle, starting
  // just after a break so that no run wraps over the start.
  auto at = [&](int k) { return f[((k % n) + n) % n]; };
  int start = 0;
  while (start < n && std::abs(at(start) - at(start - 1)) <= tol) ++start;
  if (start == n) {  // no break anywhere: a slow drift below the tolerance is flat
    maxima.push_back(make(0.0, pi));
    return maxima;
  }
  struct Run {
    int first, last;
  };
  std::vector<Run> runs;
  for (int k = start; k < start + n; ++k) {
    if (runs.empty() || std::abs(at(k) - at(k - 1)) > tol)
      runs.push_back({k, k});
    else
      runs.back().last = k;
  }
  const std::vector<double> candidates = candidate_planes(m, r, sxy, criterion);
  for (const Run& run : runs) {
    const bool rises_in = at(run.first) > at(run.first - 1);
    const bool falls_out = at(run.last) > at(run.last + 1);
    if (!rises_in || !falls_out) continue;
    if (run.first == run.last) {  // isolated maximum: refine between the sampled neighbours
      auto s_of = [&](double th) { return plane_effective_stress(stress, th, criterion); };
      const double lo = (run.first - 1) * h, hi = (run.first + 1) * h;
      double theta = golden_max(s_of, lo, hi);
      // Golden section finds a smooth maximum only to ~sqrt(eps); an analytic
      // candidate plane inside the bracket that is at least as high is exact.
      double best = s_of(theta);
      for (double c : candidates) {
        double u = c;  // bring into the bracket, which may straddle 0 or pi
        while (u < lo) u += pi;
        while (u > hi) u -= pi;
        if (u < lo || u > hi) continue;
        const double v = s_of(u);
        if (v >= best - 1e-12 * fmax) theta = u, best = std::max(best, v);
      }
      maxima.push_back(make(theta, 0.0));
    } else {  // flat maximum: its middle
      maxima.push_back(make(0.5 * (run.first + run.last) * h, (run.last - run.first) * h));
    }
  }
  std::sort(maxima.begin(), maxima.end(), [](const auto& a, const auto& b) { return a.normal_angle < b.normal_angle; });
  return maxima;
}

double effective_stress_bound(const Eigen::Matrix2d& stress, const ShearCriterion& criterion) {
  const double beta_s = criterion.beta_s;  // the frictional drive is <= |s_t|: the paper's bounds hold
  // Two bounds of s(theta)^2 = <s_n>_+^2 + beta^2 s_t^2, eq. (8), on the Mohr
  // circle s_n = m + R cos psi, s_t = R sin psi:
  //  (a) <= max(1, beta^2) |sigma n|^2 <= max(1, beta^2) max |lambda_i|^2 (tight in uniaxial tension);
  //  (b) <= max(lambda_1, 0)^2 + beta^2 R^2 (tight in pure compression, where s = beta |s_t|:
  //      the in-situ state, whose max |lambda| exceeds typical strengths, is skipped at once).
  const double m = 0.5 * (stress(0, 0) + stress(1, 1)), r = 0.5 * (stress(0, 0) - stress(1, 1));
  const double sxy = 0.5 * (stress(0, 1) + stress(1, 0));
  const double radius = std::hypot(r, sxy);  // Mohr circle
  const double by_principal = std::max(1.0, beta_s) * (std::abs(m) + radius);
  const double tension = std::max(m + radius, 0.0);
  const double by_branches = std::sqrt(tension * tension + beta_s * beta_s * radius * radius);
  return std::min(by_principal, by_branches);
}

std::vector<EffectiveStressMaximum> crack_requests(const Eigen::Matrix2d& stress, const ShearCriterion& criterion,
                                                   double strength, int samples) {
  std::vector<EffectiveStressMaximum> requests;
  if (effective_stress_bound(stress, criterion) <= strength) return requests;  // no plane can exceed s_bar
  for (const auto& m : effective_stress_maxima(stress, criterion, samples))
    if (m.effective_stress > strength) requests.push_back(m);  // s(theta) exceeds s_bar(V): active crack tip
  return requests;
}

double line_misalignment(double a, double b) {
  const double d = wrap_pi(a - b);
  return std::min(d, pi - d);
}

std::optional<EdgeChoice> best_aligned_edge(const mesh::Mesh& mesh, int vertex, double crack_angle,
                                            const std::vector<bool>& excluded,
                                            const std::optional<Eigen::Vector2d>& away_from) {
  std::optional<EdgeChoice> best;
  for (int k = mesh.vertex_edge_offset[vertex]; k < mesh.vertex_edge_offset[vertex + 1]; ++k) {
    const int e = mesh.vertex_edges[k];
    const mesh::Edge& edge = mesh.edges[e];
    if (edge.tag != mesh::EdgeTag::interior) continue;  // walls, boundary and perforations are no new cracks
    if (e < static_cast<int>(excluded.size()) && excluded[e]) continue;
    const int far = edge.vertices[0] == vertex ? edge.vertices[1] : edge.vertices[0];
    const Eigen::Vector2d d = mesh.vertices[far] - mesh.vertices[vertex];
    if (away_from && d.dot(*away_from) <= 0) continue;
    const double mis = line_misalignment(std::atan2(d[1], d[0]), crack_angle);
    if (!best || mis < best->misalignment - 1e-14 || (std::abs(mis - best->misalignment) <= 1e-14 && e < best->edge))
      best = EdgeChoice{e, far, mis};
  }
  return best;
}

std::vector<int> initial_crack_tips(const mesh::Mesh& mesh) { return mesh.perforation_tips; }

}  // namespace sdgfrac::fracture
