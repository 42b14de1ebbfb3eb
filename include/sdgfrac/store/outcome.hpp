#pragma once
// What one finished (or failed) realisation adds to the store: its metrics,
// per-perforation rows and, when the campaign keeps them, the bulk arrays of
// the store contract (docs/store.md). An Outcome is plain data so that it can
// be sent from an MPI worker rank to rank 0 (encode / decode).
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "sdgfrac/engine/realisation.hpp"
#include "sdgfrac/store/perforation_row.hpp"

namespace sdgfrac::store {

/// Bulk arrays of one realisation, flat row-major, in the store's HDF5 layout.
struct BulkData {
  std::vector<double> vertices;             ///< N x 2
  std::vector<std::int32_t> triangles;      ///< M x 3
  std::vector<std::int32_t> edge_vertices;  ///< E x 2
  std::vector<std::int32_t> edge_tags;      ///< E: 0 interior, 1 outer, 2 wellbore wall, 3 perforation
  std::vector<double> strength;             ///< N [Pa]
  std::vector<std::int32_t> crack_edges;    ///< K x 2
  std::vector<double> crack_damage;         ///< K
  std::vector<double> crack_opening;        ///< K [m]
  /// K [s]: when the edge's mean D first reached 0.99 (CrackNetwork::damaged_at),
  /// -1 if it never did; may be empty (then not written).
  std::vector<double> crack_damaged_at;
  std::vector<std::int32_t> crack_perforation;  ///< K, -1 microcrack
  std::vector<double> energy_time, energy_input_work, energy_kinetic, energy_strain, energy_dissipated;
  // Crack-edge creation events (RealisationResult::growth_events), G each.
  std::vector<std::int32_t> growth_edge, growth_vertex, growth_from_vertex, growth_at_tip;
  std::vector<double> growth_time, growth_crack_angle, growth_misalignment, growth_effective_stress;
  // The quiet-stretch jump's decisions (RealisationResult::jump_decisions; /quiet_jump
  // in the HDF5, written when there are any), J each: the front, what limited it
  // (JumpLimit's code), the jump's landing or -1.
  std::vector<double> jump_time, jump_landing;
  std::vector<std::int32_t> jump_limit;
  /// Field snapshots (RealisationResult::field_snapshots; /fields in the HDF5), empty without output.fields.
  std::vector<FieldSnapshot> fields;
};

/// The bulk arrays of an engine result.
BulkData bulk_from_result(const RealisationResult& result);

struct Outcome {
  std::int64_t realisation_id = 0;
  bool ok = false;
  std::string failure_reason;  ///< empty when ok
  std::string host;
  int rank = 0;
  std::string started_at, finished_at;                  ///< ISO 8601 UTC
  double wall_time = 0;                                 ///< [s], measured by the driver around run_realisation
  std::vector<std::pair<std::string, double>> metrics;  ///< named_metrics order; empty when failed
  std::vector<PerforationRow> perforations;
  std::optional<BulkData> bulk;
};

/// Byte encoding for MPI messages (same architecture on every rank).
std::vector<char> encode(const Outcome& outcome);
/// Throws std::runtime_error on a truncated or malformed buffer.
Outcome decode(std::span<const char> bytes);

}  // namespace sdgfrac::store
