#pragma once
// The hook through which interface physics (damage (5)-(11), contact,
// pressurised cracks: the fracture layer) supplies the Riemann targets of
// chosen edges without touching the tent kernel.
//
// Orientation: an edge's normal n points from its side + (mesh
// Edge::triangles[0], left of vertices[0] -> vertices[1]) to its side -
// (triangles[1]); RiemannSide/RiemannTarget components are in the local frame
// (n, tangent), tangent = n rotated by +90 degrees; s (0..1) runs from
// vertices[0] to vertices[1].
//
// Contract of target(): during one tent solve it must be an AFFINE function
// of the traces (plus, minus) for fixed `at` (state it depends on, such as D
// or the contact mode, is read from the model's own storage and held fixed:
// lagged), because the kernel solves all tetrahedra of the tent together
// with its affine map, affine_target(). Bonded, separation, stick and the
// mixtures (5) with a fixed D are affine. The default affine_target()
// identifies the map by probing target() at zero traces and 8 unit probes; a
// model that knows its map in closed form overrides it (9 times cheaper).
//
// Threading: target() and advance() may run concurrently for different
// tents; concurrent tents never share an edge (their stars are disjoint), so
// per-edge state needs no lock.
#include <functional>

#include "sdgfrac/mesh/mesh.hpp"
#include "sdgfrac/sdg/affine_target.hpp"
#include "sdgfrac/sdg/riemann.hpp"
#include "sdgfrac/sdg/tent.hpp"

namespace sdgfrac::sdg {

/// A point of an edge in spacetime, where a target is wanted.
struct EdgePoint {
  int edge = -1;
  double s = 0;   ///< along the edge, 0 at vertices[0], 1 at vertices[1]
  mesh::Point x;  ///< position
  double t = 0;   ///< time
};

/// What one tent did to one overridden edge (docs/design.md, "Formulation" "damage along an
/// edge"): the vertical facet (V_old, V_new, A) sweeps, at edge parameter s,
/// the time interval [t_old(s), t_new(s)] (length zero at A's end), and the
/// solved traces and targets are known everywhere on it.
struct EdgeSweep {
  int edge = -1;
  const Tent* tent = nullptr;
  /// Swept interval at parameter s (0 at vertices[0]).
  double t_old(double s) const { return lower_at_0 + s * (lower_at_1 - lower_at_0); }
  double t_new(double s) const { return upper_at_0 + s * (upper_at_1 - upper_at_0); }
  double lower_at_0 = 0, lower_at_1 = 0, upper_at_0 = 0, upper_at_1 = 0;
  /// The tent's solution traces of both sides at (s, t) in the facet
  /// (t in [t_old(s), t_new(s)]), local frame, impedances filled.
  std::function<void(double s, double t, RiemannSide& plus, RiemannSide& minus)> traces;
};

/// The interface state a target reads: the committed one (a tent solved
/// once, and the predictor pass) or the one predicted for the middle of the
/// tent (the corrector pass; predictor_corrector_solver.hpp).
enum class DamageView { committed, predicted };

/// What the kernel tells the model after a tent is solved, per overridden
/// edge of its star: advance (commit; a tent solved once), predict (the
/// predictor pass: store a prediction, commit nothing) or correct (the
/// corrector pass: commit, drop the prediction).
enum class SweepReport { advance, predict, correct };

class EdgeTargetModel {
 public:
  virtual ~EdgeTargetModel() = default;
  /// True when this model supplies the targets of `edge` (interior edges
  /// only); otherwise the kernel's default applies (bonded, or the
  /// perforation / boundary choice of BoundaryConditions).
  virtual bool overrides(int edge) const = 0;
  /// Targets at a point of an overridden edge from the state `view`; affine in (plus, minus), see above.
  virtual RiemannTarget target(const EdgePoint& at, const RiemannSide& plus, const RiemannSide& minus,
                               DamageView view) const = 0;
  /// The affine map of target() at `at` for sides of the given impedance (local frame).
  virtual AffineTarget affine_target(const EdgePoint& at, const Eigen::Vector2d& impedance, DamageView view) const {
    return probe_affine(
        [&](const RiemannSide& plus, const RiemannSide& minus) { return target(at, plus, minus, view); }, impedance);
  }
  /// True when the jacobian of affine_target() is the same at every point of
  /// `edge` for the coming solve (only the offset may vary along it): the
  /// kernel then treats the edge like a default one, with one map per facet.
  virtual bool uniform_jacobian(int edge, DamageView view) const { return false; }
  /// After a tent solved once: commit what it did to the edge.
  virtual void advance(const EdgeSweep& sweep) {}

  // --- Predictor-corrector (predictor_corrector_solver.hpp) ---
  /// True when the model implements predict() and correct() and the predicted view.
  virtual bool can_predict() const { return false; }
  /// After the predictor solve: store what the corrector needs (per edge),
  /// change nothing the committed view reads. Default: std::logic_error.
  virtual void predict(const EdgeSweep& sweep);
  /// After the corrector solve: commit the new state over the sweep and drop
  /// the prediction. Default: std::logic_error.
  virtual void correct(const EdgeSweep& sweep);
  /// The call of `report` (advance, predict or correct).
  void report(SweepReport report, const EdgeSweep& sweep);
};

}  // namespace sdgfrac::sdg
