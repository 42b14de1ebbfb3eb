#pragma once
// A realisation that traps (SIGFPE, SIGSEGV, SIGBUS, SIGILL, SIGABRT) kills
// the whole process; without a record it would stay 'running' and crash
// every resume again. CrashRecord installs handlers that append
// "<realisation id> <signal>" to DIR/crashed-realisations (async-signal-safe:
// write(2) on a file opened in advance) and then let the signal kill the
// process as before; the next `sdgfrac campaign` on the store marks those
// realisations failed with the signal as the reason (take_crash_records).
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace sdgfrac::campaign {

inline constexpr const char* crash_file_name = "crashed-realisations";

class CrashRecord {
 public:
  /// Opens DIR/crashed-realisations for appending and installs the handlers.
  explicit CrashRecord(const std::filesystem::path& store_dir);
  /// Restores the previous handlers and closes the file.
  ~CrashRecord();
  CrashRecord(const CrashRecord&) = delete;
  CrashRecord& operator=(const CrashRecord&) = delete;
};

/// Marks the calling thread as running realisation `id` (0: none) for the
/// handlers; RAII so that an exception clears it.
class RunningRealisation {
 public:
  explicit RunningRealisation(std::int64_t id);
  ~RunningRealisation();
  RunningRealisation(const RunningRealisation&) = delete;
  RunningRealisation& operator=(const RunningRealisation&) = delete;
};

/// The (realisation id, reason) pairs recorded in DIR/crashed-realisations,
/// and removes the file. Empty if there is none.
std::vector<std::pair<std::int64_t, std::string>> take_crash_records(const std::filesystem::path& store_dir);

}  // namespace sdgfrac::campaign
