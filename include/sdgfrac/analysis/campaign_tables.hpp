#pragma once
// The statistics tables of a campaign report, computed from a store snapshot
// with the functions of statistics.hpp: per design point the distribution of
// the active-perforation count K and each perforation's activation
// probability (with intervals), summaries of the crack and length metrics,
// Monte Carlo convergence, the realisations still needed for a requested
// interval half-width, and comparisons between levels of one factor (e.g.
// deterministic vs Weibull nucleation) with the other factors held fixed.
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "sdgfrac/analysis/statistics.hpp"
#include "sdgfrac/analysis/store_reader.hpp"

namespace sdgfrac::analysis {

struct TableOptions {
  double confidence = 0.95;
  IntervalMethod method = IntervalMethod::wilson;
  double half_width = 0.05;                ///< target half-width of every proportion's interval
  double mean_relative_half_width = 0.10;  ///< target half-width of a mean, relative to |mean|
  int gallery = 6;                         ///< realisations to draw (chosen automatically)
  std::vector<std::int64_t> gallery_ids;   ///< realisations to draw instead, when not empty
  int default_perforations = 4;            ///< when the store has no perforation rows
};

/// Summary of one metric at one design point. Metric names are the store's;
/// per-perforation ones are "perforation_<j>.fracture_length" etc.
struct MetricSummary {
  std::string metric;
  SampleSummary summary;
};

/// How many realisations a quantity needs for the target half-width.
struct Requirement {
  std::string quantity;    ///< e.g. "P(K = 2)", "P(perforation 1 active)", "mean crack_count"
  bool proportion = true;  ///< false: a mean
  double estimate = 0.0;
  std::int64_t trials = 0;  ///< realisations used so far
  double half_width_now = 0.0;
  double target_half_width = 0.0;
  std::int64_t required = -1;  ///< -1: unknown (fewer than two values, or mean = 0)
  std::int64_t additional() const { return required < 0 ? -1 : std::max<std::int64_t>(0, required - trials); }
};

/// Running estimate of P(K = k) after the first n finished realisations (by index).
struct ConvergencePoint {
  int k = 0;
  std::int64_t n = 0;
  Proportion estimate;
};

/// Activation of the perforations of one direction group at a design point
/// (docs/reports.md, "Activation by direction"): perforation j points at
/// theta_j = theta_0 + 2 pi j / P (theta_0: the design point's
/// geometry.perforation_angle factor, else 0), along sigma_H (the x axis)
/// when |cos theta_j| > |sin theta_j|, across it otherwise.
struct DirectionActivation {
  std::string direction;          ///< "along sigma_H" or "across sigma_H"
  std::vector<int> perforations;  ///< indices in the group
  Proportion pooled;              ///< active (realisation, perforation) pairs / all pairs of the group
  Proportion all_active;          ///< realisations in which every perforation of the group is active
  Proportion none_active;         ///< realisations in which none is
};

/// The direction group of perforation j of P with the first at theta_0 [rad]: true = along sigma_H (x).
bool perforation_along_sigma_H(int j, int perforations, double theta_0);

struct DesignPointTable {
  int id = 0;
  std::string label;
  std::int64_t total = 0, done = 0, failed = 0, queued = 0, running = 0;
  std::int64_t count_missing = 0;                         ///< done but active_perforations NULL / absent
  std::vector<Proportion> active_count;                   ///< P(K = k), k = 0 .. perforations
  std::vector<Proportion> perforation_active;             ///< P(perforation j active)
  std::vector<DirectionActivation> direction_activation;  ///< along sigma_H, then across (groups present only)
  Proportion any_active;                                  ///< P(K >= 1)
  std::vector<MetricSummary> metrics;
  std::vector<Requirement> requirements;
  std::vector<ConvergencePoint> convergence;
  const MetricSummary* metric(const std::string& name) const;
  /// The binding (largest) requirement among proportions, or nullptr.
  const Requirement* binding_proportion_requirement() const;
};

/// One cell of a comparison table.
struct ComparisonEntry {
  std::string factor;    ///< the compared factor, e.g. nucleation.model
  std::string group;     ///< the other factors' levels, "loading.ramp_time=10us; in_situ.anisotropy=1"
  std::string quantity;  ///< "P(K = 4)", "mean crack_count", ...
  std::string level;     ///< level of the compared factor
  int design_point_id = 0;
  std::int64_t n = 0;
  double estimate = 0.0;
  Interval interval;
};

/// A realisation chosen for the crack-pattern gallery.
struct GalleryPick {
  std::int64_t realisation_id = 0;
  int design_point_id = 0;
  std::int64_t realisation_index = 0;
  double active_perforations = 0.0;
};

/// The roles of recognised factors (empty name: absent from the store).
struct FactorRoles {
  std::string ramp_time;   ///< loading.ramp_time
  std::string nucleation;  ///< nucleation.model
  std::string anisotropy;  ///< in_situ.anisotropy
};

struct CampaignTables {
  TableOptions options;
  int perforations = 4;
  FactorRoles roles;
  std::vector<std::string> summarised_metrics;  ///< metric names in table order
  std::vector<DesignPointTable> points;
  std::vector<ComparisonEntry> comparisons;
  std::vector<std::string> compared_factors;
  std::vector<GalleryPick> gallery;
  std::vector<std::string> notes;  ///< what is missing or unusual, in plain words
};

FactorRoles recognise_factors(const std::vector<std::string>& factor_names);

/// Throws std::invalid_argument for invalid options (confidence, half-widths, gallery < 0).
CampaignTables compute_tables(const StoreSnapshot& store, const TableOptions& options);

/// Metrics every report shows first (docs/design.md, "Metrics"): crack_count, microcracks,
/// branching_events, fracture_length, radial_reach.
const std::vector<std::string>& key_metrics();

}  // namespace sdgfrac::analysis
