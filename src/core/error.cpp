#include "scole/core/error.hpp"

namespace scole {
namespace {
std::string Format(const SourceLocation& w, const std::string& key, const std::string& msg,
                   const std::string& value, const std::string& allowed) {
  std::string s;
  s.append(w.file.empty() ? std::string("<input>") : w.file);
  if (w.line > 0) s.append(":").append(std::to_string(w.line));
  if (w.column > 0) s.append(":").append(std::to_string(w.column));
  s.append(": ");
  if (!key.empty()) s.append("key '").append(key).append("': ");
  s.append(msg);
  if (!value.empty() || !allowed.empty()) {
    s.append(" (");
    if (!value.empty()) s.append("got '").append(value).append("'");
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
