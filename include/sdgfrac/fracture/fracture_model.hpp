#pragma once
// The options of the fracture layer: the interfacial damage model, eqs.
// (6)-(11), and the nucleation strength s_bar of (10a), constant or Weibull
// (12). Defaults: docs/fracture.md, "Defaults of the criterion and the load",
// and docs/design.md, "Defaults". All quantities SI.

namespace sdgfrac::fracture {

/// Shear drive of the effective stress (8) (docs/fracture.md, "Effective stress"):
/// `paper`: beta_s |s_t| whatever the normal traction, as (8) is printed;
/// `frictional`: beta_s <|s_t| - mu_s <-s_n>_+>_+, compression resists shear
/// (Mohr-Coulomb with cohesion s_bar / beta_s); identical to `paper` for s_n >= 0.
enum class ShearDrive { paper, frictional };

/// Interfacial damage model, eqs. (6)-(11).
struct DamageModel {
  double relaxation_time = 30e-6;  ///< tau_r [s], eq. (6) (paper prints 30 ms, see docs/design.md, "Defaults")
  double h_decay = 10.0;           ///< a in H(x) = exp(-a x), eq. (6)
  double beta_s = 0.5;             ///< shear stress factor, eq. (8): T / cohesion (docs/fracture.md, "Defaults")
  ShearDrive shear_drive = ShearDrive::frictional;  ///< form of the shear term of (8)
  double shear_friction = 0.6;                      ///< mu_s of the frictional shear drive (not the contact friction)
  double beta_delta = 1.0;                          ///< displacement mode mixity, eq. (9)
  double s_lo = 0.0;                                ///< onset effective stress, eq. (10a) [Pa]
  double delta_lo = 0.0;                            ///< onset effective jump, eq. (10b) [m]
  double delta_bar = 50e-6;                         ///< full-damage effective jump, eq. (10b) [m]
  double friction = 0.6;                            ///< Coulomb coefficient for contact-slip
  bool predictor_corrector = false;
};

enum class NucleationModel { deterministic, weibull };

/// Fracture strength s_bar of (10a): constant, or per-vertex Weibull samples (12).
struct Nucleation {
  NucleationModel model = NucleationModel::weibull;
  double deterministic_strength = 2.9e6;  ///< [Pa], the weakest-link mean of the 4 m^2 domain
  double weibull_modulus = 4.0;           ///< m
  double weibull_scale = 3.8e6;           ///< s_0 [Pa]
  double weibull_min = 0.5e6;             ///< s_min [Pa]
  double weibull_reference_area = 1.0;    ///< A_0 [m^2]
  double max_misalignment =
      0.5235987755982988;      ///< largest angle between a requested crack and its mesh edge [rad] (30 deg)
  double max_tip_speed = 0.0;  ///< c_lim: fastest crack-tip advance [m/s]; 0 = the Rayleigh speed c_R of the material
};

}  // namespace sdgfrac::fracture
