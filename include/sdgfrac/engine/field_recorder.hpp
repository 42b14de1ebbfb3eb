#pragma once
// Records field snapshots of a run on chosen flat fronts (field_snapshot.hpp).
// The snapshots of a realisation: the initial front t = 0, each of
// output.snapshot_times and the end time (run_realisation). Work happens only
// on those fronts: one pass over the triangles and the crack edges.
#include <vector>

#include "sdgfrac/engine/field_snapshot.hpp"
#include "sdgfrac/fracture/crack_interface.hpp"
#include "sdgfrac/sdg/elastodynamics_run.hpp"

namespace sdgfrac {

/// The snapshot of a flat front at time t on `mesh`, with the crack network
/// then (its vertex pairs in `mesh`'s numbers).
FieldSnapshot field_snapshot(const mesh::Mesh& mesh, const sdg::FrontSolution& front, const sdg::ElasticMedium& medium,
                             fracture::CrackNetwork network, double t);
/// The snapshot of the run's current flat front at time t, with the cracks' state.
FieldSnapshot field_snapshot(const sdg::ElastodynamicsRun& run, const fracture::CrackInterface& cracks, double t);

class FieldRecorder final : public sdg::FlatFrontObserver {
 public:
  /// Records the flat fronts at exactly the given times (flat fronts land on
  /// their requested times, tent_pitcher.hpp).
  FieldRecorder(const fracture::CrackInterface& cracks, std::vector<double> times);

  void flat_front(const sdg::ElastodynamicsRun& run, double t) override;
  /// Records the current front unconditionally (the initial front before run()).
  void record(const sdg::ElastodynamicsRun& run, double t);
  std::vector<FieldSnapshot> take() { return std::move(snapshots_); }

 private:
  const fracture::CrackInterface* cracks_;
  std::vector<double> times_;
  std::vector<FieldSnapshot> snapshots_;
};

}  // namespace sdgfrac
