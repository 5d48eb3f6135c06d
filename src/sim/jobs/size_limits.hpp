#pragma once
// The sizes a run may have (private to src/sim; docs/config.md, "Size limits"), checked before
// any work: by the scenario reader where the keys are written (with their line), by the plan
// where they follow from the maneuver (jobs/plan.cpp), by the recorder before the integration.
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>

#include "scole/core/format.hpp"
#include "scole/core/shortest_text.hpp"

namespace scole::sim::jobs {

inline constexpr std::size_t kMaxOutputRows = 10'000'000;      ///< output times of a run
inline constexpr std::size_t kMaxHistoryCells = 100'000'000;   ///< history.csv rows x columns
inline constexpr std::size_t kMaxForcedSteps = 100'000'000;    ///< steps the forcing's bound implies
inline constexpr std::size_t kMaxRecordBytes = std::size_t{4} << 30;  ///< a tabulation or the pictures' motion

/// A simulation's dense N x N matrices (N = 6 + the model's DOFs: Eq. 51c's M of the
/// residual-vibration meter, the first-order operators): at most this many bytes, counted as
/// kDenseCopies of them (measured: SCOLE at refinement 64, 17 400 DOFs, peaks at 1.3 copies).
inline constexpr std::size_t kMaxDenseBytes = std::size_t{8} << 30;
inline constexpr double kDenseCopies = 2;

/// What is too large and what is allowed instead.
struct SizeProblem {
  std::string message, allowed;
};

/// A run from 0 to `end_time` [s] printed every `output_step` [s] (rows counted in double:
/// the quotient may exceed any integer); nothing when it has at most kMaxOutputRows rows.
inline std::optional<SizeProblem> OutputRowsProblem(double end_time, double output_step) {
  const double rows = std::max(1.0, std::round(end_time / output_step));
  if (rows <= static_cast<double>(kMaxOutputRows)) return std::nullopt;
  return SizeProblem{"the run would have " + Fmt("%.3g", rows) + " output rows (simulation.duration " +
                         ShortestText(end_time) + " s / output_step)",
                     "at most " + Fmt("%.3g", static_cast<double>(kMaxOutputRows)) + " rows: output_step >= " +
                         ShortestText(end_time / static_cast<double>(kMaxOutputRows)) +
                         " s, or a shorter simulation.duration"};
}

}  // namespace scole::sim::jobs
