// Contact modes of a crack interface and the macroscopic targets (5).
#include "sdgfrac/fracture/contact.hpp"

#include <cmath>

namespace sdgfrac::fracture {

const char* to_string(ContactMode mode) {
  switch (mode) {
    case ContactMode::bonded: return "bonded";
    case ContactMode::separation: return "separation";
    case ContactMode::contact_stick: return "contact-stick";
    case ContactMode::contact_slip: return "contact-slip";
  }
  return "?";
}

RiemannTarget target_for_traction(const RiemannSide& plus, const RiemannSide& minus, const Eigen::Vector2d& traction) {
  RiemannTarget t;
  t.traction = traction;
  t.velocity_plus = plus.velocity + ((traction - plus.traction).array() / plus.impedance.array()).matrix();
  t.velocity_minus = minus.velocity - ((traction - minus.traction).array() / minus.impedance.array()).matrix();
  return t;
}

namespace {
// Contact from the already computed stick (= bonded) solution.
RiemannTarget contact_from_stick(const RiemannTarget& stick, const RiemannSide& plus, const RiemannSide& minus,
                                 const Eigen::Vector2d& open_traction, double friction, ContactMode* mode) {
  const double pressure = std::abs(stick.traction[0] - open_traction[0]);  // solid contact pressure
  const double limit = friction * pressure;                                // Coulomb cone radius
  const double excess = stick.traction[1] - open_traction[1];
  if (std::abs(excess) <= limit) {
    if (mode) *mode = ContactMode::contact_stick;
    return stick;
  }
  if (mode) *mode = ContactMode::contact_slip;
  const Eigen::Vector2d traction(stick.traction[0], open_traction[1] + std::copysign(limit, excess));
  RiemannTarget slip = target_for_traction(plus, minus, traction);
  // Normal components stay bonded: one common normal velocity (3b).
  slip.velocity_plus[0] = slip.velocity_minus[0] = stick.velocity_plus[0];
  return slip;
}
}  // namespace

RiemannTarget contact_target(const RiemannSide& plus, const RiemannSide& minus, const Eigen::Vector2d& open_traction,
                             double friction, ContactMode* mode) {
  // contact-stick = bonded, eq. (3)
  return contact_from_stick(sdg::bonded_target(plus, minus), plus, minus, open_traction, friction, mode);
}

bool faces_open(const RiemannTarget& bonded, const Eigen::Vector2d& open_traction) {
  return bonded.traction[0] > open_traction[0];
}

RiemannTarget debonded_target(const RiemannSide& plus, const RiemannSide& minus, const Eigen::Vector2d& open_traction,
                              double friction, ContactMode* mode, double opening) {
  const RiemannTarget bonded = sdg::bonded_target(plus, minus);
  if (opening > 0.0 || faces_open(bonded, open_traction)) {
    if (mode) *mode = ContactMode::separation;
    return sdg::separation_target(plus, minus, open_traction);  // eq. (4)
  }
  return contact_from_stick(bonded, plus, minus, open_traction, friction, mode);
}

RiemannTarget blend_targets(const RiemannTarget& bonded, const RiemannTarget& debonded, double damage) {
  const double keep = 1.0 - damage;
  RiemannTarget t;
  t.traction = keep * bonded.traction + damage * debonded.traction;                    // eq. (5a)
  t.velocity_plus = keep * bonded.velocity_plus + damage * debonded.velocity_plus;     // eq. (5b)
  t.velocity_minus = keep * bonded.velocity_minus + damage * debonded.velocity_minus;  // eq. (5b)
  return t;
}

InterfaceTargets interface_targets(const RiemannSide& plus, const RiemannSide& minus, double damage,
                                   const Eigen::Vector2d& open_traction, double friction, double opening) {
  InterfaceTargets t;
  t.open_traction = open_traction;
  t.bonded = sdg::bonded_target(plus, minus);
  if (opening > 0.0 || faces_open(t.bonded, open_traction)) {
    t.debonded = sdg::separation_target(plus, minus, open_traction);
    t.debonded_mode = ContactMode::separation;
  } else {
    t.debonded = contact_from_stick(t.bonded, plus, minus, open_traction, friction, &t.debonded_mode);
  }
  t.macroscopic = blend_targets(t.bonded, t.debonded, damage);
  return t;
}

DebondedMode select_debonded_mode(const RiemannSide& plus, const RiemannSide& minus,
                                  const Eigen::Vector2d& open_traction, double friction, double opening) {
  const RiemannTarget bonded = sdg::bonded_target(plus, minus);
  if (opening > 0.0 || faces_open(bonded, open_traction)) return {ContactMode::separation, 0.0};
  const double limit = friction * std::abs(bonded.traction[0] - open_traction[0]);
  const double excess = bonded.traction[1] - open_traction[1];
  if (std::abs(excess) <= limit) return {ContactMode::contact_stick, 0.0};
  return {ContactMode::contact_slip, excess > 0 ? 1.0 : -1.0};
}

RiemannTarget debonded_target_in_mode(const RiemannSide& plus, const RiemannSide& minus,
                                      const Eigen::Vector2d& open_traction, double friction, const DebondedMode& mode) {
  switch (mode.mode) {
    case ContactMode::separation: return sdg::separation_target(plus, minus, open_traction);  // eq. (4)
    case ContactMode::bonded:
    case ContactMode::contact_stick: return sdg::bonded_target(plus, minus);  // eq. (3)
    case ContactMode::contact_slip: break;
  }
  const RiemannTarget stick = sdg::bonded_target(plus, minus);
  const double pressure = open_traction[0] - stick.traction[0];  // >= 0 while in contact
  const Eigen::Vector2d traction(stick.traction[0], open_traction[1] + friction * pressure * mode.slip_direction);
  RiemannTarget slip = target_for_traction(plus, minus, traction);
  slip.velocity_plus[0] = slip.velocity_minus[0] = stick.velocity_plus[0];
  return slip;
}

InterfaceTargets interface_targets_in_mode(const RiemannSide& plus, const RiemannSide& minus, double damage,
                                           const Eigen::Vector2d& open_traction, double friction,
                                           const DebondedMode& mode) {
  InterfaceTargets t;
  t.open_traction = open_traction;
  t.bonded = sdg::bonded_target(plus, minus);
  t.debonded = debonded_target_in_mode(plus, minus, open_traction, friction, mode);
  t.debonded_mode = mode.mode;
  t.macroscopic = blend_targets(t.bonded, t.debonded, damage);
  return t;
}

double mode_change_traction(const RiemannSide& plus, const RiemannSide& minus, double damage,
                            const Eigen::Vector2d& open_traction, double friction, const DebondedMode& from,
                            const DebondedMode& to) {
  const RiemannTarget a = debonded_target_in_mode(plus, minus, open_traction, friction, from);
  const RiemannTarget b = debonded_target_in_mode(plus, minus, open_traction, friction, to);
  return damage * (b.traction - a.traction).norm();  // (5): the bonded part is the same in both
}

sdg::AffineTarget debonded_affine_in_mode(const Eigen::Vector2d& z_plus, const Eigen::Vector2d& z_minus,
                                          const Eigen::Vector2d& open_traction, double friction,
                                          const DebondedMode& mode) {
  using namespace sdg;
  switch (mode.mode) {
    case ContactMode::separation: return separation_affine(z_plus, z_minus, open_traction);  // eq. (4)
    case ContactMode::bonded:
    case ContactMode::contact_stick: return bonded_affine(z_plus, z_minus);  // eq. (3)
    case ContactMode::contact_slip: break;
  }
  // Slip: normal components bonded (3); tangential traction on the cone edge,
  // s*2 = S2 + mu_f (S1 - s_B1) dir, and v*2± from the characteristics of each side.
  AffineTarget a = bonded_affine(z_plus, z_minus);
  auto& J = a.jacobian;
  const double k = friction * mode.slip_direction;
  J.row(row_traction + 1) = -k * J.row(row_traction);
  a.offset[row_traction + 1] = open_traction[1] + k * open_traction[0];
  // v*2+ = v2+ + (s*2 - s2+)/Z2+, v*2- = v2- - (s*2 - s2-)/Z2-
  J.row(row_velocity_plus + 1) = J.row(row_traction + 1) / z_plus[1];
  J(row_velocity_plus + 1, col_traction_plus + 1) -= 1.0 / z_plus[1];
  J(row_velocity_plus + 1, col_velocity_plus + 1) += 1.0;
  a.offset[row_velocity_plus + 1] = a.offset[row_traction + 1] / z_plus[1];
  J.row(row_velocity_minus + 1) = -J.row(row_traction + 1) / z_minus[1];
  J(row_velocity_minus + 1, col_traction_minus + 1) += 1.0 / z_minus[1];
  J(row_velocity_minus + 1, col_velocity_minus + 1) += 1.0;
  a.offset[row_velocity_minus + 1] = -a.offset[row_traction + 1] / z_minus[1];
  return a;
}

sdg::AffineTarget interface_affine_in_mode(const Eigen::Vector2d& z_plus, const Eigen::Vector2d& z_minus, double damage,
                                           const Eigen::Vector2d& open_traction, double friction,
                                           const DebondedMode& mode) {
  return sdg::blend_affine(sdg::bonded_affine(z_plus, z_minus),
                           debonded_affine_in_mode(z_plus, z_minus, open_traction, friction, mode),
                           damage);  // eq. (5)
}

}  // namespace sdgfrac::fracture
