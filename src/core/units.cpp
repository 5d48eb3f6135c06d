#include "scole/core/units.hpp"

#include <array>

namespace scole {
namespace {
// g0 = 9.80665 m/s^2 exactly = 32.17404856 ft/s^2; GM = 3.986004418e14 m^3/s^2 (WGS-84),
// converted with 1 ft = 0.3048 m exactly.
const std::array<UnitSystem, 2> kSystems = {{
    {"ft-slug-s", "ft", "slug", "lb", 9.80665 / 0.3048, 3.986004418e14 / (0.3048 * 0.3048 * 0.3048),
     6378137.0 / 0.3048},
    {"SI", "m", "kg", "N", 9.80665, 3.986004418e14, 6378137.0},
}};
}  // namespace

const UnitSystem* FindUnitSystem(std::string_view name) {
  for (const auto& s : kSystems)
    if (s.name == name) return &s;
  return nullptr;
}

std::string KnownUnitSystems() {
  std::string s;
  for (const auto& u : kSystems) s += (s.empty() ? "" : ", ") + u.name;
  return s;
}

}  // namespace scole
