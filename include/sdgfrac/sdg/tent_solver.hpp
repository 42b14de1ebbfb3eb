#pragma once
// The spacetime DG solve of one tent (DESIGN §3, §8; docs/formulation.md):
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
  const EdgeTargetModel* edge_model = nullptr;  ///< optional: overrides targets of some interior edges
  EdgeTargetModel* edge_model_advance = nullptr;  ///< optional: receives advance() (usually the same object)
  bool dense_reference = false;  ///< solve the assembled tent matrix densely (slow; to test the fast solve)
};

/// Per-edge energy bookkeeping, written only by tents of the edge's two
/// vertices (never concurrent), summed in edge order: deterministic.
struct EdgeLedger {
  std::vector<double> boundary_work;  ///< int s*.v* over the edge's boundary facets [J/m]
  explicit EdgeLedger(std::size_t edges = 0) : boundary_work(edges, 0.0) {}
  double total_boundary_work() const;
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
