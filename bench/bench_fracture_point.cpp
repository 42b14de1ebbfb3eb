// Cost of the fracture physics per call (docs/performance.md "## Fracture physics"):
// one interface quadrature-point update (targets at both ends of the swept
// interval + damage + jump + energy), one lagged-mode target evaluation (the
// tent kernel probes it 9 times per facet quadrature point), and the
// nucleation check at one vertex (effective stress over 360 plane
// orientations, maxima, edge choice).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "sdgfrac/fracture/contact.hpp"
#include "sdgfrac/fracture/interface_state.hpp"
#include "sdgfrac/fracture/nucleation.hpp"
#include "sdgfrac/fracture/strength.hpp"
#include "sdgfrac/mesh/mesh.hpp"

using namespace sdgfrac;
using namespace sdgfrac::fracture;
using Eigen::Vector2d;

namespace {

const Vector2d Z(2500 * 2981.0, 2500 * 1826.0);

// A bank of varied traces so that every mode (separation, stick, slip) occurs.
std::vector<std::pair<RiemannSide, RiemannSide>> trace_bank(int n) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> s(0.0, 3e6), v(0.0, 0.2);
  std::vector<std::pair<RiemannSide, RiemannSide>> bank;
  for (int i = 0; i < n; ++i)
    bank.push_back({RiemannSide{Vector2d(s(rng), s(rng)), Vector2d(v(rng), v(rng)), Z},
                    RiemannSide{Vector2d(s(rng), s(rng)), Vector2d(v(rng), v(rng)), Z}});
  return bank;
}

void BM_InterfacePointUpdate(benchmark::State& state) {
  const auto bank = trace_bank(256);
  const DamageModel model;
  const Vector2d S(-10e6, 0.0);
  InterfacePoint p;
  p.damage = 0.3;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& a = bank[i % bank.size()];
    const auto& b = bank[(i + 1) % bank.size()];
    const InterfaceTargets start = interface_targets_in_mode(a.first, a.second, p.damage, S, 0.6, p.mode);
    const InterfaceTargets end = interface_targets_in_mode(b.first, b.second, p.damage, S, 0.6, p.mode);
    InterfacePoint q = advance_point(p, start, end, p.time + 1e-7, model, 2.9e6, DamageTargetRule::lagged);
    q.mode = select_debonded_mode(b.first, b.second, S, 0.6, q.jump[0]);
    benchmark::DoNotOptimize(q);
    p.time = q.time;  // keep the state bounded: damage and jump reset
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_InterfacePointUpdate);

void BM_LaggedTargetEvaluation(benchmark::State& state) {
  const auto bank = trace_bank(256);
  const Vector2d S(-10e6, 0.0);
  const DebondedMode modes[] = {
      {ContactMode::separation, 0}, {ContactMode::contact_stick, 0}, {ContactMode::contact_slip, 1}};
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& a = bank[i % bank.size()];
    benchmark::DoNotOptimize(interface_targets_in_mode(a.first, a.second, 0.5, S, 0.6, modes[i % 3]).macroscopic);
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LaggedTargetEvaluation);

// The closed-form affine map of the same targets, which the tent kernel
// takes once per facet quadrature point (it used to probe 9 evaluations).
void BM_LaggedAffineMap(benchmark::State& state) {
  const Vector2d S(-10e6, 0.0), z = trace_bank(1).front().first.impedance;
  const DebondedMode modes[] = {
      {ContactMode::separation, 0}, {ContactMode::contact_stick, 0}, {ContactMode::contact_slip, 1}};
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(interface_affine_in_mode(z, z, 0.5, S, 0.6, modes[i % 3]));
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LaggedAffineMap);

void BM_NucleationCheckPerVertex(benchmark::State& state) {
  const int samples = static_cast<int>(state.range(0));
  const mesh::Mesh m = mesh::structured_rectangle(0, 0, 1, 1, 8, 8);
  const int vertex = 4 * 9 + 4;
  const std::vector<bool> cracked(m.edge_count(), false);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> s(0.0, 3e6);
  std::vector<Eigen::Matrix2d> stresses;
  for (int k = 0; k < 64; ++k) {
    const double xy = s(rng);
    Eigen::Matrix2d t;
    t << s(rng), xy, xy, s(rng);
    stresses.push_back(t);
  }
  std::size_t i = 0, requests = 0;
  for (auto _ : state) {
    const auto found = crack_requests(stresses[i % stresses.size()], ShearCriterion::paper(1.0), 2.9e6, samples);
    for (const auto& r : found) {
      const auto edge = best_aligned_edge(m, vertex, r.crack_angle, cracked);
      benchmark::DoNotOptimize(edge);
    }
    requests += found.size();
    ++i;
  }
  state.counters["requests_per_check"] = static_cast<double>(requests) / static_cast<double>(state.iterations());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_NucleationCheckPerVertex)->Arg(90)->Arg(360);

// The common case: a vertex far below its strength (in-situ compression plus
// a modest load): the Mohr-circle bound rejects it without sampling.
void BM_NucleationCheckBelowStrength(benchmark::State& state) {
  Eigen::Matrix2d s;
  s << -2.4e6, 0.3e6, 0.3e6, 1.0e6;
  for (auto _ : state) benchmark::DoNotOptimize(crack_requests(s, ShearCriterion::paper(1.0), 2.9e6));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_NucleationCheckBelowStrength);

void BM_WeibullStrengthField(benchmark::State& state) {
  const mesh::Mesh m = mesh::structured_rectangle(-1, -1, 2, 2, 64, 64);
  const Nucleation law;
  std::uint64_t seed = 1;
  for (auto _ : state) benchmark::DoNotOptimize(sample_strength_field(m, law, seed++));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(m.vertex_count()));
}
BENCHMARK(BM_WeibullStrengthField);

}  // namespace

BENCHMARK_MAIN();
