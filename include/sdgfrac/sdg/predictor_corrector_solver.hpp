#pragma once
// Predictor-corrector tent solve (docs/design.md, "Formulation", docs/predictor-corrector.md):
// a TentSolver that solves every tent whose star has an overridden edge
// twice, so that the interface state an edge model holds fixed during one
// solve (the damage D in the targets (5)) can be taken at mid-tent instead
// of at the tent's start.
//
//   pass 1 (predictor): the front under the star is saved; the tent is solved
//     with the model's lagged targets (DamageView::committed), without the
//     ledger; the model's predict(sweep) stores a prediction per edge and
//     commits nothing;
//   the front under the star is restored;
//   pass 2 (corrector): the tent is solved again with the targets of
//     DamageView::predicted (the model's state at mid-tent), with the ledger;
//     the model's correct(sweep) commits the new state and drops the prediction.
//
// Tents with no overridden edge in their star are solved once, exactly as by
// the plain kernel (bit-identical). Each pass is an ordinary kernel
// (make_tent_solver) set up with the pass's damage view and sweep report.
//
// Threads: the passes of one tent run on the calling thread, one after the
// other; concurrent tents have disjoint stars and never share an edge, so a
// model may keep its predictions in per-edge slots without a lock. Results
// do not depend on the thread count.
#include <memory>

#include "sdgfrac/sdg/edge_target_model.hpp"
#include "sdgfrac/sdg/tent_solver.hpp"

namespace sdgfrac::sdg {

/// The predictor-corrector decorator over two kernels of degree `order`
/// built from `setup` (its damage_view and report are set per pass).
/// setup.edge_model must outlive the solver and can_predict() (else
/// std::invalid_argument). Throws like make_tent_solver.
std::unique_ptr<TentSolver> make_predictor_corrector_solver(int order, const TentSolverSetup& setup);

}  // namespace sdgfrac::sdg
