#pragma once
/// @file maneuver_config.hpp
/// The maneuver's options (a scenario's `maneuver` section, docs/config.md): the zero-order
/// motion of Sec. VI/VIII, a rotation about a body axis through a point (rest-to-rest, a
/// spin-up to a rate, a constant rate, a table) or a rest-to-rest translation along a body
/// axis (Eq. 61), with the profile that gives it (profile.hpp) and how it is driven (a
/// moment on a free body, or prescribed kinematically). Checks that need the model or the rest of the scenario (the point exists,
/// the laboratory turns about its joint) are the scenario reader's.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "scole/core/enum_names.hpp"
#include "scole/core/name_value.hpp"
#include "scole/core/types.hpp"
#include "scole/maneuver/profile.hpp"

namespace scole::maneuver {

/// What moves: a rotation (axis = rotation axis, angle in rad) or a translation (axis =
/// direction, "angle" = distance [length], "moment" = force [force]).
enum class Motion { kRotation, kTranslation };
/// The names of Motion in config files.
constexpr std::array<EnumName<Motion>, 2> EnumNameTable(Motion) {
  return {{{Motion::kRotation, "rotation"}, {Motion::kTranslation, "translation"}}};
}

/// How the reference body is made to follow the profile: by the zero-order moment (and force)
/// on a free body, or kinematically (its rotation, and the pivot's translation, given; the
/// drive's moment and force are reported).
enum class Drive { kMoment, kPrescribed };
/// The names of Drive in config files.
constexpr std::array<EnumName<Drive>, 2> EnumNameTable(Drive) {
  return {{{Drive::kMoment, "moment"}, {Drive::kPrescribed, "prescribed"}}};
}
/// The names of TableEnd (profile.hpp) in config files: what a table does after its last row.
constexpr std::array<EnumName<TableEnd>, 2> EnumNameTable(TableEnd) {
  return {{{TableEnd::kRest, "rest"}, {TableEnd::kContinue, "continue"}}};
}

struct ManeuverConfig {
  /// The profile: none (no maneuver), BangBang, Cycloid, TableProfile, SpinUp or ConstantRate
  /// (profile.hpp).
  enum class Type { kNone, kBangBang, kCycloid, kTable, kSpinUp, kConstantRate } type = Type::kNone;
  bool translation = false;   ///< motion: translation (axis = direction, angle = distance)
  Vec3 axis = Vec3::UnitX();  ///< body axis (unit)
  double angle = 0;           ///< [rad]; translation: distance [length]
  double max_moment = 0;      ///< bang-bang [force length]; translation: max force [force]
  double actuator_rate = 10;  ///< lambda of dM/dt = lambda (M_cmd - M) [1/s]; 0: ideal
  double sample_period = 0;   ///< bang-bang discrete-time switching period [s]; 0: continuous
  double duration = 0;        ///< cycloid [s]
  std::vector<double> table_time, table_angle;  ///< table: knots [s], angles [rad]
  TableEnd table_end = TableEnd::kRest;          ///< table: after the last row
  double ramp_time = 0;   ///< spin-up: T [s]
  double rate = 0;        ///< spin-up: Omega_s; constant rate: the rate [rad/s]
  std::string about = "center_of_mass";  ///< rotation point: center_of_mass or a point name
  /// How the motion is driven; unset: DefaultDrive().
  std::optional<Drive> drive;

  /// Whether the profile of these options ends at rest (bang-bang, cycloid, a table with
  /// after: rest) or keeps a rate (spin-up, constant rate, a table with after: continue).
  bool ends_at_rest() const {
    return !(type == Type::kSpinUp || type == Type::kConstantRate ||
             (type == Type::kTable && table_end == TableEnd::kContinue));
  }
  /// The drive by default: a moment for the motions that end at rest, prescribed for those that
  /// keep a rate (a motor holding a rate: a free body driven by the zero-order moment would
  /// follow it only to first order, its rigid perturbation drifting).
  Drive DefaultDrive() const { return ends_at_rest() ? Drive::kMoment : Drive::kPrescribed; }
  /// The drive given, or by default.
  Drive ResolvedDrive() const { return drive.value_or(DefaultDrive()); }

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

