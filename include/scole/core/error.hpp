#pragma once
/// @file error.hpp
/// The two error tiers the user sees: bad input (exit code 1) and numerical failure (exit code 2).
/// Internal invariants are plain asserts.
#include <stdexcept>
#include <string>

namespace scole {

/// Where in a user's file a value came from. line/column are 1-based; 0 means unknown.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
};

/// Bad user input: a file that cannot be read, an unknown key, a wrong type, a value out of range.
/// what() reads "file:line:column: key 'path': message (got 'value'; allowed: ...)"; a key or value longer
/// than 200 characters is shown as its first 60 and its length.
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, std::string key, std::string message,
             std::string value = {}, std::string allowed = {});
  const SourceLocation& where() const { return where_; }
  const std::string& key() const { return key_; }
  const std::string& message() const { return message_; }  ///< without location, key, value
  const std::string& value() const { return value_; }      ///< the bad value as given, if any
  const std::string& allowed() const { return allowed_; }  ///< what is allowed, if said

 private:
  SourceLocation where_;
  std::string key_, message_, value_, allowed_;
};

/// A numerical failure: solver flag, NaN, loss of definiteness. Carries the last good time
/// (NaN when there is no time axis) and the solver's flag name.
class NumericalError : public std::runtime_error {
 public:
  NumericalError(std::string message, std::string flag = {}, double last_good_time = 0.0);
  const std::string& flag() const { return flag_; }
  double last_good_time() const { return last_good_time_; }

 private:
  std::string flag_;
  double last_good_time_;
};

}  // namespace scole
