#pragma once
// Error types shared by every layer. The command-line layer maps InputError to
// one clear line on stderr and exit status 2; every other exception to exit 1.
#include <stdexcept>
#include <string>

namespace sdgfrac {

/// `text` on one line: control characters (newline, tab, NUL ...) and DEL
/// written as \n, \t, \x00 ..., backslashes kept. Every echoed value goes
/// through it, so that an error message is always exactly one line.
std::string one_line(const std::string& text);

/// Invalid user input: names where it came from (file and line, or option),
/// the offending key and value, and what is wrong with it.
class InputError : public std::runtime_error {
 public:
  InputError(std::string source, std::string key, std::string value, std::string problem);

  const std::string& source() const { return source_; }
  const std::string& key() const { return key_; }
  const std::string& value() const { return value_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string source_, key_, value_, problem_;
};

}  // namespace sdgfrac
