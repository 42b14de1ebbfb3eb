// `sdgfrac report STORE [--out DIR] [--clopper-pearson] [--half-width W] [--gallery K]`:
// statistics of a (finished or running) campaign store as CSV tables, figures
// and a self-contained HTML page; prints a summary table and the page's path.
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "sdgfrac/analysis/report.hpp"
#include "sdgfrac/common/errors.hpp"
#include "sdgfrac/version.hpp"

namespace sdgfrac::cli {

namespace {

struct ReportArguments {
  std::string store;
  std::string out;
  bool clopper_pearson = false;
  double confidence = 0.95;
  double half_width = 0.05;
  double mean_relative_half_width = 0.10;
  int gallery = 6;
  std::vector<std::int64_t> gallery_ids;
  bool no_figures = false;
};

std::string environment(const char* name) {
  const char* value = std::getenv(name);
  return value ? value : "";
}

int run_report(const ReportArguments& args) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(args.store)) throw InputError("command line", "STORE", args.store, "is not a directory");
  if (!fs::is_regular_file(fs::path(args.store) / "campaign.sqlite"))
    throw InputError("command line", "STORE", args.store, "holds no campaign.sqlite (not a campaign store)");
  if (!(args.confidence > 0 && args.confidence < 1))
    throw InputError("--confidence", "confidence", std::to_string(args.confidence), "must lie in (0, 1)");
  if (!(args.half_width > 0 && args.half_width < 0.5))
    throw InputError("--half-width", "half-width", std::to_string(args.half_width), "must lie in (0, 0.5)");
  if (!(args.mean_relative_half_width > 0))
    throw InputError("--mean-half-width", "relative half-width", std::to_string(args.mean_relative_half_width),
                     "must be > 0");
  if (args.gallery < 0) throw InputError("--gallery", "K", std::to_string(args.gallery), "must be >= 0");

  analysis::ReportRequest request;
  request.store = args.store;
  request.out = args.out;
  request.tables.confidence = args.confidence;
  request.tables.method =
      args.clopper_pearson ? analysis::IntervalMethod::clopper_pearson : analysis::IntervalMethod::wilson;
  request.tables.half_width = args.half_width;
  request.tables.mean_relative_half_width = args.mean_relative_half_width;
  request.tables.gallery = args.gallery;
  request.tables.gallery_ids = args.gallery_ids;
  request.figures = !args.no_figures;
  // The interpreter the build found (numpy, matplotlib, h5py), unless overridden.
  request.python = environment("SDGFRAC_PYTHON");
  if (request.python.empty()) request.python = sdgfrac::analysis_python;
  const std::string analysis_dir = environment("SDGFRAC_ANALYSIS_DIR");
  request.script_dir = fs::path(analysis_dir.empty() ? SDGFRAC_ANALYSIS_DIR : analysis_dir) / "python";

  analysis::ReportOutcome outcome;
  try {
    outcome = analysis::make_report(request);
  } catch (const analysis::StoreError& e) {
    throw InputError("command line", "STORE", args.store, e.what());
  }
  std::cout << outcome.summary;
  if (request.figures)
    std::cout << "report: " << outcome.html.string() << "\n";
  else
    std::cout << "tables: " << (outcome.out / "tables").string() << "\n";
  return 0;
}

}  // namespace

void register_report_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<ReportArguments>();
  CLI::App* cmd = app.add_subcommand("report", "Statistics, figures and an HTML report of a campaign store");
  cmd->add_option("store", args->store, "Campaign store directory (holds campaign.sqlite)")->required();
  cmd->add_option("--out", args->out, "Report directory (default STORE/report)");
  cmd->add_flag("--clopper-pearson", args->clopper_pearson, "Clopper-Pearson (exact) intervals instead of Wilson");
  cmd->add_option("--confidence", args->confidence, "Confidence level of every interval (default 0.95)");
  cmd->add_option("--half-width", args->half_width,
                  "Target interval half-width of the probabilities, for the realisations-needed table (default 0.05)");
  cmd->add_option("--mean-half-width", args->mean_relative_half_width,
                  "Target half-width of the means, relative to the mean (default 0.10)");
  cmd->add_option("--gallery", args->gallery, "Realisations drawn in the crack-pattern gallery (default 6)");
  cmd->add_option("--realisation", args->gallery_ids,
                  "Draw this realisation in the gallery instead of the automatic choice (repeatable)");
  cmd->add_flag("--no-figures", args->no_figures, "Tables and summary only (no Python, no HTML)");
  cmd->callback([&action, args] { action = [args] { return run_report(*args); }; });
}

}  // namespace sdgfrac::cli
