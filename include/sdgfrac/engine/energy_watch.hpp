#pragma once
// What a realisation records on its flat fronts: the energy history (strain
// energy relative to the initial Kirsch state; a non-finite energy fails the
// run), passed on to the field recorder and the quiet-stretch jump; and
// which flat fronts those are.
#include <vector>

#include "sdgfrac/engine/realisation.hpp"
#include "sdgfrac/engine/stop_rules.hpp"
#include "sdgfrac/fracture/interface_state.hpp"
#include "sdgfrac/sdg/elastodynamics_run.hpp"

namespace sdgfrac {

class QuietJumpPlanner;

struct EnergyWatch : sdg::FlatFrontObserver {
  const fracture::InterfaceState* cracks = nullptr;
  double initial_strain = 0;
  std::vector<EnergySample> history;
  /// Boundary work of the runs before this one (segments of a jumped or
  /// remeshed run) and of the jumps between them.
  double work_offset = 0;
  sdg::FlatFrontObserver* next = nullptr;  ///< also told of every flat front (field snapshots)
  QuietJumpPlanner* jump = nullptr;        ///< told last, so that it sees the front the others recorded

  /// The energy sample of the run's flat front t (also a jump's landing).
  void record(const sdg::ElastodynamicsRun& run, double t);
  void flat_front(const sdg::ElastodynamicsRun& run, double t) override;
  /// The energy metrics at the end of `run`, the last segment: K, U (relative
  /// to the initial state), the input work, D and the balance error, with
  /// m.remesh_energy (the front transfers' change of K + U, 0 on one mesh)
  /// closing the balance. Returns the final front's energy.
  sdg::FrontEnergy finish(const sdg::ElastodynamicsRun& run, Metrics& m) const;
};

/// The flat fronts in (start_time, end_time) of the output and the stop
/// rules, ascending: the snapshot times, the energy history's (every
/// output.energy_interval, or 40 per run when none is asked for; activation
/// times come from the edges' damaged_at, at the end) and the stop rules'
/// check fronts.
std::vector<double> recording_times(const RealisationSpec& spec, double start_time, const StopRules& stop_rules);

}  // namespace sdgfrac
