#pragma once
// The spacetime DG solve of one tent (docs/design.md, "Spacetime DG", "Formulation"; docs/formulation.md):
// all tetrahedra of the tent together, inflow from the front solution store,
// Riemann targets on the vertical facets, new traces written back to the
// store. A pure function of (tent, inflow traces, boundary data): tents
// solved in any order consistent with the dependency graph give bit-identical
// results, on any number of threads.
#include <cstdint>
#include <memory>
#include <vector>

#include "sdgfrac/mesh/mesh.hpp"
#include "sdgfrac/sdg/boundary_conditions.hpp"
#include "sdgfrac/sdg/edge_target_model.hpp"
#include "sdgfrac/sdg/elastic_state.hpp"
#include "sdgfrac/sdg/front_solution.hpp"
#include "sdgfrac/sdg/tent.hpp"

namespace sdgfrac::sdg {

struct TentSolverSetup {
  const mesh::Mesh* mesh = nullptr;
  ElasticMedium medium;
  const BoundaryConditions* boundary = nullptr;
  EdgeTargetModel* edge_model = nullptr;           ///< optional: overrides targets of some interior edges
  DamageView damage_view = DamageView::committed;  ///< the state edge_model's targets read
  SweepReport report = SweepReport::advance;       ///< what edge_model is told after each solve
  bool dense_reference = false;  ///< solve the assembled tent matrix densely (slow; to test the fast solve)
};

/// Per-edge energy bookkeeping, written only by tents of the edge's two
/// vertices (never concurrent), summed in edge order: deterministic.
struct EdgeLedger {
  std::vector<double> boundary_work;  ///< int s*.v* over the edge's boundary facets [J/m]
  explicit EdgeLedger(std::size_t edges = 0) : boundary_work(edges, 0.0) {}
  double total_boundary_work() const;

  // --- Energy audit (optional, start_audit): the discrete energy identity of
  // the scheme (docs/formulation.md, "Energy audit"): per tent,
  //   E_top = E_bottom - D_inflow - sum_facets (D_facet + s*.w) + boundary work,
  // so over a run  W_boundary = Delta E + D_numerical + W_interface.
  /// Turns the audit on (sizes the tallies; cleared).
  void start_audit(std::size_t edges, std::size_t triangles);
  bool audit() const { return !inflow_dissipation.empty(); }
  /// Upwind dissipation of the jumps across the inflow faces (the old front), per triangle [J/m].
  std::vector<double> inflow_dissipation;
  /// Dissipation of the Riemann targets against the traces on the vertical
  /// facets (riemann.hpp's interface_dissipation; one-sided on the boundary), per edge [J/m].
  std::vector<double> facet_dissipation;
  /// int s*.w over the vertical facets of interior edges, w = v*- - v*+: the
  /// work the interfaces take from the bulk (zero on bonded edges), per edge [J/m].
  std::vector<double> interface_work;
  double total_numerical_dissipation() const;  ///< inflow + facet dissipation
  double total_interface_work() const;
};

class TentSolver {
 public:
  virtual ~TentSolver() = default;
  virtual int order() const = 0;
  /// Solves `tent`: reads the traces of its star triangles from `front`,
  /// writes the new ones, and adds boundary work to `ledger` (may be null).
  /// Thread-safe for tents with disjoint stars.
  virtual void solve(const Tent& tent, FrontSolution& front, EdgeLedger* ledger) const = 0;
};

/// Throws InputError unless 1 <= order <= 3.
std::unique_ptr<TentSolver> make_tent_solver(int order, const TentSolverSetup& setup);

}  // namespace sdgfrac::sdg
