#pragma once
// Interfacial damage law of the paper's §2.1.3: effective stress (8),
// effective displacement jump (9), target damage (10a), (10b), (11) and the
// damage evolution (6) with H(x) = exp(-a x). Pure functions, SI units.
// All vectors are in the edge's local frame: component 0 along the normal n
// (from side + to side -), component 1 along the tangent.
#include <Eigen/Core>

#include "sdgfrac/fracture/fracture_model.hpp"

namespace sdgfrac::fracture {

/// Positive part <x>_+.
inline double positive_part(double x) { return x > 0.0 ? x : 0.0; }

/// The effective-stress criterion of (8): beta_s and the form of the shear
/// drive (docs/fracture.md, "Effective stress"). `paper` is (8) as printed;
/// `frictional` lets compression resist shear with coefficient mu_s.
struct ShearCriterion {
  double beta_s = 1.0;
  ShearDrive drive = ShearDrive::paper;
  double mu_s = 0.0;  ///< used by `frictional` only

  static ShearCriterion paper(double beta_s) { return {beta_s, ShearDrive::paper, 0.0}; }
  static ShearCriterion frictional(double beta_s, double mu_s) { return {beta_s, ShearDrive::frictional, mu_s}; }
};

/// The criterion a damage model uses.
ShearCriterion shear_criterion(const DamageModel& model);

/// Shear drive of (8) for normal traction s_n and tangential traction s_t:
/// paper |s_t|; frictional <|s_t| - mu_s <-s_n>_+>_+ (the Coulomb excess of
/// the shear over the friction of the compressed plane; equal to |s_t| when
/// s_n >= 0). Not yet multiplied by beta_s.
double shear_drive(double normal_traction, double tangential_traction, const ShearCriterion& criterion);

/// Effective stress of (8) with the criterion's shear drive:
/// sqrt(<s_n>_+^2 + beta_s^2 drive(s_n, s_t)^2).
double effective_stress(const Eigen::Vector2d& bonded_traction, const ShearCriterion& criterion);

/// Effective stress s, eq. (8), of the bonded traction s_B (local frame):
/// sqrt(<s_B^1>_+^2 + beta_s^2 <s_B^2>_+^2). In 2D there is one tangential
/// component; the printed (8) applies <.>_+ to it too, so a negative shear
/// traction does not count. We follow the print only for the normal part and
/// take |s_B^2| for the shear part: shear damage cannot depend on which way
/// the tangent of the edge happens to point (see docs/fracture.md).
double effective_stress(const Eigen::Vector2d& bonded_traction, double beta_s);

/// Effective displacement jump, eq. (9), of delta = u- - u+ (local frame):
/// sqrt(<delta_1>_+^2 + beta_delta^2 delta_2^2).
double effective_jump(const Eigen::Vector2d& jump, double beta_delta);

/// Linear ramp of (10a)/(10b): 0 below lo, (x - lo)/(hi - lo) in [lo, hi), 1 from hi on.
double ramp(double x, double lo, double hi);

/// Traction target damage D_t^s, eq. (10a), with s_lo from the model and
/// s_bar the local fracture strength.
double traction_target_damage(double effective_stress, double s_lo, double s_bar);

/// Displacement-jump target damage D_t^delta, eq. (10b).
double jump_target_damage(double effective_jump, double delta_lo, double delta_bar);

/// Target damage D_t, eq. (11): min(sqrt(D_s^2 + D_delta^2), 1).
double combine_target_damage(double traction_damage, double jump_damage);

/// D_t = g(s, delta), eqs. (7)-(11), from the bonded traction and the jump.
double target_damage(const Eigen::Vector2d& bonded_traction, const Eigen::Vector2d& jump, const DamageModel& model,
                     double strength);

/// Damage rate, eq. (6): (1/tau_r)(1 - exp(-a <D_t - D>_+)) for D < 1, 0 at D = 1.
double damage_rate(double damage, double target, double relaxation_time, double h_decay);

/// Exact solution of (6) over a time dt with constant target D_t. For
/// x = D_t - D > 0, dx/dt = -(1/tau_r)(1 - e^{-a x}) integrates to
/// e^{a x} - 1 = (e^{a x0} - 1) e^{-a dt / tau_r}; for x0 <= 0 D stays.
/// D approaches D_t <= 1 and never passes it, so D <= 1 always; D = 1 is
/// absorbing. Throws InputError for D outside [0, 1], negative dt or
/// non-positive tau_r, a.
double advance_damage(double damage, double target, double dt, double relaxation_time, double h_decay);

/// Checks a DamageModel (positive tau_r, a, delta_bar > delta_lo, ...);
/// throws InputError naming the key ("damage.relaxation_time", ...).
void validate(const DamageModel& model);

}  // namespace sdgfrac::fracture
