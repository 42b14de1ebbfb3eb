// Physics checks of whole fracturing runs (issue 4, "Verification"):
//  - crack tips never run faster than the Rayleigh speed,
//  - a single perforation under a slow isotropic load grows along its axis,
//  - energy balance W = K + U + D at the end of a fracturing run.
//
// Everything comes from run_realisation's result: the mesh, the crack
// network at the end and the growth events (which vertex made which crack
// edge when, in which tent).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numbers>
#include <queue>
#include <vector>

#include "sdgfrac/engine/realisation.hpp"
#include "sdgfrac/fracture/interface_state.hpp"
#include "sdgfrac/mesh/wellbore_mesh.hpp"

using namespace sdgfrac;

namespace {

/// Rayleigh speed ratio c_R / c_s for Poisson ratio nu, from the Rayleigh
/// equation (2 - x^2)^2 = 4 sqrt(1 - x^2) sqrt(1 - k^2 x^2), k = c_s / c_d,
/// by bisection on (0, 1) (independent of the engine).
double rayleigh_ratio(double nu) {
  const double k2 = (1 - 2 * nu) / (2 * (1 - nu));  // (c_s / c_d)^2
  auto f = [k2](double x) {
    const double x2 = x * x;
    return (2 - x2) * (2 - x2) - 4 * std::sqrt(1 - x2) * std::sqrt(1 - k2 * x2);
  };
  double lo = 0.5, hi = 0.999999;  // f < 0 between 0 and x_R, f > 0 above, for 0 <= nu < 0.5
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

/// A finished run and, per mesh edge, when and in which tent it became a
/// crack (perforations: time 0, before every tent).
struct FinishedRun {
  RealisationResult result;
  std::map<int, double> made;             ///< crack edge -> time made
  std::map<int, std::int64_t> made_tent;  ///< crack edge -> tent that made it (-1: perforation)
};

int edge_between(const mesh::Mesh& mesh, int a, int b) {
  for (int k = mesh.vertex_edge_offset[static_cast<std::size_t>(a)];
       k < mesh.vertex_edge_offset[static_cast<std::size_t>(a) + 1]; ++k) {
    const int e = mesh.vertex_edges[static_cast<std::size_t>(k)];
    const auto& v = mesh.edges[static_cast<std::size_t>(e)].vertices;
    if ((v[0] == a && v[1] == b) || (v[0] == b && v[1] == a)) return e;
  }
  return -1;
}

FinishedRun finished_run(const RealisationSpec& spec) {
  FinishedRun r{run_realisation(spec), {}, {}};
  const mesh::Mesh& mesh = r.result.mesh;
  for (const auto& ev : r.result.growth_events) {
    EXPECT_EQ(r.made.count(ev.edge), 0u) << "edge " << ev.edge << " made twice";
    r.made[ev.edge] = ev.time;
    r.made_tent[ev.edge] = ev.tent;
  }
  for (const auto& pair : r.result.cracks.edges) {
    const int e = edge_between(mesh, pair[0], pair[1]);
    EXPECT_GE(e, 0);
    if (mesh.edges[static_cast<std::size_t>(e)].tag == mesh::EdgeTag::perforation) {
      r.made[e] = 0.0;
      r.made_tent[e] = -1;
    } else {
      EXPECT_EQ(r.made.count(e), 1u) << "crack edge " << e << " without a growth event";
    }
  }
  EXPECT_EQ(r.made.size(), r.result.cracks.edges.size()) << "an event for an edge that is no crack";
  return r;
}

bool on_wall(const mesh::Mesh& mesh, int v) {
  return mesh.vertex_tags[static_cast<std::size_t>(v)] & mesh::vertex_wellbore_wall;
}

/// Crack edges (any D) connected to perforation k through crack edges and
/// vertices off the wellbore wall, perforation edges included.
std::vector<int> connected_to_perforation(const FinishedRun& r, int k) {
  const mesh::Mesh& mesh = r.result.mesh;
  std::vector<char> seen_vertex(mesh.vertices.size(), 0), seen_edge(mesh.edges.size(), 0);
  std::queue<int> todo;
  std::vector<int> out;
  for (const auto& [e, t] : r.made) {
    const mesh::Edge& edge = mesh.edges[static_cast<std::size_t>(e)];
    if (edge.tag == mesh::EdgeTag::perforation && edge.perforation == k) {
      seen_edge[static_cast<std::size_t>(e)] = 1;
      out.push_back(e);
      for (int v : edge.vertices)
        if (!on_wall(mesh, v) && !seen_vertex[static_cast<std::size_t>(v)]) {
          seen_vertex[static_cast<std::size_t>(v)] = 1;
          todo.push(v);
        }
    }
  }
  while (!todo.empty()) {
    const int v = todo.front();
    todo.pop();
    for (int i = mesh.vertex_edge_offset[static_cast<std::size_t>(v)];
         i < mesh.vertex_edge_offset[static_cast<std::size_t>(v) + 1]; ++i) {
      const int e = mesh.vertex_edges[static_cast<std::size_t>(i)];
      if (seen_edge[static_cast<std::size_t>(e)] || !r.made.count(e)) continue;
      seen_edge[static_cast<std::size_t>(e)] = 1;
      out.push_back(e);
      for (int w : mesh.edges[static_cast<std::size_t>(e)].vertices)
        if (!on_wall(mesh, w) && !seen_vertex[static_cast<std::size_t>(w)]) {
          seen_vertex[static_cast<std::size_t>(w)] = 1;
          todo.push(w);
        }
    }
  }
  return out;
}

/// One tip advance: an event made the crack edge A -> B at time t (B the
/// vertex the crack reaches); the crack had reached A at t_A, the earliest
/// time one of A's other crack edges was made (0 for a perforation). "Other
/// crack edges" are those A had when the event happened, i.e. made by an
/// earlier tent. A is the event's vertex V when V was on a crack (at_tip);
/// when a fresh V joined a crack at its far end W (from_vertex = W), A = W.
struct TipStep {
  int edge = -1, from = -1;
  bool joining = false;
  double length = 0, t_from = 0, t_to = 0;
  double speed() const { return t_to > t_from ? length / (t_to - t_from) : std::numeric_limits<double>::infinity(); }
};

/// When the crack reached vertex a before the event `ev` (made by tent
/// ev.tent) and other than ev's own edge; infinity when a had no crack edge.
double reached_before(const FinishedRun& r, int a, const GrowthEvent& ev) {
  const mesh::Mesh& mesh = r.result.mesh;
  double t = std::numeric_limits<double>::infinity();
  for (int i = mesh.vertex_edge_offset[static_cast<std::size_t>(a)];
       i < mesh.vertex_edge_offset[static_cast<std::size_t>(a) + 1]; ++i) {
    const int e = mesh.vertex_edges[static_cast<std::size_t>(i)];
    if (e == ev.edge) continue;
    auto it = r.made.find(e);
    if (it != r.made.end() && r.made_tent.at(e) < ev.tent) t = std::min(t, it->second);
  }
  return t;
}

std::vector<TipStep> tip_steps(const FinishedRun& r, const std::vector<int>& edges_in_scope) {
  const mesh::Mesh& mesh = r.result.mesh;
  std::vector<char> in_scope(mesh.edges.size(), 0);
  for (int e : edges_in_scope) in_scope[static_cast<std::size_t>(e)] = 1;
  std::vector<TipStep> steps;
  for (const GrowthEvent& ev : r.result.growth_events) {
    if (!in_scope[static_cast<std::size_t>(ev.edge)]) continue;
    const auto& ends = mesh.edges[static_cast<std::size_t>(ev.edge)].vertices;
    const int far = ends[0] == ev.vertex ? ends[1] : ends[0];
    TipStep s;
    s.edge = ev.edge;
    if (ev.at_tip) {
      s.from = ev.vertex;
    } else if (std::isfinite(reached_before(r, far, ev))) {
      s.from = far, s.joining = true;  // a nucleus at V joining the crack at W
    } else {
      continue;  // a free nucleus: no tip moved
    }
    s.t_from = reached_before(r, s.from, ev);
    EXPECT_TRUE(std::isfinite(s.t_from)) << "a tip event at a vertex on no crack";
    EXPECT_EQ(ev.from_vertex, s.from) << "the event names another crack vertex";
    s.length =
        (mesh.vertices[static_cast<std::size_t>(ends[0])] - mesh.vertices[static_cast<std::size_t>(ends[1])]).norm();
    s.t_to = ev.time;
    steps.push_back(s);
  }
  return steps;
}

/// The paper's problem on a coarse mesh, overdriven: p_max = 40 MPa reached
/// in 10 us, Weibull strengths (seed 7), 120 us simulated; (8) as printed
/// with beta_s = 1 (the model these checks and their figures in
/// docs/fracture.md were made with, pinned since the defaults changed).
RealisationSpec paper_model_spec() {
  RealisationSpec spec;
  spec.damage.shear_drive = ShearDrive::paper;
  spec.damage.beta_s = 1.0;
  spec.loading.peak_pressure = 40e6;
  return spec;
}

RealisationSpec fracturing_spec() {
  RealisationSpec spec = paper_model_spec();
  spec.mesh.h_min = 0.04;
  spec.mesh.h_max = 0.3;
  spec.numerics.end_time = 120e-6;
  spec.loading.ramp_time = 10e-6;
  spec.seeds.strength = 7;
  return spec;
}

/// One perforation along +x (length 0.25 m), isotropic in-situ stress
/// (r_s = 1), constant strength 6 MPa, p(t) ramped to 8 MPa over 400 us
/// (the half-domain transit is 0.4 m / c_d = 134 us) and held to 700 us.
/// The static Kirsch estimate of the wall's largest effective stress at p_max,
/// the shear R = (sigma_thetatheta - sigma_rr)/2 = p - sigma_h = 5.6 MPa, is
/// below the strength, yet the run does crack the wall (40 new crack edges,
/// 14 touching the wall, the rest microcracks): none of them joins the
/// perforation's network (the hole separates cracks that touch it), which
/// is what the checks below look at.
RealisationSpec single_perforation_spec() {
  RealisationSpec spec = paper_model_spec();
  spec.geometry.domain_size = 1.0;
  spec.geometry.perforation_count = 1;
  spec.geometry.perforation_length = 0.25;
  spec.in_situ.anisotropy = 1.0;
  spec.mesh.h_min = 0.03;
  spec.mesh.h_max = 0.15;
  spec.nucleation.model = NucleationModel::deterministic;
  spec.nucleation.deterministic_strength = 6e6;
  spec.loading.peak_pressure = 8e6;
  spec.loading.ramp_time = 400e-6;
  spec.numerics.end_time = 700e-6;
  return spec;
}

/// The single-perforation run, shared by the checks that look at it.
const FinishedRun& single_perforation_run() {
  static const FinishedRun r = finished_run(single_perforation_spec());
  return r;
}

struct SpeedSummary {
  std::size_t steps = 0, joining = 0, too_fast = 0, above_cd = 0, fully_damaged = 0;
  double fastest = 0, median = 0;
};

/// Rounding allowance of "speed <= c_R": the engine and this file compute
/// c_R by different bisections, and a step at the limit is |VW| / (t - t_V)
/// with t = t_V + |VW| / c_R up to round-off.
constexpr double speed_rounding = 1e-9;

/// Tip steps of the crack networks connected to the perforations.
SpeedSummary tip_speeds(const RealisationSpec& spec, const FinishedRun& r, double c_r) {
  std::vector<int> scope;  // crack edges connected to any perforation (networks may merge)
  for (int k = 0; k < spec.geometry.perforation_count; ++k)
    for (int e : connected_to_perforation(r, k)) scope.push_back(e);
  std::sort(scope.begin(), scope.end());
  scope.erase(std::unique(scope.begin(), scope.end()), scope.end());
  const std::vector<TipStep> steps = tip_steps(r, scope);
  std::map<int, double> damage;  // final mean D per crack edge
  for (std::size_t k = 0; k < r.result.cracks.edges.size(); ++k)
    damage[edge_between(r.result.mesh, r.result.cracks.edges[k][0], r.result.cracks.edges[k][1])] =
        r.result.cracks.damage[k];
  SpeedSummary out;
  out.steps = steps.size();
  std::vector<double> speeds;
  for (const TipStep& s : steps) {
    speeds.push_back(s.speed());
    out.fastest = std::max(out.fastest, s.speed());
    if (s.joining) ++out.joining;
    if (s.speed() > c_r * (1 + speed_rounding)) ++out.too_fast;
    if (s.speed() > spec.material.dilatational_speed()) ++out.above_cd;
    if (damage.at(s.edge) >= 0.99) ++out.fully_damaged;
  }
  std::sort(speeds.begin(), speeds.end());
  if (!speeds.empty()) out.median = speeds[speeds.size() / 2];
  std::printf(
      "tip steps %zu (%zu of them a nucleus joining a crack): faster than c_R = %.1f m/s: %zu, above "
      "c_d = %.1f m/s: %zu; median %.1f m/s, fastest %.1f m/s; %zu of the step edges fully damaged at the "
      "end; %lld requests deferred by the tip-speed limit\n",
      out.steps, out.joining, c_r, out.too_fast, spec.material.dilatational_speed(), out.above_cd, out.median,
      out.fastest, out.fully_damaged, static_cast<long long>(r.result.deferred_growth));
  return out;
}

double rayleigh_speed(const Material& m) { return rayleigh_ratio(m.poisson_ratio) * m.shear_speed(); }

/// Vertices of the new crack edges connected to perforation 0: largest angle
/// between (x - tip) and the perforation axis, over vertices farther than
/// `min_distance` from the tip; reach ahead of the tip along the axis.
struct ConeSummary {
  std::size_t new_edges = 0;
  double widest = 0, reach = 0;
};

ConeSummary cone(const RealisationSpec& spec, const FinishedRun& run, double min_distance) {
  const mesh::Mesh& mesh = run.result.mesh;
  const mesh::Point tip = mesh.vertices[static_cast<std::size_t>(mesh.perforation_tips.at(0))];
  const mesh::Point axis = mesh::perforation_direction(spec.geometry, 0);
  ConeSummary out;
  for (int e : connected_to_perforation(run, 0)) {
    const mesh::Edge& edge = mesh.edges[static_cast<std::size_t>(e)];
    if (edge.tag == mesh::EdgeTag::perforation) continue;
    ++out.new_edges;
    for (int v : edge.vertices) {
      const mesh::Point d = mesh.vertices[static_cast<std::size_t>(v)] - tip;
      out.reach = std::max(out.reach, d.dot(axis));
      if (d.norm() <= min_distance) continue;
      out.widest = std::max(out.widest, std::acos(std::clamp(d.dot(axis) / d.norm(), -1.0, 1.0)));
    }
  }
  std::size_t all_new = 0, at_wall = 0;
  for (const auto& [e, t] : run.made) {
    const mesh::Edge& edge = mesh.edges[static_cast<std::size_t>(e)];
    if (edge.tag == mesh::EdgeTag::perforation) continue;
    ++all_new;
    if (on_wall(mesh, edge.vertices[0]) || on_wall(mesh, edge.vertices[1])) ++at_wall;
  }
  std::printf("new crack edges: %zu, %zu of them at the wellbore wall\n", all_new, at_wall);
  std::printf(
      "perforation 0: %zu new crack edges connected, reach ahead of the tip %.3f m, widest angle from "
      "the axis beyond %.3f m of the tip %.1f deg\n",
      out.new_edges, out.reach, min_distance, out.widest * 180 / std::numbers::pi);
  return out;
}

/// The growth events of perforation 0's network, for the record.
void print_network_events(const FinishedRun& run) {
  const mesh::Mesh& mesh = run.result.mesh;
  const mesh::Point tip = mesh.vertices[static_cast<std::size_t>(mesh.perforation_tips.at(0))];
  std::vector<char> in(mesh.edges.size(), 0);
  for (int e : connected_to_perforation(run, 0)) in[static_cast<std::size_t>(e)] = 1;
  for (const GrowthEvent& ev : run.result.growth_events) {
    if (!in[static_cast<std::size_t>(ev.edge)]) continue;
    const auto& ends = mesh.edges[static_cast<std::size_t>(ev.edge)].vertices;
    const int far = ends[0] == ev.vertex ? ends[1] : ends[0];
    const mesh::Point a = mesh.vertices[static_cast<std::size_t>(ev.vertex)] - tip;
    const mesh::Point b = mesh.vertices[static_cast<std::size_t>(far)] - tip;
    std::printf("  t %7.2f us  V (%+.3f, %+.3f) -> (%+.3f, %+.3f)  request %6.1f deg  off %4.1f deg  s %.2f MPa  %s\n",
                ev.time * 1e6, a.x(), a.y(), b.x(), b.y(), ev.crack_angle * 180 / std::numbers::pi,
                ev.misalignment * 180 / std::numbers::pi, ev.effective_stress * 1e-6,
                ev.at_tip ? "tip" : (ev.from_vertex >= 0 ? "joins" : "nucleus"));
  }
}

}  // namespace

TEST(FractureRunChecks, RayleighSpeedOfTheReferenceMaterial) {
  // Independent values: nu = 0.25 gives the classical 0.9194; nu = 0.2 gives 0.9110.
  EXPECT_NEAR(rayleigh_ratio(0.25), 0.919402, 2e-6);
  EXPECT_NEAR(rayleigh_ratio(0.2), 0.9110, 1e-4);
}

// Slow loading: the perforation tip advances edge by edge, each step timed
// from the creation of the edge that brought the tip to V to the creation of
// the next one from V.
TEST(FractureRunChecks, CrackTipsUnderSlowLoadingStayBelowTheRayleighSpeed) {
  const RealisationSpec spec = single_perforation_spec();
  const FinishedRun& r = single_perforation_run();
  const SpeedSummary s = tip_speeds(spec, r, rayleigh_speed(spec.material));
  ASSERT_GE(s.steps, 3u) << "the perforation must grow for the check to mean anything";
  EXPECT_EQ(s.too_fast, 0u);
  EXPECT_LE(s.fastest, rayleigh_speed(spec.material) * (1 + speed_rounding));
}

// The paper's overdriven load (40 MPa in 10 us against strengths of a few
// MPa): the stress wave exceeds the strength wherever it arrives, but a crack
// tip still advances at most at c_R (the growth rule's tip-speed limit,
// docs/fracture.md).
TEST(FractureRunChecks, CrackTipsNeverRunFasterThanTheRayleighSpeed) {
  const RealisationSpec spec = fracturing_spec();
  const FinishedRun r = finished_run(spec);
  const SpeedSummary s = tip_speeds(spec, r, rayleigh_speed(spec.material));
  ASSERT_GT(s.steps, 5u) << "the run must fracture for the check to mean anything";
  EXPECT_EQ(s.too_fast, 0u);
  EXPECT_LE(s.fastest, rayleigh_speed(spec.material) * (1 + speed_rounding));
}

// Direction of growth beyond the tip's first cells: every vertex of the
// crack network grown from the perforation farther than 2 h_min from its tip
// lies within 20 deg of the axis (seen from the tip), and the crack has
// advanced at least 3 h_min.
TEST(FractureRunChecks, SinglePerforationGrowsAlongItsAxis) {
  const RealisationSpec spec = single_perforation_spec();
  const FinishedRun& r = single_perforation_run();
  print_network_events(r);
  const ConeSummary c = cone(spec, r, 2 * spec.mesh.h_min);
  ASSERT_GE(c.new_edges, 3u) << "the perforation must grow for the check to mean anything";
  EXPECT_GE(c.reach, 3 * spec.mesh.h_min);
  EXPECT_LE(c.widest, 20.0 * std::numbers::pi / 180);
}

// The whole network, the tip's first cells included, in a cone of
// half-angle nucleation.max_misalignment (30 deg) about the axis, seen from
// the tip. The bound: the problem is symmetric about the axis (isotropic
// in-situ stress and pressure), so a straight crack along it is what the
// requests ask for, up to the mesh's asymmetry; edge-restricted paths take
// edges within max_misalignment of the request, and a path of steps each
// within 30 deg of the axis stays in the 30 deg cone (the cone is convex).
// A side branch (the former 65 deg one) or a kink that runs away does not.
TEST(FractureRunChecks, SinglePerforationNetworkStaysInA30DegreeCone) {
  const RealisationSpec spec = single_perforation_spec();
  const FinishedRun& r = single_perforation_run();
  const ConeSummary c = cone(spec, r, 0.0);
  ASSERT_GE(c.new_edges, 3u);
  EXPECT_LE(c.widest, spec.nucleation.max_misalignment);
  for (const GrowthEvent& ev : r.result.growth_events) EXPECT_LE(ev.misalignment, spec.nucleation.max_misalignment);
}

// W = K + U + D at the end of the overdriven run, against the same run with
// no fracture (infinite strength: perforations only, D = 0), whose imbalance
// is the DG scheme's own upwind dissipation on this coarse mesh (a 10 us
// ramp is shorter than h_min / c_d = 13 us: poorly resolved, a few % of W).
// Tolerance: the fracturing run's imbalance must be >= 0 (the scheme only
// dissipates) and within 1.5 % of W of the intact run's: the numerical
// dissipation changes with the rougher cracked fields (observed: +0.85 % of
// W; the tolerance is that, with margin, not a derived bound). D is ~12 % of
// W here, so losing D from the books (imbalance 16 %), or counting it more
// than ~5 % short or ~20 % over, fails.
//
// The energy audit (numerics.energy_audit, docs/formulation.md) then
// accounts for the imbalance exactly: the scheme's discrete identity
// W_wall = Delta(K + U) + numerical dissipation + int s*.w over crack facets
// must close to round-off (tallies built from the solved traces, not from
// the energies), and the fracture layer's books (D and fluid work, from
// its points, trapezoidal in time) must agree with the kernel's s*.w.
TEST(FractureRunChecks, EnergyBalanceOfAFracturingRun) {
  RealisationSpec spec = fracturing_spec();
  spec.output.energy_interval = 0;
  spec.numerics.energy_audit = true;
  RealisationSpec intact = spec;
  intact.nucleation.model = NucleationModel::deterministic;
  intact.nucleation.deterministic_strength = 1e15;  // no crack ever nucleates
  const RealisationResult fr = run_realisation(spec), nr = run_realisation(intact);
  const Metrics &f = fr.metrics, &n = nr.metrics;
  for (const RealisationResult* r : {&fr, &nr}) {
    const EnergyAudit& a = r->energy_audit;
    const double w = r->metrics.input_work;
    std::printf(
        "audit: numerical %.4f (inflow %.4f, crack facets %.4f), interface work %.4f, bookkeeping %.3e, "
        "closure %.3e J/m\n",
        a.numerical_dissipation, a.inflow_dissipation, a.crack_facet_dissipation, a.interface_work,
        a.interface_bookkeeping, a.closure);
    ASSERT_TRUE(a.computed);
    EXPECT_GT(a.numerical_dissipation, 0.0);
    EXPECT_LT(std::abs(a.closure), 1e-9 * w);
    EXPECT_LT(std::abs(a.interface_bookkeeping), 5e-3 * w);
  }
  auto imbalance = [](const Metrics& m) {
    return (m.input_work - m.kinetic_energy - m.strain_energy - m.dissipated_energy) / m.input_work;
  };
  std::printf("fracturing: W %.4f K %.4f U %.4f D %.4f J/m, imbalance %.5f\n", f.input_work, f.kinetic_energy,
              f.strain_energy, f.dissipated_energy, imbalance(f));
  std::printf("intact:     W %.4f K %.4f U %.4f D %.4f J/m, imbalance %.5f\n", n.input_work, n.kinetic_energy,
              n.strain_energy, n.dissipated_energy, imbalance(n));
  ASSERT_GT(f.dissipated_energy, 0.05 * f.input_work) << "the run must fracture for the check to mean anything";
  EXPECT_EQ(n.dissipated_energy, 0.0);
  EXPECT_GE(imbalance(n), 0.0);
  EXPECT_LT(imbalance(n), 0.05);
  EXPECT_GE(imbalance(f), 0.0);
  EXPECT_NEAR(imbalance(f), imbalance(n), 0.015);
  EXPECT_NEAR(f.energy_balance_error, std::abs(imbalance(f)), 1e-12);
}

// Activation times from the edges' damage times (docs/design.md, "Metrics"; crack_metrics.hpp):
// an edge has a damage time exactly when it ended fully damaged, no earlier
// than the growth event that made it and no later than the run; active
// perforations have an activation time in the run, inactive ones none, and
// the breakdown pressure is p at the first activation.
TEST(FractureRunChecks, ActivationTimesComeFromWhenEdgesBecameFullyDamaged) {
  const RealisationSpec spec = fracturing_spec();
  const FinishedRun run = finished_run(spec);
  const RealisationResult& r = run.result;
  const CrackNetwork& net = r.cracks;
  ASSERT_EQ(net.damaged_at.size(), net.edges.size());
  std::size_t timed = 0;
  for (std::size_t i = 0; i < net.edges.size(); ++i) {
    EXPECT_EQ(std::isfinite(net.damaged_at[i]), net.damage[i] >= fracture::fully_damaged) << "edge " << i;
    if (!std::isfinite(net.damaged_at[i])) continue;
    ++timed;
    EXPECT_LE(net.damaged_at[i], spec.numerics.end_time * (1 + 1e-12));
    const auto it = run.made.find(edge_between(r.mesh, net.edges[i][0], net.edges[i][1]));
    if (it != run.made.end()) {
      EXPECT_GE(net.damaged_at[i], it->second) << "edge " << i;
    }
  }
  ASSERT_GT(timed, 10u) << "the run must fracture for the check to mean anything";
  double first = std::numeric_limits<double>::infinity();
  int active = 0;
  for (const PerforationMetrics& p : r.metrics.perforations) {
    EXPECT_EQ(p.active, std::isfinite(p.activation_time)) << "perforation " << p.index;
    if (!p.active) continue;
    ++active;
    EXPECT_GT(p.activation_time, 0.0);
    EXPECT_LE(p.activation_time, spec.numerics.end_time);
    first = std::min(first, p.activation_time);
  }
  ASSERT_GT(active, 0);
  EXPECT_DOUBLE_EQ(r.metrics.breakdown_pressure, spec.loading.pressure(first));
  std::printf("%d active, first activation at %.3f us, breakdown %.2f MPa\n", active, 1e6 * first,
              r.metrics.breakdown_pressure / 1e6);
}
