#pragma once
// Each subcommand registers itself on the CLI11 app and sets the action that
// main() runs after parsing. Actions return the exit status.
#include <CLI/CLI.hpp>
#include <functional>

namespace sdgfrac::cli {

using Action = std::function<int()>;

void register_mesh_command(CLI::App& app, Action& action);
void register_simulate_command(CLI::App& app, Action& action);
void register_campaign_command(CLI::App& app, Action& action);
void register_status_command(CLI::App& app, Action& action);
void register_rerun_command(CLI::App& app, Action& action);
void register_report_command(CLI::App& app, Action& action);
void register_merge_command(CLI::App& app, Action& action);
void register_spec_command(CLI::App& app, Action& action);
void register_export_command(CLI::App& app, Action& action);

}  // namespace sdgfrac::cli
