#pragma once
// The key=value command line of the verification programs in tools/.
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

namespace sdgfrac::tools {

using KeyValues = std::map<std::string, std::string>;

/// argv[1..] as key=value pairs; anything else: a one-line error naming the
/// program and the argument, exit status 2.
inline KeyValues parse_key_values(int argc, char** argv, const char* program) {
  KeyValues kv;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto eq = a.find('=');
    if (eq == std::string::npos) {
      std::fprintf(stderr, "%s: expected key=value, got '%s'\n", program, a.c_str());
      std::exit(2);
    }
    kv[a.substr(0, eq)] = a.substr(eq + 1);
  }
  return kv;
}

/// The number at `key`, or `fallback` when the key is absent.
inline double number(const KeyValues& kv, const std::string& key, double fallback) {
  const auto it = kv.find(key);
  return it == kv.end() ? fallback : std::stod(it->second);
}

}  // namespace sdgfrac::tools
