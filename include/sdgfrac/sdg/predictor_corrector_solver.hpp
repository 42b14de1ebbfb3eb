#pragma once
// Predictor-corrector tent solve (docs/design.md, "Formulation", docs/predictor-corrector.md):
// a TentSolver that solves every tent whose star has an overridden edge
// twice, so that the interface state an edge model holds fixed during one
// solve (the damage D in the targets (5)) can be taken at mid-tent instead
// of at the tent's start.
//
//   pass 1 (predictor): the front under the star is saved; the tent is solved
//     with the model's lagged targets (target()), without the ledger; the
//     model's predict(sweep) stores a prediction per edge and commits nothing;
//   the front under the star is restored;
//   pass 2 (corrector): the tent is solved again with corrected_target()
//     (the model's state at mid-tent, from the prediction), with the ledger;
//     the model's correct(sweep) commits the new state and drops the prediction.
//
// Tents with no overridden edge in their star are solved once, exactly as by
// the plain kernel (bit-identical). The kernel itself is not changed: each
// pass is an ordinary kernel (make_tent_solver) whose edge model is an
// adapter that routes target()/advance() to the pass's methods.
//
// Threads: the passes of one tent run on the calling thread, one after the
// other; concurrent tents have disjoint stars and never share an edge, so a
// model may keep its predictions in per-edge slots without a lock. Results
// do not depend on the thread count.
#include <memory>

#include "sdgfrac/sdg/edge_target_model.hpp"
#include "sdgfrac/sdg/tent_solver.hpp"

namespace sdgfrac::sdg {

/// An edge model that can take part in a predictor-corrector solve. Its
/// EdgeTargetModel part (target, advance) is the single-solve behaviour and
/// pass 1's targets; the additions are the rest of the two passes.
class PredictorCorrectorModel : public EdgeTargetModel {
 public:
  /// Pass 1, after the predictor solve of a tent: store what the corrector
  /// needs (per edge), change nothing the targets read.
  virtual void predict(const EdgeSweep& sweep) = 0;
  /// Pass 2 targets, from the state predicted by predict() for this edge;
  /// affine in (plus, minus) like target().
  virtual RiemannTarget corrected_target(const EdgePoint& at, const RiemannSide& plus,
                                         const RiemannSide& minus) const = 0;
  /// The affine map of corrected_target() (default: probed, like EdgeTargetModel::affine_target).
  virtual AffineTarget corrected_affine_target(const EdgePoint& at, const Eigen::Vector2d& impedance) const {
    return probe_affine(
        [&](const RiemannSide& plus, const RiemannSide& minus) { return corrected_target(at, plus, minus); },
        impedance);
  }
  /// uniform_jacobian() for corrected_affine_target() (default: false).
  virtual bool corrected_uniform_jacobian(int edge) const { return false; }
  /// Pass 2, after the corrector solve: commit the new state over the sweep
  /// and drop the prediction.
  virtual void correct(const EdgeSweep& sweep) = 0;
};

/// The predictor-corrector decorator over two kernels of degree `order`
/// built from `setup` (whose edge_model / edge_model_advance are ignored and
/// replaced by the two passes' adapters over `model`). `model` must outlive
/// the solver. Throws like make_tent_solver.
std::unique_ptr<TentSolver> make_predictor_corrector_solver(int order, const TentSolverSetup& setup,
                                                            PredictorCorrectorModel& model);

}  // namespace sdgfrac::sdg
