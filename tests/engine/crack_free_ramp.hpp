#pragma once
// A crack-free realisation (strength out of reach) on the steady ramp of a
// quasi-static start at t_0 = gamma t_r = 0.25 ms (no start-up waves),
// with the end-time snapshot: the engine tests' slow-ramp reference.
#include "sdgfrac/engine/realisation_spec.hpp"

namespace sdgfrac::test_specs {

inline RealisationSpec crack_free_ramp(double h_min, double h_max, double end_time) {
  RealisationSpec spec;
  spec.mesh.h_min = h_min;
  spec.mesh.h_max = h_max;
  spec.nucleation.model = NucleationModel::deterministic;
  spec.nucleation.deterministic_strength = 1e9;
  spec.loading.ramp_time = 20e-3;
  spec.numerics.end_time = end_time;
  spec.numerics.quasi_static_start = QuasiStaticStart::on;
  spec.numerics.quasi_static_gamma = 0.0125;
  spec.damage.friction = 0.0;  // no Coulomb friction on the faces: a contact state without memory of its path
  spec.output.fields = true;   // the snapshot at the end time
  return spec;
}

}  // namespace sdgfrac::test_specs
