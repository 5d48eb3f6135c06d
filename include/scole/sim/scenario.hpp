#pragma once
/// @file scenario.hpp
/// A scenario: which model, which environment, which analyses (docs/config.md). Loaded
/// strictly from YAML; every module's options are plain structs with defaults.
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "scole/core/enum_names.hpp"
#include "scole/core/name_value.hpp"
#include "scole/core/types.hpp"
#include "scole/integrate/cvode_integrator.hpp"
#include "scole/io/config_override.hpp"
#include "scole/maneuver/actuation.hpp"
#include "scole/maneuver/maneuver_config.hpp"
#include "scole/model/load_station_config.hpp"
#include "scole/model/model_spec.hpp"
#include "scole/model/statics.hpp"
#include "scole/sim/build_cache.hpp"
#include "scole/sim/pictures.hpp"

namespace scole::sim {

/// Where the spacecraft is: free space, a point-mass Earth's orbit (Eq. 11), or hanging in
/// the laboratory under gravity (Sec. VIII).
enum class EnvironmentType { kSpace, kOrbit, kLaboratory };
/// The names of EnvironmentType in config files.
constexpr std::array<EnumName<EnvironmentType>, 3> EnumNameTable(EnvironmentType) {
  using E = EnvironmentType;
  return {{{E::kSpace, "space"}, {E::kOrbit, "orbit"}, {E::kLaboratory, "laboratory"}}};
}
const char* ToString(EnvironmentType t);  ///< NameOf(t)

/// The initial attitude of an orbit (EnvironmentConfig::attitude).
enum class OrbitAttitude { kLvlh, kInertial };
/// The names of OrbitAttitude in config files.
constexpr std::array<EnumName<OrbitAttitude>, 2> EnumNameTable(OrbitAttitude) {
  return {{{OrbitAttitude::kLvlh, "lvlh"}, {OrbitAttitude::kInertial, "inertial"}}};
}

/// The `environment` section.
struct EnvironmentConfig {
  EnvironmentType type = EnvironmentType::kSpace;
  /// |g| in the model's units: read as NaN for `standard` (the default) and resolved by
  /// LoadScenario to the unit system's standard gravity (laboratory), 0 elsewhere.
  double gravity = std::nan("");
  // Orbit (Eq. 11: point-mass Earth, GM of the model's unit system): perigee altitude above the
  // equatorial radius [length], eccentricity, and the initial attitude: lvlh (body axes on
  // the local vertical/local horizontal frame and turning with it, x0 along the velocity,
  // z0 toward the Earth's centre), or inertial (not turning).
  double altitude = 0;
  double eccentricity = 0;
  OrbitAttitude attitude = OrbitAttitude::kLvlh;

  /// The keys: type; gravity (laboratory); altitude, eccentricity, attitude (orbit).
  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit(Key("type", &type, {.required = true}));
    const bool lab = type == EnvironmentType::kLaboratory, orbit = type == EnvironmentType::kOrbit;
    a.Visit(Key("gravity", &gravity, {.form = Form::kPositiveOrStandard}), lab,
            Misplaced{!lab, "gravity is only used in the laboratory environment", "remove the key"});
    const Misplaced not_orbit{!orbit, "only used in the orbit environment", "remove the key, or type: orbit"};
    a.Visit(Key("altitude", &altitude, {.form = Form::kPositive, .required = true}), orbit, not_orbit);
    a.Visit(Key("eccentricity", &eccentricity, {.form = Form::kNonNegative}), orbit, not_orbit);
    a.Visit(Key("attitude", &attitude), orbit, not_orbit);
  }
  /// Throws InputError (relative key) for an open orbit.
  void Validate() const;
};

/// The `modes` section: how many natural modes, and (laboratory) which linearisation terms.
struct ModesConfig {
  int count = 20;                   ///< modes to compute, rigid ones included
  model::LinearizationTerms terms;  ///< laboratory: preload, rigid_gravity, rotation_coupling

