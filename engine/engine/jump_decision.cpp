// The planner's decisions (jump_decision.hpp).
#include "sdgfrac/engine/jump_decision.hpp"

namespace sdgfrac {

const char* to_string(JumpLimit limit) {
  switch (limit) {
    case JumpLimit::settle_growth: return "settle_growth";
    case JumpLimit::settle_full_damage: return "settle_full_damage";
    case JumpLimit::settle_landing: return "settle_landing";
    case JumpLimit::settle_contact: return "settle_contact";
    case JumpLimit::window: return "window";
    case JumpLimit::pending_growth: return "pending_growth";
    case JumpLimit::growth_ahead: return "growth_ahead";
    case JumpLimit::contact_ahead: return "contact_ahead";
    case JumpLimit::damage_step: return "damage_step";
    case JumpLimit::full_damage_ahead: return "full_damage_ahead";
    case JumpLimit::horizon: return "horizon";
  }
  return "?";
}

}  // namespace sdgfrac
