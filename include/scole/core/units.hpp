#pragma once
/// @file units.hpp
/// Declared unit systems. A model names one; every constant (g, GM of the Earth) follows it.
#include <string>
#include <string_view>

namespace scole {

/// A consistent unit system (length-mass-time; force is derived).
struct UnitSystem {
  std::string name;          ///< "ft-slug-s" or "SI"
  std::string length;        ///< "ft" or "m"
  std::string mass;          ///< "slug" or "kg"
  std::string force;         ///< "lb" or "N"
  double standard_gravity;   ///< g0: 32.174049 ft/s^2 or 9.80665 m/s^2
  double earth_gm;           ///< GM of the Earth: 1.40764438e16 ft^3/s^2 or 3.986004418e14 m^3/s^2
  double earth_radius;       ///< equatorial radius: 20925646.3 ft or 6378137 m
  double length_in_m;        ///< one length unit in metres: 0.3048 (exact) or 1
  double mass_in_kg;         ///< one mass unit in kilograms: 14.5939029372 or 1
};

/// The unit system called `name` ("ft-slug-s" or "SI"); nullptr if unknown.
const UnitSystem* FindUnitSystem(std::string_view name);

/// The names FindUnitSystem accepts, for error messages.
std::string KnownUnitSystems();

}  // namespace scole
