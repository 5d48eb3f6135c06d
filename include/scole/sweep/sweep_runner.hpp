#pragma once
/// @file sweep_runner.hpp
/// Runs the cases of a sweep (in-process, on a pool of threads) and writes the table
/// DIR/sweep.csv (docs/results.md). A failing case is recorded and the sweep goes on.
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "scole/sim/run_case.hpp"
#include "scole/sweep/sweep_spec.hpp"

namespace scole::sweep {

/// What the table says about one case.
struct CaseResult {
  int id = 0;
  sim::RunStatus status = sim::RunStatus::kOk;
  std::vector<std::string> values;  ///< the report keys' values (text), empty when absent
  std::string message;              ///< the error, if any
  std::string warnings;             ///< summary.json `warnings`, joined by "; " (ok cases)
  double wall_time = 0;             ///< [s]; 0 when resumed
  bool resumed = false;             ///< finished before (--resume), not run again
};

/// Where a process's worker threads take their next case (by position in the sweep): the
/// dynamic schedule of an MPI sweep (communicator.hpp). Next() is thread-safe and may block;
/// Serve() runs on the process's main thread while the workers run (only it talks to the other
/// ranks) and returns once `workers_done()` is true.
class CaseSource {
 public:
  virtual ~CaseSource() = default;
  virtual int Next() = 0;  ///< the next case's position, or -1: none left for this process
  virtual void Serve(const std::function<bool()>& workers_done) = 0;
};

struct SweepOptions {
  std::string out_dir;   ///< DIR: DIR/case-NNNN/, DIR/sweep.csv
  int jobs = 1;          ///< worker threads
  bool hdf5 = false;     ///< each case also writes results.h5
  bool resume = false;   ///< skip cases whose summary.json exists and whose config.yaml matches
  int rank = 0;          ///< without a source, this process's share: the cases DealCases gives it
  int ranks = 1;
  /// Null: the static share above, the main thread one of the `jobs` workers. Otherwise cases
  /// come from the source, on `jobs` worker threads, while the main thread serves it.
  CaseSource* source = nullptr;
  const std::atomic<int>* stop = nullptr;  ///< non-zero: finish no further case
  /// Called (under a lock) after each case of this process: cases done, cases of this process.
  std::function<void(int done, int total)> on_case_done;
  /// What the cases build from their models, shared by all of this process's workers. Null:
  /// the sweep makes one of its own for the process (sim/build_cache.hpp).
  sim::BuildCache* cache = nullptr;
};

/// The rank of each case (by position in the sweep): round-robin over a fixed shuffle, so
/// every rank gets cases/ranks (+-1) and the grid's structure does not decide who runs what.
std::vector<int> DealCases(int cases, int ranks);

/// Runs this process's cases; returns their results in case order (static or dynamic). Cases interrupted by a stop
/// are left out. Rank 0 first removes an earlier DIR/sweep.csv.
std::vector<CaseResult> RunSweepCases(const SweepSpec& spec, const SweepOptions& options);

/// sweep.csv: a header, then one row per result in the given order.
std::string SweepTable(const SweepSpec& spec, const std::vector<CaseResult>& results);

/// The report keys that no successful case's summary.json has (a misspelt key, most likely).
std::vector<std::string> MissingReportKeys(const SweepSpec& spec, const std::vector<CaseResult>& results);

/// Results as one line of text each, to send between MPI ranks; Decode(Encode(r)) == r.
std::string EncodeResults(const std::vector<CaseResult>& results);
std::vector<CaseResult> DecodeResults(const std::string& text);

}  // namespace scole::sweep