  /// The keys: type; motion; axis; distance, table (and after) or angle_deg; max_force or
  /// max_moment, actuator_rate, sample_period (bang-bang); duration (cycloid); ramp_time and
  /// final_rate (spin-up); rate (constant rate); about; drive. With type none every other key
  /// but sample_period is ignored.
  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit(Key("type", &type, {.required = true}));
    Motion motion = translation ? Motion::kTranslation : Motion::kRotation;
    a.Visit(Key("motion", &motion, {.omit_zero = true}));
    translation = motion == Motion::kTranslation;
    const bool moving = type != Type::kNone, rotating = moving && !translation;
    const bool bang = type == Type::kBangBang, spin = type == Type::kSpinUp, constant = type == Type::kConstantRate;
    const bool by_angle = type == Type::kBangBang || type == Type::kCycloid;  // rest-to-rest by an angle
    a.Visit(Key("axis", &axis, {.form = Form::kAxis, .required = true}), moving);
    a.Visit(Key("distance", &angle, {.required = true}), moving && translation && type != Type::kTable,
            Misplaced{rotating, "only for motion: translation", "angle_deg, max_moment"});
    std::vector<TableRow> rows = Rows();
    a.Visit(Key("table", &rows, {.form = Form::kRow, .required = true}), rotating && type == Type::kTable);
    a.Visit(Key("after", &table_end), moving && type == Type::kTable,  // written: a table that stops before the run warns without it
            Misplaced{moving, "only for type: table (what the table does after its last row)", "type: table"});
    SetRows(rows);
    a.Visit(Key("ramp_time", &ramp_time, {.form = Form::kPositive, .required = true}), moving && spin,
            Misplaced{moving, "only for type: spin_up", "type: spin_up"});
    a.Visit(Key("final_rate", &rate, {.required = true}), moving && spin,
            Misplaced{moving, "only for type: spin_up (constant_rate has rate)", "type: spin_up"});
    a.Visit(Key("rate", &rate, {.required = true}), moving && constant,
            Misplaced{moving, "only for type: constant_rate (spin_up has final_rate)", "type: constant_rate"});
    a.Visit(Key("angle_deg", &angle, {.form = Form::kDegrees, .required = true}), rotating && by_angle,
            Misplaced{moving, by_angle ? "a translation has distance and max_force" : "only for bang_bang and cycloid",
                      by_angle ? "distance, max_force" : "remove the key"});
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
    // Written only when it is not the default for the profile.
    Drive d = ResolvedDrive();
    a.Visit(Key("drive", &d), moving && (a.reading() || d != DefaultDrive()));
    if (a.reading() && moving) drive = d;
  }

  /// Throws InputError with a key relative to the section: a translation with a table, a spin-up
  /// or a constant rate, a zero angle, distance or rate, a table of fewer than two rows or with
  /// times not increasing.
  void Validate() const;

 private:
  std::vector<TableRow> Rows() const;
  /// Sets the table from rows and, for a table profile, the angle it turns through.
  void SetRows(const std::vector<TableRow>& rows);
};

/// The names of ManeuverConfig::Type in config files.
constexpr std::array<EnumName<ManeuverConfig::Type>, 6> EnumNameTable(ManeuverConfig::Type) {
  using T = ManeuverConfig::Type;
  return {{{T::kNone, "none"},
           {T::kBangBang, "bang_bang"},
           {T::kCycloid, "cycloid"},
           {T::kTable, "table"},
           {T::kSpinUp, "spin_up"},
           {T::kConstantRate, "constant_rate"}}};
}

}  // namespace scole::maneuver
