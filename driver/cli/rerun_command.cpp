// `sdgfrac rerun DIR --realisation ID`: recomputes one realisation from the
// stored spec text and seeds and compares its metrics and perforation rows
// with the stored ones bit for bit (wall_time excluded: it is a measurement,
// not a result). Exit 0 when they match, 1 when they differ.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "sdgfrac/campaign/design.hpp"
#include "sdgfrac/campaign/execute.hpp"
#include "sdgfrac/common/errors.hpp"
#include "sdgfrac/store/store.hpp"

namespace sdgfrac::cli {

namespace {

struct RerunArguments {
  std::string dir;
  std::int64_t id = 0;
};

/// Bitwise equality; NaN (stored NULL) equals NaN.
bool same_bits(double a, double b) {
  if (std::isnan(a) && std::isnan(b)) return true;
  return std::memcmp(&a, &b, sizeof a) == 0;
}

std::string show(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

int run_rerun(const RerunArguments& args) {
  const auto store = store::Store::open_read_only(args.dir);  // rerun only reads the store
  const auto rec = store.realisation(args.id);
  if (!rec) throw InputError("--realisation", "ID", std::to_string(args.id), "no such realisation in " + args.dir);
  if (rec->status == store::Status::queued || rec->status == store::Status::running)
    throw InputError("--realisation", "ID", std::to_string(args.id),
                     std::string("is ") + store::status_name(rec->status) + ": no stored result to compare");
  const auto c = store.campaign();
  const auto spec =
      campaign::parse_campaign_spec(c.spec_text, c.spec_path.empty() ? "campaign.spec_text" : c.spec_path);
  if (spec.hash != c.spec_hash)
    std::cerr << "sdgfrac: warning: the stored spec text now hashes to " << spec.hash << " (stored " << c.spec_hash
              << "): this program reads the spec differently from the one that ran the campaign\n";
  const auto points = campaign::design_points(spec);
  const auto plan = campaign::plan_realisation(spec, points.at(rec->design_point_id), rec->realisation_index);

  int differences = 0;
  const auto stored_seeds = campaign::parse_seeds_json(rec->seeds_json);
  for (const auto& [name, value] : plan.seeds.named()) {
    std::uint64_t s = name == "strength" ? stored_seeds.strength
                      : name == "mesh"   ? stored_seeds.mesh
                                         : stored_seeds.sample;
    if (s != value) {
      std::cout << "seed " << name << ": stored " << s << ", derived " << value << "\n";
      ++differences;
    }
  }
  std::cout << "rerunning realisation " << rec->id << " (design point " << rec->design_point_id << ": "
            << points.at(rec->design_point_id).label << ", index " << rec->realisation_index << ")\n";
  const auto o = campaign::execute_realisation(plan, campaign::BulkPolicy::none, campaign::host_name(), 0);
  std::cout << "wall time: stored " << (rec->wall_time ? show(*rec->wall_time) : "-") << " s, rerun "
            << show(o.wall_time) << " s (not compared)\n";

  if (rec->status == store::Status::failed || !o.ok) {
    std::cout << "stored: " << store::status_name(rec->status)
              << (rec->failure_reason.empty() ? "" : ": " + rec->failure_reason)
              << "\nrerun:  " << (o.ok ? "done" : "failed: " + o.failure_reason) << "\n";
    const bool match = rec->status == store::Status::failed && !o.ok && o.failure_reason == rec->failure_reason;
    std::cout << (match && differences == 0 ? "MATCH: failed again with the same reason\n" : "MISMATCH\n");
    return match && differences == 0 ? 0 : 1;
  }

  const auto stored = store.metrics(rec->id);
  std::size_t compared = 0;
  for (const auto& [name, value] : o.metrics) {
    if (name == "wall_time") continue;
    const auto it = std::find_if(stored.begin(), stored.end(), [&](const auto& m) { return m.first == name; });
    if (it == stored.end()) {
      std::cout << "metric " << name << ": not stored, rerun " << show(value) << "\n";
      ++differences;
      continue;
    }
    ++compared;
    if (!same_bits(it->second, value)) {
      std::cout << "metric " << name << ": stored " << show(it->second) << ", rerun " << show(value) << "\n";
      ++differences;
    }
  }
  for (const auto& [name, value] : stored)
    if (name != "wall_time" && std::find_if(o.metrics.begin(), o.metrics.end(),
                                            [&](const auto& m) { return m.first == name; }) == o.metrics.end()) {
      std::cout << "metric " << name << ": stored " << show(value) << ", not in the rerun\n";
      ++differences;
    }
  const auto rows = store.perforations(rec->id);
  if (rows.size() != o.perforations.size()) {
    std::cout << "perforation rows: stored " << rows.size() << ", rerun " << o.perforations.size() << "\n";
    ++differences;
  } else {
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const auto &a = rows[k], &b = o.perforations[k];
      if (a.perforation != b.perforation || a.active != b.active || !same_bits(a.fracture_length, b.fracture_length) ||
          !same_bits(a.radial_reach, b.radial_reach) || !same_bits(a.activation_time, b.activation_time)) {
        std::cout << "perforation " << a.perforation << ": stored (active " << a.active << ", length "
                  << show(a.fracture_length) << ", reach " << show(a.radial_reach) << ", t_act "
                  << show(a.activation_time) << "), rerun (active " << b.active << ", length "
                  << show(b.fracture_length) << ", reach " << show(b.radial_reach) << ", t_act "
                  << show(b.activation_time) << ")\n";
        ++differences;
      }
    }
  }
  if (differences == 0) {
    std::cout << "MATCH: " << compared << " metrics and " << rows.size()
              << " perforation rows identical bit for bit (wall_time excluded)\n";
    return 0;
  }
  std::cout << "MISMATCH: " << differences << " difference(s)\n";
  return 1;
}

}  // namespace

void register_rerun_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<RerunArguments>();
  CLI::App* cmd = app.add_subcommand("rerun", "Recompute one stored realisation and compare its metrics bit for bit");
  cmd->add_option("dir", args->dir, "Store directory")->required();
  cmd->add_option("--realisation", args->id, "Realisation id (realisations.id)")->required();
  cmd->callback([&action, args] { action = [args] { return run_rerun(*args); }; });
}

}  // namespace sdgfrac::cli
