// sdgfrac: the command line (docs/design.md, "Command line"). Exit status: 0 success, 2 bad input
// (one line naming file / option, key and value), 1 anything else.
#include <iostream>
#include <string>

#include "commands.hpp"
#include "sdgfrac/common/errors.hpp"
#include "sdgfrac/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"sdgfrac: Monte Carlo study of dynamic wellbore fracture with a spacetime DG engine"};
  app.require_subcommand(1);
  app.set_version_flag("--version",
                       std::string("sdgfrac ") + sdgfrac::version + " (git " + sdgfrac::git_revision + ")");
  sdgfrac::cli::Action action;
  sdgfrac::cli::register_mesh_command(app, action);
  sdgfrac::cli::register_simulate_command(app, action);
  sdgfrac::cli::register_campaign_command(app, action);
  sdgfrac::cli::register_status_command(app, action);
  sdgfrac::cli::register_rerun_command(app, action);
  sdgfrac::cli::register_report_command(app, action);
  sdgfrac::cli::register_merge_command(app, action);
  sdgfrac::cli::register_spec_command(app, action);
  sdgfrac::cli::register_export_command(app, action);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  try {
    return action ? action() : 0;
  } catch (const sdgfrac::InputError& e) {
    std::cerr << "sdgfrac: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sdgfrac: failed: " << sdgfrac::one_line(e.what()) << "\n";
    return 1;
  }
}
