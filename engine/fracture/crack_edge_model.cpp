// The tent kernel's edge-target hook for crack edges.
#include "sdgfrac/fracture/crack_edge_model.hpp"

namespace sdgfrac::fracture {

namespace {

InterfaceState::IntervalFunction interval_of(const sdg::EdgeSweep& sweep) {
  return [&sweep](double xi) { return SweptInterval{sweep.t_old(xi), sweep.t_new(xi)}; };
}

InterfaceState::TraceFunction traces_of(const sdg::EdgeSweep& sweep) {
  return [&sweep](double xi, double t) {
    std::pair<RiemannSide, RiemannSide> sides;
    sweep.traces(xi, t, sides.first, sides.second);
    return sides;
  };
}

}  // namespace

sdg::RiemannTarget CrackEdgeModel::target(const sdg::EdgePoint& at, const sdg::RiemannSide& plus,
                                          const sdg::RiemannSide& minus, sdg::DamageView view) const {
  // Both layers use the same frame: n from triangles[0] to triangles[1],
  // tangent = n rotated by +90 deg = vertices[0] -> vertices[1], s = xi.
  return state_->targets(at.edge, at.s, at.t, plus, minus, view).macroscopic;
}

sdg::AffineTarget CrackEdgeModel::affine_target(const sdg::EdgePoint& at, const Eigen::Vector2d& impedance,
                                                sdg::DamageView view) const {
  return state_->affine_targets(at.edge, at.s, at.t, impedance, view);
}

void CrackEdgeModel::advance(const sdg::EdgeSweep& sweep) {
  state_->advance(sweep.edge, interval_of(sweep), traces_of(sweep));
}

void CrackEdgeModel::predict(const sdg::EdgeSweep& sweep) {
  state_->predict(sweep.edge, interval_of(sweep), traces_of(sweep));
}

void CrackEdgeModel::correct(const sdg::EdgeSweep& sweep) {
  state_->correct(sweep.edge, interval_of(sweep), traces_of(sweep));
}

}  // namespace sdgfrac::fracture
