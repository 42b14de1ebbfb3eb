#pragma once
// The fracture layer's implementation of the tent kernel's edge-target hook
// (sdg::EdgeTargetModel): crack edges of a CrackSet get the interface
// targets (5) of their InterfaceState with lagged damage and lagged debonded mode (affine in the
// traces, as the kernel requires), and after each tent their points are
// advanced over exactly the swept intervals (docs/design.md, "Formulation").
//
//   CrackInterface cracks(mesh, spec.damage, spec.loading, strength);
//   CrackEdgeModel model(cracks.state());
//   setup.edge_model = &model;
//   setup.predictor_corrector = spec.damage.predictor_corrector;  // optional re-solve
//
// Predictor-corrector: with RunSetup::predictor_corrector the run solves
// every tent with a crack edge twice (sdg/predictor_corrector_solver.hpp):
// predictor with the lagged damage (DamageView::committed, predict),
// corrector with the mid-tent damage (D_old + D_pred)/2
// (DamageView::predicted, correct; docs/predictor-corrector.md).
// Without it (a tent solved once, advance), DamageModel::predictor_corrector
// only switches the target damage over an interval to the mean of its start
// and end values (DamageTargetRule::trapezoidal).
#include "sdgfrac/fracture/crack_interface_state.hpp"
#include "sdgfrac/sdg/edge_target_model.hpp"

namespace sdgfrac::fracture {

class CrackEdgeModel : public sdg::EdgeTargetModel {
 public:
  explicit CrackEdgeModel(InterfaceState& state) : state_(&state) {}

  bool overrides(int edge) const override { return state_->crack_set().is_crack(edge); }
  sdg::RiemannTarget target(const sdg::EdgePoint& at, const sdg::RiemannSide& plus, const sdg::RiemannSide& minus,
                            sdg::DamageView view) const override;
  sdg::AffineTarget affine_target(const sdg::EdgePoint& at, const Eigen::Vector2d& impedance,
                                  sdg::DamageView view) const override;
  bool uniform_jacobian(int edge, sdg::DamageView view) const override { return state_->uniform_state(edge, view); }
  void advance(const sdg::EdgeSweep& sweep) override;

  bool can_predict() const override { return true; }
  void predict(const sdg::EdgeSweep& sweep) override;
  void correct(const sdg::EdgeSweep& sweep) override;

  const InterfaceState& state() const { return *state_; }

 private:
  InterfaceState* state_;
};

}  // namespace sdgfrac::fracture
