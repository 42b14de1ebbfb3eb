// The perforations' state for a run that starts from a quasi-static state
// (docs/quasi-static-start.md): the static opening of the perforation faces,
// and the debonded mode it implies.
#include <stdexcept>

#include "sdgfrac/fracture/crack_interface_state.hpp"
#include "sdgfrac/fracture/perforation.hpp"

namespace sdgfrac::fracture {

void InterfaceState::start_perforations(double time, const std::function<Eigen::Vector2d(int, double)>& jump) {
  for (int e : perforation_edges(cracks_->mesh())) {
    Slot& c = slots_[static_cast<std::size_t>(e)];
    for (std::size_t q = 0; q < c.points.size(); ++q) {
      InterfacePoint& p = c.points[q];
      if (p.time != 0.0 || p.dissipated != 0.0 || p.fluid_work != 0.0)
        throw std::logic_error("InterfaceState::start_perforations: the perforation has already been advanced");
      p.jump = jump(e, rule_.points[q]);
      p.time = time;
      p.mode =
          p.jump[0] > 0.0 ? DebondedMode{ContactMode::separation, 0.0} : DebondedMode{ContactMode::contact_stick, 0.0};
    }
  }
}

}  // namespace sdgfrac::fracture
