#pragma once
// Everything one engine run depends on (DESIGN §1): geometry, material,
// loading, damage and nucleation models, numerics, output and seeds. The
// defaults are the paper's problem (§3) with the values DESIGN §2/§4 chose
// where the paper is silent. All quantities SI.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "sdgfrac/mesh/wellbore_mesh.hpp"

namespace sdgfrac {

/// Isotropic linear elastic rock, plane strain.
struct Material {
  double youngs_modulus = 20e9;  ///< E [Pa]
  double poisson_ratio = 0.20;   ///< nu
  double density = 2500.0;       ///< rho [kg/m^3]

  double lambda() const { return youngs_modulus * poisson_ratio / ((1 + poisson_ratio) * (1 - 2 * poisson_ratio)); }
  double mu() const { return youngs_modulus / (2 * (1 + poisson_ratio)); }
  double dilatational_speed() const { return std::sqrt((lambda() + 2 * mu()) / density); }  ///< c_d, eq. (1)
  double shear_speed() const { return std::sqrt(mu() / density); }                          ///< c_s, eq. (1)
};

/// Far-field in-situ stress, compressive magnitudes: sigma_H along x,
/// sigma_h along y, anisotropy r_s = sigma_H / sigma_h.
struct InSituStress {
  double sigma_h = 2.425e6;   ///< minimum horizontal stress magnitude [Pa]
  double anisotropy = 1.0;    ///< r_s
  double sigma_H() const { return anisotropy * sigma_h; }
};

/// Wellbore pressure p(t) = p_max min(t / t_r, 1) on the wall and perforation faces.
struct Loading {
  double peak_pressure = 80e6;   ///< p_max [Pa] (not given by the paper; docs/fracture.md, "Defaults")
  double ramp_time = 100e-6;     ///< t_r [s]
  bool pressure_in_new_cracks = false;  ///< pressure also in new cracks connected to the wellbore
  double pressure(double t) const { return peak_pressure * std::min(t / ramp_time, 1.0); }
};

/// Shear drive of the effective stress (8) (docs/fracture.md, "Effective stress"):
/// `paper`: beta_s |s_t| whatever the normal traction, as (8) is printed;
/// `frictional`: beta_s <|s_t| - mu_s <-s_n>_+>_+, compression resists shear
/// (Mohr-Coulomb with cohesion s_bar / beta_s); identical to `paper` for s_n >= 0.
enum class ShearDrive { paper, frictional };

/// Interfacial damage model, eqs. (6)-(11) (DESIGN §4 defaults).
struct DamageModel {
  double relaxation_time = 30e-6;  ///< tau_r [s], eq. (6) (paper prints 30 ms, see DESIGN §4)
  double h_decay = 10.0;           ///< a in H(x) = exp(-a x), eq. (6)
  double beta_s = 0.5;             ///< shear stress factor, eq. (8): T / cohesion (docs/fracture.md, "Defaults")
  ShearDrive shear_drive = ShearDrive::frictional;  ///< form of the shear term of (8)
  double shear_friction = 0.6;     ///< mu_s of the frictional shear drive (not the contact friction)
  double beta_delta = 1.0;         ///< displacement mode mixity, eq. (9)
  double s_lo = 0.0;               ///< onset effective stress, eq. (10a) [Pa]
  double delta_lo = 0.0;           ///< onset effective jump, eq. (10b) [m]
  double delta_bar = 50e-6;        ///< full-damage effective jump, eq. (10b) [m]
  double friction = 0.6;           ///< Coulomb coefficient for contact-slip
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
  double max_misalignment = 0.5235987755982988;  ///< largest angle between a requested crack and its mesh edge [rad] (30 deg)
  double max_tip_speed = 0.0;  ///< c_lim: fastest crack-tip advance [m/s]; 0 = the Rayleigh speed c_R of the material
};

enum class OuterBoundary { absorbing, traction };

/// Start from the quasi-static state (docs/quasi-static-start.md): off, on,
/// or automatic (on when t_r >= quasi_static_auto_ratio x the wave transit time).
enum class QuasiStaticStart { off, on, automatic };

struct Numerics {
  int order = 1;                  ///< p, total degree of the spacetime basis
  double end_time = 1.7e-3;       ///< [s]
  double causality_safety = 0.9;  ///< |grad tau| <= safety / c_d
  int threads = 1;
  OuterBoundary outer_boundary = OuterBoundary::absorbing;
  double wall_time_limit = 0.0;   ///< [s] of wall time; 0 = none
  bool energy_audit = false;      ///< keep the scheme's energy audit (RealisationResult::energy_audit)
  /// Load the wellbore wall as the circle it stands for (BoundaryCondition::true_normal,
  /// docs/formulation.md "Curved wall"); false: the inscribed polygon's chords carry -p n
  /// (the old treatment, whose wall stress creeps onto a wrong state under a held load).
  bool curved_wall = true;
  QuasiStaticStart quasi_static_start = QuasiStaticStart::automatic;
  double quasi_static_gamma = 0.8;   ///< gamma: the dynamic run starts where p = gamma p_1 (docs/quasi-static-start.md)
  double stop_after_breakdown = 0.0; ///< [s] stop this long after the first perforation activation; 0 = never
  double stop_when_quiet = 0.0;      ///< [s] stop when nothing has grown for this long once p = p_max; 0 = never
};

struct Output {
  std::vector<double> snapshot_times;  ///< flat-front field snapshots [s]
  double energy_interval = 0.0;        ///< energy history sampling [s]; 0 = at snapshots and end only
  bool fields = false;                 ///< write field snapshots (large)
};

/// Seeds of the random streams of one realisation (derived by the driver).
struct Seeds {
  std::uint64_t strength = 1;  ///< Weibull strength field
  std::uint64_t mesh = 0;      ///< mesh perturbation (0 = unperturbed mesh)
};

struct RealisationSpec {
  mesh::WellboreGeometry geometry;
  mesh::MeshOptions mesh;
  Material material;
  InSituStress in_situ;
  Loading loading;
  DamageModel damage;
  Nucleation nucleation;
  Numerics numerics;
  Output output;
  Seeds seeds;
  double activation_length = 0.05;  ///< L_act: growth that makes a perforation active [m] (DESIGN §6)
  double process_zone_length = 0.0;  ///< l_pz of the near-tip process zone [m]; 0 = 2 mesh.h_min

  /// l_pz in use: the key, or 2 h_min when it is 0 (docs/fracture.md, "Crack-network metrics").
  double near_tip_process_zone() const { return process_zone_length > 0 ? process_zone_length : 2 * mesh.h_min; }
};

}  // namespace sdgfrac
