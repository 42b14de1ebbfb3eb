#pragma once
// The crack interfaces of one realisation: which mesh edges are cracks, their
// quadrature-point state (interface_state.hpp), the traction their open faces
// carry, and the Riemann targets the tent solve uses on their vertical facets.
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
//     D_pred per point (advanced_points, nothing committed);
//  2'. corrector solve with targets(..., DamageView::predicted): D = corrector_damage(D_old,
//     D_pred) = (D_old + D_pred)/2 at each point; then correct(edge, ...)
//     advances from the committed state with the corrector's traces (D_t by
//     the trapezoidal rule), commits and drops the prediction.
//
// Threads: per-edge state (and prediction) lives in fixed slots, so target()/advance() on one
// edge never race with add_crack() or advance() on another (concurrent tents
// have disjoint stars); the wellbore-connection flags that add_crack may
// change on other edges are atomics; the list of crack edges is guarded by a
// mutex (add_crack from concurrent tents is safe).
#include <cstdint>
#include <functional>
#include <limits>
#include <mutex>
#include <utility>
#include <vector>

#include "sdgfrac/fracture/crack_network.hpp"
#include "sdgfrac/fracture/interface_state.hpp"
#include "sdgfrac/sdg/edge_target_model.hpp"

namespace sdgfrac::fracture {

/// One crack edge and its points.
struct CrackEdge {
  int edge = -1;
  bool perforation = false;  ///< pre-existing, fully debonded, pressurised
  double created = 0;        ///< time the crack was made [s]
  /// Time its weighted mean D first reached fully_damaged: the latest point
  /// time of the commit that got it there [s]; +inf until then, 0 for perforations.
  double damaged_at = std::numeric_limits<double>::infinity();
  std::vector<InterfacePoint> points;
};

class CrackInterface {
 public:
  /// Traces (side +, side -) in the edge's local frame at parameter xi and time t.
  using TraceFunction = std::function<std::pair<RiemannSide, RiemannSide>(double xi, double t)>;
  /// The swept time interval at edge parameter xi.
  using IntervalFunction = std::function<SweptInterval(double xi)>;

  /// Perforation edges of the mesh become cracks with D = 1 at time 0, in
  /// stick contact (the initial state is the closed in-situ state).
  /// `vertex_strength` is s_bar per vertex (strength.hpp). Throws InputError
  /// for an invalid damage model, std::invalid_argument for sizes.
  CrackInterface(const mesh::Mesh& mesh, const DamageModel& model, const sdg::Loading& loading,
                 std::vector<double> vertex_strength, int points_per_edge = 3);
  CrackInterface(const CrackInterface&) = delete;
  CrackInterface& operator=(const CrackInterface&) = delete;

  const mesh::Mesh& mesh() const { return *mesh_; }
  const DamageModel& model() const { return model_; }
  const EdgeQuadrature& quadrature() const { return rule_; }
  const std::vector<double>& vertex_strength() const { return strength_; }
  /// Crack edges by mesh edge index (deterministic whatever the thread count).
  std::vector<int> crack_edges() const;
  std::size_t crack_count() const;
  /// Flag per mesh edge (for best_aligned_edge's exclusion).
  std::vector<bool> cracked_edges() const;
  bool is_crack(int edge) const { return slots_.at(static_cast<std::size_t>(edge)).edge >= 0; }
  const CrackEdge& crack(int edge) const;

  /// Makes an interior edge a new crack (D = 0, zero jump). Its points start
  /// at the front times: (1 - xi) tau(vertices[0]) + xi tau(vertices[1]).
  /// Throws std::invalid_argument if the edge is not interior or already a crack.
  void add_crack(int edge, double tau_vertex0, double tau_vertex1);

  /// A start from a quasi-static state at `time` (crack_interface_start.cpp):
  /// every perforation point gets the displacement jump `jump(edge, xi)`
  /// (delta = u- - u+, local frame), the time `time`, zero energies, and the
  /// mode separation where the jump opens (delta_n > 0), stick contact
  /// elsewhere. Call before the run; std::logic_error once a point has moved.
  void start_perforations(double time, const std::function<Eigen::Vector2d(int edge, double xi)>& jump);
  /// s_bar along an edge: linear between its two vertex strengths.
  double strength_at(int edge, double xi) const;

  /// True when the open faces of this crack carry the wellbore pressure: a
  /// perforation, or with Loading::pressure_in_new_cracks a crack connected
  /// to the wellbore through crack edges.
  bool pressurised(int edge) const;

