#pragma once
// Stop rules of a realisation (docs/quasi-static-start.md, "Stop rules"): besides the
// hard limit numerics.end_time,
//  - numerics.stop_after_breakdown = Delta_b: stop once t >= t_b + Delta_b,
//    t_b the breakdown (the first perforation activation, docs/design.md, "Metrics");
//  - numerics.stop_when_quiet = Delta_q: stop once t >= max(t_r, t_g) + Delta_q,
//    t_g the last growth (a new crack edge, or an edge becoming fully
//    damaged): nothing has grown for Delta_q while p = p_max.
// The rules are checked on flat fronts (no tent solve runs then); the run
// adds check fronts every max(Delta / 2, (end - start) / 400) for the
// smaller Delta, so the run stops within that of the rule's time.
#include <limits>
#include <string>
#include <vector>

#include "sdgfrac/engine/realisation.hpp"
#include "sdgfrac/fracture/crack_growth.hpp"
#include "sdgfrac/fracture/crack_interface.hpp"

namespace sdgfrac {

enum class StopReason { end_time = 0, breakdown = 1, quiet = 2 };
const char* to_string(StopReason reason);

struct StopRecord {
  StopReason reason = StopReason::end_time;
  double time = 0;                                                   ///< the flat front the run ended on [s]
  double breakdown_time = std::numeric_limits<double>::quiet_NaN();  ///< t_b when seen [s]
  double last_growth = std::numeric_limits<double>::quiet_NaN();     ///< t_g at the stop (quiet rule) [s]
};

class StopRules {
 public:
  StopRules(const RealisationSpec& spec, const mesh::Mesh& mesh, const fracture::CrackInterface& cracks,
            const fracture::CrackGrowth& growth);

  bool active() const { return after_breakdown_ > 0 || when_quiet_ > 0; }
  /// Flat fronts for the checks in (start, end) (empty when no rule is active).
  std::vector<double> check_times(double start, double end) const;
  /// On the flat front t: true when a rule says stop (then record() says why).
  bool should_stop(double t);
  const StopRecord& record() const { return record_; }
  /// Goes on from the record of the same run's rules on another mesh (an
  /// h-adaptive run's remesh, or the flat front it goes back to).
  void resume(const StopRecord& record) { record_ = record; }
  /// On a flat front: whether a perforation has activated by now (the
  /// breakdown, whatever the rules; record().breakdown_time once seen).
  bool broken_down();

 private:
  const RealisationSpec& spec_;
  const mesh::Mesh& mesh_;
  const fracture::CrackInterface& cracks_;
  const fracture::CrackGrowth& growth_;
  double after_breakdown_, when_quiet_;
  StopRecord record_;
};

}  // namespace sdgfrac
