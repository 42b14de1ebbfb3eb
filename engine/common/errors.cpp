#include "sdgfrac/common/errors.hpp"

namespace sdgfrac {

std::string one_line(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c != 0x7f) {
      out += ch;
    } else if (ch == '\n') {
      out += "\\n";
    } else if (ch == '\r') {
      out += "\\r";
    } else if (ch == '\t') {
      out += "\\t";
    } else {
      const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

namespace {
std::string format_input_error(const std::string& source, const std::string& key, const std::string& value,
                               const std::string& problem) {
  std::string text;
  if (!source.empty()) text += one_line(source) + ": ";
  text += one_line(key);
  if (!value.empty()) text += " = '" + one_line(value) + "'";
  text += ": " + one_line(problem);
  return text;
}
}  // namespace

InputError::InputError(std::string source, std::string key, std::string value, std::string problem)
    : std::runtime_error(format_input_error(source, key, value, problem)),
      source_(std::move(source)),
      key_(std::move(key)),
      value_(std::move(value)),
      problem_(std::move(problem)) {}

}  // namespace sdgfrac
