#pragma once
// A finished run as results (private to src/sim/jobs): pure formatting of the plan, the
// record and the analyses into summary.json, the tables, the report and the matrix files.
#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "analyses.hpp"
#include "plan.hpp"
#include "record.hpp"
#include "scole/io/json.hpp"

namespace scole::sim::jobs {

/// What the analyses gave, beside the record.
struct Analyses {
  std::vector<MatrixSet> matrices;                ///< free space (the record holds the others)
  std::optional<ForceDistribution> forces;        ///< free-space rotations
  std::vector<Vec3> zero_order_moments;           ///< free-space rotations, at the record's times
};

/// summary.json (docs/results.md); `started`: when the job began (its timings).
io::Json SummaryJson(const Plan& plan, const Built& built, const RunRecord& record, const Analyses& analyses,
                     std::chrono::steady_clock::time_point started);
/// summary.json `notes` (and stderr's): the record's, and the residual vibration's (a run that
/// ends before the maneuver does; a nonlinear residual that moved by more than 1e-3 after it).
std::vector<std::string> RunNotes(const Plan& plan, const RunRecord& record);
/// The console report.
std::string Report(const Plan& plan, const RunRecord& record, double wall_time);
/// history.csv: the reference, per scheme its vibration energy (and, linear in free space, the
/// modal forces of Fig. 8b), the zero-order moments, the nonlinear runs' conserved quantities.
Table HistoryTable(const Plan& plan, const RunRecord& record, const Analyses& analyses);
/// eigen-history.csv.
Table EigenTable(const Plan& plan, const EigenHistory& eigen);
/// matrices-t<time>-<name>.mtx (Matrix Market, dense), five per set.
std::vector<NamedFile> MatrixFiles(const Plan& plan, const std::vector<MatrixSet>& sets);
/// The plots' data (pictures.hpp).
PlotData PlotDataOf(const Plan& plan, const RunRecord& record, const Analyses& analyses);

}  // namespace scole::sim::jobs
