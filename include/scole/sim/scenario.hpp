#pragma once
/// @file scenario.hpp
/// A scenario: which model, which environment, which analyses (docs/config.md). Loaded
/// strictly from YAML; every module's options are plain structs with defaults.
#include <optional>
#include <string>
#include <vector>

#include "scole/core/types.hpp"
#include "scole/model/model_spec.hpp"

namespace scole::sim {

enum class EnvironmentType { kSpace, kOrbit, kLaboratory };
const char* ToString(EnvironmentType t);

struct EnvironmentConfig {
  EnvironmentType type = EnvironmentType::kSpace;
  /// |g| in the model's units; NaN until resolved (then the unit system's standard gravity).
  double gravity = 0;
};

struct ModesConfig {
  int count = 20;               ///< modes to compute, rigid ones included
  bool preload = true;          ///< laboratory: member preload geometric stiffness
  bool rigid_gravity = true;    ///< laboratory: gravity stiffness of the rigid rotations
  bool rotation_coupling = true;  ///< laboratory: gravity vector turning in the body frame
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
  EnvironmentConfig environment;
  ModesConfig modes;
  std::optional<PaperReference> reference;
};

/// Loads a scenario and the files it names. Throws InputError.
Scenario LoadScenario(const std::string& path);

}  // namespace scole::sim
