// A realisation on an h-adaptive mesh (adaptive_realisation.hpp).
#include "sdgfrac/engine/adaptive_realisation.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <utility>

#include "sdgfrac/engine/adaptive_refinement.hpp"
#include "sdgfrac/engine/energy_watch.hpp"
#include "sdgfrac/engine/field_recorder.hpp"
#include "sdgfrac/engine/network_results.hpp"
#include "sdgfrac/engine/quasi_static_start.hpp"
#include "sdgfrac/engine/realisation_stage.hpp"
#include "sdgfrac/engine/stop_rules.hpp"
#include "sdgfrac/fracture/crack_transfer.hpp"
#include "sdgfrac/sdg/front_transfer.hpp"

namespace sdgfrac {

namespace {

/// For each triangle of `to`, the triangle of `from` it is, by the working
/// mesh's default numbers (transfer_front's match).
std::vector<int> match_to_default(const mesh::AdaptiveMesh& working, std::size_t default_triangles) {
  std::vector<int> match(default_triangles, -1);
  for (std::size_t t = 0; t < working.default_triangle.size(); ++t)
    if (const int d = working.default_triangle[t]; d >= 0) match[static_cast<std::size_t>(d)] = static_cast<int>(t);
  return match;
}

/// The crack network of `cracks` (on `working`) in the default mesh's vertex numbers.
CrackNetwork default_network(const fracture::CrackInterface& cracks, const mesh::AdaptiveMesh& working) {
  CrackNetwork net = cracks.network();
  for (auto& e : net.edges)
    for (int& v : e) v = working.default_vertex[static_cast<std::size_t>(v)];
  return net;
}

/// A flat front to go back to (or to go on from on a new mesh).
struct FrontRecord {
  double time = 0;
  std::shared_ptr<const mesh::AdaptiveMesh> mesh;
  std::vector<double> front;  ///< FrontSolution::data() on `mesh`
  sdg::FrontEnergy energy;
  fracture::CarriedCracks cracks;  ///< in the default mesh's numbers
  StopRecord stop;
  std::size_t history = 0, snapshots = 0;  ///< lengths of the energy history and the field snapshots
  double work_offset = 0;
};

/// Everything of the run that lives on one working mesh.
struct Segment {
  std::shared_ptr<const mesh::AdaptiveMesh> working;
  std::unique_ptr<RealisationStage> stage;
  std::unique_ptr<StopRules> stop_rules;
};

/// The checks on every flat front (adaptive_realisation.hpp), and the field
/// snapshots on the default mesh. Told of each flat front after the energy watch.
class AdaptiveCheck final : public sdg::FlatFrontObserver {
 public:
  enum class Action { none, remesh, redo };

  AdaptiveCheck(const RealisationSpec& spec, AdaptiveRefinement& refinement, std::vector<double> check_times,
                std::vector<double> snapshot_times)
      : spec_(&spec),
        refinement_(&refinement),
        criterion_(fracture::shear_criterion(spec.damage)),
        check_times_(std::move(check_times)),
        snapshot_times_(std::move(snapshot_times)) {}

  void attach(Segment& segment, EnergyWatch& watch) {
    segment_ = &segment;
    watch_ = &watch;
    action_ = Action::none;
    checked_cracks_ = segment.stage->cracks.crack_set().crack_count();
  }
  Action action() const { return action_; }
  /// A remesh asked for on this front is not needed: the run stops here.
  void stand_down() { action_ = Action::none; }
  const FrontRecord& last() const { return last_; }
  const std::vector<char>& needed() const { return needed_; }
  std::vector<FieldSnapshot>& snapshots() { return snapshots_; }

  /// The record of the current flat front t of `run` (the one to go back to).
  FrontRecord record(const sdg::ElastodynamicsRun& run, double t) const {
    const RealisationStage& stage = *segment_->stage;
    const mesh::AdaptiveMesh& w = *segment_->working;
    FrontRecord r;
    r.time = t;
    r.mesh = segment_->working;
    r.front = run.front().data();
    r.energy = run.energy();
    r.cracks = fracture::carry_cracks(stage.cracks, stage.growth, w.default_vertex, w.default_edge);
    r.stop = segment_->stop_rules->record();
    r.history = watch_->history.size();
    r.snapshots = snapshots_.size();
    r.work_offset = watch_->work_offset + run.boundary_work();
    return r;
  }
  void keep(FrontRecord r) { last_ = std::move(r); }

