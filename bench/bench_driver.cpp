// Driver overhead per realisation (issue 5: below 10 ms): building a
// realisation's plan, recording its result in the store (one SQLite
// transaction), writing its bulk HDF5 + XDMF, the MPI message codec, and the
// whole dispatch + store path around a trivial engine configuration
// (coarse mesh, 1 us end time), minus the engine's own time.
// Figures: docs/performance.md "## Campaign driver".
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "sdgfrac/campaign/campaign_run.hpp"
#include "sdgfrac/campaign/campaign_spec.hpp"
#include "sdgfrac/campaign/design.hpp"
#include "sdgfrac/campaign/execute.hpp"
#include "sdgfrac/campaign/scheduler.hpp"
#include "sdgfrac/store/bulk.hpp"
#include "sdgfrac/store/store.hpp"

namespace fs = std::filesystem;
using namespace sdgfrac;

namespace {

const char* trivial_spec = R"(
[campaign]
master_seed = 1
realisations_per_point = 10
[grid]
"nucleation.model" = ["deterministic", "weibull"]
[store]
bulk = "cracks"
[mesh]
h_min = "0.075m"
h_max = "0.4m"
[numerics]
order = 1
end_time = "1us"
)";

fs::path scratch(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("sdgfrac_bench_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

void BM_PlanRealisation(benchmark::State& state) {
  const auto spec = campaign::parse_campaign_spec(trivial_spec, "bench.toml");
  const auto points = campaign::design_points(spec);
  int r = 0;
  for (auto _ : state) {
    auto plan = campaign::plan_realisation(spec, points[1], r++ % spec.realisations_per_point);
    benchmark::DoNotOptimize(plan);
  }
}
BENCHMARK(BM_PlanRealisation);

/// One realisation's result, as the trivial configuration produces it.
store::Outcome sample_outcome(const campaign::CampaignSpec& spec) {
  const auto points = campaign::design_points(spec);
  return campaign::execute_realisation(campaign::plan_realisation(spec, points[1], 0), spec.bulk, "bench", 0);
}

void BM_StoreRecord(benchmark::State& state) {
  const auto spec = campaign::parse_campaign_spec(trivial_spec, "bench.toml");
  const auto dir = scratch("record");
  auto prepared = campaign::prepare_store(spec, "bench.toml", dir, false, false);
  auto outcome = sample_outcome(spec);
  outcome.bulk.reset();
  std::int64_t id = 1;
  for (auto _ : state) {
    outcome.realisation_id = id;
    prepared.store->mark_running(id, "bench", 0, store::utc_now());
    prepared.store->record(outcome, "");
    id = id % spec.realisation_count() + 1;
  }
  state.counters["metrics"] = static_cast<double>(outcome.metrics.size());
  fs::remove_all(dir);
}
BENCHMARK(BM_StoreRecord)->Unit(benchmark::kMillisecond);

void BM_BulkWrite(benchmark::State& state) {
  const auto spec = campaign::parse_campaign_spec(trivial_spec, "bench.toml");
  const auto outcome = sample_outcome(spec);
  const auto dir = scratch("bulk");
  fs::create_directories(dir);
  for (auto _ : state) store::write_bulk(dir, 1, 1, *outcome.bulk);
  state.counters["triangles"] = static_cast<double>(outcome.bulk->triangles.size() / 3);
  fs::remove_all(dir);
}
BENCHMARK(BM_BulkWrite)->Unit(benchmark::kMillisecond);

void BM_OutcomeCodec(benchmark::State& state) {
  const auto spec = campaign::parse_campaign_spec(trivial_spec, "bench.toml");
  const auto outcome = sample_outcome(spec);
  std::size_t bytes = 0;
  for (auto _ : state) {
    auto b = store::encode(outcome);
    bytes = b.size();
    benchmark::DoNotOptimize(store::decode(b));
  }
  state.counters["bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_OutcomeCodec)->Unit(benchmark::kMicrosecond);

/// The whole path per realisation: dispatch to a worker thread, run, event
/// back, bulk file, transaction. Reports the driver's share: (elapsed - sum of
/// engine wall times) / realisations with one worker.
class TimingSink : public campaign::StoreSink {
 public:
  using StoreSink::StoreSink;
  void finished(store::Outcome&& o) override {
    engine_seconds += o.wall_time;
    StoreSink::finished(std::move(o));
  }
  double engine_seconds = 0;
};

void BM_DispatchAndStorePerRealisation(benchmark::State& state) {
  const auto spec = campaign::parse_campaign_spec(trivial_spec, "bench.toml");
  const auto points = campaign::design_points(spec);
  double overhead = 0, engine = 0;
  long n = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const auto dir = scratch("dispatch");
    auto prepared = campaign::prepare_store(spec, "bench.toml", dir, false, false);
    const auto jobs = campaign::pending_jobs(*prepared.store);
    TimingSink sink(*prepared.store, nullptr);
    campaign::DispatchOptions options;
    options.local_workers = 1;
    state.ResumeTiming();
    const auto t0 = std::chrono::steady_clock::now();
    campaign::run_jobs(spec, points, jobs, options, sink);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    state.PauseTiming();
    overhead += elapsed - sink.engine_seconds;
    engine += sink.engine_seconds;
    n += static_cast<long>(jobs.size());
    fs::remove_all(dir);
    state.ResumeTiming();
  }
  state.counters["driver_ms_per_realisation"] = 1e3 * overhead / n;
  state.counters["engine_ms_per_realisation"] = 1e3 * engine / n;
  state.counters["realisations"] = static_cast<double>(n);
}
BENCHMARK(BM_DispatchAndStorePerRealisation)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
