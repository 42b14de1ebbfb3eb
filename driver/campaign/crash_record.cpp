#include "sdgfrac/campaign/crash_record.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <csignal>
#include <cstring>
#include <fstream>
#include <sstream>

namespace sdgfrac::campaign {

namespace {

constexpr std::array fatal_signals{SIGFPE, SIGSEGV, SIGBUS, SIGILL, SIGABRT};

int crash_fd = -1;                         // DIR/crashed-realisations, opened before any realisation runs
std::filesystem::path crash_file;          // its path, removed at the end when nothing was written
thread_local std::int64_t running_id = 0;  // realisation of this thread (0: none)
std::array<struct sigaction, fatal_signals.size()> previous{};

const char* signal_name(int sig) {
  switch (sig) {
    case SIGFPE: return "SIGFPE (arithmetic exception)";
    case SIGSEGV: return "SIGSEGV (invalid memory access)";
    case SIGBUS: return "SIGBUS (bus error)";
    case SIGILL: return "SIGILL (illegal instruction)";
    case SIGABRT: return "SIGABRT (abort)";
  }
  return "a fatal signal";
}

/// Decimal digits of v into buf (no allocation: called from a signal handler).
std::size_t format_id(std::int64_t v, char* buf) {
  char digits[24];
  std::size_t n = 0;
  do {
    digits[n++] = static_cast<char>('0' + v % 10);
    v /= 10;
  } while (v > 0 && n < sizeof digits);
  for (std::size_t i = 0; i < n; ++i) buf[i] = digits[n - 1 - i];
  return n;
}

void on_fatal_signal(int sig) {
  const std::int64_t id = running_id;
  if (id > 0 && crash_fd >= 0) {
    char line[128];
    std::size_t n = format_id(id, line);
    line[n++] = ' ';
    const char* name = signal_name(sig);
    const std::size_t len = std::strlen(name);
    std::memcpy(line + n, name, len);
    n += len;
    line[n++] = '\n';
    [[maybe_unused]] ssize_t w = ::write(crash_fd, line, n);
    static const char note[] = "sdgfrac: a realisation killed the process; the next run marks it failed\n";
    w = ::write(STDERR_FILENO, note, sizeof note - 1);
  }
  // The handler was installed with SA_RESETHAND: the signal now kills the process as before.
  ::raise(sig);
}

}  // namespace

CrashRecord::CrashRecord(const std::filesystem::path& store_dir) {
  crash_file = store_dir / crash_file_name;
  crash_fd = ::open(crash_file.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  struct sigaction action {};
  action.sa_handler = on_fatal_signal;
  action.sa_flags = SA_RESETHAND | SA_NODEFER;
  sigemptyset(&action.sa_mask);
  for (std::size_t k = 0; k < fatal_signals.size(); ++k) sigaction(fatal_signals[k], &action, &previous[k]);
}

CrashRecord::~CrashRecord() {
  for (std::size_t k = 0; k < fatal_signals.size(); ++k) sigaction(fatal_signals[k], &previous[k], nullptr);
  if (crash_fd >= 0) ::close(crash_fd);
  crash_fd = -1;
  std::error_code ignored;
  if (std::filesystem::file_size(crash_file, ignored) == 0) std::filesystem::remove(crash_file, ignored);
}

RunningRealisation::RunningRealisation(std::int64_t id) { running_id = id; }
RunningRealisation::~RunningRealisation() { running_id = 0; }

std::vector<std::pair<std::int64_t, std::string>> take_crash_records(const std::filesystem::path& store_dir) {
  std::vector<std::pair<std::int64_t, std::string>> out;
  const auto file = store_dir / crash_file_name;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::int64_t id = 0;
    std::string reason;
    if (!(s >> id) || id <= 0) continue;  // a line cut short by the crash
    std::getline(s >> std::ws, reason);
    out.emplace_back(id, reason);
  }
  std::error_code ignored;
  std::filesystem::remove(file, ignored);
  return out;
}

}  // namespace sdgfrac::campaign
