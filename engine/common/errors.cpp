#include "sdgfrac/common/errors.hpp"

namespace sdgfrac {

namespace {
std::string format_input_error(const std::string& source, const std::string& key,
                               const std::string& value, const std::string& problem) {
  std::string text;
  if (!source.empty()) text += source + ": ";
  text += key;
  if (!value.empty()) text += " = '" + value + "'";
  text += ": " + problem;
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
