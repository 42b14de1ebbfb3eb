// The quasi-static start (quasi_static_start.hpp, docs/quasi-static-start.md).
#include "sdgfrac/engine/quasi_static_start.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "sdgfrac/engine/wellbore_boundary.hpp"
#include "sdgfrac/fracture/crack_growth.hpp"
#include "sdgfrac/fracture/interface_state.hpp"
#include "sdgfrac/fracture/nucleation.hpp"
#include "sdgfrac/sdg/compatibility_projection.hpp"
#include "sdgfrac/statics/triangle_locator.hpp"

namespace sdgfrac {
namespace {

constexpr int static_order = 2;  // P2: its stresses are linear per triangle, exact in the P1 front

Eigen::Matrix2d as_matrix(const Eigen::Vector3d& s) {
  Eigen::Matrix2d m;
  m << s[0], s[2], s[2], s[1];
  return m;
}

double normal_stress(const Eigen::Vector3d& s, const Eigen::Vector2d& n) {
  return s[0] * n.x() * n.x() + s[1] * n.y() * n.y() + 2 * s[2] * n.x() * n.y();
}

// Points along perforation edge e where the crack interface keeps its state.
std::vector<double> interface_points() { return fracture::gauss_legendre(3).points; }

/// The wall's load as the dynamic run applies it: with numerics.curved_wall
/// the chords stand in for the circle (docs/formulation.md, "Curved wall"), so
/// a traction sigma(x) c and the pressure act on the circle's normal
/// c = -x / |x|, not on the chord's.
Eigen::Vector2d wall_normal(const RealisationSpec& spec, const mesh::Point& x, const Eigen::Vector2d& chord_normal) {
  return spec.numerics.curved_wall ? wellbore_wall_normal(x) : chord_normal;
}

statics::TractionField wall_traction(const RealisationSpec& spec, statics::StressField sigma) {
  return [&spec, sigma = std::move(sigma)](const mesh::Point& x, const Eigen::Vector2d& n) -> Eigen::Vector2d {
    const Eigen::Vector3d s = sigma(x);
    const Eigen::Vector2d c = wall_normal(spec, x, n);
    return {s[0] * c.x() + s[2] * c.y(), s[2] * c.x() + s[1] * c.y()};
  };
}

statics::TractionField wall_pressure(const RealisationSpec& spec) {  // unit pressure: t = -c
  return
      [&spec](const mesh::Point& x, const Eigen::Vector2d& n) -> Eigen::Vector2d { return -wall_normal(spec, x, n); };
}

/// Whether the state carries the ramp's lag: the steady ramp against an
/// absorbing outer boundary (a traction boundary has no dashpots).
bool with_ramp_lag(const RealisationSpec& spec) {
  return spec.numerics.quasi_static_lag == QuasiStaticLag::steady_ramp &&
         spec.numerics.outer_boundary == OuterBoundary::absorbing;
}

/// The steady ramp's load on the absorbing outer boundary (docs/quasi-static-start.md,
/// "The steady ramp"): the dashpot traction -W v of the ramp velocity v = (dp/dt) u_1,
/// u_1 the unit field's displacement.
statics::TractionField ramp_dashpot_load(const RealisationSpec& spec, const statics::StaticField& unit) {
  const double dpdt = spec.loading.peak_pressure / spec.loading.ramp_time;
  return [&spec, &unit, dpdt](const mesh::Point& x, const Eigen::Vector2d& n) -> Eigen::Vector2d {
    return sdg::dashpot_traction(spec.material, n, dpdt * unit.displacement_at(x));
  };
}

/// One branch's two static fields (docs/quasi-static-start.md, "Two linear
/// branches"): closed, no slits and the wall under the unit pressure; open,
/// slits whose faces carry it too. The unit field is solved first, then the
/// in-situ correction (wall, and open faces, made traction-free at p = 0),
/// which with the steady ramp also carries the outer dashpots' force of the
/// unit field's velocity. Returns (correction, unit).
std::pair<statics::StaticField, statics::StaticField> solve_branch(const RealisationSpec& spec, const mesh::Mesh& mesh,
                                                                   PerforationBranch branch) {
  const bool open = branch == PerforationBranch::open;
  // Slits: every perforation edge (the default, empty) or none.
  std::vector<bool> slits = open ? std::vector<bool>{} : std::vector<bool>(mesh.edge_count(), false);
  const statics::StaticProblem problem(mesh, spec.material, static_order, std::move(slits));
  const auto gauge = spec.numerics.outer_boundary == OuterBoundary::absorbing ? statics::RigidBodyGauge::outer_impedance
                                                                              : statics::RigidBodyGauge::zero_momentum;
  const statics::StressField minus_in_situ = [&spec](const mesh::Point& x) -> Eigen::Vector3d {
    return -wellbore_initial_state(spec, x).head<3>();
  };
  statics::StaticLoad unit = open ? statics::StaticLoad::unit_wellbore_pressure() : statics::StaticLoad{};
  unit.wall = wall_pressure(spec);
  statics::StaticLoad correction;
  correction.wall = wall_traction(spec, minus_in_situ);
  if (open) correction.perforation = statics::traction_of(minus_in_situ);
  statics::StaticField unit_field = problem.solve(unit, gauge);
  if (with_ramp_lag(spec)) correction.outer = ramp_dashpot_load(spec, unit_field);
  statics::StaticField in_situ = problem.solve(correction, gauge);
  return {std::move(in_situ), std::move(unit_field)};
}
}  // namespace

double wave_transit_time(const RealisationSpec& spec) {
  const double reach = spec.geometry.domain_size / std::numbers::sqrt2 - spec.geometry.wellbore_radius;
  return reach / spec.material.shear_speed();
}

bool quasi_static_start_requested(const RealisationSpec& spec) {
  switch (spec.numerics.quasi_static_start) {
    case QuasiStaticStart::off: return false;
    case QuasiStaticStart::on: return true;
    case QuasiStaticStart::automatic: break;
  }
  return spec.loading.ramp_time >= quasi_static_auto_ratio * wave_transit_time(spec);
}

QuasiStaticField::QuasiStaticField(const RealisationSpec& spec, const mesh::Mesh& mesh)
    : spec_(spec),
      mesh_(mesh),
      closed_{[&] {
        auto [in_situ, unit] = solve_branch(spec, mesh, PerforationBranch::closed);
        return Branch{std::move(in_situ), std::move(unit), std::nullopt, std::nullopt};
      }()},
      open_{[&] {
        auto [in_situ, unit] = solve_branch(spec, mesh, PerforationBranch::open);
        return Branch{std::move(in_situ), std::move(unit), std::nullopt, std::nullopt};
      }()} {
  // p_c: the closed branch's bonded normal traction sigma_nn(p) = s0 + p s1
  // reaches the open faces' -p at a perforation point: p = -s0 / (1 + s1).
  // p_open: the open branch's opening delta_n(p) = d0 + p d1 >= 0 at every point.
  closing_pressure_ = std::numeric_limits<double>::infinity();
  opening_pressure_ = 0;
  for (std::size_t e = 0; e < mesh.edge_count(); ++e) {
    if (mesh.edges[e].tag != mesh::EdgeTag::perforation) continue;
    const fracture::EdgeFrame frame = fracture::edge_frame(mesh, static_cast<int>(e));
    for (double xi : interface_points()) {
      const mesh::Point x = frame.origin + xi * frame.length * frame.tangent;
      Eigen::Vector3d s0 = wellbore_initial_state(spec, x).head<3>(), s1 = Eigen::Vector3d::Zero();
      for (int side = 0; side < 2; ++side) {
        const int t = mesh.edges[e].triangles[side];
        const Eigen::Vector3d L = statics::barycentric_coordinates(mesh, t, x);
        s0 += 0.5 * closed_.in_situ.stress(t, L);
        s1 += 0.5 * closed_.unit.stress(t, L);
      }
      const double sn0 = normal_stress(s0, frame.n), sn1 = normal_stress(s1, frame.n);
      if (sn0 >= 0)
        closing_pressure_ = 0;
      else if (1 + sn1 > 0)
        closing_pressure_ = std::min(closing_pressure_, -sn0 / (1 + sn1));
      const double d0 = perforation_jump(static_cast<int>(e), xi, 0.0, PerforationBranch::open)[0];
      const double d1 = perforation_jump(static_cast<int>(e), xi, 1.0, PerforationBranch::open)[0] - d0;
      if (d0 < 0)
        opening_pressure_ = d1 > 0 ? std::max(opening_pressure_, -d0 / d1) : std::numeric_limits<double>::infinity();
    }
  }
  if (spec.numerics.quasi_static_stress == QuasiStaticStress::stationary) {
    locator_ = std::make_shared<statics::TriangleLocator>(mesh);
    add_stationary_stress(closed_, false);
    add_stationary_stress(open_, true);
  }
}

void QuasiStaticField::add_stationary_stress(Branch& branch, bool open) {
  // The loads of the dynamic run (wellbore_boundary) at p = 0, and those of
  // a unit pressure alone: the stationary stress is linear in them.
  const sdg::BoundaryConditions at_rest = [&] {
    sdg::BoundaryConditions bc = wellbore_boundary(spec_);
    bc.wellbore.traction = {};  // p = 0
    bc.perforation_pressure = [](double) { return 0.0; };
    return bc;
  }();
  const sdg::BoundaryConditions unit = [&] {
    sdg::BoundaryConditions bc = wellbore_boundary(spec_);
    const auto one = [](double) { return 1.0; };
    const auto true_normal = bc.wellbore.true_normal;
    bc.wellbore = sdg::BoundaryCondition::pressure(one);
    bc.wellbore.true_normal = true_normal;
    bc.perforation_pressure = one;
    bc.outer.traction = {};  // the far field carries no part of the unit pressure's
    bc.outer.exterior = {};
    return bc;
  }();
  std::vector<char> free_faces(mesh_.edge_count(), 0);
  if (open)
    for (std::size_t e = 0; e < mesh_.edge_count(); ++e)
      free_faces[e] = mesh_.edges[e].tag == mesh::EdgeTag::perforation && mesh_.edges[e].triangles[1] >= 0;
  const int order = spec_.numerics.order;
  const sdg::CompatibilityProjection projection(mesh_, sdg::ElasticMedium::from(spec_.material), order, at_rest,
                                                std::move(free_faces));
  // Each from the P2 stress (on the front of the run's order) to the nearest
  // stationary state of the scheme under the same loads.
  auto stationary = [&](const statics::StaticField& fe, bool with_kirsch, const Eigen::VectorXd& forces) {
    sdg::FrontSolution front(order, mesh_.triangle_count());
    front.project(mesh_, [&](const mesh::Point& x) {
      sdg::State q = with_kirsch ? wellbore_initial_state(spec_, x) : sdg::State::Zero();
      q.head<3>() += fe.stress_at(x);
      q.tail<2>().setZero();
      return q;
    });
    projection.nearest_stationary(forces, front);
    return front;
  };
  Eigen::VectorXd forces_0 = projection.stationary_forces(at_rest, 0.0);
  if (with_ramp_lag(spec_)) {  // sigma_0 carries the steady ramp's dashpot force on the outer boundary
    sdg::BoundaryConditions dashpots;
    const statics::TractionField load = ramp_dashpot_load(spec_, branch.unit);
    dashpots.outer.traction = [&load](const mesh::Point& x, double, const Eigen::Vector2d& n) { return load(x, n); };
    forces_0 += projection.stationary_forces(dashpots, 0.0);
  }
  branch.stationary_0.emplace(stationary(branch.in_situ, true, forces_0));
  branch.stationary_1.emplace(stationary(branch.unit, false, projection.stationary_forces(unit, 0.0)));
}

std::optional<sdg::FrontSolution> QuasiStaticField::stationary_front(double p, PerforationBranch b) const {
  const Branch& f = branch(b);
  if (!f.stationary_0) return std::nullopt;
  sdg::FrontSolution front = *f.stationary_0;
  for (std::size_t k = 0; k < front.data().size(); ++k) front.coefficients(0)[k] += p * f.stationary_1->data()[k];
  return front;
}

Eigen::Matrix2d QuasiStaticField::vertex_stress(int v, double p, PerforationBranch b) const {
  const Branch& f = branch(b);
  if (f.stationary_0)
    return fracture::vertex_stress(mesh_, *f.stationary_0, v) + p * fracture::vertex_stress(mesh_, *f.stationary_1, v);
  const Eigen::Vector3d s = wellbore_initial_state(spec_, mesh_.vertices[v]).head<3>() + f.in_situ.vertex_stress(v) +
                            p * f.unit.vertex_stress(v);
  return as_matrix(s);
}

sdg::State QuasiStaticField::state_at(const mesh::Point& x, double p, double dpdt, PerforationBranch b) const {
  const Branch& f = branch(b);
  sdg::State q = wellbore_initial_state(spec_, x);
  q.tail<2>() += dpdt * f.unit.displacement_at(x);
  if (f.stationary_0) {
    const statics::MeshLocation at = locator_->locate(x);
    if (at.triangle < 0) throw std::invalid_argument("QuasiStaticField::state_at: point outside the mesh");
    q.head<3>() = f.stationary_0->evaluate(at.triangle, at.barycentric).head<3>() +
                  p * f.stationary_1->evaluate(at.triangle, at.barycentric).head<3>();
    return q;
  }
  q.head<3>() += f.in_situ.stress_at(x) + p * f.unit.stress_at(x);
  return q;
}

Eigen::Vector2d QuasiStaticField::side_displacement(const statics::StaticField& f, int edge, int side,
                                                    const mesh::Point& x) const {
  const int t = mesh_.edges[edge].triangles[side];
  return f.displacement(t, statics::barycentric_coordinates(mesh_, t, x));
}

Eigen::Vector2d QuasiStaticField::perforation_jump(int edge, double xi, double p, PerforationBranch b) const {
  const Branch& f = branch(b);
  const fracture::EdgeFrame frame = fracture::edge_frame(mesh_, edge);
  const mesh::Point x = frame.origin + xi * frame.length * frame.tangent;
  // delta = u- - u+, side + = triangles[0], side - = triangles[1] (interface_state.hpp).
  Eigen::Vector2d jump = Eigen::Vector2d::Zero();
  for (const statics::StaticField* field : {&f.in_situ, &f.unit}) {
    const double scale = field == &f.in_situ ? 1.0 : p;
    jump += scale * (side_displacement(*field, edge, 1, x) - side_displacement(*field, edge, 0, x));
  }
  return frame.to_local(jump);
}

NucleationPrediction predict_first_nucleation(const QuasiStaticField& field, const std::vector<double>& strength,
                                              const RealisationSpec& spec) {
  const mesh::Mesh& m = field.mesh();
  const double p_max = spec.loading.peak_pressure, p_c = field.closing_pressure(), p_open = field.opening_pressure();
  const double served_angle = fracture::GrowthOptions{}.satisfied_angle;
  // The line of the perforation through an interior perforation vertex (its
  // requests along it are served by the perforation; fracture::CrackGrowth).
  auto perforation_line = [&m](int v) -> double {
    for (int k = m.vertex_edge_offset[v]; k < m.vertex_edge_offset[v + 1]; ++k) {
      const mesh::Edge& e = m.edges[m.vertex_edges[k]];
      if (e.tag != mesh::EdgeTag::perforation) continue;
      const mesh::Point d = m.vertices[e.vertices[1]] - m.vertices[e.vertices[0]];
      return std::atan2(d.y(), d.x());
    }
    return std::nan("");
  };
  auto requests_at = [&](int v, double p, PerforationBranch b, double line) {
    auto r =
        fracture::crack_requests(field.vertex_stress(v, p, b), fracture::shear_criterion(spec.damage), strength[v]);
    if (std::isfinite(line))
      std::erase_if(r, [&](const auto& q) { return fracture::line_misalignment(q.crack_angle, line) <= served_angle; });
    return !r.empty();
  };
  auto nucleates = [&](int v, double p, double line) {
    if (p <= p_c && requests_at(v, p, PerforationBranch::closed, line)) return true;
    if (p >= p_open && requests_at(v, p, PerforationBranch::open, line)) return true;
    if (p > p_c && p < p_open)  // partly open: either branch (conservative)
      return requests_at(v, p, PerforationBranch::closed, line) || requests_at(v, p, PerforationBranch::open, line);
    return false;
  };
  constexpr int steps = 64;
  NucleationPrediction best;
  for (int v = 0; v < static_cast<int>(m.vertex_count()); ++v) {
    const std::uint32_t tag = m.vertex_tags[v];
    if (tag & mesh::vertex_outer_boundary) continue;  // no requests there (run_realisation)
    const bool through =
        (tag & mesh::vertex_perforation) && !(tag & (mesh::vertex_perforation_tip | mesh::vertex_wellbore_wall));
    const double line = through ? perforation_line(v) : std::nan("");
    double lo = -1, hi = -1;
    for (int k = 0; k <= steps; ++k) {
      const double p = p_max * k / steps;
      if (p > best.pressure) break;  // cannot beat the best vertex so far
      if (nucleates(v, p, line)) {
        hi = p, lo = k > 0 ? p_max * (k - 1) / steps : p;
        break;
      }
    }
    if (hi < 0) continue;
    while (hi - lo > 1e-9 * p_max) {
      const double mid = 0.5 * (lo + hi);
      (nucleates(v, mid, line) ? hi : lo) = mid;
    }
    if (hi < best.pressure) best = {hi, v};
  }
  return best;
}

QuasiStaticRecord plan_quasi_static_start(const RealisationSpec& spec, const QuasiStaticField& field,
                                          const NucleationPrediction& prediction) {
  QuasiStaticRecord r;
  r.requested = true;
  r.gamma = spec.numerics.quasi_static_gamma;
  r.nucleation_pressure = prediction.pressure;
  r.nucleation_vertex = prediction.vertex;
  r.closing_pressure = field.closing_pressure();
  r.opening_pressure = field.opening_pressure();
  const double p_max = spec.loading.peak_pressure;
  const double target = r.gamma * std::min(prediction.pressure, p_max);
  if (target <= r.closing_pressure) {
    r.branch = PerforationBranch::closed, r.start_pressure = target;
  } else if (target >= r.opening_pressure) {
    r.branch = PerforationBranch::open, r.start_pressure = target;
  } else {
    r.branch = PerforationBranch::closed, r.start_pressure = r.closing_pressure;
    r.note = "perforations partly open at gamma p_1: start at p_c, ";
  }
  r.start_time = spec.loading.ramp_time * r.start_pressure / p_max;
  if (!(r.start_time > 0)) {
    r.note += "no quasi-static stretch (p_start = 0): full run from t = 0";
    r.start_time = 0, r.start_pressure = 0;
    return r;
  }
  if (!(r.start_time < spec.numerics.end_time)) {
    r.note += "t_0 not before the end time: full run from t = 0";
    r.start_time = 0, r.start_pressure = 0;
    return r;
  }
  r.used = true;
  r.note += r.branch == PerforationBranch::open ? "started on the open branch" : "started on the closed branch";
  return r;
}

void apply_quasi_static_start(const QuasiStaticRecord& plan, const QuasiStaticField& field, const RealisationSpec& spec,
                              sdg::RunSetup& setup, fracture::InterfaceState& cracks) {
  if (!plan.used) return;
  const double p0 = plan.start_pressure, dpdt = spec.loading.peak_pressure / spec.loading.ramp_time;
  const PerforationBranch branch = plan.branch;
  setup.start_time = plan.start_time;
  setup.initial = [&field, p0, dpdt, branch](const mesh::Point& x) { return field.state_at(x, p0, dpdt, branch); };
  cracks.start_perforations(plan.start_time, [&field, p0, branch](int edge, double xi) {
    return field.perforation_jump(edge, xi, p0, branch);
  });
}

void record_quasi_static_start(const QuasiStaticRecord& plan, RealisationResult& result) {
  Metrics& m = result.metrics;
  m.quasi_static_start = plan.used ? 1 : 0;
  m.start_time = plan.start_time;
  m.start_pressure = plan.start_pressure;
  m.predicted_nucleation_pressure = plan.nucleation_pressure;
  m.predicted_nucleation_vertex = plan.nucleation_vertex;
  result.quasi_static_note = plan.note;
}

}  // namespace sdgfrac
