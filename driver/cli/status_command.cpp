// `sdgfrac status DIR`: progress of a campaign store by status and design
// point, the failures with their reasons, and an ETA from mean wall times.
// Reads the store through analysis::read_store, as `report` and `export` do.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "sdgfrac/analysis/store_reader.hpp"
#include "sdgfrac/campaign/progress.hpp"
#include "sdgfrac/campaign/summary.hpp"
#include "sdgfrac/store/store.hpp"

namespace sdgfrac::cli {

namespace {

struct StatusArguments {
  std::string dir;
};

int run_status(const StatusArguments& args) {
  // A missing, damaged or foreign store is refused here (exit 2), before reading.
  { const auto checked = store::Store::open_read_only(args.dir); }
  const auto snapshot = analysis::read_store(args.dir);
  const auto& c = snapshot.campaign;
  const auto points = campaign::point_summaries(snapshot);
  int queued = 0, running = 0, done = 0, failed = 0, not_needed = 0;
  for (const auto& p : points)
    queued += p.queued, running += p.running, done += p.done, failed += p.failed, not_needed += p.not_needed;
  const int total = queued + running + done + failed + not_needed;
  std::cout << "campaign '" << c.name << "' (spec " << c.spec_path << ", hash " << c.spec_hash << ")\n";
  std::cout << "created " << c.created_at << " by sdgfrac " << c.program_version << " (git " << c.git_revision
            << "), master seed " << c.master_seed << "\n";
  std::cout << "realisations: " << total << " total, " << done << " done, " << failed << " failed, " << running
            << " running, " << queued + not_needed << " queued\n";
  if (snapshot.shard)
    std::cout << "shard " << snapshot.shard->first << "/" << snapshot.shard->second
              << " of the campaign (the other shards' realisations show as queued; combine with `sdgfrac merge`)\n";
  if (!snapshot.stopped_points.empty())
    std::cout << "precision target met at " << snapshot.stopped_points.size() << " design point(s): " << not_needed
              << " queued realisations not needed\n";

  // ETA: the remaining realisations of each design point at that point's mean
  // wall time (the campaign mean where a point has none yet), divided by the
  // workers of the latest session.
  double work = 0, all_wall = 0;
  int all_done = 0;
  for (const auto& p : points)
    if (std::isfinite(p.mean_wall_time)) all_wall += p.mean_wall_time * p.done, all_done += p.done;
  const double campaign_mean = all_done ? all_wall / all_done : std::nan("");
  for (const auto& p : points)
    work += (p.queued + p.running) * (std::isfinite(p.mean_wall_time) ? p.mean_wall_time : campaign_mean);
  const auto& sessions = snapshot.sessions;
  const int workers = sessions.empty() ? 1 : std::max(1, sessions.back().workers);
  const int remaining = queued + running;
  if (remaining == 0)
    std::cout << "complete\n";
  else
    std::cout << "ETA: " << campaign::Progress::duration_text(work / workers) << " for " << remaining
              << " realisations on " << workers << " worker(s) (mean wall times per design point)\n";
  if (!sessions.empty())
    std::cout << "sessions: " << sessions.size() << ", last started " << sessions.back().started_at << " on "
              << sessions.back().host
              << (sessions.back().finished_at.empty() ? " (not finished: running or killed)" : "") << "\n";
  std::cout << "\n";
  campaign::print_summary(snapshot, std::cout, 1000000);
  return 0;
}

}  // namespace

void register_status_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<StatusArguments>();
  CLI::App* cmd = app.add_subcommand("status", "Progress, failures and ETA of a campaign store");
  cmd->add_option("dir", args->dir, "Store directory")->required();
  cmd->callback([&action, args] { action = [args] { return run_status(*args); }; });
}

}  // namespace sdgfrac::cli
