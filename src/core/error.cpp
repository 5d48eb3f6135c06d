#include "scole/core/error.hpp"

namespace scole {
namespace {
/// A value or key as shown in a message: in full up to 200 characters, else its start and its
/// length (a 1 MB string in a file is not echoed whole).
std::string Shown(const std::string& s) {
  constexpr std::size_t kShown = 200, kHead = 60;
  if (s.size() <= kShown) return s;
  return s.substr(0, kHead) + "... (" + std::to_string(s.size()) + " characters)";
}

std::string Format(const SourceLocation& w, const std::string& key, const std::string& msg,
                   const std::string& value, const std::string& allowed) {
  std::string s;
  s.append(w.file.empty() ? std::string("<input>") : w.file);
  if (w.line > 0) s.append(":").append(std::to_string(w.line));
  if (w.column > 0) s.append(":").append(std::to_string(w.column));
  s.append(": ");
  if (!key.empty()) s.append("key '").append(Shown(key)).append("': ");
  s.append(msg);
  if (!value.empty() || !allowed.empty()) {
    s.append(" (");
    if (!value.empty()) s.append("got '").append(Shown(value)).append("'");
    if (!value.empty() && !allowed.empty()) s.append("; ");
    if (!allowed.empty()) s.append("allowed: ").append(allowed);
    s.append(")");
  }
  return s;
}
}  // namespace

InputError::InputError(SourceLocation where, std::string key, std::string message,
                       std::string value, std::string allowed)
    : std::runtime_error(Format(where, key, message, value, allowed)),
      where_(std::move(where)),
      key_(std::move(key)),
      message_(std::move(message)),
      value_(std::move(value)),
      allowed_(std::move(allowed)) {}

NumericalError::NumericalError(std::string message, std::string flag, double last_good_time)
    : std::runtime_error(std::move(message)), flag_(std::move(flag)),
      last_good_time_(last_good_time) {}

}  // namespace scole
