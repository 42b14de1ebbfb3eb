#pragma once
// The interface state of the crack edges of one realisation: the quadrature
// points of every crack edge of a CrackSet (interface_state.hpp), the
// traction their open faces carry, the Riemann targets the tent solve uses on
// their vertical facets, and their update after a tent. Which edges are
// cracks is the CrackSet's (crack_set.hpp); CrackInterface (crack_interface.hpp)
// holds both and makes new cracks in both.
//
// Use from the tent solve (docs/design.md, "Spacetime DG", "Formulation"), for a crack edge of a tent's star:
//  1. at every facet quadrature point (xi, t): targets(edge, xi, t, plus, minus)
//     gives s*, v*± of (5) with the lagged damage and lagged debonded mode
//     (affine in the traces, as sdg::EdgeTargetModel requires);
//  2. after the solve: advance(edge, interval, traces) advances every point
//     over exactly its swept interval with the solved traces at its start and
//     end, and selects each point's debonded mode for the next tent.
// crack_edge_model.hpp wraps this as the sdg::EdgeTargetModel of the kernel.
// Predictor-corrector (sdg/predictor_corrector_solver.hpp, which solves such
// tents twice; docs/predictor-corrector.md):
//  1'. predictor solve with targets() (lagged, DamageView::committed), then predict(edge, ...) stores
//     D_pred per point (nothing committed);
//  2'. corrector solve with targets(..., DamageView::predicted): D = corrector_damage(D_old,
//     D_pred) = (D_old + D_pred)/2 at each point; then correct(edge, ...)
//     advances from the committed state with the corrector's traces (D_t by
//     the trapezoidal rule), commits and drops the prediction.
//
// Threads: the points (and prediction) of an edge live in a fixed slot per
// mesh edge, written only by the tents of that edge, so targets() /
// advance() on one edge never race with the making of a crack or advance()
// on another (concurrent tents have disjoint stars). The sums over all crack
// edges read the CrackSet's guarded list.
#include <functional>
#include <limits>
#include <utility>
#include <vector>

#include "sdgfrac/fracture/crack_set.hpp"
#include "sdgfrac/fracture/interface_state.hpp"
#include "sdgfrac/sdg/edge_target_model.hpp"

namespace sdgfrac::fracture {

class CrackInterface;

class InterfaceState {
 public:
  /// Traces (side +, side -) in the edge's local frame at parameter xi and time t.
  using TraceFunction = std::function<std::pair<RiemannSide, RiemannSide>(double xi, double t)>;
  /// The swept time interval at edge parameter xi.
  using IntervalFunction = std::function<SweptInterval(double xi)>;

  /// The cracks of `cracks` at construction (the perforations) get D = 1 at
  /// time 0, in stick contact (the initial state is the closed in-situ
  /// state). `vertex_strength` is s_bar per vertex (strength.hpp). Throws
  /// InputError for an invalid damage model, std::invalid_argument for sizes.
  InterfaceState(const CrackSet& cracks, const DamageModel& model, const sdg::Loading& loading,
                 std::vector<double> vertex_strength, int points_per_edge = 3);
  InterfaceState(const InterfaceState&) = delete;
  InterfaceState& operator=(const InterfaceState&) = delete;

  const CrackSet& crack_set() const { return *cracks_; }
  const DamageModel& model() const { return model_; }
  const EdgeQuadrature& quadrature() const { return rule_; }
  const std::vector<double>& vertex_strength() const { return strength_; }

  /// The points of a crack edge (std::invalid_argument if not a crack).
  const std::vector<InterfacePoint>& points(int edge) const { return slot(edge).points; }
  /// Time the edge's weighted mean D first reached fully_damaged: the latest
  /// point time of the commit that got it there [s]; +inf until then, 0 for perforations.
  double damaged_at(int edge) const { return slot(edge).damaged_at; }

  /// A start from a quasi-static state at `time` (crack_interface_start.cpp):
  /// every perforation point gets the displacement jump `jump(edge, xi)`
  /// (delta = u- - u+, local frame), the time `time`, zero energies, and the
  /// mode separation where the jump opens (delta_n > 0), stick contact
  /// elsewhere. Call before the run; std::logic_error once a point has moved.
  void start_perforations(double time, const std::function<Eigen::Vector2d(int edge, double xi)>& jump);

  /// S on the open faces at time t, local frame: (-p(t), 0) if
  /// CrackSet::pressurised, else 0.
  Eigen::Vector2d open_traction(int edge, double t) const;

  /// Damage at xi: from the committed points (lagged in a tent solve), or for
  /// DamageView::predicted the corrector's, interpolated from
  /// corrector_damage(D_old, D_pred) at the points (the committed one
  /// without a prediction).
  double damage_at(int edge, double xi, sdg::DamageView view = sdg::DamageView::committed) const;
  /// Lagged debonded mode at xi: that of the nearest point.
  DebondedMode mode_at(int edge, double xi) const;

  /// Riemann targets (5) at (xi, t) of a crack edge with damage_at(edge, xi, view)
  /// and the lagged mode: affine in the traces.
  InterfaceTargets targets(int edge, double xi, double t, const RiemannSide& plus, const RiemannSide& minus,
                           sdg::DamageView view = sdg::DamageView::committed) const;
  /// The affine map of targets(...).macroscopic for sides of impedance z (contact.hpp, closed form).
  sdg::AffineTarget affine_targets(int edge, double xi, double t, const Eigen::Vector2d& z,
                                   sdg::DamageView view = sdg::DamageView::committed) const;
  /// True when every point of the crack has the same D (of the view) and the
  /// same debonded mode: its targets' affine map is then the same all along
  /// the edge (only S(t) varies).
  bool uniform_state(int edge, sdg::DamageView view = sdg::DamageView::committed) const;

