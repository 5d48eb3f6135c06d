#pragma once
/// @file modal_job.hpp
/// The structural job of a scenario: mass properties, the static equilibrium under gravity
/// (laboratory) and the natural modes, with the paper's values beside them.
#include <string>
#include <utility>
#include <vector>

#include "scole/core/table.hpp"
#include "scole/io/json.hpp"
#include "scole/sim/scenario.hpp"

namespace scole::sim {

struct ModalJobResult {
  io::Json summary;       ///< summary.json (keys in docs/results.md)
  std::vector<Table> tables;  ///< "modes" (modes.csv, and in results.h5)
  std::string report;     ///< the console tables
  /// With an `output:` section: the mode-shape pictures (MakeModePictures), name -> PNG bytes.
  std::vector<std::pair<std::string, std::string>> files;
  /// What the run decided that the scenario did not say (a mode count raised to keep a
  /// cluster of equal frequencies whole); also in summary.json `notes`.
  std::vector<std::string> notes;
  /// What the run could not do or suspects in the scenario without failing (a picture that
  /// could not be drawn, a run shorter than its maneuver); also in summary.json `warnings`,
  /// printed as "scole-sim: warning: ..." (docs/results.md, "warnings").
  std::vector<std::string> warnings;
};

/// Runs the job. Throws InputError (model problems) or NumericalError.
ModalJobResult RunModalJob(const Scenario& scenario);

}  // namespace scole::sim