  /// The field snapshot of the default mesh at t (output.fields).
  void snapshot(const sdg::ElastodynamicsRun& run, double t) {
    const mesh::Mesh& d = refinement_->default_mesh();
    const mesh::AdaptiveMesh& w = *segment_->working;
    const sdg::FrontSolution front =
        sdg::transfer_front(w.mesh, run.front(), d, match_to_default(w, d.triangle_count()));
    FieldSnapshot s = field_snapshot(d, front, run.medium(), default_network(segment_->stage->cracks, w), t);
    snapshots_.push_back(std::move(s));
  }

  void flat_front(const sdg::ElastodynamicsRun& run, double t) override {
    if (spec_->output.fields && std::find(snapshot_times_.begin(), snapshot_times_.end(), t) != snapshot_times_.end())
      snapshot(run, t);
    if (action_ != Action::none) return;
    const fracture::CrackSet& set = segment_->stage->cracks.crack_set();
    if (set.crack_count() != checked_cracks_) {
      for (int e : set.crack_edges())
        if (!set.is_perforation(e) && !refinement_->allowed_crack(e)) {
          // Redo from the last check, on a mesh that takes in what this front grew.
          action_ = Action::redo;
          needed_ = refinement_->needed(set, refinement_->indicated(run.front(), criterion_));
          return;
        }
      checked_cracks_ = set.crack_count();
    }
    if (!std::binary_search(check_times_.begin(), check_times_.end(), t)) return;
    needed_ = refinement_->needed(set, refinement_->indicated(run.front(), criterion_));
    if (needed_ != refinement_->region()) {
      action_ = Action::remesh;
      next_ = record(run, t);
    } else {
      last_ = record(run, t);
    }
  }
  /// The front to go on from after a remesh.
  const FrontRecord& next() const { return next_; }

