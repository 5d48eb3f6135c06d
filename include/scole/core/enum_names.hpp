#pragma once
/// @file enum_names.hpp
/// One name table per enum: the enum's header defines, in the enum's namespace,
///   constexpr std::array<EnumName<E>, N> EnumNameTable(E) { return {{{E::kA, "a"}, ...}}; }
/// and everything else (config reading and writing, ToString, messages listing the allowed
/// values) goes through NameOf / EnumFromName / AllowedNames, found by argument-dependent lookup.
#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace scole {

/// A value of an enum and its name in config files and outputs.
template <typename E>
struct EnumName {
  E value;
  const char* name;
};

/// The name of `e` in its table ("?" for a value not in the table).
template <typename E>
const char* NameOf(E e) {
  for (const auto& n : EnumNameTable(E{}))
    if (n.value == e) return n.name;
  return "?";
}

/// The value named `name`, if any.
template <typename E>
std::optional<E> EnumFromName(std::string_view name) {
  for (const auto& n : EnumNameTable(E{}))
    if (name == n.name) return n.value;
  return std::nullopt;
}

/// The names joined by ", " in table order (what an error message lists as allowed).
template <typename E>
std::string AllowedNames() {
  std::string s;
  for (const auto& n : EnumNameTable(E{})) s += (s.empty() ? "" : ", ") + std::string(n.name);
  return s;
}

}  // namespace scole
