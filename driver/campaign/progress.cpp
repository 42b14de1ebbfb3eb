#include "sdgfrac/campaign/progress.hpp"

#include <cmath>
#include <cstdio>
#include <ostream>

namespace sdgfrac::campaign {

Progress::Progress(std::ostream& out, bool terminal, long total, long already, double interval_seconds)
    : out_(out),
      terminal_(terminal),
      total_(total),
      already_(already),
      interval_(interval_seconds),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

double Progress::eta_seconds(double elapsed, long finished_here, long remaining) {
  if (finished_here <= 0) return std::nan("");
  return elapsed / static_cast<double>(finished_here) * static_cast<double>(remaining);
}

std::string Progress::duration_text(double s) {
  if (!std::isfinite(s)) return "?";
  char buf[32];
  const long t = std::lround(s);
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  else if (t >= 60)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%lds", t);
  return buf;
}

void Progress::started(int running) {
  running_ = running;
  draw(false);
}

void Progress::finished(bool ok, int running) {
  (ok ? done_ : failed_) += 1;
  running_ = running;
  draw(false);
}

void Progress::tick() { draw(false); }

void Progress::draw(bool force) {
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_draw_).count();
  if (!force && drawn_ && since < (terminal_ ? 0.2 : interval_)) return;
  last_draw_ = now;
  drawn_ = true;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const long finished = already_ + done_ + failed_;
  const long remaining = total_ - finished;
  const std::string eta = duration_text(eta_seconds(elapsed, done_ + failed_, remaining));
  const double frac = total_ > 0 ? static_cast<double>(finished) / static_cast<double>(total_) : 1.0;
  char line[256];
  if (terminal_) {
    constexpr int width = 30;
    const int filled = static_cast<int>(std::lround(frac * width));
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar += std::string(static_cast<std::size_t>(width - filled), '-');
    std::snprintf(line, sizeof line, "\r[%s] %ld/%ld %3.0f%%  failed %ld  running %d  elapsed %s  ETA %s   ",
                  bar.c_str(), finished, total_, 100 * frac, failed_, running_, duration_text(elapsed).c_str(),
                  eta.c_str());
    out_ << line << std::flush;
  } else {
    std::snprintf(line, sizeof line,
                  "progress: %ld/%ld done or failed (%.0f%%), failed %ld, running %d, elapsed %s, ETA %s\n", finished,
                  total_, 100 * frac, failed_, running_, duration_text(elapsed).c_str(), eta.c_str());
    out_ << line << std::flush;
  }
}

void Progress::close() {
  draw(true);
  if (terminal_) out_ << "\n" << std::flush;
}

}  // namespace sdgfrac::campaign
