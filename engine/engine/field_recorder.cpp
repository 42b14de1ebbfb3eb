// Field snapshots on chosen flat fronts (see field_recorder.hpp).
#include "sdgfrac/engine/field_recorder.hpp"

#include <algorithm>

namespace sdgfrac {

FieldSnapshot field_snapshot(const mesh::Mesh& mesh, const sdg::FrontSolution& front, const sdg::ElasticMedium& medium,
                             fracture::CrackNetwork network, double t) {
  FieldSnapshot s;
  s.time = t;
  s.fields = sdg::front_fields(mesh, front, medium);
  s.crack_edges = std::move(network.edges);
  s.crack_damage = std::move(network.damage);
  s.crack_opening = std::move(network.opening);
  return s;
}

FieldSnapshot field_snapshot(const sdg::ElastodynamicsRun& run, const fracture::CrackInterface& cracks, double t) {
  // On a flat front every crack point is at t.
  return field_snapshot(run.mesh(), run.front(), run.medium(), cracks.network(), t);
}

FieldRecorder::FieldRecorder(const fracture::CrackInterface& cracks, std::vector<double> times)
    : cracks_(&cracks), times_(std::move(times)) {}

void FieldRecorder::flat_front(const sdg::ElastodynamicsRun& run, double t) {
  if (std::find(times_.begin(), times_.end(), t) != times_.end()) record(run, t);
}

void FieldRecorder::record(const sdg::ElastodynamicsRun& run, double t) {
  snapshots_.push_back(field_snapshot(run, *cracks_, t));
}

}  // namespace sdgfrac
