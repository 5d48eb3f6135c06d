#pragma once
// Strict YAML reading (private to src/io): every accessor knows the file, the key path and the
// node's line/column, so that a bad value becomes one InputError naming all of them.
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scole/core/error.hpp"
#include "scole/core/types.hpp"
#include "scole/io/config_override.hpp"

namespace scole::io::detail {

class YamlReader {
 public:
  /// Parses `path` and applies `overrides` to the tree; throws InputError on a missing file,
  /// a YAML syntax error or a malformed override. Errors at or below an overridden key name
  /// the override's origin instead of the file's line.
  static YamlReader Load(const std::string& path, const std::vector<ConfigOverride>& overrides = {});
  /// The same for a file's text already read (`path` names it in messages).
  static YamlReader FromText(const std::string& path, const std::string& text,
                             const std::vector<ConfigOverride>& overrides = {});
  YamlReader(YAML::Node node, std::string file, std::string path,
             std::shared_ptr<const std::vector<ConfigOverride>> overrides = {})
      : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)),
        overrides_(std::move(overrides)) {}

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }
  SourceLocation where() const;
  [[noreturn]] void Fail(const std::string& message, const std::string& value = {},
                         const std::string& allowed = {}) const;

  bool IsMap() const { return node_.IsMap(); }
  bool IsSequence() const { return node_.IsSequence(); }
  bool Has(const std::string& key) const { return node_.IsMap() && node_[key]; }
  /// Requires a map whose keys are all in `allowed`.
  void ExpectMap(std::initializer_list<const char*> allowed) const;
  void ExpectMap(const std::vector<std::string>& allowed) const;
  void ExpectMap() const;  ///< any keys
  void ExpectSequence() const;

  YamlReader operator[](const std::string& key) const;  ///< required child of a map
  YamlReader At(std::size_t i) const;                   ///< element of a sequence
  std::size_t size() const { return node_.size(); }
  std::vector<std::pair<std::string, YamlReader>> Items() const;  ///< map entries in file order
  /// The node at a relative key path (`a.b[2]`), if present.
  std::optional<YamlReader> Find(const std::string& relative_path) const;

  std::string AsString() const;
  double AsDouble() const;
  int AsInt() const;
  bool AsBool() const;
  Vec3 AsVec3() const;
  std::vector<std::string> AsStrings() const;
  /// One of `choices`.
  std::string AsChoice(std::initializer_list<const char*> choices) const;

  // Optional children with defaults.
  std::string Get(const std::string& key, const std::string& def) const;
  double Get(const std::string& key, double def) const;
  int Get(const std::string& key, int def) const;
  bool Get(const std::string& key, bool def) const;

  /// A number > 0 (or >= 0 when `allow_zero`).
  double Positive(bool allow_zero = false) const;

 private:
  /// The place to report for the key at `path` whose YAML mark is `m`.
  SourceLocation Locate(const std::string& path, const YAML::Mark& m) const;
  YamlReader Child(YAML::Node node, std::string path) const {
    return YamlReader(std::move(node), file_, std::move(path), overrides_);
  }

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::shared_ptr<const std::vector<ConfigOverride>> overrides_;
};

/// The longest string or key read from a YAML input, in characters (docs/config.md, "Size
/// limits"): AsString and ExpectMap refuse longer ones, at their line and key.
inline constexpr std::size_t kMaxScalarChars = 65536;
/// The longest number, in characters: more than any double needs, and a bound on the work.
inline constexpr std::size_t kMaxNumberChars = 100;

/// True when `s` is a plain decimal number: [+-]?(D+.?D*|.D+)([eE][+-]?D+)?, D a digit 0-9.
/// Linear in `s`, no recursion.
bool IsDecimalNumber(const std::string& s);

/// The first YAML document of `text`, and where a second one starts (`second`), if any.
/// `stuck_at`: yaml-cpp 0.7's parser returns empty documents forever without reading on at
/// some malformed text (a line that starts with ',' after an indented one), which is why
/// YAML::LoadAll is not used (it looped until memory ran out); the position it is stuck at.
/// At most two documents are looked at. Throws YAML::Exception on a syntax error.
struct FirstYamlDocument {
  YAML::Node node;
  std::optional<YAML::Mark> second, stuck_at;
};
FirstYamlDocument ParseFirstYamlDocument(const std::string& text);

/// Parses a YAML file (no strictness yet); throws InputError on a missing file or a syntax error.
YAML::Node LoadYamlFile(const std::string& path);
/// A YAML file's text (scole::ReadInputFile: a regular file of bounded size, opened once);
/// throws InputError when it cannot be read.
std::string ReadYamlText(const std::string& path);
/// Parses YAML text read from `path`; throws InputError on a syntax error, an empty file or a
/// second document (at its line).
YAML::Node ParseYamlText(const std::string& path, const std::string& text);

/// Sets each override's value in `root` (creating missing maps on the way). Throws InputError
/// naming the override's origin when a key path runs through a scalar or a list index is out
/// of range, a list element has no such name, or the value is not valid YAML. Returns the
/// overrides with their [name] steps as indices (what errors below them are located by).
std::vector<ConfigOverride> ApplyOverrides(YAML::Node root, const std::vector<ConfigOverride>& overrides);

/// True when `path` is `key` or lies below it (`key.x`, `key[0]`).
bool IsAtOrBelow(const std::string& path, const std::string& key);

/// A path relative to the directory of `base_file` (absolute paths unchanged).
std::string Resolve(const std::string& base_file, const std::string& relative);

}  // namespace scole::io::detail
