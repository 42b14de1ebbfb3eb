#include "sdgfrac/campaign/execute.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>

#include "sdgfrac/campaign/crash_record.hpp"
#include "sdgfrac/common/errors.hpp"
#include "sdgfrac/store/store.hpp"

namespace sdgfrac::campaign {

namespace {
double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string seconds_text(double s) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.3g s", s);
  return buf;
}

/// Fault injection for tests/cli/campaign_crash.sh: SDGFRAC_TRAP_REALISATION=<id>
/// raises SIGFPE in realisation <id>, as an arithmetic trap in the engine would.
void inject_trap(std::int64_t id) {
  static const char* wanted = std::getenv("SDGFRAC_TRAP_REALISATION");
  if (wanted && std::to_string(id) == wanted) std::raise(SIGFPE);
}

template <class V>
std::string first_non_finite(const V& values, const char* what) {
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i])) return std::string("non-finite value in ") + what + " at " + std::to_string(i);
  return {};
}
}  // namespace

CancelObserver::CancelObserver(const std::atomic<bool>* cancel) : cancel_(cancel), start_(now_seconds()) {}

double CancelObserver::elapsed() const { return now_seconds() - start_; }

bool CancelObserver::keep_going() { return !(cancel_ && cancel_->load(std::memory_order_relaxed)); }

std::string result_defect(const RealisationResult& r) {
  for (const auto& [name, value] : named_metrics(r.metrics))
    if (std::isinf(value)) return "non-finite metric " + name + " = " + (value > 0 ? "inf" : "-inf");
  if (auto d = first_non_finite(r.vertex_strength, "/strength"); !d.empty()) return d;
  if (auto d = first_non_finite(r.cracks.damage, "/cracks/damage"); !d.empty()) return d;
  if (auto d = first_non_finite(r.cracks.opening, "/cracks/opening"); !d.empty()) return d;
  for (std::size_t i = 0; i < r.energy_history.size(); ++i) {
    const auto& e = r.energy_history[i];
    if (!std::isfinite(e.time) || !std::isfinite(e.input_work) || !std::isfinite(e.kinetic) ||
        !std::isfinite(e.strain) || !std::isfinite(e.dissipated))
      return "non-finite value in /energy at sample " + std::to_string(i);
  }
  return {};
}

store::Outcome execute_realisation(const RealisationPlan& plan, BulkPolicy bulk, const std::string& host, int rank,
                                   const std::atomic<bool>* cancel) {
  store::Outcome o;
  o.realisation_id = plan.id;
  o.host = host;
  o.rank = rank;
  o.started_at = store::utc_now();
  const double limit = plan.spec.numerics.wall_time_limit;
  CancelObserver observer(cancel);
  const RunningRealisation running(plan.id);  // a trap in this thread is recorded for it (crash_record.hpp)
  try {
    inject_trap(plan.id);
    RealisationResult result = run_realisation(plan.spec, &observer);
    o.wall_time = observer.elapsed();
    if (limit > 0 && o.wall_time > limit) {
      // The engine polls the limit while it meshes and solves, not after its
      // last poll: a run that returns past the limit is failed here.
      o.failure_reason =
          "wall-time limit of " + seconds_text(limit) + " exceeded (ran " + seconds_text(o.wall_time) + ")";
    } else if (auto defect = result_defect(result); !defect.empty()) {
      o.failure_reason = defect;
    } else {
      o.ok = true;
      o.metrics = named_metrics(result.metrics);
      for (const auto& p : result.metrics.perforations)
        o.perforations.push_back({p.index, p.active, p.fracture_length, p.radial_reach, p.activation_time});
      if (bulk != BulkPolicy::none) o.bulk = store::bulk_from_result(result);
    }
  } catch (const RunAborted& e) {
    o.wall_time = observer.elapsed();
    if (cancel && cancel->load())
      o.failure_reason = "cancelled";
    else
      o.failure_reason = "wall-time limit of " + seconds_text(limit) + " exceeded (" + e.what() + ")";
  } catch (const InputError& e) {
    o.wall_time = observer.elapsed();
    o.failure_reason = std::string("invalid input: ") + e.what();
  } catch (const std::exception& e) {
    o.wall_time = observer.elapsed();
    o.failure_reason = std::string("exception: ") + e.what();
  } catch (...) {
    o.wall_time = observer.elapsed();
    o.failure_reason = "unknown exception";
  }
  o.finished_at = store::utc_now();
  return o;
}

std::string host_name() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

}  // namespace sdgfrac::campaign
