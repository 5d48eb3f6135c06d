// Overrides of config values (--set key.path=value, sweep cases), applied to the YAML tree
// before the strict parse.
#include "scole/io/config_override.hpp"

#include <cctype>
#include <variant>

#include "yaml_reader.hpp"

namespace scole::io {

namespace {

/// One step of a key path: a map key or a list index.
using PathStep = std::variant<std::string, std::size_t>;

[[noreturn]] void Bad(const ConfigOverride& o, const std::string& message, const std::string& value,
                      const std::string& allowed) {
  throw InputError(o.origin, o.key, message, value, allowed);
}

bool IsNameChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; }

/// `a.b[2][0].c` -> a, b, 2, 0, c.
std::vector<PathStep> ParseKeyPath(const ConfigOverride& o) {
  constexpr const char* kAllowed = "map keys joined by '.', list elements as [i] (e.g. maneuver.table[1][0])";
  std::vector<PathStep> steps;
  const std::string& k = o.key;
  std::size_t i = 0;
  while (i < k.size()) {
    if (!steps.empty()) {
      if (k[i] == '[') {
        const std::size_t close = k.find(']', i);
        const std::string digits = close == std::string::npos ? "" : k.substr(i + 1, close - i - 1);
        if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9)
          Bad(o, "malformed list index in the key path", k, kAllowed);
        steps.emplace_back(static_cast<std::size_t>(std::stoul(digits)));
        i = close + 1;
        continue;
      }
      if (k[i] != '.') Bad(o, "malformed key path", k, kAllowed);
      ++i;
    }
    const std::size_t start = i;
    while (i < k.size() && IsNameChar(k[i])) ++i;
    if (i == start) Bad(o, "malformed key path", k, kAllowed);
    steps.emplace_back(k.substr(start, i - start));
  }
  if (steps.empty()) Bad(o, "empty key path", k, kAllowed);
  return steps;
}

/// `null` or `~`: the override removes its key (docs/config.md, "Overrides").
bool RemovesKey(const ConfigOverride& o) {
  const std::size_t a = o.value.find_first_not_of(" \t"), b = o.value.find_last_not_of(" \t");
  const std::string v = a == std::string::npos ? "" : o.value.substr(a, b - a + 1);
  return v == "null" || v == "~";
}

YAML::Node ParseValue(const ConfigOverride& o) {
  if (RemovesKey(o)) return YAML::Node();
  try {
    YAML::Node v = YAML::Load(o.value);
    if (!v || v.IsNull())
      Bad(o, "empty value", o.value, "a YAML value (number, word, [list], {map}), or null to remove the key");
    return v;
  } catch (const YAML::Exception& e) {
    Bad(o, "the value is not valid YAML: " + e.msg, o.value, "a YAML value (number, word, [list], {map})");
  }
}

std::string Prefix(const std::vector<PathStep>& steps, std::size_t n) {
  std::string s;
  for (std::size_t i = 0; i < n; ++i) {
    if (const auto* name = std::get_if<std::string>(&steps[i])) {
      if (!s.empty()) s += '.';
      s += *name;
    } else {
      s += '[';
      s += std::to_string(std::get<std::size_t>(steps[i]));
      s += ']';
    }
  }
  return s;
}

/// Removes the map key steps[i..] below `node` (an override with the value null); the key must
/// be there (a misspelt key is an error, not a silent no-op).
void RemoveAt(YAML::Node node, const std::vector<PathStep>& steps, std::size_t i, const ConfigOverride& o) {
  const bool last = i + 1 == steps.size();
  const std::string here = Prefix(steps, i + 1);
  if (const auto* name = std::get_if<std::string>(&steps[i])) {
    if (!node.IsMap() || !node[*name])
      Bad(o, "nothing to remove: '" + here + "' is not in the scenario", o.key, "a key the scenario has");
    if (last) {
      node.remove(*name);
      return;
    }
    RemoveAt(node[*name], steps, i + 1, o);
    return;
  }
  const std::size_t index = std::get<std::size_t>(steps[i]);
  if (last) Bad(o, "a list element cannot be removed", o.key, "a map key (null removes it)");
  if (!node.IsSequence() || index >= node.size())
    Bad(o, "nothing to remove: '" + here + "' is not in the scenario", o.key, "a key the scenario has");
  RemoveAt(node[index], steps, i + 1, o);
}

/// Sets steps[i..] below `node` to `value`. `node` is a handle: copies refer to the same tree.
void SetAt(YAML::Node node, const std::vector<PathStep>& steps, std::size_t i, const YAML::Node& value,
           const ConfigOverride& o) {
  const bool last = i + 1 == steps.size();
  if (const auto* name = std::get_if<std::string>(&steps[i])) {
    if (!node.IsMap() && !node.IsNull())
      Bad(o, "'" + Prefix(steps, i) + "' is not a map, so it has no key '" + *name + "'", o.key,
          "a key path through maps");
    if (last) {
      node[*name] = value;
      return;
    }
    if (!node[*name]) node[*name] = YAML::Node(YAML::NodeType::Map);
    SetAt(node[*name], steps, i + 1, value, o);
    return;
  }
  const std::size_t index = std::get<std::size_t>(steps[i]);
  if (!node.IsSequence())
    Bad(o, "'" + Prefix(steps, i) + "' is not a list", o.key, "[i] only after a list");
  if (index >= node.size())
    Bad(o, "list index out of range", std::to_string(index),
        "0 to " + std::to_string(static_cast<long>(node.size()) - 1));
  if (last) {
    node[index] = value;
    return;
  }
  SetAt(node[index], steps, i + 1, value, o);
}

}  // namespace

ConfigOverride ParseSetArgument(const std::string& argument) {
  ConfigOverride o;
  o.origin = {"--set " + argument, 0, 0};
  const std::size_t eq = argument.find('=');
  if (eq == std::string::npos)
    throw InputError(o.origin, "", "expected key.path=value", argument, "e.g. --set maneuver.max_moment=20");
  o.key = argument.substr(0, eq);
  o.value = argument.substr(eq + 1);
  ParseKeyPath(o);
  ParseValue(o);
  return o;
}

namespace detail {

void ApplyOverrides(YAML::Node root, const std::vector<ConfigOverride>& overrides) {
  for (const ConfigOverride& o : overrides) {
    if (RemovesKey(o))
      RemoveAt(root, ParseKeyPath(o), 0, o);
    else
      SetAt(root, ParseKeyPath(o), 0, ParseValue(o), o);
  }
}

}  // namespace detail
}  // namespace scole::io
