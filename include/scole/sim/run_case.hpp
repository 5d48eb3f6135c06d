#pragma once
/// @file run_case.hpp
/// One run of a scenario into an output directory, as the command line and each sweep case do
/// it: load (with overrides), run the modal or the simulation job, write the results whole or
/// not at all, and on failure DIR/error.json instead. Catches InputError and NumericalError and
/// turns them into a status; other exceptions (bugs) pass through.
#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include "scole/io/config_override.hpp"
#include "scole/io/json.hpp"
#include "scole/sim/simulation_job.hpp"

namespace scole::sim {

enum class RunStatus { kOk, kInputError, kNumericalFailure, kInterrupted };
/// "ok", "input_error", "numerical_failure", "interrupted" (sweep.csv, error.json).
const char* ToString(RunStatus s);
/// The exit code of the command line: 0, 1, 2; interrupted: 128 + the signal number.
int ExitCode(RunStatus s, int signal_number = 0);

/// Thrown from the progress hook when a stop was requested (SIGTERM, SIGINT).
class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

struct RunRequest {
  std::string config;                         ///< scenario file
  std::vector<io::ConfigOverride> overrides;  ///< --set, or a sweep case's parameters
  std::string out_dir;                        ///< empty: write nothing
  bool write_config = false;                  ///< also write DIR/config.yaml (sweep cases)
  bool hdf5 = false;                          ///< also write DIR/results.h5 (io::Hdf5ResultsImage)
  ProgressFn progress;                        ///< may be empty
  /// Non-zero (a signal number): stop at the next output time, write nothing. May be null.
  const std::atomic<int>* stop = nullptr;
  /// The process's BuildCache (sweeps: one per process, shared by its threads), or null.
  BuildCache* cache = nullptr;
  /// A failure leaves a finished result in DIR as it is, without error.json (sweep cases);
  /// otherwise error.json is committed with the earlier result's files kept beside it.
  bool failure_keeps_results = false;
  /// Stale staging directories beside DIR are removed by the caller (sweeps: once, with
  /// io::RemoveStaleStaging), not at every commit.
  bool stale_cleaned_by_caller = false;
};

struct RunOutcome {
  RunStatus status = RunStatus::kOk;
  std::string message;       ///< the error, one line (not ok)
  std::string report;        ///< the console tables (ok)
  io::Json summary;          ///< summary.json (ok)
  std::vector<std::string> notes;  ///< the job's notes (ok; also in summary.json), for stderr
  /// The job's warnings (ok; also in summary.json `warnings`), for stderr and sweep.csv.
  std::vector<std::string> warnings;
  /// The resolved scenario (PrintScenario) when it loads, else the YAML tree with the
  /// overrides applied; empty if even that could not be read.
  std::string config_text;
  double wall_time = 0;      ///< [s], the whole case
};

/// Runs the request. With out_dir: first checks that DIR can be committed (io::CheckOutputDir:
/// an InputError with key "-o", no error.json); on success DIR holds exactly summary.json and
/// modes.csv or history.csv, the job's other files and manifest.json; on failure
/// DIR/error.json (docs/results.md) and nothing else new; interrupted: nothing. DIR is
/// committed as a whole (io::AtomicOutputs: one staging directory exchanged with DIR).
RunOutcome RunCase(const RunRequest& request);

/// The digest of a run's resolved inputs (manifest.json `inputs`): SHA-256 over the resolved
/// scenario text (PrintScenario) and the content of every file the run reads: the scenario,
/// the model file (and with model overrides the resolved model), its URDF and visual meshes,
/// the reference file. `files` lists them ({"role", "path", "size", "sha256"}).
struct InputsDigest {
  std::string sha256;  ///< 64 hex digits; empty: the scenario does not load
  io::Json files;      ///< the list of input files
};
InputsDigest DigestInputs(const Scenario& scenario, const std::string& config_text);

/// DigestInputs of `config` with `overrides` as it loads now (sweep --resume); an empty
/// sha256 when it does not load. Never throws InputError.
InputsDigest CaseInputs(const std::string& config, const std::vector<io::ConfigOverride>& overrides,
                        BuildCache* cache = nullptr);

/// The resolved scenario text of `config` with `overrides`, or the merged YAML tree when it
/// does not load (what RunCase writes as config.yaml). Never throws InputError.
std::string CaseConfigText(const std::string& config, const std::vector<io::ConfigOverride>& overrides,
                           BuildCache* cache = nullptr);

}  // namespace scole::sim
