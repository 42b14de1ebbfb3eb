#pragma once
// The quasi-static start of a slowly loaded realisation
// (docs/quasi-static-start.md). Before the first crack nucleates the rock is
// linear elastic, and on a slow ramp inertia is negligible: the state at
// wellbore pressure p is
//     sigma(p) = sigma_0 + p sigma_1,   v = (dp/dt) u_1,
// sigma_0 the static in-situ state of the mesh (the Kirsch field plus the
// static correction that makes the polygonal wall, and open perforation
// faces, traction-free), sigma_1 / u_1 the static field of a unit pressure on
// the wall (and on the faces of open perforations), both from the P2 static
// solve of engine/statics on the run's own mesh. Two linear branches:
//  - closed: the perforations closed in stick contact (the engine's contact:
//    bonded while the bonded normal traction is below -p), valid for
//    p <= p_c, the first pressure at which a perforation point loses contact;
//  - open: every perforation open, faces carrying -p n, valid for
//    p >= p_open, from which every perforation point has opened.
// The stress sigma_0 + p sigma_1 is, by default (numerics.quasi_static_stress
// = stationary), not the P2 solve's but the dynamic scheme's own static limit
// on the run's mesh and order: the stationary state of the tent solve under
// the same loads nearest to the P2 stress in the energy norm
// (sdg::CompatibilityProjection::nearest_stationary), close to the state a
// held load settles on. The P2 stress differs
// from it near the wall (8 % of p at single wall vertices on the coarse mesh
// at p = 1) and most near the perforation tips, where it carries the tip
// singularity the P1 fields do not.
// The steady ramp (numerics.quasi_static_lag = steady_ramp, the default): on
// a ramp the state moves at v = (dp/dt) u_1, and the absorbing outer
// boundary's dashpots push back on it with -W v; sigma_0 then also carries
// (dp/dt) sigma_2, the static response to that traction, which makes
//     sigma_0 + p(t) sigma_1,  v = (dp/dt) u_1
// an exact solution of the ramp at every t (inertia-free: dv/dt = 0). A run
// from rest tends to it after a few transits; its wall stress lags the static
// one by (dp/dt) sigma_2, ~ rho c_d a^2 / (mu R t) of p.
// The first nucleation pressure p_1 is the lowest p at which a vertex's
// star-averaged stress (as the engine's crack growth evaluates it) gives a
// crack request of (8) above its strength (fracture::crack_requests). The
// dynamic run starts at the time where p = gamma p_1 (gamma < 1) from this
// state.
#include <Eigen/Core>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sdgfrac/engine/realisation.hpp"
#include "sdgfrac/engine/realisation_spec.hpp"
#include "sdgfrac/fracture/crack_interface_state.hpp"
#include "sdgfrac/mesh/mesh.hpp"
#include "sdgfrac/sdg/elastic_state.hpp"
#include "sdgfrac/sdg/elastodynamics_run.hpp"
#include "sdgfrac/sdg/front_solution.hpp"
#include "sdgfrac/statics/static_elasticity.hpp"
#include "sdgfrac/statics/triangle_locator.hpp"

namespace sdgfrac {

/// auto: on when t_r >= this many wave transit times.
inline constexpr double quasi_static_auto_ratio = 10.0;

/// The slowest wave's transit from the wall to the farthest point of the
/// domain: (domain_size / sqrt 2 - a) / c_s [s].
double wave_transit_time(const RealisationSpec& spec);

/// Whether the spec asks for a quasi-static start: on, or auto with
/// t_r >= quasi_static_auto_ratio * wave_transit_time.
bool quasi_static_start_requested(const RealisationSpec& spec);

enum class PerforationBranch { closed, open };

/// The static state of one mesh along the two linear branches.
class QuasiStaticField {
 public:
  QuasiStaticField(const RealisationSpec& spec, const mesh::Mesh& mesh);

  const mesh::Mesh& mesh() const { return mesh_; }
  double closing_pressure() const { return closing_pressure_; }  ///< p_c
  double opening_pressure() const { return opening_pressure_; }  ///< p_open

