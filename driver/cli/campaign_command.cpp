// `sdgfrac campaign SPEC.toml --store DIR [--workers N] [--new] [--retry-failed]`:
// runs every realisation of a campaign (docs/campaigns.md), threads on one
// machine or, under `mpirun -np N`, rank 0 coordinating the other ranks.
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "commands.hpp"
#include "sdgfrac/analysis/store_reader.hpp"
#include "sdgfrac/campaign/campaign_run.hpp"
#include "sdgfrac/campaign/crash_record.hpp"
#include "sdgfrac/campaign/execute.hpp"
#include "sdgfrac/campaign/precision_jobs.hpp"
#include "sdgfrac/campaign/scheduler.hpp"
#include "sdgfrac/campaign/shards.hpp"
#include "sdgfrac/campaign/summary.hpp"
#include "sdgfrac/campaign/work_estimate.hpp"
#include "sdgfrac/common/errors.hpp"
#include "sdgfrac/store/store.hpp"

namespace sdgfrac::cli {

namespace {

struct CampaignArguments {
  std::string spec;
  std::string store;
  int workers = -1;  // -1: [campaign] workers, else the default
  bool start_new = false;
  bool retry_failed = false;
  bool quiet = false;
  std::string shard;  // "i/n", empty: the whole campaign
};

/// A shard store runs its shard only: resuming it as another shard (or as
/// the whole campaign) is refused. A new store records its shard.
void check_shard(store::Store& store, const campaign::Shard& shard, bool resumed) {
  const auto stored = store.shard();
  const bool fresh = !resumed || (!stored && store.sessions().empty());
  if (fresh) {
    if (!shard.whole()) store.set_shard(shard.index, shard.count);
    return;
  }
  const campaign::Shard was = stored ? campaign::Shard{stored->first, stored->second} : campaign::Shard{};
  if (was.index != shard.index || was.count != shard.count)
    throw InputError("--shard", "i/n", shard.whole() ? std::string("(none)") : shard.text(),
                     "the store " + store.dir().string() + " runs " +
                         (was.whole() ? std::string("the whole campaign") : "shard " + was.text()) +
                         "; resume it with the same --shard, or merge shards with `sdgfrac merge`");
}

int default_workers(const campaign::CampaignSpec& spec, const CampaignArguments& args, bool mpi) {
  if (args.workers >= 0) return args.workers;
  if (spec.workers > 0) return spec.workers;
  if (mpi) return 1;  // under mpirun: one rank per core, rank 0 also runs one realisation at a time
  return std::max(1u, std::thread::hardware_concurrency());
}

int run_campaign(const CampaignArguments& args) {
  campaign::MpiSession mpi;
  const bool use_mpi = mpi.active() && mpi.size() > 1;

  if (mpi.rank() != 0) {
    // Worker rank: the spec text comes from rank 0 (which also checked it).
    std::string message;
    if (!mpi.broadcast(false, message)) return 2;
    try {
      const auto split = message.find('\n');
      const auto spec = campaign::parse_campaign_spec(message.substr(split + 1), message.substr(0, split));
      const auto points = campaign::design_points(spec);
      campaign::run_mpi_worker(spec, points, mpi.rank());
    } catch (const std::exception& e) {
      // Rank 0 would wait for this rank forever: take the whole job down.
      std::cerr << "sdgfrac: rank " << mpi.rank() << " failed: " << e.what() << "\n";
      mpi.abort(1);
    }
    return 0;
  }

  campaign::CampaignSpec spec;
  campaign::Shard shard;
  std::optional<campaign::PreparedStore> prepared;
  std::optional<campaign::StoreLock> lock;
  try {
    // Everything that can be checked is checked before the disk is touched.
    if (args.workers < -1) throw InputError("--workers", "N", std::to_string(args.workers), "must be >= 0");
    if (!args.shard.empty()) shard = campaign::parse_shard(args.shard);
    spec = campaign::load_campaign_spec(args.spec);
    if (std::filesystem::exists(args.store) && !std::filesystem::is_directory(args.store))
      throw InputError("--store", "DIR", args.store, "exists and is not a directory");
    if (default_workers(spec, args, use_mpi) == 0 && !use_mpi)
      throw InputError("--workers", "N", "0", "needs >= 1 without mpirun");
    const std::filesystem::path dir(args.store);
    const bool dir_existed = std::filesystem::exists(dir);
    const bool lock_existed = std::filesystem::exists(dir / campaign::lock_file_name);
    try {
      lock.emplace(args.store);
      prepared = campaign::prepare_store(spec, args.spec, args.store, args.start_new, args.retry_failed);
      check_shard(*prepared->store, shard, prepared->resumed);
    } catch (...) {
      // Refused or failed: leave DIR as it was. The lock file is removed
      // while still held (a process that opened it meanwhile fails to lock it).
      std::error_code ignored;
      if (lock && !lock_existed) std::filesystem::remove(dir / campaign::lock_file_name, ignored);
      lock.reset();
      if (!dir_existed) {
        std::filesystem::remove(dir / "bulk", ignored);  // only if empty
        std::filesystem::remove(dir, ignored);           // only if empty
      }
      throw;
    }
  } catch (...) {
    std::string none;
    mpi.broadcast(false, none);
    throw;
  }
  std::string message = spec.source + "\n" + spec.text;
  mpi.broadcast(true, message);

  store::Store& store = *prepared->store;
  const campaign::CrashRecord crash_record(args.store);
  const int workers = default_workers(spec, args, use_mpi);
  if (workers == 0 && !use_mpi) throw InputError("--workers", "N", "0", "needs >= 1 without mpirun");
  const auto points = campaign::design_points(spec);
  // Identical realisations run once (docs/campaigns.md, "Shared runs").
  const campaign::SharedRuns shared = campaign::shared_runs(spec, points);
  const int filled = campaign::record_finished_shared(store, shared);
  // Without a precision target nothing is stopped (an extended campaign).
  if (!spec.target.active())
    for (const auto& [d, n] : store.stopped_points()) store.set_stopped(d, 0);
  // Dearest design points first (docs/campaigns.md, "Order of the work").
  const auto costs = campaign::design_point_costs(spec, points);
  auto pending = campaign::pending_jobs(store);
  long total = static_cast<long>(spec.realisation_count());
  if (!shard.whole()) {
    const auto members = campaign::shard_members(spec, points, shared, costs, shard);
    std::erase_if(pending, [&](const campaign::Job& j) { return !members.count(j.id); });
    total = static_cast<long>(members.size());
  }
  const auto jobs = campaign::longest_first(campaign::jobs_to_run(pending, shared), costs);

  if (!prepared->moved_aside.empty())
    std::cerr << "sdgfrac: moved the old contents of the store to " << prepared->moved_aside << "\n";
  std::cerr << "campaign '" << spec.name << "': " << points.size() << " design points x " << spec.realisations_per_point
            << " realisations = " << spec.realisation_count();
  if (!shard.whole()) std::cerr << "; shard " << shard.text() << ": " << total;
  std::cerr << "; " << (prepared->resumed ? "resuming, " : "") << jobs.size() << " to run";
  if (spec.target.active())
    std::cerr << " at most (precision target: looks at " << spec.target.min_realisations << " + k x "
              << spec.target.check_every << ")";
  if (prepared->requeued) std::cerr << " (" << prepared->requeued << " interrupted or failed, redone)";
  if (prepared->crashed)
    std::cerr << " (" << prepared->crashed << " failed: killed the last run with a signal, sdgfrac status)";
  if (!shared.empty())
    std::cerr << "; " << shared.size() << " share the run of an identical earlier realisation"
              << (filled ? " (" + std::to_string(filled) + " recorded now)" : "");
  std::cerr << "; " << workers << " worker thread(s)"
            << (use_mpi ? " on rank 0 + " + std::to_string(mpi.size() - 1) + " MPI ranks" : "") << "; store "
            << args.store << "\n";

  store::SessionRecord session;
  session.started_at = store::utc_now();
  session.host = campaign::host_name();
  session.ranks = use_mpi ? mpi.size() : 1;
  session.workers = workers + (use_mpi ? mpi.size() - 1 : 0);
  const auto session_id = store.begin_session(session);

  campaign::Progress progress(std::cerr, isatty(STDERR_FILENO) != 0, total, total - static_cast<long>(pending.size()));
  campaign::StoreSink sink(store, args.quiet ? nullptr : &progress, shared);
  campaign::DispatchOptions options;
  options.local_workers = workers;
  options.use_mpi = use_mpi;
  try {
    if (spec.target.active()) {
      campaign::PrecisionJobs source(spec, store, jobs);
      campaign::run_jobs(spec, points, source, options, sink);
    } else {
      campaign::run_jobs(spec, points, jobs, options, sink);
    }
  } catch (const std::exception& e) {
    std::cerr << "\nsdgfrac: failed: " << e.what() << "\n";
    mpi.abort(1);
  }
  if (!args.quiet) progress.close();
  store.end_session(session_id, store::utc_now());

  std::cout << "campaign '" << spec.name << "' in " << args.store << ": " << sink.done() << " done and "
            << sink.failed() << " failed in this run\n";
  campaign::print_summary(analysis::read_store(args.store), std::cout);
  return 0;
}

}  // namespace

void register_campaign_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<CampaignArguments>();
  CLI::App* cmd = app.add_subcommand("campaign", "Run (or resume) a Monte Carlo campaign into a store directory");
  cmd->add_option("spec", args->spec, "Campaign spec (TOML, docs/campaigns.md)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--store", args->store, "Store directory (campaign.sqlite + bulk/)")->required();
  cmd->add_option("--workers", args->workers,
                  "Concurrent realisations on this process (default: [campaign] workers, else the number of cores; "
                  "1 under mpirun)");
  cmd->add_flag("--new", args->start_new,
                "Start a new campaign even if DIR holds another one (its contents move to DIR/previous-<timestamp>)");
  cmd->add_flag("--retry-failed", args->retry_failed, "On resume, run the failed realisations again");
  cmd->add_flag("--quiet", args->quiet, "No progress display");
  cmd->add_option("--shard", args->shard,
                  "Run shard i of n (i/n) into this store: a deterministic subset; combine with `sdgfrac merge`");
  cmd->callback([&action, args] { action = [args] { return run_campaign(*args); }; });
}

}  // namespace sdgfrac::cli
