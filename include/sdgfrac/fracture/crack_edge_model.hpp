#pragma once
// The fracture layer's implementation of the tent kernel's edge-target hook
// (sdg::EdgeTargetModel): crack edges of a CrackInterface get the interface
// targets (5) with lagged damage and lagged debonded mode (affine in the
// traces, as the kernel requires), and after each tent their points are
// advanced over exactly the swept intervals (DESIGN §8).
//
//   CrackInterface cracks(mesh, spec.damage, spec.loading, strength);
//   CrackEdgeModel model(cracks);
//   setup.edge_model = &model; setup.edge_model_advance = &model;
//
// Predictor-corrector: the kernel solves each tent once, so through this hook
// DamageModel::predictor_corrector only switches the target damage over an
// interval to the mean of its start and end values (DamageTargetRule::trapezoidal);
// a full re-solve needs the kernel to solve twice (CrackInterface's
// advanced_points / targets_with_damage / commit provide the pieces).
#include "sdgfrac/fracture/crack_interface.hpp"
#include "sdgfrac/sdg/edge_target_model.hpp"

namespace sdgfrac::fracture {

class CrackEdgeModel : public sdg::EdgeTargetModel {
 public:
  explicit CrackEdgeModel(CrackInterface& cracks) : cracks_(&cracks) {}

  bool overrides(int edge) const override { return cracks_->is_crack(edge); }
  sdg::RiemannTarget target(const sdg::EdgePoint& at, const sdg::RiemannSide& plus,
                            const sdg::RiemannSide& minus) const override;
  void advance(const sdg::EdgeSweep& sweep) override;

  const CrackInterface& cracks() const { return *cracks_; }

 private:
  CrackInterface* cracks_;
};

}  // namespace sdgfrac::fracture
