// Predictor-corrector tent solve (see predictor_corrector_solver.hpp).
#include "sdgfrac/sdg/predictor_corrector_solver.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace sdgfrac::sdg {

namespace {

/// One pass's view of the model: pass 1 (predictor) sees the lagged
/// targets and advance() = predict(); pass 2 (corrector) the corrected
/// targets and advance() = correct().
class PassView final : public EdgeTargetModel {
 public:
  PassView(PredictorCorrectorModel& model, bool corrector) : model_(model), corrector_(corrector) {}
  bool overrides(int edge) const override { return model_.overrides(edge); }
  RiemannTarget target(const EdgePoint& at, const RiemannSide& plus, const RiemannSide& minus) const override {
    return corrector_ ? model_.corrected_target(at, plus, minus) : model_.target(at, plus, minus);
  }
  AffineTarget affine_target(const EdgePoint& at, const Eigen::Vector2d& impedance) const override {
    return corrector_ ? model_.corrected_affine_target(at, impedance) : model_.affine_target(at, impedance);
  }
  bool uniform_jacobian(int edge) const override {
    return corrector_ ? model_.corrected_uniform_jacobian(edge) : model_.uniform_jacobian(edge);
  }
  void advance(const EdgeSweep& sweep) override { corrector_ ? model_.correct(sweep) : model_.predict(sweep); }

 private:
  PredictorCorrectorModel& model_;
  bool corrector_;
};

class PredictorCorrectorSolver final : public TentSolver {
 public:
  PredictorCorrectorSolver(int order, const TentSolverSetup& setup, PredictorCorrectorModel& model)
      : mesh_(*setup.mesh), model_(model), predictor_pass_(model, false), corrector_pass_(model, true) {
    TentSolverSetup first = setup, second = setup;
    first.edge_model = &predictor_pass_;
    first.edge_model_advance = &predictor_pass_;
    second.edge_model = &corrector_pass_;
    second.edge_model_advance = &corrector_pass_;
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
  PredictorCorrectorModel& model_;
  PassView predictor_pass_;
  PassView corrector_pass_;
  std::unique_ptr<TentSolver> predictor_, corrector_;
};

}  // namespace

std::unique_ptr<TentSolver> make_predictor_corrector_solver(int order, const TentSolverSetup& setup,
                                                            PredictorCorrectorModel& model) {
  if (!setup.mesh || !setup.boundary)
    throw std::invalid_argument("make_predictor_corrector_solver: mesh and boundary are required");
  return std::make_unique<PredictorCorrectorSolver>(order, setup, model);
}

}  // namespace sdgfrac::sdg
