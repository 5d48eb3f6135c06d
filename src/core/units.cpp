#include "scole/core/units.hpp"

#include <array>

namespace scole {
namespace {
// g0 = 9.80665 m/s^2 exactly = 32.17404856 ft/s^2; GM = 3.986004418e14 m^3/s^2 (WGS-84),
// converted with 1 ft = 0.3048 m exactly. 1 slug = 1 lb s^2/ft with 1 lb = 0.45359237 kg x g0,
// both exact by definition: 0.45359237 x 9.80665 / 0.3048 = 14.593902937206... kg.
constexpr double kFoot = 0.3048;
constexpr double kSlug = 0.45359237 * 9.80665 / kFoot;
const std::array<UnitSystem, 2> kSystems = {{
    {"ft-slug-s", "ft", "slug", "lb", 9.80665 / kFoot, 3.986004418e14 / (kFoot * kFoot * kFoot),
     6378137.0 / kFoot, kFoot, kSlug},
    {"SI", "m", "kg", "N", 9.80665, 3.986004418e14, 6378137.0, 1.0, 1.0},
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
