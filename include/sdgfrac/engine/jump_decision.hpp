#pragma once
// What the quiet-stretch jump's planner decided on each flat front it looked
// at (quiet_jump.hpp; docs/quiet-jump.md, "What holds the jump back"): a
// record of the run, written to its bulk file (/quiet_jump), that says which
// of the planner's rules took the dynamics time that was not jumped.
#include <cstdint>

namespace sdgfrac {

/// What ended the quiet stretch seen from one planner front. For a front
/// without a jump: what held the jump back. For a jump: what set its landing
/// (growth_ahead, contact_ahead, damage_step, full_damage_ahead or horizon).
enum class JumpLimit : std::int32_t {
  settle_growth = 0,       ///< within `settle` of a growth event (a new crack edge)
  settle_full_damage = 1,  ///< within `settle` of a crack edge becoming fully damaged
  settle_landing = 2,      ///< within `settle` of the run's start or of a jump's landing
  settle_contact = 3,      ///< within `settle` of a crack point's change of debonded mode
  window = 4,              ///< the quiet fronts span less than `window`: no rates yet
  pending_growth = 5,      ///< rule (8) holds at the front already (the tip-speed limit defers it)
  growth_ahead = 6,        ///< growth predicted on the grid ahead
  contact_ahead = 7,       ///< a change of debonded mode predicted on the grid ahead
  damage_step = 8,         ///< a crack point's D would rise by more than max_damage_step
  full_damage_ahead = 9,   ///< a crack edge's mean D would reach fully_damaged
  horizon = 10,            ///< t_r, the end time or a snapshot time
};

/// The name of a limit, as docs/quiet-jump.md writes it ("settle_growth", ...).
const char* to_string(JumpLimit limit);

struct JumpDecision {
  double time = 0;  ///< the planner's flat front [s]
  JumpLimit limit = JumpLimit::horizon;
  double landing = -1;  ///< the jump's target [s] when a jump was armed here, -1 otherwise
};

}  // namespace sdgfrac
