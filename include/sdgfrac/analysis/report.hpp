#pragma once
// `sdgfrac report`: statistics tables (CSV) and a manifest (report.json)
// written by C++, then the figures and the self-contained HTML page drawn by
// analysis/python/sdgfrac_report.py from exactly those tables (Python computes
// no statistic of its own).
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "sdgfrac/analysis/campaign_tables.hpp"
#include "sdgfrac/analysis/store_reader.hpp"

namespace sdgfrac::analysis {

/// CSV tables under OUT/tables/ and OUT/report.json (see docs/reports.md):
/// design_points, active_count, perforation_activation, metric_summary,
/// convergence, required_realisations, comparisons, realisations (gallery in the manifest).
void write_table_files(const StoreSnapshot& store, const CampaignTables& tables, const std::filesystem::path& out);

/// The short terminal summary: one line per design point.
std::string summary_text(const StoreSnapshot& store, const CampaignTables& tables);

struct ReportRequest {
  std::filesystem::path store;
  std::filesystem::path out;  ///< empty: STORE/report
  TableOptions tables;
  std::string python;                ///< interpreter with numpy, matplotlib, h5py
  std::filesystem::path script_dir;  ///< folder of sdgfrac_report.py
  bool figures = true;               ///< false: tables and manifest only
};

struct ReportOutcome {
  std::filesystem::path out;
  std::filesystem::path html;  ///< OUT/index.html
  std::string summary;
};

/// Reads the store, writes tables and manifest, runs the figure / HTML
/// generator (its output goes to `log`'s file descriptor: stderr). Throws
/// StoreError for an unreadable store, std::invalid_argument for bad
/// options, std::runtime_error when the generator fails.
ReportOutcome make_report(const ReportRequest& request);

/// Runs argv[0] with the arguments, its stdout redirected to our stderr;
/// returns the exit status (127 when it cannot be started).
int run_program(const std::vector<std::string>& argv);

}  // namespace sdgfrac::analysis
