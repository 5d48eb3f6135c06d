#pragma once
/// @file communicator.hpp
/// The processes a sweep runs on: one, or the ranks of an MPI job (`mpiexec -n N scole-sim
/// sweep ...`). MPI is used only when the program was built with it (configure-time option,
/// on when found) and was started by mpiexec; no MPI type appears here.
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "scole/sweep/sweep_runner.hpp"

namespace scole::sweep {

class Communicator {
 public:
  /// MPI's world when built with MPI and launched by mpiexec (MPI_Init here, MPI_Finalize in
  /// the destructor), otherwise a single process.
  static std::unique_ptr<Communicator> Create(int* argc, char*** argv);
  virtual ~Communicator() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  /// Every rank's text, in rank order, on rank 0; an empty list on the others.
  virtual std::vector<std::string> GatherToRoot(const std::string& mine) = 0;
  /// The smallest and the largest of the ranks' values, on every rank (did every rank load the
  /// sweep file; did any rank get a stop signal).
  virtual int Min(int mine) = 0;
  virtual int Max(int mine) = 0;
  /// The dynamic schedule of `cases` cases over the ranks (SweepOptions::source): rank 0's main
  /// thread hands out case positions on request, its own workers take them directly, the other
  /// ranks keep one case ahead of their workers. Every rank must call Serve (RunSweepCases
  /// does). Null for a single process (and if MPI cannot give threads + one MPI-calling main
  /// thread): then RunSweepCases deals the cases statically.
  virtual std::unique_ptr<CaseSource> Schedule(int cases, const std::atomic<int>* stop) = 0;
  /// Cases handed out so far by Schedule's source, on rank 0 (progress); -1 elsewhere.
  virtual int cases_started() const { return -1; }
  /// Ends every rank at once with `code` (after a bug on this rank: the others would wait for
  /// it in the next collective call).
  [[noreturn]] virtual void Abort(int code) = 0;
};

/// True when the program was built with MPI support.
bool BuiltWithMpi();

}  // namespace scole::sweep
