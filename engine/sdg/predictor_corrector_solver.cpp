// Predictor-corrector tent solve (see predictor_corrector_solver.hpp).
#include "sdgfrac/sdg/predictor_corrector_solver.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace sdgfrac::sdg {

namespace {

class PredictorCorrectorSolver final : public TentSolver {
 public:
  PredictorCorrectorSolver(int order, const TentSolverSetup& setup) : mesh_(*setup.mesh), model_(*setup.edge_model) {
    TentSolverSetup first = setup, second = setup;
    first.damage_view = DamageView::committed;
    first.report = SweepReport::predict;
    second.damage_view = DamageView::predicted;
    second.report = SweepReport::correct;
    predictor_ = make_tent_solver(order, first);
    corrector_ = make_tent_solver(order, second);
  }

  int order() const override { return corrector_->order(); }

  void solve(const Tent& tent, FrontSolution& front, EdgeLedger* ledger) const override {
    if (!has_overridden_edge(tent)) {
      // Nothing is lagged in this tent: one solve. The corrector kernel
      // treats every edge of this star by the kernel's defaults.
      corrector_->solve(tent, front, ledger);
      return;
    }
    // (i) The kernel overwrites exactly the star's front triangles.
    const std::size_t block = 5 * static_cast<std::size_t>(front.face_size());
    thread_local std::vector<double> saved;
    saved.resize(tent.triangles.size() * block);
    for (std::size_t k = 0; k < tent.triangles.size(); ++k) {
      const double* c = front.coefficients(tent.triangles[k]);
      std::copy(c, c + block, saved.begin() + static_cast<std::ptrdiff_t>(k * block));
    }
    // (ii) Predictor: lagged targets, no energy bookkeeping, predictions only.
    predictor_->solve(tent, front, nullptr);
    // (iii) Back to the inflow data.
    for (std::size_t k = 0; k < tent.triangles.size(); ++k)
      std::copy(saved.begin() + static_cast<std::ptrdiff_t>(k * block),
                saved.begin() + static_cast<std::ptrdiff_t>((k + 1) * block), front.coefficients(tent.triangles[k]));
    // (iv) Corrector: mid-tent targets, ledger, commit.
    corrector_->solve(tent, front, ledger);
  }

 private:
  bool has_overridden_edge(const Tent& tent) const {
    for (int e : tent.edges)
      if (mesh_.edges[static_cast<std::size_t>(e)].triangles[1] >= 0 && model_.overrides(e)) return true;
    return false;
  }

  const mesh::Mesh& mesh_;
  const EdgeTargetModel& model_;
  std::unique_ptr<TentSolver> predictor_, corrector_;
};

}  // namespace

std::unique_ptr<TentSolver> make_predictor_corrector_solver(int order, const TentSolverSetup& setup) {
  if (!setup.mesh || !setup.boundary)
    throw std::invalid_argument("make_predictor_corrector_solver: mesh and boundary are required");
  if (!setup.edge_model || !setup.edge_model->can_predict())
    throw std::invalid_argument("make_predictor_corrector_solver: the edge model cannot predict and correct");
  return std::make_unique<PredictorCorrectorSolver>(order, setup);
}

}  // namespace sdgfrac::sdg
