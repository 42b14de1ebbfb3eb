// A seeded mutation fuzzer of the spec front end: campaign files
// (parse_campaign_spec), realisation spec files and --set overrides
// (load_realisation_spec), as the command line calls them. Every input must
// be accepted or refused with InputError (exit status 2) whose message is one
// line; anything else (another exception, a crash, a sanitizer report) is a
// failure, and the input is written to the failure directory.
//
//   spec_fuzz CORPUS_DIR [--iterations N] [--seconds S] [--seed K] [--failures DIR]
//
// Corpus: *.toml (campaign or realisation specs) and *.set (one key=value per line).
// Same seed and iterations => same inputs.
#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "sdgfrac/campaign/campaign_spec.hpp"
#include "sdgfrac/common/errors.hpp"
#include "sdgfrac/spec/realisation_spec_io.hpp"

namespace fs = std::filesystem;
using namespace sdgfrac;

namespace {

struct Seed {
  std::string name;
  std::string text;
  bool assignments;  // a .set file
};

/// Tokens that reach the checks: keys, units, extreme numbers, TOML syntax.
std::vector<std::string> dictionary() {
  std::vector<std::string> d = {"1e308",
                                "-1e308",
                                "1e-310",
                                "5e-324",
                                "4294967297",
                                "18446744073709551616",
                                "9223372036854775807",
                                "-9223372036854775808",
                                "0",
                                "-0",
                                "nan",
                                "inf",
                                "-inf",
                                "1e400",
                                "0x10",
                                "1_000",
                                "+",
                                "-",
                                ".",
                                "us",
                                "ms",
                                "ns",
                                "s",
                                "h",
                                "min",
                                "m",
                                "mm",
                                "um",
                                "cm",
                                "Pa",
                                "kPa",
                                "MPa",
                                "GPa",
                                "deg",
                                "rad",
                                "m/s",
                                "km/s",
                                "kg/m^3",
                                "m^2",
                                "\"",
                                "'",
                                "[",
                                "]",
                                "{",
                                "}",
                                "=",
                                ",",
                                "\n",
                                "\t",
                                "\\u0000",
                                "\\n",
                                "[[",
                                "]]",
                                "[grid]",
                                "[sample.",
                                "[campaign]",
                                "[store]",
                                "[seeds]",
                                "distribution = \"uniform\"",
                                "low",
                                "high",
                                "mean",
                                "std_dev",
                                "shape",
                                "scale",
                                "location",
                                "master_seed",
                                "realisations_per_point",
                                "wall_time_limit",
                                "workers",
                                "perturb_mesh",
                                "bulk",
                                "true",
                                "false",
                                "weibull",
                                "deterministic",
                                "absorbing",
                                "traction",
                                "\"fields\"",
                                "#",
                                "\"\"\"",
                                "'''",
                                "\r\n",
                                "\x01",
                                std::string(1, '\0')};
  for (const auto& k : spec::realisation_keys()) {
    d.push_back(k.key);
    d.push_back("\"" + k.key + "\"");
    d.push_back(k.key.substr(k.key.find('.') + 1));
  }
  return d;
}

class Mutator {
 public:
  explicit Mutator(std::uint64_t seed) : rng_(seed), dict_(dictionary()) {}

  std::size_t below(std::size_t n) { return n ? std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_) : 0; }

  std::string mutate(std::string s, const std::vector<Seed>& corpus) {
    const std::size_t rounds = 1 + below(6);
    for (std::size_t r = 0; r < rounds; ++r) {
      const std::size_t at = below(s.size() + 1);
      switch (below(7)) {
        case 0:  // flip a byte
          if (!s.empty()) s[below(s.size())] ^= static_cast<char>(1u << below(8));
          break;
        case 1:  // insert a random byte
          s.insert(at, 1, static_cast<char>(below(256)));
          break;
        case 2:  // delete a run
          if (!s.empty()) s.erase(below(s.size()), 1 + below(16));
          break;
        case 3:  // insert a dictionary token
        case 4: s.insert(at, dict_[below(dict_.size())]); break;
        case 5: {  // replace a number-like run with a dictionary token
          std::size_t b = at;
          while (b < s.size() && (std::isdigit(static_cast<unsigned char>(s[b])) || s[b] == '.' || s[b] == 'e')) ++b;
          s.replace(at, b - at, dict_[below(dict_.size())]);
          break;
        }
        case 6: {  // splice a piece of another seed
          const std::string& other = corpus[below(corpus.size())].text;
          if (!other.empty()) {
            const std::size_t from = below(other.size());
            s.insert(at, other.substr(from, 1 + below(80)));
          }
          break;
        }
      }
    }
    if (s.size() > 1 << 16) s.resize(1 << 16);
    return s;
  }

