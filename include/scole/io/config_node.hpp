#pragma once
/// @file config_node.hpp
/// A node of a loaded YAML config file, without YAML types: it knows its file, its key path
/// (`simulation.solver.rtol`, `maneuver.table[2][0]`), its line and column, and the `--set`
/// overrides applied to the tree, so every accessor that rejects a value throws one
/// InputError naming all of them ("FILE:LINE:COLUMN: key 'PATH': MESSAGE (got ...; allowed: ...)").
/// An error at or below an overridden key names the override's origin instead of the file's line.
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scole/core/error.hpp"
#include "scole/core/types.hpp"
#include "scole/io/config_override.hpp"

namespace scole::io {

namespace detail {
class YamlReader;
}

class ConfigNode {
 public:
  /// Parses `path` and applies `overrides` to the tree; throws InputError on a missing file,
  /// a YAML syntax error, an empty file or a malformed override.
  static ConfigNode Load(const std::string& path, const std::vector<ConfigOverride>& overrides = {});

  const std::string& file() const;  ///< the file the node was read from
  const std::string& path() const;  ///< key path from the root ("" for the root)
  SourceLocation where() const;     ///< file:line:column, or the override's origin
  /// Throws InputError at this node: where(), path(), message, the value and what is allowed.
  [[noreturn]] void Fail(const std::string& message, const std::string& value = {},
                         const std::string& allowed = {}) const;

  bool IsMap() const;
  bool IsSequence() const;
  bool IsScalar() const;
  bool IsNull() const;
  /// True when this is a map with the key.
  bool Has(const std::string& key) const;
  /// Requires a map (plain, unique keys) whose keys are all in `allowed` (else "unknown key",
  /// naming the allowed keys in the order given).
  void ExpectMap(const std::vector<std::string>& allowed) const;
  void ExpectMap(std::initializer_list<const char*> allowed) const;
  void ExpectMap() const;  ///< any keys
  void ExpectSequence() const;

  ConfigNode operator[](const std::string& key) const;  ///< required child ("missing required key")
  ConfigNode At(std::size_t i) const;                   ///< element of a sequence
  std::size_t size() const;
  std::vector<std::pair<std::string, ConfigNode>> Items() const;  ///< map entries in file order
  /// The node at a key path relative to this one (`rtol`, `table[2][0]`), if present.
  std::optional<ConfigNode> Find(const std::string& relative_path) const;

  std::string Scalar() const;  ///< the scalar's text as written ("" for a map or list)
  std::string AsString() const;
  double AsDouble() const;  ///< a plain decimal number, finite
  int AsInt() const;
  bool AsBool() const;      ///< true or false
  Vec3 AsVec3() const;      ///< [x, y, z]
  std::vector<std::string> AsStrings() const;
  std::string AsChoice(std::initializer_list<const char*> choices) const;  ///< one of `choices`
  /// A number > 0 (or >= 0 when `allow_zero`).
  double Positive(bool allow_zero = false) const;
  /// The node as one line of flow-style YAML (20, nonlinear, [0, 1, 0], {a: 1}); a quoted
  /// scalar stays quoted ("20" is the string, not the number), aliases are written out (at
  /// most 100000 nodes, else InputError).
  std::string FlowText() const;

  /// An error thrown with a key relative to this map (by a lower module's Validate(), or by
  /// a check of the caller) placed in the file: the key's node and full path when the key
  /// is present, else this node and its path. Errors that already carry a location are
  /// returned unchanged.
  InputError Locate(const InputError& error) const;

 private:
  explicit ConfigNode(std::shared_ptr<const detail::YamlReader> reader);
  std::shared_ptr<const detail::YamlReader> reader_;
};

/// Throws InputError from `node`'s point of view: at the child `key` (full path, its line)
/// when present, else at `node` itself (the pattern of a cross-field check that names the
/// key it is about when the user wrote it).
[[noreturn]] void FailAt(const ConfigNode& node, const std::string& key, const std::string& message,
                         const std::string& value = {}, const std::string& allowed = {});

/// True when `path` is `key` or lies below it (`key.x`, `key[0]`).
bool IsAtOrBelow(const std::string& path, const std::string& key);

/// A path relative to the directory of `base_file` (absolute paths unchanged).
std::string ResolvePath(const std::string& base_file, const std::string& relative);

/// The YAML file `path` with `overrides` applied, emitted as block YAML (what a case that
/// does not load was asked to run). Throws InputError as ConfigNode::Load.
std::string OverriddenYamlText(const std::string& path, const std::vector<ConfigOverride>& overrides);

}  // namespace scole::io
