#pragma once
// Everything one engine run depends on (docs/design.md, "Entry point"): geometry, material,
// loading, damage and nucleation models, numerics, output and seeds. The
// defaults are the paper's problem (§3) with the values docs/design.md, "Problem and defaults", "Fracture" chose
// where the paper is silent. All quantities SI.
#include <cstdint>
#include <string>
#include <vector>

#include "sdgfrac/fracture/fracture_model.hpp"
#include "sdgfrac/mesh/wellbore_mesh.hpp"
#include "sdgfrac/sdg/material.hpp"

namespace sdgfrac {

// The types of the lower layers that a spec gathers, under their engine-level
// spellings (driver code names them so).
using fracture::DamageModel;
using fracture::Nucleation;
using fracture::NucleationModel;
using fracture::ShearDrive;
using sdg::InSituStress;
using sdg::Loading;
using sdg::Material;

enum class OuterBoundary { absorbing, traction };

/// Start from the quasi-static state (docs/quasi-static-start.md): off, on,
/// or automatic (on when t_r >= quasi_static_auto_ratio x the wave transit time).
enum class QuasiStaticStart { off, on, automatic };
/// Quiet-stretch jump (engine/quiet_jump.hpp): off, on, or automatic (on
/// for slow ramps, quiet_jump_auto_ratio there).
enum class QuietJump { off, on, automatic };

/// The stress of the quasi-static state (docs/quasi-static-start.md):
/// stationary, the dynamic scheme's own static limit on the run's mesh and
/// order (sdg::CompatibilityProjection::stationary_forces); fe, the P2
/// finite-element solve's stress (the displacement always comes from it).
enum class QuasiStaticStress { stationary, fe };

/// The ramp's lag in the quasi-static state (docs/quasi-static-start.md,
/// "The steady ramp"): steady_ramp adds the static response to the absorbing
/// outer boundary's dashpot force -W (dp/dt) u_1, which makes the state the
/// exact steady solution of the ramp; none leaves it out (the state before
/// 2026-12-23).
enum class QuasiStaticLag { steady_ramp, none };

struct Numerics {
  int order = 1;                  ///< p, total degree of the spacetime basis
  double end_time = 1.7e-3;       ///< [s]
  double causality_safety = 0.9;  ///< |grad tau| <= safety / c_d
  int threads = 1;
  OuterBoundary outer_boundary = OuterBoundary::absorbing;
  double wall_time_limit = 0.0;  ///< [s] of wall time; 0 = none
  bool energy_audit = false;     ///< keep the scheme's energy audit (RealisationResult::energy_audit)
  /// Load the wellbore wall as the circle it stands for (BoundaryCondition::true_normal,
  /// docs/formulation.md "Curved wall"); false: the inscribed polygon's chords carry -p n
  /// (the old treatment, whose wall stress creeps onto a wrong state under a held load).
  bool curved_wall = true;
  QuasiStaticStart quasi_static_start = QuasiStaticStart::automatic;
  double quasi_static_gamma = 0.8;  ///< gamma: the dynamic run starts where p = gamma p_1 (docs/quasi-static-start.md)
  QuasiStaticStress quasi_static_stress = QuasiStaticStress::stationary;
  QuasiStaticLag quasi_static_lag = QuasiStaticLag::steady_ramp;
  double stop_after_breakdown = 0.0;      ///< [s] stop this long after the first perforation activation; 0 = never
  double stop_when_quiet = 0.0;           ///< [s] stop when nothing has grown for this long once p = p_max; 0 = never
  QuietJump quiet_jump = QuietJump::off;  ///< jump over the quiet stretches of a slow ramp (engine/quiet_jump.hpp)
  /// h-adaptive mesh (engine/adaptive_refinement.hpp, docs/adaptivity.md):
  /// the default mesh only where cracks nucleate and grow, coarser elsewhere.
  bool adaptive_mesh = false;
  double adaptive_band = 0.05;         ///< [m] the fine region's reach beyond the nucleation disc
  int adaptive_rings = 4;              ///< rings of default triangles kept around every crack vertex
  double adaptive_rate = 1.0;          ///< coarse edge length growth per metre from the fine region
  double adaptive_interval = 0.25e-3;  ///< [s] between the flat fronts that check and remesh
  double adaptive_margin = 0.8;        ///< refine around default vertices where s >= margin s_bar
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
  double activation_length = 0.05;   ///< L_act: growth that makes a perforation active [m] (docs/design.md, "Metrics")
  double process_zone_length = 0.0;  ///< l_pz of the near-tip process zone [m]; 0 = 2 mesh.h_min

  /// l_pz in use: the key, or 2 h_min when it is 0 (docs/fracture.md, "Crack-network metrics").
  double near_tip_process_zone() const { return process_zone_length > 0 ? process_zone_length : 2 * mesh.h_min; }
};

}  // namespace sdgfrac