  /// S on the open faces at time t, local frame: (-p(t), 0) if pressurised, else 0.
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
  /// True when every point of the crack has the same D (of the view) and the
  /// same debonded mode: its targets' affine map is then the same all along
  /// the edge (only S(t) varies).
  bool uniform_state(int edge, sdg::DamageView view = sdg::DamageView::committed) const;
  /// The affine map of targets(...).macroscopic for sides of impedance z (contact.hpp, closed form).
  sdg::AffineTarget affine_targets(int edge, double xi, double t, const Eigen::Vector2d& z,
                                   sdg::DamageView view = sdg::DamageView::committed) const;
  /// The same with a given damage (as targets_with_damage).
  sdg::AffineTarget affine_targets_with_damage(int edge, double xi, double t, const Eigen::Vector2d& z,
                                               double damage) const;
  /// The same with a given damage (predictor-corrector re-solve).
  InterfaceTargets targets_with_damage(int edge, double xi, double t, const RiemannSide& plus, const RiemannSide& minus,
                                       double damage) const;

  /// New states of the points of crack `edge` over a facet that sweeps
  /// interval(xi) at each point. Each point's time must equal the start of
  /// its interval (else std::logic_error: the tent order broke causality
  /// along the crack). The targets over the interval use the point's lagged
  /// mode; the next mode is selected from the end traces. Nothing is changed.
  std::vector<InterfacePoint> advanced_points(int edge, const IntervalFunction& interval, const TraceFunction& traces,
                                              DamageTargetRule rule,
                                              const std::vector<double>* solve_damage = nullptr) const;
  /// `solve_damage`: the damage per point that the solve's targets used
  /// (default: the committed D), for the jump rates and energies of the
  /// interval; the closed-form update of D still starts from the committed D.
  /// The facet (V_old, V_new, A) of a tent pitched at V = `pitched_vertex`
  /// from t_bottom to t_top, with tau(A) = far_time (swept_interval()).
  std::vector<InterfacePoint> advanced_points(int edge, int pitched_vertex, double t_bottom, double t_top,
                                              double far_time, const TraceFunction& traces,
                                              DamageTargetRule rule) const;
  /// Replaces the points of a crack edge (after advanced_points).
  void commit(int edge, std::vector<InterfacePoint> points);
  /// advanced_points + commit, for a tent solved once: rule lagged, or
  /// trapezoidal if the model asks for predictor-corrector (the target rule
  /// alone, without the re-solve of predict / correct).
  void advance(int edge, const IntervalFunction& interval, const TraceFunction& traces);
  void advance_facet(int edge, int pitched_vertex, double t_bottom, double t_top, double far_time,
                     const TraceFunction& traces);

  // --- Predictor-corrector (see the file comment) ---
  /// After the predictor solve: stores D_pred of every point (advanced over
  /// its interval with the predictor's traces, D_t by the trapezoidal rule);
  /// the committed state is unchanged.
  void predict(int edge, const IntervalFunction& interval, const TraceFunction& traces);
  bool has_prediction(int edge) const { return !predictions_.at(static_cast<std::size_t>(edge)).predicted.empty(); }
  /// D_pred per point (empty without a prediction).
  const std::vector<double>& predicted_damage(int edge) const {
    return predictions_.at(static_cast<std::size_t>(edge)).predicted;
  }
  /// After the corrector solve: advances the committed points with the
  /// corrector's traces (targets at the corrected damage, D_t trapezoidal),
  /// commits and drops the prediction. std::logic_error without a prediction.
  void correct(int edge, const IntervalFunction& interval, const TraceFunction& traces);

  /// Totals over all crack edges: sum over points of weight * length * value [J/m].
  double dissipated_energy() const;
  double fluid_work() const;

  /// The crack network for the result (docs/design.md, "Metrics"): edges, mean D, mean normal
  /// jump, perforation index of perforation edges (-1 otherwise; crack_metrics.hpp's
  /// assign_perforations fills the rest).
  CrackNetwork network() const;

 private:
  DamageTargetRule default_rule() const;
  std::vector<int> edges_in_mesh_order_unlocked() const;
  void update_connectivity();  // with mutex_ held
  std::vector<bool> cracked_edges_unlocked() const;
  const mesh::Mesh* mesh_;
  DamageModel model_;
  sdg::Loading loading_;
  std::vector<double> strength_;
  EdgeQuadrature rule_;
  std::vector<CrackEdge> slots_;  ///< one per mesh edge; edge = -1 when not a crack
  struct Prediction {
    std::vector<double> predicted;  ///< D_pred per point; empty = none
    std::vector<double> corrected;  ///< corrector_damage(D_old, D_pred) per point
  };
  std::vector<Prediction> predictions_;  ///< one per mesh edge (written only by the edge's tents)
  std::vector<int> order_;               ///< crack edges in creation order (guarded by mutex_)
  mutable std::mutex mutex_;             ///< serialises add_crack and the readers of order_
  std::vector<std::uint8_t> connected_;  ///< per mesh edge, accessed through std::atomic_ref
};

}  // namespace sdgfrac::fracture
