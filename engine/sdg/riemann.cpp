// Riemann solutions on an edge (paper §2.1.1, docs/design.md, "Formulation"). All formulas act
// per component i of the local frame (i = 0 normal, i = 1 tangent), with the
// characteristic values s - Z v carried into the edge from side + and s + Z v
// from side - (n points from + to -).
#include "sdgfrac/sdg/riemann.hpp"

#include <array>

namespace sdgfrac::sdg {

RiemannTarget bonded_target(const RiemannSide& plus, const RiemannSide& minus) {
  RiemannTarget target;
  for (int i = 0; i < 2; ++i) {
    const double zp = plus.impedance[i], zm = minus.impedance[i];
    const double sum = zp + zm;
    // s* = (Z- s+ + Z+ s-)/(Z+ + Z-) + Z+ Z- (v- - v+)/(Z+ + Z-): eq. (3a), corrected (docs/design.md, "Formulation")
    target.traction[i] =
        (zm * plus.traction[i] + zp * minus.traction[i]) / sum + zp * zm * (minus.velocity[i] - plus.velocity[i]) / sum;
    // v* = (s- - s+)/(Z+ + Z-) + (Z+ v+ + Z- v-)/(Z+ + Z-): eq. (3b)
    const double v =
        (minus.traction[i] - plus.traction[i]) / sum + (zp * plus.velocity[i] + zm * minus.velocity[i]) / sum;
    target.velocity_plus[i] = v;
    target.velocity_minus[i] = v;
  }
  return target;
}

RiemannTarget separation_target(const RiemannSide& plus, const RiemannSide& minus,
                                const Eigen::Vector2d& prescribed_traction) {
  RiemannTarget target;
  for (int i = 0; i < 2; ++i) {
    target.traction[i] = prescribed_traction[i];  // s* = S, eq. (4a)
    // v*± = v± ± (S - s±)/Z±, eq. (4b)
    target.velocity_plus[i] = plus.velocity[i] + (prescribed_traction[i] - plus.traction[i]) / plus.impedance[i];
    target.velocity_minus[i] = minus.velocity[i] - (prescribed_traction[i] - minus.traction[i]) / minus.impedance[i];
  }
  return target;
}

RiemannTarget boundary_traction_target(const RiemannSide& interior, const Eigen::Vector2d& prescribed_traction) {
  RiemannTarget target;
  for (int i = 0; i < 2; ++i) {
    target.traction[i] = prescribed_traction[i];  // s* = S, eq. (4a)
    target.velocity_plus[i] = interior.velocity[i] + (prescribed_traction[i] - interior.traction[i]) /
                                                         interior.impedance[i];  // eq. (4b), side +
  }
  target.velocity_minus = target.velocity_plus;  // no exterior body: the one velocity of the edge
  return target;
}

CurvedBoundaryTraction curved_boundary_traction(const Eigen::Vector2d& n, const Eigen::Vector2d& c,
                                                const Eigen::Vector2d& load) {
  // s* = sigma n - d (c . n) - c (d . n) + (d . c)(c . n) c with d = sigma c - S splits into
  // a part linear in sigma (d = sigma c) and the load's part (d = -S), each without cancellation.
  auto part = [&](const Eigen::Matrix2d& sigma, const Eigen::Vector2d& d) -> Eigen::Vector2d {
    return sigma * n - d * c.dot(n) - c * d.dot(n) + d.dot(c) * c.dot(n) * c;
  };
  CurvedBoundaryTraction out;
  out.offset = part(Eigen::Matrix2d::Zero(), -load);
  const std::array<Eigen::Matrix2d, 3> units{(Eigen::Matrix2d() << 1, 0, 0, 0).finished(),
                                             (Eigen::Matrix2d() << 0, 0, 0, 1).finished(),
                                             (Eigen::Matrix2d() << 0, 1, 1, 0).finished()};
  for (int k = 0; k < 3; ++k) out.stress_map.col(k) = part(units[k], units[k] * c);
  return out;
}

Eigen::Matrix2d curved_boundary_weight(const Eigen::Vector2d& n, const Eigen::Vector2d& c) {
  const double cn = c.dot(n);
  return cn * Eigen::Matrix2d::Identity() + c * n.transpose() - cn * c * c.transpose();
}

RiemannTarget boundary_absorbing_target(const RiemannSide& interior, const RiemannSide& exterior) {
  // Bonded contact with the exterior state (eq. (3)): the outgoing
  // characteristic s - Z v leaves without reflection, the incoming one is
  // the exterior's s + Z v.
  return bonded_target(interior, exterior);
}

double interface_dissipation(const RiemannSide& plus, const RiemannSide& minus, const RiemannTarget& target) {
  // Energy the DG facet terms remove per unit area and time (docs/design.md, "Formulation"):
  // (s* - s+).(v*+ - v+) on side + and -(s* - s-).(v*- - v-) on side -.
  return (target.traction - plus.traction).dot(target.velocity_plus - plus.velocity) -
         (target.traction - minus.traction).dot(target.velocity_minus - minus.velocity);
}

}  // namespace sdgfrac::sdg
