#pragma once
// Progress of a running campaign on stderr: a bar with ETA redrawn in place
// when stderr is a terminal, a plain line every `interval` seconds otherwise.
#include <chrono>
#include <iosfwd>
#include <string>

namespace sdgfrac::campaign {

class Progress {
 public:
  /// `total`: realisations of the campaign; `already`: finished before this run.
  Progress(std::ostream& out, bool terminal, long total, long already, double interval_seconds = 10.0);
  /// A realisation finished in this run (done or failed); `running` in flight now.
  void finished(bool ok, int running);
  void started(int running);
  /// Redraws if due.
  void tick();
  /// Final line.
  void close();

  /// ETA [s] from the mean rate of this run: elapsed / finished * remaining.
  static double eta_seconds(double elapsed, long finished_here, long remaining);
  static std::string duration_text(double seconds);

 private:
  void draw(bool force);
  std::ostream& out_;
  bool terminal_;
  long total_, already_, done_ = 0, failed_ = 0;
  int running_ = 0;
  double interval_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool drawn_ = false;
};

}  // namespace sdgfrac::campaign
