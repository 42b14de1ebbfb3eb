// `sdgfrac report`: tables, terminal summary, then the figure / HTML generator.
#include "sdgfrac/analysis/report.hpp"

#include <pthread.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace sdgfrac::analysis {
namespace {

namespace fs = std::filesystem;

std::string fixed(double x, int decimals, int width) {
  char buffer[64];
  if (std::isnan(x))
    std::snprintf(buffer, sizeof buffer, "%*s", width, "-");
  else
    std::snprintf(buffer, sizeof buffer, "%*.*f", width, decimals, x);
  return buffer;
}

std::string general(double x, int width) {
  char buffer[64];
  if (std::isnan(x))
    std::snprintf(buffer, sizeof buffer, "%*s", width, "-");
  else
    std::snprintf(buffer, sizeof buffer, "%*.3g", width, x);
  return buffer;
}

std::string padded(std::string s, std::size_t width) {
  if (s.size() > width) s = s.substr(0, width - 1) + "~";
  return s + std::string(width - s.size(), ' ');
}

}  // namespace

std::string summary_text(const StoreSnapshot& store, const CampaignTables& tables) {
  std::ostringstream out;
  std::int64_t total = 0, done = 0, failed = 0;
  for (const auto& p : tables.points) total += p.total, done += p.done, failed += p.failed;
  const int percent = static_cast<int>(std::lround(100 * tables.options.confidence));
  out << "campaign '" << (store.campaign.present ? store.campaign.name : std::string("?"))
      << "': " << tables.points.size() << " design point(s), " << done << "/" << total << " realisations done, "
      << failed << " failed\n";
  out << "P(K = k): probability of k active perforations ("
      << (tables.options.method == IntervalMethod::wilson ? "Wilson" : "Clopper-Pearson") << " " << percent
      << "% intervals in the report); E[...]: means\n";
  // Short labels: the factor levels in factor-name order ("10us weibull"), the label without factors.
  std::vector<std::string> labels;
  for (const auto& record : store.design_points) {
    std::string s;
    for (const auto& name : store.factor_names) {
      const auto it = record.factors.find(name);
      s += (s.empty() ? "" : " ") + (it == record.factors.end() ? std::string("-") : it->second.text);
    }
    labels.push_back(s.empty() ? record.label : s);
  }
  if (!store.factor_names.empty()) {
    out << "levels of:";
    for (const auto& name : store.factor_names) out << " " << name;
    out << "\n";
  }
  std::size_t width = 12;
  for (const auto& l : labels) width = std::max(width, std::min<std::size_t>(36, l.size() + 1));
  out << "  dp " << padded(store.factor_names.empty() ? "label" : "levels", width) << " done fail";
  for (int k = 0; k <= tables.perforations; ++k) out << "  P(K=" << k << ")";
  out << "   E[K] cracks  length[m]   more n\n";
  for (std::size_t i = 0; i < tables.points.size(); ++i) {
    const auto& p = tables.points[i];
    char head[32];
    std::snprintf(head, sizeof head, "%4d ", p.id);
    out << head << padded(labels[i], width);
    char counts[32];
    std::snprintf(counts, sizeof counts, "%5lld%5lld", static_cast<long long>(p.done),
                  static_cast<long long>(p.failed));
    out << counts;
    for (const auto& c : p.active_count) out << fixed(c.estimate, 3, 8);
    const auto* k = p.metric("active_perforations");
    const auto* cracks = p.metric("crack_count");
    const auto* length = p.metric("fracture_length");
    out << fixed(k ? k->summary.mean : NAN, 2, 7) << fixed(cracks ? cracks->summary.mean : NAN, 1, 7)
        << general(length ? length->summary.mean : NAN, 11);
    const auto* need = p.binding_proportion_requirement();
    char more[32];
    if (need && need->additional() >= 0)
      std::snprintf(more, sizeof more, "%9lld", static_cast<long long>(need->additional()));
    else
      std::snprintf(more, sizeof more, "%9s", "-");
    out << more << "\n";
  }
  out << "more n: further realisations for every proportion's interval half-width <= " << tables.options.half_width
      << "\n";
  // Activation by perforation direction (sigma_H along x): the anisotropy effect at a glance.
  out << "activation by perforation direction (P(a perforation of the group active) [" << percent
      << "% interval]; P(all of the group active); P(none active)):\n";
  for (std::size_t i = 0; i < tables.points.size(); ++i) {
    const auto& p = tables.points[i];
    char head[32];
    std::snprintf(head, sizeof head, "%4d ", p.id);
    out << head << padded(labels[i], width);
    for (const auto& g : p.direction_activation) {
      char cell[160];
      std::snprintf(cell, sizeof cell, "  %s: %.2f [%.2f, %.2f] all %.2f none %.2f", g.direction.c_str(),
                    g.pooled.estimate, g.pooled.interval.lower, g.pooled.interval.upper, g.all_active.estimate,
                    g.none_active.estimate);
      out << cell;
    }
    out << "\n";
  }
  if (!tables.notes.empty()) {
    out << "missing or unusual:\n";
    for (const auto& n : tables.notes) out << "  - " << n << "\n";
  }
  return out.str();
}

