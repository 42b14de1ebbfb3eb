#pragma once
// Riemann targets as affine maps of the traces (docs/design.md, "Formulation"). For a fixed
// contact mode (and fixed D in (5)) every target of paper §2.1.1 is affine
// in the traces of the two sides,
//     y = J x + y0,  x = (s+, v+, s-, v-),  y = (s*, v*+, v*-),
// local frame (component 0 normal, 1 tangent) as in riemann.hpp. The tent
// kernel needs exactly this map; these functions give it in closed form
// (bonded (3), separation (4)) or identify it by probing a target function.
#include <Eigen/Core>
#include <functional>

#include "sdgfrac/sdg/riemann.hpp"

namespace sdgfrac::sdg {

struct AffineTarget {
  Eigen::Matrix<double, 6, 8> jacobian = Eigen::Matrix<double, 6, 8>::Zero();  ///< J
  Eigen::Matrix<double, 6, 1> offset = Eigen::Matrix<double, 6, 1>::Zero();    ///< y0, the targets at zero traces

  /// J x + y0 for the given sides.
  RiemannTarget apply(const RiemannSide& plus, const RiemannSide& minus) const;
};

/// Rows / columns of the parts of y and x.
enum AffineRow { row_traction = 0, row_velocity_plus = 2, row_velocity_minus = 4 };
enum AffineColumn { col_traction_plus = 0, col_velocity_plus = 2, col_traction_minus = 4, col_velocity_minus = 6 };

/// Bonded / contact-stick, eq. (3) (riemann.hpp's bonded_target): no offset.
AffineTarget bonded_affine(const Eigen::Vector2d& z_plus, const Eigen::Vector2d& z_minus);

/// Separation with prescribed traction S, eq. (4): s* = S, v*± = v± ± (S - s±)/Z±.
AffineTarget separation_affine(const Eigen::Vector2d& z_plus, const Eigen::Vector2d& z_minus,
                               const Eigen::Vector2d& prescribed_traction);

/// (1 - w) a + w b: the blend of (5) applied to the maps (targets are linear in them).
AffineTarget blend_affine(const AffineTarget& a, const AffineTarget& b, double w);

/// Identifies the affine map of `target` (which must be affine in the
/// traces) from its value at zero traces and at 8 unit probes; stress probes
/// have size Z^1 x (1 m/s) so that every probe is of the same order.
AffineTarget probe_affine(const std::function<RiemannTarget(const RiemannSide&, const RiemannSide&)>& target,
                          const Eigen::Vector2d& impedance);

}  // namespace sdgfrac::sdg
