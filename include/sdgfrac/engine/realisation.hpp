#pragma once
// The engine's one entry point (docs/design.md, "Entry point"): a pure function of its inputs.
// Same spec => bit-identical result, whatever the scheduling around it.
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "sdgfrac/engine/field_snapshot.hpp"
#include "sdgfrac/engine/jump_decision.hpp"
#include "sdgfrac/engine/realisation_spec.hpp"
#include "sdgfrac/fracture/crack_network.hpp"
#include "sdgfrac/mesh/mesh.hpp"

namespace sdgfrac {

using fracture::PerforationMetrics;

/// The metrics of docs/design.md, "Metrics". Values the engine does not compute (yet) are NaN.
/// The network metrics (active_perforations ... breakdown_pressure, perforations)
/// are the fracture layer's (fracture/crack_network.hpp).
struct Metrics : fracture::NetworkMetrics {
  double input_work = not_computed;      ///< [J/m]
  double kinetic_energy = not_computed;  ///< at the end [J/m]
  double strain_energy = not_computed;   ///< at the end, relative to the initial state [J/m]
  double dissipated_energy = not_computed;
  double energy_balance_error = not_computed;  ///< |W - K - U - D| / W
  double weakest_strength = not_computed;      ///< min over vertices of s_bar [Pa]
  std::int64_t tents = 0;
  std::int64_t tetrahedra = 0;
  std::int64_t triangles = 0;   ///< of the space mesh
  double simulated_time = 0.0;  ///< the time the run ended at [s]
  double wall_time = 0.0;       ///< [s]
  // Quasi-static start and stop rules (docs/quasi-static-start.md).
  int quasi_static_start = 0;                           ///< 1 when the run started from the quasi-static state
  double start_time = 0.0;                              ///< t_0, the flat front the dynamic run started from [s]
  double start_pressure = 0.0;                          ///< p(t_0) [Pa]
  double predicted_nucleation_pressure = not_computed;  ///< p_1 from the static field [Pa]
  int predicted_nucleation_vertex = -1;  ///< the vertex that nucleates first at p_1 (-1: none / not computed)
  int stop_reason = 0;                   ///< 0 end_time, 1 stop_after_breakdown, 2 stop_when_quiet
  int quiet_jumps = 0;                   ///< quiet-stretch jumps taken (engine/quiet_jump.hpp)
  double jumped_time = 0.0;              ///< simulated time they skipped [s]
  // h-adaptive mesh (engine/adaptive_refinement.hpp).
  int remeshes = 0;            ///< working meshes made after the first
  int redone_segments = 0;     ///< segments redone on a finer mesh (a crack left the default mesh's region)
  double remesh_energy = 0.0;  ///< change of K + U by the front transfers at the remeshes [J/m] (<= 0)
};

/// Scalar metrics as (name, value) pairs in a fixed order, for stores and JSON.
std::vector<std::pair<std::string, double>> named_metrics(const Metrics& metrics);

using fracture::CrackNetwork;
using fracture::GrowthEvent;

struct EnergySample {
  double time = 0, input_work = 0, kinetic = 0, strain = 0, dissipated = 0;
};

/// The energy audit of a run (numerics.energy_audit; docs/formulation.md,
/// "Energy audit"): where the input work went, by the scheme's own discrete
/// identity, so that energy_balance_error can be split into numerical
/// dissipation and the error of the interface bookkeeping [J/m].
struct EnergyAudit {
  bool computed = false;
  double numerical_dissipation = 0;    ///< upwind dissipation of inflow jumps and facet targets
  double inflow_dissipation = 0;       ///< its part on the inflow faces (jumps across the old front)
  double crack_facet_dissipation = 0;  ///< its part on the vertical facets of crack edges
  double interface_work = 0;           ///< int s*.w over crack facets, by the tent solves' quadrature
  /// Wall work + fluid work - Delta(K + U) - numerical_dissipation - interface_work - fluid work
  /// (zero up to round-off and the quadrature of non-polynomial loads).
  double closure = 0;
  /// (dissipated - fluid work) of the crack points (trapezoidal in time, Metrics) minus interface_work.
  double interface_bookkeeping = 0;
};

struct RealisationResult {
  Metrics metrics;
  mesh::Mesh mesh;                      ///< the space mesh at the end
  std::vector<double> vertex_strength;  ///< s_bar per vertex [Pa]
  CrackNetwork cracks;
  std::vector<EnergySample> energy_history;
  /// Every crack edge made, sorted by (time, edge): the same for any thread count.
  std::vector<GrowthEvent> growth_events;
  /// Requests at crack vertices held back by the tip-speed limit (checks, not distinct cracks).
  std::int64_t deferred_growth = 0;
  EnergyAudit energy_audit;
  /// With output.fields: the flat fronts t = 0, output.snapshot_times and the
  /// end time, in order (field_recorder.hpp); empty otherwise.
  std::vector<FieldSnapshot> field_snapshots;
  std::string quasi_static_note;  ///< why the run did (not) start quasi-statically ("" when not requested)
  /// With numerics.quiet_jump: the planner's decision on each of its flat fronts (jump_decision.hpp).
  std::vector<JumpDecision> jump_decisions;
};

/// Receives progress and may stop a run (wall-time limits, cancellation).
class Observer {
 public:
  virtual ~Observer() = default;
  /// Called now and then with the front's lowest time and tents done so far.
  virtual void progress(double simulated_time, std::int64_t tents) {}
  /// Return false to stop the run: run_realisation then throws RunAborted.
  virtual bool keep_going() { return true; }
};

struct RunAborted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Runs one realisation. Throws InputError for an invalid spec, RunAborted
/// when the observer stops it, std::runtime_error for a failed run (NaN).
RealisationResult run_realisation(const RealisationSpec& spec, Observer* observer = nullptr);

}  // namespace sdgfrac