  /// The keys: count, then (laboratory) the terms' keys (preload, rigid_gravity,
  /// rotation_coupling): elsewhere there is no hanging state to linearise about.
  template <typename Archive>
  void Serialize(Archive& a, bool laboratory = true) {
    a.Visit(SCOLE_NVP(count));
    terms.Serialize(a, laboratory,
                    Misplaced{true,
                              "a term of the stiffness about the hanging state, only in the laboratory environment",
                              "remove the key, or environment.type: laboratory"});
  }
  /// Throws InputError (relative key) for a count outside 1..500.
  void Validate() const;
};

/// Time integration of the equations of motion (free space; orbit and laboratory: nonlinear).
struct SimulationConfig {
  enum class Equations { kNonlinear, kFirstOrder, kQuasiModal } equations = Equations::kQuasiModal;
  int modes = 20;            ///< quasi-modal: pre-maneuver modes (rigid included);
                             ///< nonlinear: clamped appendage modes as admissible functions (0: all)
  /// The maneuver's inertial loads stiffen the appendage (the geometric stiffness of the member
  /// forces they produce, docs/theory.md Secs. 7a, 8) in every set of equations; conventional
  /// (false) leaves it out, for comparison: it diverges for spin rates past the first frequency.
  bool consistent_stiffening = true;
  double duration = 0;       ///< [s]; 0: maneuver end + 2 s
  double output_step = 0.01; ///< [s]
  double damping_ratio = 0;  ///< modal damping of the appendage (nonlinear)
  int cable_modes = 8;       ///< laboratory, nonlinear: Craig-Bampton cable modes (0: every FE DOF)
  /// The `solver` subsection (method, rtol, atol, max_order); max_order `auto` (kAuto) is
  /// resolved by ResolvedMaxOrder when the run is planned.
  integrate::CvodeOptions solver{.max_order = kAuto};
  // Initial state (nonlinear; orbit and laboratory first_order): body angular velocity
  // [rad/s] and a deformation in the lowest clamped appendage mode (amplitude of the
  // mass-normalised mode). Free-space first_order and quasi_modal start at rest on the reference.
  Vec3 initial_angular_velocity = Vec3::Zero();
  double initial_mode_amplitude = 0;
  /// Times at which to export M, G, K_S, K_NS and F* of Eq. 50 (full order) as Matrix Market.
  std::vector<double> export_times;
  /// Times at which to solve the frozen eigenvalue problem of the integrated first-order
  /// equations (Tables 5-6), and how many modes to report (lowest first, rigid ones included).
  std::vector<double> eigen_times;
  int eigen_count = 12;

  /// The stiffening as written (`stiffening:`).
  enum class Stiffening { kConventional, kConsistent };

  /// The keys, in the order printed. A key the chosen equations and environment do not use
  /// is an error when given (docs/config.md, "Which keys each run uses"): `cable_modes`
  /// outside the laboratory; `damping_ratio` in the first-order equations of orbit and
  /// laboratory (linearised from the undamped nonlinear ones); `initial` in the free-space
  /// first-order and quasi-modal equations (they start at rest on the reference);
  /// `eigen_count` without `eigenvalues_at`.
  template <typename Archive>
  void Serialize(Archive& a, EnvironmentType environment) {
    const bool laboratory = environment == EnvironmentType::kLaboratory;
    const bool space = environment == EnvironmentType::kSpace;
    a.Visit(SCOLE_NVP(equations));
    const bool nonlinear = equations == Equations::kNonlinear;
    a.Visit(SCOLE_NVP(modes));
    a.Visit(SCOLE_NVP(cable_modes), laboratory,
            Misplaced{!laboratory, "only used in the laboratory environment", "remove the key"});
    Stiffening stiffening = consistent_stiffening ? Stiffening::kConsistent : Stiffening::kConventional;
    a.Visit(SCOLE_NVP(stiffening));
    consistent_stiffening = stiffening == Stiffening::kConsistent;
    a.Visit(Key("duration", &duration, {.form = Form::kPositive, .omit_zero = true}));
    if (duration == 0) a.Comment("duration: the maneuver's end + 2 s (the default)");
    a.Visit(Key("output_step", &output_step, {.form = Form::kPositive}));
    const bool tabulated = !space && !nonlinear;  // orbit, laboratory: linearised from the nonlinear equations
    a.Visit(Key("damping_ratio", &damping_ratio, {.form = Form::kNonNegative}), !tabulated,
            Misplaced{true,
                      "the first-order equations of orbit and laboratory are linearised from the undamped "
                      "nonlinear ones (no damping)",
                      "remove the key, or equations: nonlinear"});
    a.Visit(SCOLE_NVP(solver));
    if (solver.max_order == kAuto)
      a.Comment("solver.max_order auto: " + std::to_string(ResolvedMaxOrder(equations, environment, solver.method)) +
                " for these equations and method (0: CVODE's default)");
    const bool at_rest = space && !nonlinear;  // Eq. 50 / 67 from x = 0 on the reference
    if (Archive::reading() || !at_rest)
      a.Section("initial", [&](auto& s) {
        const Misplaced misplaced{true,
                                  "the free-space first-order and quasi-modal equations start at rest on the "
                                  "reference (x = 0)",
                                  "remove the key, or equations: nonlinear, or an orbit or laboratory"};
        s.Visit(Key("angular_velocity", &initial_angular_velocity), !at_rest, misplaced);
        s.Visit(Key("mode_amplitude", &initial_mode_amplitude), !at_rest, misplaced);
      });
    a.Visit(Key("export_matrices_at", &export_times, {.form = Form::kNonNegative, .omit_zero = true}));
    a.Visit(Key("eigenvalues_at", &eigen_times, {.form = Form::kNonNegative, .omit_zero = true}));
    a.Visit(SCOLE_NVP(eigen_count), !eigen_times.empty(),
            Misplaced{true, "the number of modes of eigenvalues_at, which is not given",
                      "remove the key, or add eigenvalues_at"});
  }
  /// Throws InputError (relative key) for counts and lists out of range, and for two export
  /// times whose files would have the same names (ExportTag).
  void Validate() const;
  /// The file-name prefix of the matrices exported at `t` [s]: "matrices-t<t, %.4f>-".
  static std::string ExportTag(double t);

