#pragma once
// State of crack interfaces on mesh edges and its update over the vertical
// facets of tents (docs/design.md, "Formulation"). Each crack edge carries fixed Gauss-Legendre
// points along it; each point holds the damage D, the displacement jump
// delta = u- - u+ (local frame), the time up to which it has been advanced and
// the energies of energy.hpp.
// Vectors of an edge are in its local frame (sdg/edge_frame.hpp): component
// 0 along the normal n from side + to side -, component 1 along the tangent
// vertices[0] -> vertices[1]; xi runs from 0 at vertices[0] to 1 at vertices[1].
#include <Eigen/Core>
#include <vector>

#include "sdgfrac/fracture/contact.hpp"
#include "sdgfrac/fracture/energy.hpp"
#include "sdgfrac/fracture/fracture_model.hpp"
#include "sdgfrac/mesh/mesh.hpp"
#include "sdgfrac/sdg/edge_frame.hpp"
#include "sdgfrac/sdg/material.hpp"

namespace sdgfrac::fracture {

/// Gauss-Legendre rule on [0, 1].
struct EdgeQuadrature {
  std::vector<double> points;   ///< xi_q
  std::vector<double> weights;  ///< sum to 1
};

/// n-point Gauss-Legendre rule on [0, 1], n = 1..5 (exact for degree 2n - 1).
EdgeQuadrature gauss_legendre(int n);

/// Local frame of a mesh edge (the sdg layer's, shared with the tent kernel).
using sdg::edge_frame;
using sdg::EdgeFrame;

/// State at one quadrature point of a crack edge.
/// Mean D from which a crack edge counts as fully damaged (crack graph,
/// fracture length, CrackNetwork::damaged_at).
inline constexpr double fully_damaged = 0.99;

struct InterfacePoint {
  double damage = 0;                               ///< D
  Eigen::Vector2d jump = Eigen::Vector2d::Zero();  ///< delta = u- - u+, local frame [m]
  double time = 0;                                 ///< advanced up to this time [s]
  double dissipated = 0;                           ///< integral of (s* - S) . w dt [J/m^2]
  double fluid_work = 0;                           ///< integral of -S . w dt [J/m^2]
  /// Debonded mode held (lagged) over the next tent: selected from the traces
  /// at the end of the last interval (the tent kernel needs targets affine in
  /// the traces, so the nonlinear mode choice cannot be made inside a solve).
  DebondedMode mode;
};

/// How the target damage D_t is held over an interval in the closed-form update.
enum class DamageTargetRule {
  lagged,       ///< D_t from the start of the interval (explicit)
  trapezoidal,  ///< mean of D_t at the start and at the end (with the end jump): the corrector
};

/// Advances one point over [p.time, t_end] given the targets at the start
/// and at the end of the interval (both from the tent solve): the jump by
/// the trapezoidal rule on w = v*- - v*+, the damage by the closed form of (6)
/// with D_t by `rule`, the energies by the trapezoidal rule. A point with
/// D = 1 (perforation) stays at 1. The mode is left as it was (the caller
/// selects the next one from the end traces). Pure function.
InterfacePoint advance_point(const InterfacePoint& p, const InterfaceTargets& start, const InterfaceTargets& end,
                             double t_end, const DamageModel& model, double strength, DamageTargetRule rule);

/// A point carried over a quiet stretch (the quiet-stretch jump,
/// engine/quiet_jump.hpp): from its state `a` at a.time and `b` at b.time
/// to time t >= b.time at the rates between them. D, the jump delta and the
/// dissipation go on linearly in time, D kept in [D_b, 1] (damage never
/// heals); the fluid work grows by `work_ratio` times its increment from a
/// to b (the work of a pressure that rises with the ramp,
/// quiet_jump.hpp). The mode stays that of b. Pure function.
InterfacePoint extrapolate_point(const InterfacePoint& a, const InterfacePoint& b, double t, double work_ratio);

/// Damage to use in the re-solve of a predictor-corrector step: the midpoint
/// of the damage before and after the predictor, (D_old + D_pred)/2.
double corrector_damage(double before, double predicted);

/// Time interval swept at edge parameter s (0 at the pitched vertex V, 1 at
/// the far end A) by the vertical facet (V_old, V_new, A) of a tent:
/// [(1-s) t_bottom + s tau_A, (1-s) t_top + s tau_A], of length (1-s)(t_top - t_bottom).
struct SweptInterval {
  double start, end;
};
SweptInterval swept_interval(double s, double t_bottom, double t_top, double far_time);

/// Damage interpolated at xi from the values at the quadrature points
/// (Lagrange polynomial through them, exact for profiles of degree < n,
/// limited to [0, 1] where a steep profile makes the polynomial overshoot).
double interpolate_damage(const EdgeQuadrature& rule, const std::vector<InterfacePoint>& points, double xi);
/// The same from damage values at the quadrature points.
double interpolate_damage(const EdgeQuadrature& rule, const std::vector<double>& damage, double xi);

}  // namespace sdgfrac::fracture
