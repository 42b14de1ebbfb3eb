#pragma once
// One row of the store's `perforations` table (docs/store.md): the type the
// writer (store::Store, MPI outcomes) and the read-only reader
// (analysis::read_store: status, report, export) share.

namespace sdgfrac::store {

struct PerforationRow {
  int perforation = 0;
  bool active = false;
  double fracture_length = 0, radial_reach = 0, activation_time = 0;  ///< NaN = not computed (NULL)
};

}  // namespace sdgfrac::store