  /// A tent solved once: advances the points of crack `edge` over a facet
  /// that sweeps interval(xi) at each point and commits them. Each point's
  /// time must equal the start of its interval (else std::logic_error: the
  /// tent order broke causality along the crack). The targets over the
  /// interval use the point's lagged mode; the next mode is selected from
  /// the end traces. D_t is lagged, or trapezoidal if the model asks for
  /// predictor-corrector (the target rule alone, without the re-solve of
  /// predict / correct).
  void advance(int edge, const IntervalFunction& interval, const TraceFunction& traces);
  /// The same over the facet (V_old, V_new, A) of a tent pitched at V =
  /// `pitched_vertex` from t_bottom to t_top, with tau(A) = far_time (swept_interval()).
  void advance_facet(int edge, int pitched_vertex, double t_bottom, double t_top, double far_time,
                     const TraceFunction& traces);

  // --- Predictor-corrector (see the file comment) ---
  /// After the predictor solve: stores D_pred of every point (advanced over
  /// its interval with the predictor's traces, D_t by the trapezoidal rule);
  /// the committed state is unchanged.
  void predict(int edge, const IntervalFunction& interval, const TraceFunction& traces);
  bool has_prediction(int edge) const { return !slots_.at(static_cast<std::size_t>(edge)).predicted.empty(); }
  /// D_pred per point (empty without a prediction).
  const std::vector<double>& predicted_damage(int edge) const {
    return slots_.at(static_cast<std::size_t>(edge)).predicted;
  }
  /// After the corrector solve: advances the committed points with the
  /// corrector's traces (targets at the corrected damage, D_t trapezoidal),
  /// commits and drops the prediction. std::logic_error without a prediction.
  void correct(int edge, const IntervalFunction& interval, const TraceFunction& traces);

  // --- Quiet-stretch jump (engine/quiet_jump.hpp) ---
  /// The points of every crack edge, on a flat front.
  using PointsSnapshot = std::vector<std::pair<int, std::vector<InterfacePoint>>>;
  PointsSnapshot snapshot() const;
  /// Carries every crack edge from its points in `earlier` (a snapshot on
  /// an earlier flat front) and its current ones, on the flat front `from`, to time t
  /// (extrapolate_point); an edge made since `earlier` only moves to t.
  /// damaged_at is set to t where the mean D reaches fully_damaged.
  /// std::logic_error when a point is not at `from`.
  void jump(const PointsSnapshot& earlier, double from, double t, double work_ratio);

  /// The state of a crack edge carried over from another mesh of the same
  /// edge (crack_transfer.hpp): its points and damaged_at as they were there.
  /// Call on flat fronts only; std::invalid_argument if the edge is not a
  /// crack or the point count differs.
  void restore_edge(int edge, std::vector<InterfacePoint> points, double damaged_at);

  /// Totals over all crack edges: sum over points of weight * length * value [J/m].
  double dissipated_energy() const;
  double fluid_work() const;

 private:
  friend class CrackInterface;  // makes the points of a new crack before adding it to the set
  /// The points of a new crack (D = 0, zero jump) on the front:
  /// time (1 - xi) tau(vertices[0]) + xi tau(vertices[1]).
  void start_edge(int edge, double tau_vertex0, double tau_vertex1);

  struct Slot {
    std::vector<InterfacePoint> points;  ///< empty when not a crack
    double damaged_at = std::numeric_limits<double>::infinity();
    std::vector<double> predicted;  ///< D_pred per point; empty = none
    std::vector<double> corrected;  ///< corrector_damage(D_old, D_pred) per point
  };
  const Slot& slot(int edge) const;  // of a crack edge
  double strength_at(int edge, double xi) const;
  DamageTargetRule default_rule() const;
  InterfaceTargets targets_with_damage(int edge, double xi, double t, const RiemannSide& plus, const RiemannSide& minus,
                                       double damage) const;
  sdg::AffineTarget affine_targets_with_damage(int edge, double xi, double t, const Eigen::Vector2d& z,
                                               double damage) const;
  /// New states of the points over the facet (nothing is changed).
  /// `solve_damage`: the damage per point that the solve's targets used
  /// (default: the committed D), for the jump rates and energies of the
  /// interval; the closed-form update of D still starts from the committed D.
  std::vector<InterfacePoint> advanced_points(int edge, const IntervalFunction& interval, const TraceFunction& traces,
                                              DamageTargetRule rule,
                                              const std::vector<double>* solve_damage = nullptr) const;
  /// Replaces the points of a crack edge (after advanced_points).
  void commit(int edge, std::vector<InterfacePoint> points);
  double total(double InterfacePoint::*value) const;

  const CrackSet* cracks_;
  DamageModel model_;
  sdg::Loading loading_;
  std::vector<double> strength_;
  EdgeQuadrature rule_;
  std::vector<Slot> slots_;  ///< one per mesh edge (written only by the edge's tents)
};

}  // namespace sdgfrac::fracture