  /// The order limit that `solver.max_order: auto` means (docs/performance.md, "Solver
  /// defaults"; measured on the bundled configs): 2 for BDF on the first-order equations in
  /// free space (full FE order) and the laboratory (the cable's static shapes), whose
  /// undamped stiff modes make BDF of order > 2 unstable (theory.md Sec. 8); 0 (CVODE's
  /// default) for everything else.
  static int ResolvedMaxOrder(Equations equations, EnvironmentType environment, integrate::Method method);
};

/// The names of SimulationConfig::Equations in config files.
constexpr std::array<EnumName<SimulationConfig::Equations>, 3> EnumNameTable(SimulationConfig::Equations) {
  using E = SimulationConfig::Equations;
  return {{{E::kNonlinear, "nonlinear"}, {E::kFirstOrder, "first_order"}, {E::kQuasiModal, "quasi_modal"}}};
}
/// The names of SimulationConfig::Stiffening in config files.
constexpr std::array<EnumName<SimulationConfig::Stiffening>, 2> EnumNameTable(SimulationConfig::Stiffening) {
  using S = SimulationConfig::Stiffening;
  return {{{S::kConventional, "conventional"}, {S::kConsistent, "consistent"}}};
}
const char* ToString(SimulationConfig::Equations e);  ///< NameOf(e)

/// The maneuver (zero-order motion, Sec. VI/VIII): maneuver/maneuver_config.hpp.
using maneuver::ManeuverConfig;

/// The actuation schemes to compare on the same maneuver (maneuver/actuation.hpp); each is
/// one integration of the perturbation equations. Empty: one "shuttle" scheme.
struct ActuationConfig {
  std::vector<maneuver::SchemeSpec> schemes;
};