 private:
  const RealisationSpec* spec_;
  AdaptiveRefinement* refinement_;
  fracture::ShearCriterion criterion_;  ///< of the refinement indicator
  std::vector<double> check_times_, snapshot_times_;
  Segment* segment_ = nullptr;
  EnergyWatch* watch_ = nullptr;
  Action action_ = Action::none;
  std::size_t checked_cracks_ = 0;
  FrontRecord last_, next_;
  std::vector<char> needed_;
  std::vector<FieldSnapshot> snapshots_;
};

}  // namespace

bool run_adaptive_realisation(const RealisationSpec& spec, RealisationResult& result,
                              const std::function<bool()>& keep_going) {
  const mesh::Mesh& default_mesh = result.mesh;
  AdaptiveRefinement refinement(spec, default_mesh, result.vertex_strength);
  Metrics& m = result.metrics;

  // The first working mesh, and the quasi-static start on it.
  Segment segment;
  segment.working = refinement.working_ptr();
  segment.stage =
      std::make_unique<RealisationStage>(spec, segment.working->mesh, refinement.working_strength(), keep_going);
  std::unique_ptr<QuasiStaticField> quasi_static;  // the first run's initial state reads it
  if (quasi_static_start_requested(spec)) {
    quasi_static = std::make_unique<QuasiStaticField>(spec, segment.working->mesh);
    const QuasiStaticRecord plan = plan_quasi_static_start(
        spec, *quasi_static,
        predict_first_nucleation(*quasi_static, segment.stage->cracks.state().vertex_strength(), spec));
    apply_quasi_static_start(plan, *quasi_static, spec, segment.stage->setup, segment.stage->cracks.state());
    record_quasi_static_start(plan, result);
    if (plan.nucleation_vertex >= 0)  // in the default mesh's numbers
      m.predicted_nucleation_vertex = segment.working->default_vertex[static_cast<std::size_t>(plan.nucleation_vertex)];
  }
  const double start_time = segment.stage->setup.start_time;
  segment.stop_rules =
      std::make_unique<StopRules>(spec, segment.working->mesh, segment.stage->cracks, segment.stage->growth);

  // Flat fronts: the output's and stop rules' (recording_times), and the checks.
  const std::vector<double> recorded = recording_times(spec, start_time, *segment.stop_rules);
  std::vector<double> checks;
  for (int k = 1; start_time + k * spec.numerics.adaptive_interval < spec.numerics.end_time * (1 - 1e-12); ++k)
    checks.push_back(start_time + k * spec.numerics.adaptive_interval);
  std::vector<double> flat_times = recorded;
  flat_times.insert(flat_times.end(), checks.begin(), checks.end());
  std::sort(flat_times.begin(), flat_times.end());
  flat_times.erase(std::unique(flat_times.begin(), flat_times.end()), flat_times.end());
  std::vector<double> snapshot_times = spec.output.snapshot_times;
  snapshot_times.push_back(spec.numerics.end_time);

  AdaptiveCheck check(spec, refinement, checks, snapshot_times);
  EnergyWatch watch;
  watch.next = &check;
  // The stop rules are checked on the fronts a run without adaptivity would have.
  auto wire = [&](Segment& s) {
    s.stage->setup.stop_at_flat = [&check, &s, &recorded](double t) {
      if (check.action() == AdaptiveCheck::Action::redo) return true;  // this front is not valid
      if (s.stop_rules->active() && std::binary_search(recorded.begin(), recorded.end(), t) &&
          s.stop_rules->should_stop(t)) {
        check.stand_down();  // the run ends here: no remesh
        return true;
      }
      return check.action() == AdaptiveCheck::Action::remesh;
    };
  };
  wire(segment);
  auto run = std::make_unique<sdg::ElastodynamicsRun>(segment.stage->setup);
  const sdg::FrontEnergy initial = run->energy();
  watch.cracks = &segment.stage->cracks.state();
  watch.initial_strain = initial.strain;
  watch.history.push_back({start_time, 0.0, initial.kinetic, 0.0, 0.0});
  check.attach(segment, watch);
  if (spec.output.fields) check.snapshot(*run, 0.0);  // before the record, which keeps it on a redo
  check.keep(check.record(*run, start_time));

  sdg::PitchStatistics stats{};
  for (;;) {
    const sdg::PitchStatistics part = run->run(spec.numerics.end_time, flat_times, &watch);
    stats.tents += part.tents;
    stats.tetrahedra += part.tetrahedra;
    if (run->stopped()) return false;
    const AdaptiveCheck::Action action = check.action();
    if (action == AdaptiveCheck::Action::none) break;  // the end time or a stop rule
    // Go on from `from` on the refined mesh: the check's front (remesh) or the last one kept (redo).
    FrontRecord from;
    if (action == AdaptiveCheck::Action::remesh) {
      from = check.next();
      refinement.refine(check.needed());
    } else {
      if (!refinement.refine(check.needed()))
        throw std::runtime_error(
            "adaptive mesh: a crack left the default mesh's region and refining did not take it in");
      from = check.last();
      ++m.redone_segments;
      watch.history.resize(from.history);
      check.snapshots().resize(from.snapshots);
    }
    // The new segment: its stage on the new working mesh, the front and the cracks moved onto it.
    Segment next;
    next.working = refinement.working_ptr();
    next.stage =
        std::make_unique<RealisationStage>(spec, next.working->mesh, refinement.working_strength(), keep_going);
    sdg::FrontSolution old_front(spec.numerics.order, from.mesh->mesh.triangle_count());
    std::copy(from.front.begin(), from.front.end(), old_front.coefficients(0));
    const sdg::FrontSolution moved = sdg::transfer_front(from.mesh->mesh, old_front, next.working->mesh,
                                                         sdg::matching_triangles(from.mesh->mesh, next.working->mesh));
    fracture::restore_cracks(from.cracks, next.stage->cracks, next.stage->growth, refinement.working_vertex(),
                             refinement.working_edge());
    next.stop_rules = std::make_unique<StopRules>(spec, next.working->mesh, next.stage->cracks, next.stage->growth);
    next.stop_rules->resume(from.stop);
    next.stage->setup.start_time = from.time;
    next.stage->setup.initial_coefficients = moved.data();
    // The old run and stage go before the mesh they stand on.
    run.reset();
    segment.stop_rules.reset();
    segment.stage.reset();
    segment = std::move(next);
    wire(segment);
    std::erase_if(flat_times, [&from](double t) { return t <= from.time; });
    run = std::make_unique<sdg::ElastodynamicsRun>(segment.stage->setup);
    watch.cracks = &segment.stage->cracks.state();
    watch.work_offset = from.work_offset;
    m.remesh_energy += run->energy().total() - from.energy.total();
    watch.record(*run, from.time);
    check.attach(segment, watch);
    check.keep(check.record(*run, from.time));
  }
  m.remeshes = refinement.remeshes();

  m.tents = stats.tents;
  m.tetrahedra = stats.tetrahedra;
  m.simulated_time = run->final_time();
  m.stop_reason =
      static_cast<int>(run->ended_by_stop_rule() ? segment.stop_rules->record().reason : StopReason::end_time);
  const RealisationStage& stage = *segment.stage;
  // The transfers' change of K + U (m.remesh_energy) is the mesh's, not the body's: it closes the balance.
  watch.finish(*run, m);

  result.energy_history = std::move(watch.history);
  result.field_snapshots = std::move(check.snapshots());
  const fracture::CarriedCracks carried = fracture::carry_cracks(
      stage.cracks, stage.growth, segment.working->default_vertex, segment.working->default_edge);
  result.growth_events = carried.events;
  result.deferred_growth = carried.deferred;
  result.cracks = default_network(stage.cracks, *segment.working);
  finish_network_metrics(spec, default_mesh, result);
  return true;
}

}  // namespace sdgfrac
