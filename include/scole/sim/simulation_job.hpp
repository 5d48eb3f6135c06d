#pragma once
/// @file simulation_job.hpp
/// The time-integration job of a scenario (free space): the maneuver planned as a rigid-body
/// rotation, then the nonlinear equations (Eq. 18), the first-order equations (Eq. 50) or their
/// quasi-modal form (Eq. 67) integrated with CVODE; time histories and a summary.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "scole/core/table.hpp"
#include "scole/io/json.hpp"
#include "scole/sim/scenario.hpp"

namespace scole::sim {

struct SimulationJobResult {
  io::Json summary;          ///< summary.json (docs/results.md)
  /// history (first), eigen-history, force-distribution: written as <name>.csv and into
  /// results.h5 (docs/results.md).
  std::vector<Table> tables;
  std::string report;        ///< the console report
  /// The run's other files, name -> content: matrices-t<time>-<name>.mtx (Matrix Market),
  /// the pictures (PNG bytes, ParaView XML).
  std::vector<std::pair<std::string, std::string>> files;
  /// What the run decided that the scenario did not say (a mode count raised to keep a
  /// cluster of equal frequencies whole); also in summary.json `notes`.
  std::vector<std::string> notes;
  /// What the run could not do or suspects in the scenario without failing (a picture that
  /// could not be drawn, a run shorter than its maneuver); also in summary.json `warnings`,
  /// printed as "scole-sim: warning: ..." (docs/results.md, "warnings").
  std::vector<std::string> warnings;
};

/// Called at every output time with the simulated time and the run's end time [s] (for a
/// progress bar); must be cheap. May be empty.
using ProgressFn = std::function<void(double t, double t_end)>;

/// Throws InputError or NumericalError (the CVODE flag and the last good time). With a cache
/// (build_cache.hpp), what is built from the model is shared with the process's other runs.
SimulationJobResult RunSimulationJob(const Scenario& scenario, const ProgressFn& progress = {},
                                     BuildCache* cache = nullptr);

}  // namespace scole::sim
