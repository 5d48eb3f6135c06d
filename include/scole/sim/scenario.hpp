#pragma once
/// @file scenario.hpp
/// A scenario: which model, which environment, which analyses (docs/config.md). Loaded
/// strictly from YAML; every module's options are plain structs with defaults.
#include <optional>
#include <string>
#include <vector>

#include "scole/core/types.hpp"
#include "scole/io/config_override.hpp"
#include "scole/maneuver/actuation.hpp"
#include "scole/model/model_spec.hpp"
#include "scole/sim/build_cache.hpp"
#include "scole/sim/pictures.hpp"

namespace scole::sim {

enum class EnvironmentType { kSpace, kOrbit, kLaboratory };
const char* ToString(EnvironmentType t);

struct EnvironmentConfig {
  EnvironmentType type = EnvironmentType::kSpace;
  /// |g| in the model's units; NaN until resolved (then the unit system's standard gravity).
  double gravity = 0;
  // Orbit (Eq. 11: point-mass Earth, GM of the model's unit system): perigee altitude above the
  // equatorial radius [length], eccentricity, and the initial attitude: "lvlh" (body axes on
  // the local vertical/local horizontal frame and turning with it, x0 along the velocity,
  // z0 toward the Earth's centre), or "inertial" (not turning).
  double altitude = 0;
  double eccentricity = 0;
  std::string attitude = "lvlh";
};

struct ModesConfig {
  int count = 20;               ///< modes to compute, rigid ones included
  bool preload = true;          ///< laboratory: member preload geometric stiffness
  bool rigid_gravity = true;    ///< laboratory: gravity stiffness of the rigid rotations
  bool rotation_coupling = true;  ///< laboratory: gravity vector turning in the body frame
};

/// The maneuver (zero-order motion, Sec. VI/VIII): a rest-to-rest rotation about a body axis
/// through a point, or a rest-to-rest translation along a body axis (Eq. 61).
struct ManeuverConfig {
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
};

/// Time integration of the equations of motion (free space; orbit and laboratory: nonlinear).
struct SimulationConfig {
  enum class Equations { kNonlinear, kFirstOrder, kQuasiModal } equations = Equations::kQuasiModal;
  int modes = 20;            ///< quasi-modal: pre-maneuver modes (rigid included);
                             ///< nonlinear: clamped appendage modes as admissible functions (0: all)
  bool consistent_stiffening = false;
  double duration = 0;       ///< [s]; 0: maneuver end + 2 s
  double output_step = 0.01; ///< [s]
  double damping_ratio = 0;  ///< modal damping of the appendage (nonlinear)
  int cable_modes = 8;       ///< laboratory, nonlinear: Craig-Bampton cable modes (0: every FE DOF)
  std::string method = "bdf";
  double rtol = 1e-8, atol = 1e-10;
  int max_order = 0;
  // Initial state (nonlinear): body angular velocity [rad/s] and a deformation in the lowest
  // clamped appendage mode (amplitude of the mass-normalised mode).
  Vec3 initial_angular_velocity = Vec3::Zero();
  double initial_mode_amplitude = 0;
  /// Times at which to export M, G, K_S, K_NS and F* of Eq. 50 (full order) as Matrix Market.
  std::vector<double> export_times;
  /// Times at which to solve the frozen eigenvalue problem of the integrated first-order
  /// equations (Tables 5-6), and how many modes to report (lowest first, rigid ones included).
  std::vector<double> eigen_times;
  int eigen_count = 12;
};

const char* ToString(SimulationConfig::Equations e);

/// The actuation schemes to compare on the same maneuver (maneuver/actuation.hpp); each is
/// one integration of the perturbation equations. Empty: one "shuttle" scheme.
struct ActuationConfig {
  std::vector<maneuver::SchemeSpec> schemes;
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
  /// built from the model are keyed on); empty otherwise.
  std::string model_key;
  EnvironmentConfig environment;
  ModesConfig modes;
  std::optional<PaperReference> reference;
  std::string reference_file;  ///< resolved path of the reference values, if any
  std::optional<SimulationConfig> simulation;  ///< present: a simulation run, else the modal job
  ManeuverConfig maneuver;
  ActuationConfig actuation;
  std::optional<PicturesConfig> pictures;  ///< the `output:` section, if any (pictures.hpp, docs/config.md)
};

/// Loads a scenario and the files it names, with `overrides` applied to the scenario's YAML
/// tree before the strict parse (--set, sweep cases). With a cache, the model file is parsed
/// once per text (build_cache.hpp). Throws InputError.
Scenario LoadScenario(const std::string& path, const std::vector<io::ConfigOverride>& overrides = {},
                      BuildCache* cache = nullptr);

/// The scenario fully resolved (every default filled in) as a YAML scenario file that reads
/// back to the same Scenario (--print-config, a sweep case's config.yaml). Paths are absolute.
std::string PrintScenario(const Scenario& scenario);

}  // namespace scole::sim
