// Interface power split into dissipation and fluid work.
#include "sdgfrac/fracture/energy.hpp"

namespace sdgfrac::fracture {

InterfacePower interface_power(const Eigen::Vector2d& traction, const Eigen::Vector2d& jump_rate,
                               const Eigen::Vector2d& open_traction) {
  return {(traction - open_traction).dot(jump_rate), -open_traction.dot(jump_rate)};
}

InterfacePower interface_power(const InterfaceTargets& t) {
  return interface_power(t.macroscopic.traction, t.jump_rate(), t.open_traction);
}

InterfacePower interval_energy(const InterfacePower& start, const InterfacePower& end, double dt) {
  return {0.5 * dt * (start.dissipation + end.dissipation), 0.5 * dt * (start.fluid_work + end.fluid_work)};
}

}  // namespace sdgfrac::fracture
