// Rank 0's throughput under mpirun (issue 16, docs/performance.md
// "Coordinator throughput"): many worker ranks run instant realisations (a
// real engine run of a tiny problem: 103 triangles, no perforations, end time
// 10 ns, ~50-100 ms each) and send their results; rank 0 only coordinates
// (--workers 0) and records every result in the store. Prints results per
// second, rank 0's CPU time per result and its wall time recording one
// (bulk file + transaction, serial on rank 0): the figure that bounds the
// largest job, rank 0 keeps up with P ranks of mean realisation time T while
// P / T < 1 / (recording time per result).
//   mpirun --oversubscribe -np N bench/bench_coordinator [realisations] [none|cracks]
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "sdgfrac/campaign/campaign_run.hpp"
#include "sdgfrac/campaign/campaign_spec.hpp"
#include "sdgfrac/campaign/design.hpp"
#include "sdgfrac/campaign/scheduler.hpp"

namespace fs = std::filesystem;
using namespace sdgfrac;

namespace {

std::string tiny_campaign(int realisations, const std::string& bulk) {
  return "[campaign]\nmaster_seed = 16\nrealisations_per_point = " + std::to_string(realisations) +
         "\n[store]\nbulk = \"" + bulk +
         "\"\n[geometry]\ndomain_size = \"0.6m\"\nwellbore_radius = \"0.1m\"\nperforation_count = 0\n"
         "[mesh]\nh_min = \"0.075m\"\nh_max = \"0.2m\"\n[numerics]\norder = 1\nend_time = \"10ns\"\n"
         "quasi_static_start = \"off\"\n[nucleation]\nmodel = \"weibull\"\n";
}

/// The store sink, timing its own work (bulk file + transaction per result):
/// rank 0's serial work per result, whatever the polling costs besides.
class TimingSink : public campaign::StoreSink {
 public:
  using StoreSink::StoreSink;
  void finished(store::Outcome&& o) override {
    const auto t0 = std::chrono::steady_clock::now();
    StoreSink::finished(std::move(o));
    busy += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  double busy = 0;
};

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

}  // namespace

int main(int argc, char** argv) {
  const int realisations = argc > 1 ? std::stoi(argv[1]) : 200;
  const std::string bulk = argc > 2 ? argv[2] : "none";
  campaign::MpiSession mpi;
  const auto spec = campaign::parse_campaign_spec(tiny_campaign(realisations, bulk), "bench_coordinator.toml");
  const auto points = campaign::design_points(spec);
  if (mpi.rank() != 0) {
    campaign::run_mpi_worker(spec, points, mpi.rank());
    return 0;
  }
  const fs::path dir = fs::temp_directory_path() / ("sdgfrac_bench_coordinator_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  auto prepared = campaign::prepare_store(spec, "bench_coordinator.toml", dir, false, false);
  const auto jobs = campaign::pending_jobs(*prepared.store);
  TimingSink sink(*prepared.store, nullptr);
  campaign::DispatchOptions options;
  options.local_workers = 0;  // rank 0 coordinates only
  options.use_mpi = mpi.size() > 1;
  const double cpu0 = cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  campaign::run_jobs(spec, points, jobs, options, sink);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = cpu_seconds() - cpu0;
  double engine = 0;
  for (const auto& r : prepared.store->realisations()) engine += r.wall_time.value_or(0);
  const int n = std::max(1, sink.done() + sink.failed());
  std::printf(
      "ranks %d (1 coordinating + %d workers), bulk %s: %d results in %.2f s = %.1f results/s; rank 0 CPU "
      "%.3f ms per result, recording %.3f ms per result (wall); mean realisation wall %.1f ms\n",
      mpi.size(), mpi.size() - 1, bulk.c_str(), n, wall, n / wall, 1e3 * cpu / n, 1e3 * sink.busy / n,
      1e3 * engine / n);
  fs::remove_all(dir);
  return 0;
}
