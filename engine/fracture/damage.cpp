// Interfacial damage law, paper eqs. (6)-(11).
#include "sdgfrac/fracture/damage.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sdgfrac/common/errors.hpp"

namespace sdgfrac::fracture {

namespace {
std::string str(double x) { return std::to_string(x); }
}  // namespace

double effective_stress(const Eigen::Vector2d& bonded_traction, double beta_s) {
  const double normal = positive_part(bonded_traction[0]);  // <s_B^1>_+, eq. (8)
  const double shear = beta_s * bonded_traction[1];
  return std::sqrt(normal * normal + shear * shear);  // stresses never overflow a square: no hypot needed
}

ShearCriterion shear_criterion(const DamageModel& model) {
  return {model.beta_s, model.shear_drive, model.shear_friction};
}

double shear_drive(double normal_traction, double tangential_traction, const ShearCriterion& criterion) {
  const double shear = std::abs(tangential_traction);
  if (criterion.drive == ShearDrive::paper) return shear;  // |s_t|, eq. (8) as printed (sign: docs/fracture.md)
  // Coulomb excess <|s_t| - mu_s <-s_n>_+>_+: friction of the compressed plane resists the shear.
  return positive_part(shear - criterion.mu_s * positive_part(-normal_traction));
}

double effective_stress(const Eigen::Vector2d& bonded_traction, const ShearCriterion& criterion) {
  const double normal = positive_part(bonded_traction[0]);  // <s_n>_+, eq. (8)
  const double shear = criterion.beta_s * shear_drive(bonded_traction[0], bonded_traction[1], criterion);
  return std::sqrt(normal * normal + shear * shear);
}

double effective_jump(const Eigen::Vector2d& jump, double beta_delta) {
  const double opening = positive_part(jump[0]);  // <delta_1>_+, eq. (9): no damage by interpenetration
  const double sliding = beta_delta * jump[1];
  return std::sqrt(opening * opening + sliding * sliding);
}

double ramp(double x, double lo, double hi) {
  if (x < lo) return 0.0;
  if (x >= hi) return 1.0;
  return (x - lo) / (hi - lo);
}

double traction_target_damage(double effective_stress, double s_lo, double s_bar) {
  return ramp(effective_stress, s_lo, s_bar);  // eq. (10a)
}

double jump_target_damage(double effective_jump, double delta_lo, double delta_bar) {
  return ramp(effective_jump, delta_lo, delta_bar);  // eq. (10b)
}

double combine_target_damage(double traction_damage, double jump_damage) {
  return std::min(std::hypot(traction_damage, jump_damage), 1.0);  // eq. (11)
}

double target_damage(const Eigen::Vector2d& bonded_traction, const Eigen::Vector2d& jump, const DamageModel& model,
                     double strength) {
  const double ds =
      traction_target_damage(effective_stress(bonded_traction, shear_criterion(model)), model.s_lo, strength);
  const double dd = jump_target_damage(effective_jump(jump, model.beta_delta), model.delta_lo, model.delta_bar);
  return combine_target_damage(ds, dd);
}

double damage_rate(double damage, double target, double relaxation_time, double h_decay) {
  if (damage >= 1.0) return 0.0;  // eq. (6), second case: D = 1 is absorbing
  const double x = positive_part(target - damage);
  return -std::expm1(-h_decay * x) / relaxation_time;  // (1/tau)(1 - e^{-a x}), eq. (6)
}

double advance_damage(double damage, double target, double dt, double relaxation_time, double h_decay) {
  if (!(damage >= 0.0 && damage <= 1.0))
    throw InputError("advance_damage", "damage", str(damage), "damage must lie in [0, 1]");
  if (!(target >= 0.0 && target <= 1.0))
    throw InputError("advance_damage", "target", str(target), "target damage must lie in [0, 1]");
  if (!(dt >= 0.0)) throw InputError("advance_damage", "dt", str(dt), "time step must be >= 0");
  if (!(relaxation_time > 0.0))
    throw InputError("advance_damage", "damage.relaxation_time", str(relaxation_time), "must be > 0");
  if (!(h_decay > 0.0)) throw InputError("advance_damage", "damage.h_decay", str(h_decay), "must be > 0");
  if (damage >= 1.0) return 1.0;
  const double x0 = target - damage;
  if (x0 <= 0.0 || dt == 0.0) return damage;  // <D_t - D>_+ = 0: no change, D never decreases
  // e^{a x} - 1 = (e^{a x0} - 1) e^{-a dt / tau}; expm1/log1p keep small x accurate.
  const double a = h_decay;
  const double x = std::log1p(std::expm1(a * x0) * std::exp(-a * dt / relaxation_time)) / a;
  // x in (0, x0]; D = D_t - x in [D, D_t] (rounding can only move it inside).
  return std::clamp(target - x, damage, target);
}

void validate(const DamageModel& m) {
  const std::string src = "damage model";
  if (!(m.relaxation_time > 0)) throw InputError(src, "damage.relaxation_time", str(m.relaxation_time), "must be > 0");
  if (!(m.h_decay > 0)) throw InputError(src, "damage.h_decay", str(m.h_decay), "must be > 0");
  if (!(m.beta_s >= 0)) throw InputError(src, "damage.beta_s", str(m.beta_s), "must be >= 0");
  if (!(m.shear_friction >= 0)) throw InputError(src, "damage.mu_s", str(m.shear_friction), "must be >= 0");
  if (!(m.beta_delta >= 0)) throw InputError(src, "damage.beta_delta", str(m.beta_delta), "must be >= 0");
  if (!(m.s_lo >= 0)) throw InputError(src, "damage.s_lo", str(m.s_lo), "must be >= 0");
  if (!(m.delta_lo >= 0)) throw InputError(src, "damage.delta_lo", str(m.delta_lo), "must be >= 0");
  if (!(m.delta_bar > m.delta_lo))
    throw InputError(src, "damage.delta_bar", str(m.delta_bar), "must exceed damage.delta_lo");
  if (!(m.friction >= 0)) throw InputError(src, "damage.friction", str(m.friction), "must be >= 0");
}

}  // namespace sdgfrac::fracture
