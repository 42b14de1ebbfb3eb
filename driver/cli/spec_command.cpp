// `sdgfrac spec [CAMPAIGN.toml]`: without a file, the full default
// realisation spec as commented TOML (every key, unit, meaning, default);
// with a campaign file, its fixed spec the same way and then its design
// points in the order the scheduler runs them (dearest first).
#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "sdgfrac/campaign/campaign_spec.hpp"
#include "sdgfrac/campaign/design.hpp"
#include "sdgfrac/campaign/stop_rule.hpp"
#include "sdgfrac/campaign/work_estimate.hpp"
#include "sdgfrac/spec/realisation_spec_io.hpp"
#include "sdgfrac/spec/spec_template.hpp"

namespace sdgfrac::cli {

namespace {

struct SpecArguments {
  std::string campaign;
};

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return out + "\"";
}

int print_campaign(const std::string& file) {
  const auto spec = campaign::load_campaign_spec(file);
  const auto points = campaign::design_points(spec);
  const auto costs = campaign::design_point_costs(spec, points);
  std::cout << "# campaign '" << spec.name << "' (" << file << "), spec hash " << spec.hash << "\n# " << points.size()
            << " design points x " << spec.realisations_per_point << " realisations = " << spec.realisation_count()
            << ", master seed " << spec.master_seed << "\n";
  if (spec.target.active()) {
    std::cout << "# precision target: looks at";
    for (int n : campaign::precision_looks(spec.target, spec.realisations_per_point)) std::cout << " " << n;
    std::cout << "; intervals at " << campaign::per_look_confidence(spec.target, spec.realisations_per_point)
              << " each (95 % over all looks)\n";
  }
  std::cout << "\n# The fixed parameters (every key; the design points below override some)\n"
            << spec::commented_toml(spec.fixed);
  std::cout << "\n# The design points in the order they run (dearest first, by the estimate of docs/campaigns.md)\n";
  double top = 0;
  for (double c : costs) top = std::max(top, c);
  std::vector<campaign::Job> order;
  for (const auto& p : points) order.push_back({p.id, p.id, 0});
  for (const auto& j : campaign::longest_first(order, costs)) {
    const auto& p = points[static_cast<std::size_t>(j.design_point_id)];
    char cost[32];
    std::snprintf(cost, sizeof cost, "%.3g", top > 0 ? costs[static_cast<std::size_t>(p.id)] / top : 0.0);
    std::cout << "\n[[design_point]]\nid = " << p.id << "\nlabel = " << quoted(p.label) << "\nrealisation_ids = ["
              << campaign::realisation_id(spec, p.id, 0) << ", "
              << campaign::realisation_id(spec, p.id, spec.realisations_per_point - 1) << "]\nrelative_cost = " << cost
              << "\n";
    const auto plan = campaign::plan_realisation(spec, p, 0);
    for (const auto& [key, level] : p.factors)
      std::cout << quoted(key) << " = "
                << (spec::find_key(key)->kind == spec::ValueKind::choice ? quoted(spec::get_key(plan.spec, key))
                                                                         : spec::get_key(plan.spec, key))
                << "  # " << level.text << "\n";
  }
  return 0;
}

int run_spec(const SpecArguments& args) {
  if (!args.campaign.empty()) return print_campaign(args.campaign);
  std::cout << spec::commented_toml(RealisationSpec{});
  return 0;
}

}  // namespace

void register_spec_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<SpecArguments>();
  CLI::App* cmd = app.add_subcommand(
      "spec", "Print the default realisation spec as commented TOML, or a campaign's fixed spec and design points");
  cmd->add_option("campaign", args->campaign, "Campaign spec (TOML): print its expanded design points")
      ->check(CLI::ExistingFile);
  cmd->callback([&action, args] { action = [args] { return run_spec(*args); }; });
}

}  // namespace sdgfrac::cli
