// Field snapshots on chosen flat fronts (see field_recorder.hpp).
#include "sdgfrac/engine/field_recorder.hpp"

#include <algorithm>

namespace sdgfrac {

FieldSnapshot field_snapshot(const sdg::ElastodynamicsRun& run, const fracture::CrackInterface& cracks, double t) {
  FieldSnapshot s;
  s.time = t;
  s.fields = sdg::front_fields(run.mesh(), run.front(), run.medium());
  fracture::CrackNetwork net = cracks.network();  // on a flat front every crack point is at t
  s.crack_edges = std::move(net.edges);
  s.crack_damage = std::move(net.damage);
  s.crack_opening = std::move(net.opening);
  return s;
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