/// One sensor of `output.sensors` (docs/config.md): a model point or a station along a
/// member, what it measures and in which axes (the columns: docs/results.md, "Sensors").
struct SensorConfig {
  /// What a sensor may measure and the axes it may report in (the lists' allowed words).
  static constexpr const char* kMeasures[3] = {"displacement", "velocity", "acceleration"};
  static constexpr const char* kFrames[2] = {"body", "inertial"};
  std::string name;
  std::optional<std::string> point;   ///< a model point: a mesh node, or attached to the reference body
  std::optional<std::string> member;  ///< or a member (not the suspension's), with `at`
  std::optional<double> at;           ///< fraction of the member's length from its `from` end, 0..1
  std::vector<std::string> measure{"displacement", "velocity", "acceleration"};
  std::vector<std::string> frame{"body"};
  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit(Key("name", &name, {.required = true}));
    a.Visit(Key("point", &point));
    a.Visit(Key("member", &member));
    a.Visit(Key("at", &at), member.has_value(),
            Misplaced{true, "'at' is the station along a member", "member: NAME with at, or point: NAME alone"});
    a.Visit(SCOLE_NVP(measure));
    a.Visit(SCOLE_NVP(frame));
  }
  /// Throws InputError (relative key): point and member both or neither, `at` missing or
  /// outside [0, 1], an empty, repeated or unknown measure or frame.
  void Validate() const;
  bool Measures(const std::string& what) const;  ///< `what` is in `measure`
  bool In(const std::string& frame_name) const;  ///< `frame_name` is in `frame`
};

/// One line of sight of `output.pointing` (docs/config.md): a direction fixed in the structure
/// at a model point; its error against the planned attitude is reported.
struct PointingConfig {
  std::string name;
  std::string point;              ///< a model point, as SensorConfig::point
  Vec3 direction = Vec3::UnitZ(); ///< body frame (undeformed), stored unit
  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit(Key("name", &name, {.required = true}));
    a.Visit(Key("point", &point, {.required = true}));
    a.Visit(Key("direction", &direction, {.form = Form::kAxis, .required = true}));
  }
};

/// Values the paper prints, to show beside the results (data/reference/*.yaml).
struct PaperReference {
  std::string source;
  std::optional<double> total_mass;
  std::optional<Vec3> center_of_mass, sagged_center_of_mass;
  std::optional<Mat3> inertia_about_joint;
  std::vector<double> frequencies_laboratory, frequencies_space;
};

struct Scenario {
  std::string file;        ///< the scenario file
  std::string model_file;  ///< resolved path of the model
  model::ModelSpec model;
  /// The model file's path and text when loaded through a BuildCache (what the structures
  /// built from the model are keyed on: with model_overrides, the resolved text); empty otherwise.
  std::string model_key;
  /// The overrides of model keys (`--set model.sections.mast.EI=1700`, a sweep over a model
  /// key), with the `model.` removed: applied to the model file's tree before it is read.
  std::vector<io::ConfigOverride> model_overrides;
  /// With model_overrides: the resolved model (io::ResolvedModelText), which a run with an
  /// output directory keeps as DIR/model.yaml and PrintScenario names; else empty.
  std::string resolved_model;
  EnvironmentConfig environment;
  ModesConfig modes;
  std::optional<PaperReference> reference;
  std::string reference_file;  ///< resolved path of the reference values, if any
  std::optional<SimulationConfig> simulation;  ///< present: a simulation run, else the modal job
  ManeuverConfig maneuver;
  ActuationConfig actuation;
  std::optional<PicturesConfig> pictures;  ///< the `output:` section, if any (pictures.hpp, docs/config.md)
  /// What the reader suspects without it being an error (a maneuver table that ends before
  /// simulation.duration with `after` not said), "file:line: key: what"; the run adds them to
  /// its own (summary.json `warnings`, docs/results.md). Not printed by PrintScenario.
  std::vector<std::string> warnings;
  std::vector<SensorConfig> sensors;       ///< output.sensors (checked against the model)
  std::vector<PointingConfig> pointing;    ///< output.pointing (checked against the model)
  std::vector<model::LoadStationConfig> loads;  ///< output.loads: member-load stations (checked against the model)
};

/// Loads a scenario and the files it names, with `overrides` applied to the scenario's YAML
/// tree before the strict parse (--set, sweep cases). With a cache, the model file is parsed
/// once per text (build_cache.hpp). Throws InputError.
Scenario LoadScenario(const std::string& path, const std::vector<io::ConfigOverride>& overrides = {},
                      BuildCache* cache = nullptr);

/// The scenario fully resolved (every default filled in) as a YAML scenario file that reads
/// back to the same Scenario (--print-config, a sweep case's config.yaml). Paths are absolute,
/// except with model overrides: then `model: model.yaml`, the resolved model beside the
/// printed file (RunCase writes it), with the overrides listed in a comment.
std::string PrintScenario(const Scenario& scenario);

}  // namespace scole::sim
