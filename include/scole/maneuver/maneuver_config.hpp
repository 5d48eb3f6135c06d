#pragma once
/// @file maneuver_config.hpp
/// The maneuver's options (a scenario's `maneuver` section, docs/config.md): the zero-order
/// motion of Sec. VI/VIII, a rest-to-rest rotation about a body axis through a point or a
/// rest-to-rest translation along a body axis (Eq. 61), with the profile that drives it
/// (profile.hpp). Checks that need the model or the rest of the scenario (the point exists,
/// the laboratory turns about its joint) are the scenario reader's.
#include <array>
#include <string>
#include <vector>

#include "scole/core/enum_names.hpp"
#include "scole/core/name_value.hpp"
#include "scole/core/types.hpp"

namespace scole::maneuver {

/// What moves: a rotation (axis = rotation axis, angle in rad) or a translation (axis =
/// direction, "angle" = distance [length], "moment" = force [force]).
enum class Motion { kRotation, kTranslation };
/// The names of Motion in config files.
constexpr std::array<EnumName<Motion>, 2> EnumNameTable(Motion) {
  return {{{Motion::kRotation, "rotation"}, {Motion::kTranslation, "translation"}}};
}

struct ManeuverConfig {
  /// The profile: none (no maneuver), BangBang, Cycloid or TableProfile (profile.hpp).
  enum class Type { kNone, kBangBang, kCycloid, kTable } type = Type::kNone;
  bool translation = false;   ///< motion: translation (axis = direction, angle = distance)
  Vec3 axis = Vec3::UnitX();  ///< body axis (unit)
  double angle = 0;           ///< [rad]; translation: distance [length]
  double max_moment = 0;      ///< bang-bang [force length]; translation: max force [force]
  double actuator_rate = 10;  ///< lambda of dM/dt = lambda (M_cmd - M) [1/s]; 0: ideal
  double sample_period = 0;   ///< bang-bang discrete-time switching period [s]; 0: continuous
  double duration = 0;        ///< cycloid [s]
  std::vector<double> table_time, table_angle;  ///< table: knots [s], angles [rad]
  std::string about = "center_of_mass";  ///< rotation point: center_of_mass or a point name

  /// One row of a table profile as written: [time s, angle deg].
  struct TableRow {
    double time = 0;   ///< [s]
    double angle = 0;  ///< [rad]
    template <typename Archive>
    void Serialize(Archive& a) {
      a.Visit(Key("time", &time, {.form = Form::kNonNegative}));
      a.Visit(Key("angle_deg", &angle, {.form = Form::kDegrees}));
    }
  };

  /// The keys: type; motion; axis; distance, table or angle_deg; max_force or max_moment,
  /// actuator_rate, sample_period (bang-bang); duration (cycloid); about. With type none
  /// every other key but sample_period is ignored.
  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit(Key("type", &type, {.required = true}));
    Motion motion = translation ? Motion::kTranslation : Motion::kRotation;
    a.Visit(Key("motion", &motion, {.omit_zero = true}));
    translation = motion == Motion::kTranslation;
    const bool moving = type != Type::kNone, rotating = moving && !translation;
    const bool bang = type == Type::kBangBang;
    a.Visit(Key("axis", &axis, {.form = Form::kAxis, .required = true}), moving);
    a.Visit(Key("distance", &angle, {.required = true}), moving && translation && type != Type::kTable,
            Misplaced{rotating, "only for motion: translation", "angle_deg, max_moment"});
    std::vector<TableRow> rows = Rows();
    a.Visit(Key("table", &rows, {.form = Form::kRow, .required = true}), rotating && type == Type::kTable);
    SetRows(rows);
    a.Visit(Key("angle_deg", &angle, {.form = Form::kDegrees, .required = true}), rotating && type != Type::kTable,
            Misplaced{moving && translation, "a translation has distance and max_force", "distance, max_force"});
    a.Visit(Key("max_force", &max_moment, {.form = Form::kPositive, .required = true}), moving && translation && bang,
            Misplaced{rotating, "only for motion: translation", "angle_deg, max_moment"});
    a.Visit(Key("max_moment", &max_moment, {.form = Form::kPositive, .required = true}), rotating && bang,
            Misplaced{moving && translation, "a translation has distance and max_force", "distance, max_force"});
    a.Visit(Key("actuator_rate", &actuator_rate, {.form = Form::kNonNegative}), moving && bang);
    a.Visit(Key("sample_period", &sample_period, {.form = Form::kPositive, .omit_zero = true}), moving && bang,
            Misplaced{!bang, "discrete-time switching is a bang-bang option", "type: bang_bang"});
    a.Visit(Key("duration", &duration, {.form = Form::kPositive, .required = true}), moving && type == Type::kCycloid);
    // A translation accepts (and the reader checks) `about` but does not use it: not written.
    a.Visit(Key("about", &about), rotating || (moving && a.reading()));
  }

  /// Throws InputError with a key relative to the section: a translation with a table, a
  /// zero angle or distance, a table of fewer than two rows or with times not increasing.
  void Validate() const;

 private:
  std::vector<TableRow> Rows() const;
  /// Sets the table from rows and, for a table profile, the angle it turns through.
  void SetRows(const std::vector<TableRow>& rows);
};

/// The names of ManeuverConfig::Type in config files.
constexpr std::array<EnumName<ManeuverConfig::Type>, 4> EnumNameTable(ManeuverConfig::Type) {
  using T = ManeuverConfig::Type;
  return {{{T::kNone, "none"}, {T::kBangBang, "bang_bang"}, {T::kCycloid, "cycloid"}, {T::kTable, "table"}}};
}

}  // namespace scole::maneuver