 private:
  std::mt19937_64 rng_;
  std::vector<std::string> dict_;
};

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) out.push_back(line);
  return out;
}

/// Runs one input through the command line's parsing paths. Returns "" when
/// it was accepted or refused properly, else what went wrong.
std::string exercise(const std::string& input, bool assignments, const fs::path& scratch, long& accepted) {
  try {
    if (assignments) {
      spec::load_realisation_spec({}, lines(input));
      ++accepted;
    } else {
      try {
        campaign::parse_campaign_spec(input, "fuzz.toml");
        ++accepted;
      } catch (const InputError& e) {
        if (std::string(e.what()).find('\n') != std::string::npos)
          return "multi-line message: " + std::string(e.what());
      }
      {
        std::ofstream out(scratch, std::ios::binary | std::ios::trunc);
        out << input;
      }
      spec::load_realisation_spec(scratch, {});
      ++accepted;
    }
  } catch (const InputError& e) {
    if (std::string(e.what()).find('\n') != std::string::npos) return "multi-line message: " + std::string(e.what());
  } catch (const std::exception& e) {
    return std::string("exception other than InputError (exit status 1): ") + e.what();
  } catch (...) {
    return "unknown exception";
  }
  return {};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: spec_fuzz CORPUS_DIR [--iterations N] [--seconds S] [--seed K] [--failures DIR]\n";
    return 2;
  }
  const fs::path corpus_dir = argv[1];
  long iterations = 20000;
  double seconds = 60;
  std::uint64_t seed = 1;
  fs::path failures = fs::temp_directory_path() / "sdgfrac-fuzz-failures";
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string opt = argv[i], value = argv[i + 1];
    if (opt == "--iterations")
      iterations = std::stol(value);
    else if (opt == "--seconds")
      seconds = std::stod(value);
    else if (opt == "--seed")
      seed = std::stoull(value);
    else if (opt == "--failures")
      failures = value;
    else {
      std::cerr << "spec_fuzz: unknown option " << opt << "\n";
      return 2;
    }
  }
  std::vector<Seed> corpus;
  for (const auto& e : fs::directory_iterator(corpus_dir)) {
    const auto ext = e.path().extension();
    if (ext != ".toml" && ext != ".set") continue;
    std::ifstream in(e.path(), std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    corpus.push_back({e.path().filename().string(), text.str(), ext == ".set"});
  }
  if (corpus.empty()) {
    std::cerr << "spec_fuzz: no *.toml or *.set seeds in " << corpus_dir << "\n";
    return 2;
  }
  std::sort(corpus.begin(), corpus.end(), [](const Seed& a, const Seed& b) { return a.name < b.name; });
  const fs::path scratch = fs::temp_directory_path() / ("sdgfrac-fuzz-" + std::to_string(::getpid()) + ".toml");
  Mutator mutator(seed);
  const auto start = std::chrono::steady_clock::now();
  long done = 0, bad = 0, accepted = 0;
  // The seeds themselves first, then mutants.
  for (long i = 0; i < iterations + static_cast<long>(corpus.size()); ++i) {
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > seconds) break;
    const bool original = i < static_cast<long>(corpus.size());
    const Seed& s = original ? corpus[static_cast<std::size_t>(i)] : corpus[mutator.below(corpus.size())];
    const std::string input = original ? s.text : mutator.mutate(s.text, corpus);
    const std::string problem = exercise(input, s.assignments, scratch, accepted);
    ++done;
    if (!problem.empty()) {
      fs::create_directories(failures);
      const fs::path file = failures / ("input-" + std::to_string(i) + (s.assignments ? ".set" : ".toml"));
      std::ofstream(file, std::ios::binary) << input;
      std::cerr << "spec_fuzz: input " << i << " (from " << s.name << ", saved as " << file.string()
                << "): " << one_line(problem) << "\n";
      ++bad;
    }
  }
  std::error_code ignored;
  fs::remove(scratch, ignored);
  std::cout << "spec_fuzz: " << done << " inputs (seed " << seed << "), " << accepted << " parses accepted, " << bad
            << " failures\n";
  return bad ? 1 : 0;
}