/// The child run_program waits for, and the termination signal it forwarded.
volatile sig_atomic_t running_child = 0;
volatile sig_atomic_t forwarded_signal = 0;

/// SIGTERM / SIGINT / SIGHUP while the child runs: passed on to the child, so
/// that killing `sdgfrac report` does not leave it writing into the report.
void forward_to_child(int sig) {
  forwarded_signal = sig;
  if (running_child > 0) ::kill(static_cast<pid_t>(running_child), sig);
}

int run_program(const std::vector<std::string>& argv) {
  if (argv.empty()) return 127;
  constexpr int forwarded[] = {SIGTERM, SIGINT, SIGHUP};
  struct sigaction previous[3];
  struct sigaction action {};
  action.sa_handler = forward_to_child;
  sigemptyset(&action.sa_mask);
  for (int k = 0; k < 3; ++k) sigaction(forwarded[k], &action, &previous[k]);
  // Held while spawning, so that a signal cannot arrive between the spawn and
  // the record of the child's pid; the child itself starts unblocked.
  sigset_t block, old_mask;
  sigemptyset(&block);
  for (int sig : forwarded) sigaddset(&block, sig);
  pthread_sigmask(SIG_BLOCK, &block, &old_mask);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, STDERR_FILENO, STDOUT_FILENO);  // child's stdout -> our stderr
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setsigmask(&attributes, &old_mask);  // same process group (the default), signals as before
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0], &actions, &attributes, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  if (rc == 0) running_child = pid;
  pthread_sigmask(SIG_SETMASK, &old_mask, nullptr);
  int status = 0;
  bool waited = rc == 0;
  while (waited && waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) waited = false;
  running_child = 0;
  for (int k = 0; k < 3; ++k) sigaction(forwarded[k], &previous[k], nullptr);
  // Terminated ourselves: now that the child is gone, die of the same signal.
  if (forwarded_signal) ::raise(forwarded_signal);
  if (!waited) return 127;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

ReportOutcome make_report(const ReportRequest& request) {
  const StoreSnapshot store = read_store(request.store);
  const CampaignTables tables = compute_tables(store, request.tables);
  ReportOutcome outcome;
  outcome.out = request.out.empty() ? store.directory / "report" : fs::absolute(request.out).lexically_normal();
  fs::create_directories(outcome.out);
  write_table_files(store, tables, outcome.out);
  outcome.summary = summary_text(store, tables);
  outcome.html = outcome.out / "index.html";
  if (!request.figures) return outcome;

  if (request.python.empty())
    throw std::runtime_error(
        "no Python interpreter with numpy, matplotlib and h5py configured (set SDGFRAC_PYTHON); "
        "tables are in " +
        (outcome.out / "tables").string());
  const fs::path script = request.script_dir / "sdgfrac_report.py";
  if (!fs::is_regular_file(script)) throw std::runtime_error("report generator not found: " + script.string());
  const int status = run_program({request.python, script.string(), (outcome.out / "report.json").string()});
  if (status != 0)
    throw std::runtime_error("report generator " + script.string() + " failed with status " + std::to_string(status) +
                             " (interpreter " + request.python + "); tables are in " +
                             (outcome.out / "tables").string());
  if (!fs::is_regular_file(outcome.html))
    throw std::runtime_error("report generator did not write " + outcome.html.string());
  return outcome;
}

}  // namespace sdgfrac::analysis
