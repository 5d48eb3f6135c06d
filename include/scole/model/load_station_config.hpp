#pragma once
/// @file load_station_config.hpp
/// The config of the member-load stations a run reports (a list, e.g. under `output.loads`;
/// docs/results.md "Member internal loads"): plain structs with a strict Serialize
/// (core/name_value.hpp), resolved against the built structure by ResolveLoadStations.
#include <string>
#include <vector>

#include "scole/core/error.hpp"
#include "scole/core/name_value.hpp"
#include "scole/core/shortest_text.hpp"
#include "scole/model/member_loads.hpp"

namespace scole::model {

/// One station: `name` labels its outputs, `member` is a member of the model file, `at` the
/// fraction of its length from its `from` point (MemberStation).
struct LoadStationConfig {
  std::string name;
  std::string member;
  double at = 0;

  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit(Key("name", &name, {.required = true}));
    a.Visit(Key("member", &member, {.required = true}));
    a.Visit(Key("at", &at, {.form = Form::kNonNegative, .required = true}));
  }
  /// `at` in [0, 1]; a non-empty name of letters, digits, '_', '-', '.' (it labels columns).
  void Validate() const {
    if (!(at >= 0.0 && at <= 1.0))
      throw InputError({}, "at", "a station is a fraction of the member's length from its 'from' end",
                       ShortestText(at), "a number in [0, 1]");
    bool ok = !name.empty();
    for (char c : name)
      ok = ok && ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                  c == '-' || c == '.');
    if (!ok)
      throw InputError({}, "name", "a station's name labels its output columns", name,
                       "letters, digits, '_', '-' and '.', not empty");
  }
};

/// The stations of `list`, in order, for the structure `sc`. Throws InputError at `where` with
/// the key `<key>[i].name` for a name used twice, `<key>[i].member` for a member that is not
/// in the structure (ResolveMemberStation: the allowed members are listed).
inline std::vector<MemberStation> ResolveLoadStations(const Spacecraft& sc, const std::vector<LoadStationConfig>& list,
                                                      const std::string& key = "output.loads",
                                                      const SourceLocation& where = {}) {
  std::vector<MemberStation> stations;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string item = key + "[" + std::to_string(i) + "]";
    for (std::size_t j = 0; j < i; ++j)
      if (list[j].name == list[i].name)
        throw InputError(where, item + ".name", "the name is used by an earlier station", list[i].name,
                         "a name no other station has");
    stations.push_back(ResolveMemberStation(sc, list[i].member, list[i].at, where, item));
  }
  return stations;
}

}  // namespace scole::model
