#pragma once
// The crack interfaces of one realisation: which mesh edges are cracks, their
// quadrature-point state (interface_state.hpp), the traction their open faces
// carry, and the Riemann targets the tent solve uses on their vertical facets.
//
// Use from the tent solve (DESIGN §3, §8), for a tent pitched at V from
// t_bottom to t_top and a crack edge VA of its star with tau(A) = far_time:
//  1. at every facet quadrature point (xi, t): targets(edge, xi, t, plus, minus)
//     gives s*, v*± of (5) with the lagged damage;
//  2. after the solve: advance_facet(edge, V, t_bottom, t_top, far_time, traces)
//     advances every point over exactly its swept interval, with the traces
//     of the solved tent at the start and end of that interval.
// Predictor-corrector (DamageModel::predictor_corrector): after 2 with
// `advanced_points` instead of advance_facet, re-solve the tent with
// targets_with_damage(..., corrector_damage(D_old, D_pred)) and advance from
// the old state with the traces of the re-solve (rule trapezoidal), then commit.
#include <functional>
#include <utility>
#include <vector>

#include "sdgfrac/engine/realisation.hpp"
#include "sdgfrac/fracture/interface_state.hpp"

namespace sdgfrac::fracture {

/// One crack edge and its points.
struct CrackEdge {
  int edge = -1;
  bool perforation = false;  ///< pre-existing, fully debonded, pressurised
  double created = 0;        ///< time the crack was made [s]
  std::vector<InterfacePoint> points;
};

class CrackInterface {
 public:
  /// Traces (side +, side -) in the edge's local frame at parameter xi and time t.
  using TraceFunction = std::function<std::pair<RiemannSide, RiemannSide>(double xi, double t)>;

  /// Perforation edges of the mesh become cracks with D = 1 at time 0.
  /// `vertex_strength` is s_bar per vertex (strength.hpp). Throws InputError
  /// for an invalid damage model, std::invalid_argument for sizes.
  CrackInterface(const mesh::Mesh& mesh, const DamageModel& model, const Loading& loading,
                 std::vector<double> vertex_strength, int points_per_edge = 3);

  const mesh::Mesh& mesh() const { return *mesh_; }
  const DamageModel& model() const { return model_; }
  const EdgeQuadrature& quadrature() const { return rule_; }
  const std::vector<CrackEdge>& cracks() const { return cracks_; }
  const std::vector<bool>& cracked_edges() const { return is_crack_; }  ///< per mesh edge
  bool is_crack(int edge) const { return is_crack_.at(static_cast<std::size_t>(edge)); }
  const CrackEdge& crack(int edge) const;

  /// Makes an interior edge a new crack (D = 0, zero jump). Its points start
  /// at the front times: (1 - xi) tau(vertices[0]) + xi tau(vertices[1]).
  /// Throws std::invalid_argument if the edge is not interior or already a crack.
  void add_crack(int edge, double tau_vertex0, double tau_vertex1);

  /// s_bar along an edge: linear between its two vertex strengths.
  double strength_at(int edge, double xi) const;

  /// True when the open faces of this crack carry the wellbore pressure: a
  /// perforation, or with Loading::pressure_in_new_cracks a crack connected to the wellbore.
  bool pressurised(int edge) const;

  /// S on the open faces at time t, local frame: (-p(t), 0) if pressurised, else 0.
  Eigen::Vector2d open_traction(int edge, double t) const;

  /// Damage at xi from the committed points (lagged in a tent solve).
  double damage_at(int edge, double xi) const;

  /// Riemann targets (5) at (xi, t) of a crack edge with the committed damage.
  InterfaceTargets targets(int edge, double xi, double t, const RiemannSide& plus, const RiemannSide& minus) const;
  /// The same with a given damage (predictor-corrector re-solve).
  InterfaceTargets targets_with_damage(int edge, double t, const RiemannSide& plus, const RiemannSide& minus,
                                       double damage) const;

  /// New states of the points of crack `edge` over the facet (V_old, V_new, A)
  /// of a tent pitched at `pitched_vertex` (one end of the edge). Each point's
  /// time must equal the start of its swept interval (else std::logic_error:
  /// the tent order broke causality along the crack). Nothing is changed.
  std::vector<InterfacePoint> advanced_points(int edge, int pitched_vertex, double t_bottom, double t_top,
                                              double far_time, const TraceFunction& traces,
                                              DamageTargetRule rule) const;
  /// Replaces the points of a crack edge (after advanced_points).
  void commit(int edge, std::vector<InterfacePoint> points);
  /// advanced_points + commit, with the rule lagged (trapezoidal if the model asks for predictor-corrector).
  void advance_facet(int edge, int pitched_vertex, double t_bottom, double t_top, double far_time,
                     const TraceFunction& traces);

  /// Totals over all crack edges: sum over points of weight * length * value [J/m].
  double dissipated_energy() const;
  double fluid_work() const;

  /// The crack network for the result (DESIGN §6): edges, mean D, mean normal jump;
  /// `perforation` is filled by crack_metrics.hpp's assign_perforations.
  CrackNetwork network() const;

 private:
  void update_connectivity();
  const mesh::Mesh* mesh_;
  DamageModel model_;
  Loading loading_;
  std::vector<double> strength_;
  EdgeQuadrature rule_;
  std::vector<CrackEdge> cracks_;
  std::vector<int> crack_of_edge_;  ///< index into cracks_ per mesh edge, -1 if none
  std::vector<bool> is_crack_, connected_;
};

}  // namespace sdgfrac::fracture