  /// sigma at vertex v at pressure p on a branch: the star average of the
  /// triangles' values at v (area-weighted, as fracture::vertex_stress).
  Eigen::Matrix2d vertex_stress(int v, double p, PerforationBranch branch) const;
  /// With numerics.quasi_static_stress = stationary: sigma_0 + p sigma_1 on a
  /// front of the run's order (v = 0); otherwise none.
  std::optional<sdg::FrontSolution> stationary_front(double p, PerforationBranch branch) const;
  /// The state (sigma_0 + p sigma_1, dp/dt u_1) at a point of the mesh.
  sdg::State state_at(const mesh::Point& x, double p, double dpdt, PerforationBranch branch) const;
  /// The perforation faces' displacement jump delta = u- - u+ at parameter
  /// xi of perforation edge e, in the edge's local frame (normal, tangent).
  Eigen::Vector2d perforation_jump(int edge, double xi, double p, PerforationBranch branch) const;

 private:
  struct Branch {
    statics::StaticField in_situ, unit;  ///< the static correction of sigma_0, and the unit field
    /// numerics.quasi_static_stress = stationary: the scheme's stationary
    /// stress sigma_0 (whole, the Kirsch part included) and sigma_1 on the front
    /// of the run's order.
    std::optional<sdg::FrontSolution> stationary_0, stationary_1;
  };
  void add_stationary_stress(Branch& branch, bool open);
  const Branch& branch(PerforationBranch b) const { return b == PerforationBranch::closed ? closed_ : open_; }
  Eigen::Vector2d side_displacement(const statics::StaticField& f, int edge, int side, const mesh::Point& x) const;

  RealisationSpec spec_;
  const mesh::Mesh& mesh_;
  Branch closed_, open_;
  std::shared_ptr<const statics::TriangleLocator> locator_;
  double closing_pressure_ = 0, opening_pressure_ = 0;
};

/// The first vertex to nucleate as the pressure rises, and its pressure p_1
/// (+inf and -1 when none does up to p_max).
struct NucleationPrediction {
  double pressure = std::numeric_limits<double>::infinity();
  int vertex = -1;
};

/// p_1: the lowest p in [0, p_max] at which some vertex off the outer
/// boundary has a crack request (fracture::crack_requests with its strength
/// and beta_s) not served by the perforation through it; on the closed
/// branch up to p_c, the open one from p_open, either between. Resolved by a
/// scan of 64 steps and bisection to 1e-9 p_max.
NucleationPrediction predict_first_nucleation(const QuasiStaticField& field, const std::vector<double>& strength,
                                              const RealisationSpec& spec);

/// What the realisation did about a quasi-static start (recorded in the result).
struct QuasiStaticRecord {
  bool requested = false;  ///< numerics.quasi_static_start on, or auto and the ramp is slow
  bool used = false;       ///< the run started from the quasi-static state
  std::string note;        ///< why (not), in words
  double gamma = 0;
  double nucleation_pressure = std::numeric_limits<double>::quiet_NaN();  ///< p_1 [Pa]
  int nucleation_vertex = -1;
  double closing_pressure = std::numeric_limits<double>::quiet_NaN();  ///< p_c [Pa]
  double opening_pressure = std::numeric_limits<double>::quiet_NaN();  ///< p_open [Pa]
  double start_pressure = 0;                                           ///< p(t_0) [Pa]
  double start_time = 0;                                               ///< t_0 [s]
  PerforationBranch branch = PerforationBranch::closed;
};

/// The start decision from the prediction: p_target = gamma min(p_1, p_max);
/// on the closed branch if p_target <= p_c, on the open one if >= p_open,
/// else at p_c on the closed branch; t_0 = t_r p_start / p_max. Not used
/// when t_0 is 0 (p_1 = 0) or not before the end time.
QuasiStaticRecord plan_quasi_static_start(const RealisationSpec& spec, const QuasiStaticField& field,
                                          const NucleationPrediction& prediction);

/// Applies a used plan: the run starts on the flat front t_0 from
/// field.state_at(x, p_0, dp/dt, branch) (projected onto the front), and the
/// perforation points from the static jump at t_0. `field` must outlive the run.
void apply_quasi_static_start(const QuasiStaticRecord& plan, const QuasiStaticField& field, const RealisationSpec& spec,
                              sdg::RunSetup& setup, fracture::InterfaceState& cracks);

/// The plan's record in the result: the start's metrics (the predicted vertex
/// in the field's mesh's numbers) and its note.
void record_quasi_static_start(const QuasiStaticRecord& plan, RealisationResult& result);

}  // namespace sdgfrac
