#pragma once
// Riemann solutions on an edge (paper §2.1.1, docs/design.md, "Formulation"), in the edge's local
// frame: component 0 along the spatial normal n (pointing from side + to
// side -), component 1 along the tangent. Pure functions of the traces.
#include <Eigen/Core>

namespace sdgfrac::sdg {

/// Interior traces of one side of an edge, in the local frame.
struct RiemannSide {
  Eigen::Vector2d traction;   ///< s = sigma n (n from + to -), local components
  Eigen::Vector2d velocity;   ///< v, local components
  Eigen::Vector2d impedance;  ///< Z^1 = rho c_d (normal), Z^2 = rho c_s (tangent), eq. (2)
};

/// Target values: the traction s* acting on the edge and the velocity each side sees.
struct RiemannTarget {
  Eigen::Vector2d traction;
  Eigen::Vector2d velocity_plus;
  Eigen::Vector2d velocity_minus;
};

/// Bonded / contact-stick solution, eq. (3), with (3a) in its dimensionally
/// correct form (docs/design.md, "Formulation"): s* = (Z- s+ + Z+ s-)/(Z+ + Z-) + Z+ Z- (v- - v+)/(Z+ + Z-),
/// v* = (s- - s+)/(Z+ + Z-) + (Z+ v+ + Z- v-)/(Z+ + Z-), per component.
RiemannTarget bonded_target(const RiemannSide& plus, const RiemannSide& minus);

/// Traction S on faces that carry a fluid pressure p, local frame: S = -p n,
/// i.e. (-p, 0) (a compressive normal traction). The one definition of the
/// perforation pressure: the kernel's pressurised facets and the crack
/// interfaces' open faces (fracture/perforation.hpp) both use it.
inline Eigen::Vector2d pressurised_face_traction(double pressure) { return {-pressure, 0.0}; }

/// Separation solution, eq. (4): s* = S, v*± = v± ± (S - s±)/Z±, per component.
RiemannTarget separation_target(const RiemannSide& plus, const RiemannSide& minus,
                                const Eigen::Vector2d& prescribed_traction);

/// One-sided versions for a domain boundary (side + is the interior):
/// prescribed traction S (eq. (4) for one side), and a bonded contact with a
/// given exterior state (absorbing far field: the exterior is the in-situ state).
RiemannTarget boundary_traction_target(const RiemannSide& interior, const Eigen::Vector2d& prescribed_traction);

/// The traction on a straight facet (outward normal n) that stands in for a
/// curved boundary with outward normal c carrying the load S (docs/formulation.md,
/// "Curved wall"): sigma* n, where sigma* is the interior stress sigma with
/// its traction on c replaced by S, d = sigma c - S:
///     sigma* = sigma - d (x) c - c (x) d + (d . c) c (x) c,   so sigma* c = S,
/// and the stress along the true wall (t . sigma t, t perpendicular to c) is
/// the interior's. At a corner of the polygon both facets then take their
/// traction from one stress tensor (a straight facet under S = -p n instead
/// forces sigma = -p I at every corner). Returned as the affine map
/// s* = stress_map (sxx, syy, sxy) + offset; for c = n it is s* = S.
struct CurvedBoundaryTraction {
  Eigen::Matrix<double, 2, 3> stress_map;
  Eigen::Vector2d offset;
};
CurvedBoundaryTraction curved_boundary_traction(const Eigen::Vector2d& n, const Eigen::Vector2d& c,
                                                const Eigen::Vector2d& load);
/// The weight of the curved-boundary target's departure from the facet's own
/// traction: sigma* n - sigma n = -M (sigma c - S) with
///     M = (c . n) I + c n^T - (c . n) c c^T   (M = I for c = n; det M = (c . n)^2),
/// so a stress at rest is stationary at the facet exactly when
/// int w . M (sigma c - S) = 0 for the test functions w (CompatibilityProjection).
Eigen::Matrix2d curved_boundary_weight(const Eigen::Vector2d& n, const Eigen::Vector2d& c);
RiemannTarget boundary_absorbing_target(const RiemannSide& interior, const RiemannSide& exterior);

/// Energy dissipated per unit edge length and time by the facet terms of the
/// discrete scheme for a target (s*, v*±) against traces (s±, v±):
/// (s* - s+).(v*+ - v+) - (s* - s-).(v*- - v-). For targets that satisfy the
/// characteristic relations of both sides it equals Z+|v*+ - v+|^2 + Z-|v*- - v-|^2 >= 0.
double interface_dissipation(const RiemannSide& plus, const RiemannSide& minus, const RiemannTarget& target);

}  // namespace sdgfrac::sdg
