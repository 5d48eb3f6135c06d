#pragma once
/// @file modal_job.hpp
/// The structural job of a scenario: mass properties, the static equilibrium under gravity
/// (laboratory) and the natural modes, with the paper's values beside them.
#include <string>

#include "scole/io/json.hpp"
#include "scole/sim/scenario.hpp"

namespace scole::sim {

struct ModalJobResult {
  io::Json summary;       ///< summary.json (keys in docs/results.md)
  std::string modes_csv;  ///< modes.csv
  std::string report;     ///< the console tables
};

/// Runs the job. Throws InputError (model problems) or NumericalError.
ModalJobResult RunModalJob(const Scenario& scenario);

}  // namespace scole::sim
