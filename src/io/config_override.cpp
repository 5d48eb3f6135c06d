// Overrides of config values (--set key.path=value, sweep cases), applied to the YAML tree
// before the strict parse.
#include "scole/io/config_override.hpp"

#include <algorithm>
#include <cctype>
#include <variant>

#include "yaml_reader.hpp"

namespace scole::io {

namespace {

/// A list element chosen by its `name` key (`members[boom_a]`).
struct ByName {
  std::string name;
};
/// One step of a key path: a map key, a list index, or a list element by name.
using PathStep = std::variant<std::string, std::size_t, ByName>;

[[noreturn]] void Bad(const ConfigOverride& o, const std::string& message, const std::string& value,
                      const std::string& allowed) {
  throw InputError(o.origin, o.key, message, value, allowed);
}

/// The longest override value (its YAML text: a number, a word, a list or map), in characters:
/// a maneuver table as a sweep value fits; each string in it is held to kMaxScalarChars.
constexpr std::size_t kMaxOverrideChars = std::size_t{1} << 20;

/// The longest key path of an override, in characters and in steps (keys and list indices):
/// the deepest key of a scenario has fewer than 10.
constexpr std::size_t kMaxKeyPathChars = 1000;
constexpr std::size_t kMaxKeyPathSteps = 100;

bool IsNameChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; }

/// `a.b[2][0].c` -> a, b, 2, 0, c.
std::vector<PathStep> ParseKeyPath(const ConfigOverride& o) {
  constexpr const char* kAllowed =
      "map keys joined by '.', list elements as [i] or [name] (e.g. maneuver.table[1][0], model.members[mast].elements)";
  std::vector<PathStep> steps;
  const std::string& k = o.key;
  // The tree is walked recursively, one call per step (60 000 steps overflowed the stack).
  if (k.size() > kMaxKeyPathChars)
    Bad(o, "the key path is too long", k, "at most " + std::to_string(kMaxKeyPathChars) + " characters");
  std::size_t i = 0;
  while (i < k.size()) {
    if (!steps.empty()) {
      if (k[i] == '[') {
        const std::size_t close = k.find(']', i);
        const std::string inside = close == std::string::npos ? "" : k.substr(i + 1, close - i - 1);
        const bool digits = !inside.empty() && inside.find_first_not_of("0123456789") == std::string::npos;
        const bool name = !inside.empty() && std::all_of(inside.begin(), inside.end(), IsNameChar) && !digits;
        if ((!digits && !name) || inside.size() > 100 || (digits && inside.size() > 9))
          Bad(o, "malformed list index in the key path", k, kAllowed);
        if (digits)
          steps.emplace_back(static_cast<std::size_t>(std::stoul(inside)));
        else
          steps.emplace_back(ByName{inside});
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
  if (steps.size() > kMaxKeyPathSteps)
    Bad(o, "the key path has too many steps", std::to_string(steps.size()) + " steps",
        "at most " + std::to_string(kMaxKeyPathSteps) + " keys and indices");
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
  if (o.value.size() > kMaxOverrideChars)
    Bad(o, "the value is too long", o.value, "at most " + std::to_string(kMaxOverrideChars) + " characters of YAML");
  try {
    const detail::FirstYamlDocument d = detail::ParseFirstYamlDocument(o.value);  // YAML::Load would drop a second one
    if (d.stuck_at) Bad(o, "the value is not valid YAML", o.value, "a YAML value (number, word, [list], {map})");
    if (d.second) Bad(o, "a second YAML document (after '---') in the value", o.value, "one YAML value");
    YAML::Node v = d.node;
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
    } else if (const auto* by = std::get_if<ByName>(&steps[i])) {
      s += '[' + by->name + ']';
    } else {
      s += '[';
      s += std::to_string(std::get<std::size_t>(steps[i]));
      s += ']';
    }
  }
  return s;
}

/// The list index that steps[i] (of the list `node`) names: [i] itself, [name] the element
/// whose `name` is that.
std::size_t IndexOf(const YAML::Node& node, const std::vector<PathStep>& steps, std::size_t i, const ConfigOverride& o) {
  const auto* by = std::get_if<ByName>(&steps[i]);
  if (!by) return std::get<std::size_t>(steps[i]);
  std::string names;
  for (std::size_t j = 0; j < node.size(); ++j) {
    const YAML::Node n = node[j].IsMap() ? node[j]["name"] : YAML::Node();
    if (!n || !n.IsScalar()) continue;
    if (n.Scalar() == by->name) return j;
    names += (names.empty() ? "" : ", ") + n.Scalar();
  }
  Bad(o, "no element of '" + Prefix(steps, i) + "' has this name", by->name,
      names.empty() ? "[i] (the list's elements have no names)" : "[i], or the name of an element: " + names);
}

/// The override with its [name] steps replaced by the indices they name in `root` (the key
/// error messages are located by).
ConfigOverride Indexed(const YAML::Node& root, const std::vector<PathStep>& steps, const ConfigOverride& o) {
  ConfigOverride r = o;
  std::vector<PathStep> indexed = steps;
  // A walk that only reads (YAML::Node::operator= would assign through the handle: reset).
  YAML::Node node;
  node.reset(root);
  for (std::size_t i = 0; i < steps.size() && node; ++i) {
    if (const auto* name = std::get_if<std::string>(&steps[i])) {
      if (!node.IsMap() || !node[*name]) break;
      node.reset(node[*name]);
    } else {
      if (!node.IsSequence()) break;
      const std::size_t index = IndexOf(node, steps, i, o);
      indexed[i] = index;
      if (index >= node.size()) break;
      node.reset(node[index]);
    }
  }
  r.key = Prefix(indexed, indexed.size());
  return r;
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
  if (last) Bad(o, "a list element cannot be removed", o.key, "a map key (null removes it)");
  if (!node.IsSequence()) Bad(o, "nothing to remove: '" + here + "' is not in the scenario", o.key, "a key the scenario has");
  const std::size_t index = IndexOf(node, steps, i, o);
  if (index >= node.size())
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
  if (!node.IsSequence())
    Bad(o, "'" + Prefix(steps, i) + "' is not a list", o.key, "[i] only after a list");
  const std::size_t index = IndexOf(node, steps, i, o);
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
  // The origin names the argument in messages: a long one (a 27 000-digit value) by its start.
  o.origin = {"--set " + (argument.size() <= 200 ? argument
                                                 : argument.substr(0, 60) + "... (" + std::to_string(argument.size()) +
                                                       " characters)"),
              0, 0};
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

std::vector<ConfigOverride> ApplyOverrides(YAML::Node root, const std::vector<ConfigOverride>& overrides) {
  std::vector<ConfigOverride> applied;
  for (const ConfigOverride& o : overrides) {
    const std::vector<PathStep> steps = ParseKeyPath(o);
    applied.push_back(Indexed(root, steps, o));  // before: a later override may rename an element
    if (RemovesKey(o))
      RemoveAt(root, steps, 0, o);
    else
      SetAt(root, steps, 0, ParseValue(o), o);
  }
  return applied;
}

}  // namespace detail
}  // namespace scole::io
