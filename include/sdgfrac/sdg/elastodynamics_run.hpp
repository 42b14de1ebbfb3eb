#pragma once
// One elastodynamic simulation on a space mesh (docs/design.md, "Spacetime DG"): owns the material,
// boundary conditions, the front solution store and the tent solver, drives
// the causal front with advance_front(), and measures on flat fronts:
// evaluation, energy, boundary work, L2 / energy-norm errors against exact
// solutions, snapshots.
//
//   ElastodynamicsRun run(setup);          // initial field on the flat front t = 0
//   run.run(end_time, {t1, t2}, &observer); // observer.flat_front(run, t) at t1, t2, end_time
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "sdgfrac/mesh/mesh.hpp"
#include "sdgfrac/sdg/boundary_conditions.hpp"
#include "sdgfrac/sdg/compatibility_projection.hpp"
#include "sdgfrac/sdg/edge_target_model.hpp"
#include "sdgfrac/sdg/front_solution.hpp"
#include "sdgfrac/sdg/tent_scheduler.hpp"
#include "sdgfrac/sdg/tent_solver.hpp"

namespace sdgfrac::sdg {

struct RunSetup {
  const mesh::Mesh* mesh = nullptr;
  Material material;
  int order = 1;        ///< p
  double safety = 0.9;  ///< causality safety factor
  int threads = 1;
  BoundaryConditions boundary;
  std::function<State(const mesh::Point&)> initial;  ///< q at t = start_time (empty: at rest, stress-free)
  double start_time = 0.0;                           ///< the flat front the run starts from [s] (a quasi-static start)
  /// The front at start_time as FrontSolution::data() holds it (a run
  /// continued after a quiet-stretch jump); when not empty it takes the
  /// place of `initial`.
  std::vector<double> initial_coefficients;
  /// Optional: supplies the targets of some interior edges and is told what
  /// each tent did to them (EdgeTargetModel).
  EdgeTargetModel* edge_model = nullptr;
  /// Solve each tent with an overridden edge twice, predictor then corrector
  /// (predictor_corrector_solver.hpp). Needs an edge_model that can_predict()
  /// (else std::invalid_argument); without an edge model there is nothing to
  /// correct and it has no effect.
  bool predictor_corrector = false;
  /// Keep the energy audit of the scheme (EdgeLedger::start_audit; costs a
  /// pass over every solved tent's faces).
  bool energy_audit = false;
  bool progress_line = false;        ///< a progress line on stderr (simulated time, tents/s)
  std::function<bool()> keep_going;  ///< optional: false stops the run
  /// Optional: called on every flat front after the observer; true ends the
  /// run there, as a finished run (stop rules), not a stopped one.
  std::function<bool(double t)> stop_at_flat;
  /// Optional: called after each tent is solved, with the front holding the
  /// tent's new top (crack nucleation at the pitched vertex). Runs on the
  /// scheduler's threads; may only touch state of the tent's star (edges of V).
  std::function<void(const Tent&, const FrontSolution&)> after_tent;
  /// > 0: on flat fronts at every multiple of this time [s], remove the
  /// self-equilibrated part of the stress that no compatible field has
  /// (compatibility_projection.hpp; docs/formulation.md, "Compatibility
  /// projection"). 0: never.
  double compatibility_interval = 0.0;
};

struct FrontEnergy {
  double kinetic = 0, strain = 0;  ///< [J/m]
  double total() const { return kinetic + strain; }
};

struct EnergyRecord {
  double time = 0;
  double kinetic = 0, strain = 0;  ///< on the flat front [J/m]
  double boundary_work = 0;        ///< input work through the boundary since t = 0 [J/m]
  double projected = 0;            ///< strain energy the compatibility projection removed since t = 0 [J/m]
};

class ElastodynamicsRun;

class FlatFrontObserver {
 public:
  virtual ~FlatFrontObserver() = default;
  virtual void flat_front(const ElastodynamicsRun& run, double t) = 0;
};

class ElastodynamicsRun {
 public:
  explicit ElastodynamicsRun(RunSetup setup);

  /// Advances from the flat front t = start_time to end_time, stopping flat
  /// at each of flat_times (ascending, in (start_time, end_time)); energy
  /// history at each flat front. Call once. RunSetup::stop_at_flat may end
  /// it earlier on a flat front (final_time()).
  PitchStatistics run(double end_time, const std::vector<double>& flat_times = {},
                      FlatFrontObserver* observer = nullptr);

  const mesh::Mesh& mesh() const { return mesh_; }
  const ElasticMedium& medium() const { return medium_; }
  const FrontSolution& front() const { return front_; }
  int order() const { return setup_.order; }
  bool stopped() const { return stopped_; }
  /// The flat front the run ended on: end_time, or where stop_at_flat ended it.
  double final_time() const { return final_time_; }
  bool ended_by_stop_rule() const { return ended_by_rule_; }

  /// The state at a point of triangle t on the current (flat) front.
  State evaluate(int t, const Eigen::Vector3d& barycentric) const { return front_.evaluate(t, barycentric); }
  /// Cell average of each triangle on the current flat front (5 per triangle).
  std::vector<State> cell_averages() const;
  /// Kinetic and strain energy on the current flat front (triangle by triangle, summed in order).
  FrontEnergy energy() const;
  /// Work done on the body through the domain boundary so far (edge by edge, summed in order).
  double boundary_work() const { return ledger_.total_boundary_work(); }
  /// With RunSetup::energy_audit: numerical dissipation (inflow jumps + facet
  /// targets) and the work the crack interfaces took from the bulk, so far
  /// [J/m]; NaN without the audit.
  double numerical_dissipation() const;
  double interface_work() const;
  /// The per-edge / per-triangle tallies (boundary work; the audit's when kept).
  const EdgeLedger& ledger() const { return ledger_; }
  /// Strain energy removed by the compatibility projection so far [J/m] (0 without it).
  double projected_energy() const { return projected_energy_; }
  /// Compatibility projections applied so far, and how many of them had to refactorise.
  int projection_count() const { return projection_count_; }
  int projection_factorisations() const { return projection_factorisations_; }
  /// Applies the compatibility projection to the current (flat) front now.
  void project_compatible();
  /// Energy norm of q - exact(., t) on the current flat front:
  /// sqrt(int (e_sigma : S e_sigma + rho |e_v|^2) dx).
  double energy_norm_error(const std::function<State(const mesh::Point&, double)>& exact, double t) const;
  /// Same norm of a field (for relative errors).
  double energy_norm(const std::function<State(const mesh::Point&, double)>& field, double t) const;
  const std::vector<EnergyRecord>& energy_history() const { return history_; }

 private:
  RunSetup setup_;
  const mesh::Mesh& mesh_;
  ElasticMedium medium_;
  FrontSolution front_;
  EdgeLedger ledger_;
  std::unique_ptr<TentSolver> solver_;
  std::vector<EnergyRecord> history_;
  std::unique_ptr<CompatibilityProjection> projection_;
  double projected_energy_ = 0.0;
  int projection_count_ = 0, projection_factorisations_ = 0;
  bool ran_ = false, stopped_ = false, ended_by_rule_ = false;
  double final_time_ = 0.0;
};

}  // namespace sdgfrac::sdg
