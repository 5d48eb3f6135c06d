#pragma once
/// @file json.hpp
/// A small ordered JSON value for results files (summary.json). Non-finite numbers are
/// written as null, never as NaN.
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "scole/core/types.hpp"

namespace scole::io {

class Json {
 public:
  Json() : kind_(Kind::kNull) {}
  Json(double v) : kind_(Kind::kNumber), number_(v) {}  // NOLINT: implicit by design
  Json(int v) : kind_(Kind::kNumber), number_(v) {}     // NOLINT
  Json(bool v) : kind_(Kind::kBool), flag_(v) {}        // NOLINT
  Json(const char* v) : kind_(Kind::kString), text_(v) {}  // NOLINT
  Json(std::string v) : kind_(Kind::kString), text_(std::move(v)) {}  // NOLINT
  Json(const Vec3& v);                                  // NOLINT: [x, y, z]
  Json(const Vec& v);                                   // NOLINT: array
  Json(const Mat& m);                                   // NOLINT: array of rows
  Json(const std::vector<double>& v);                   // NOLINT
  Json(const std::vector<std::string>& v);              // NOLINT
  static Json Object();
  static Json Array();

  /// Object member (insertion order kept; setting a key twice replaces it).
  Json& operator[](const std::string& key);
  void Push(Json v);
  std::string Dump(int indent = 2) const;

  /// The value at `path` ("a.b", "a.list[2]"), or null when there is none.
  const Json* Find(const std::string& path) const;
  /// The value as one table cell (sweep.csv): a number as Dump prints it ("%.10g"), true or
  /// false, a string's characters, "" for null; lists and objects in flow style ([1, 2],
  /// {a: 1}).
  std::string Text() const;
  /// Parses JSON text as Dump writes it (objects, arrays, numbers, strings with \" \\ \n \t
  /// \uXXXX escapes, true, false, null; at most 64 levels deep). Throws InputError naming
  /// `what` and the offset of the first character that does not fit.
  static Json Parse(const std::string& text, const std::string& what);

 private:
  enum class Kind { kNull, kNumber, kBool, kString, kArray, kObject };
  void DumpTo(std::string& out, int indent, int depth) const;
  Kind kind_;
  double number_ = 0;
  bool flag_ = false;
  std::string text_;
  std::vector<Json> items_;
  std::vector<std::pair<std::string, Json>> members_;
};

// io::AtomicOutputs (a run's output directory committed whole): io/atomic_outputs.hpp.

}  // namespace scole::io
