#include "record.hpp"

#include <algorithm>

#include "scole/core/error.hpp"
#include "scole/core/format.hpp"
#include "scole/fe/modal.hpp"

namespace scole::sim::jobs {

namespace {
// The member loads' inertial preload (12 static solutions), built once per model.
std::shared_ptr<const model::InertialPreload> PreloadOf(const Scenario& s, const Built& built) {
  if (!Probes::NeedsPreload(s)) return nullptr;
  return built.Cached<model::InertialPreload>(
      "member-load inertial preload", [&] { return std::make_shared<const model::InertialPreload>(built.spacecraft()); });
}
}  // namespace

SchemeRecorder::SchemeRecorder(const Plan& plan, const Built& built, RunRecord& record, std::size_t scheme,
                               const ProgressFn& progress)
    : plan_(plan),
      spacecraft_(built.spacecraft()),
      record_(record),
      index_(scheme),
      progress_(progress),
      probes_(*plan.scenario, built.spacecraft(), PreloadOf(*plan.scenario, built)) {
  Pq_ = spacecraft_.T_deform().middleCols(spacecraft_.q_offset(), spacecraft_.num_q());
  u_full_.resize(spacecraft_.num_full());
  if (!first()) return;
  record_.probe_columns = probes_.columns();
  // history.csv: rows x columns (HistoryTable), counted before the integration: the reference
  // columns and conserved quantities (at most kSharedColumns), per scheme its energies, modal
  // force, drive (kSchemeColumns) and the probes' columns.
  constexpr std::size_t kSharedColumns = 16, kSchemeColumns = 10;
  const std::size_t rows = plan.output_times.size() + 1,
                    columns = kSharedColumns + plan.schemes.size() * (kSchemeColumns + record_.probe_columns.size());
  if (static_cast<double>(rows) * static_cast<double>(columns) > static_cast<double>(kMaxHistoryCells))
    throw InputError({plan.scenario->file}, "simulation.output_step",
                     "history.csv would have " + Fmt("%.3g", static_cast<double>(rows)) + " rows x about " +
                         std::to_string(columns) + " columns",
                     Fmt("%.17g", plan.simulation().output_step),
                     "at most " + Fmt("%.3g", static_cast<double>(kMaxHistoryCells)) +
                         " cells: a larger simulation.output_step, a shorter simulation.duration, fewer schemes or probes");
}

void SchemeRecorder::SetElastic(const Vec& q_fe, const Vec& qd_fe, const Vec& qdd_fe) {
  sample_.u = Pq_ * q_fe;
  sample_.u_dot = Pq_ * qd_fe;
  sample_.u_ddot = Pq_ * qdd_fe;
}

void SchemeRecorder::Sample(double t) {
  sample_.time = t;
  probes_.Add(sample_, scheme().probes);
}

void NoteRaisedCount(std::vector<std::string>& notes, const std::string& key, int asked, int used) {
  if (used == asked) return;
  notes.push_back(key + ": " + std::to_string(asked) + " would cut a cluster of equal frequencies (within " +
                  Fmt("%.0e", fe::kClusterTolerance) + " relative), so " + std::to_string(used) +
                  " are used (a cut cluster keeps an arbitrary direction of its modes)");
}

RunRecord NewRecord(const Plan& plan) {
  RunRecord r;
  for (const maneuver::SchemeSpec& spec : plan.schemes) r.schemes.emplace_back().name = spec.name;
  return r;
}

void SchemeRecorder::Row(double t, double vibration_energy, double total_energy, double momentum) {
  if (first()) {
    record_.times.push_back(t);
    record_.total_energy.push_back(total_energy);
    record_.momentum.push_back(momentum);
  }
  scheme().energy.push_back(vibration_energy);
  if (progress_) progress_(t + index_ * plan_.end_time, plan_.end_time * plan_.schemes.size());
}

void SchemeRecorder::Track(double t, const Vec& q_fe) {
  // The largest elastic translation and rotation of any appendage node over the run (the
  // equations assume both small).
  u_full_ = Pq_ * q_fe;
  SchemeRecord& R = scheme();
  for (int i = 0; i < spacecraft_.mesh().num_nodes(); ++i) {
    if (spacecraft_.roles()[i] != model::NodeRole::kAppendage) continue;
    R.max_deflection = std::max(R.max_deflection, u_full_.segment<3>(6 * i).norm());
    R.max_rotation = std::max(R.max_rotation, u_full_.segment<3>(6 * i + 3).norm());
  }
  if (plan_.tip_node < 0 || t <= 0) return;  // the tip: over the output times after 0
  const Vec3 u = u_full_.segment<3>(6 * plan_.tip_node);
  TipRecord& tip = R.tip;
  for (int k = 0; k < 3; ++k) {
    if (!tip.any || u[k] < tip.min[k]) tip.min[k] = u[k], tip.min_time[k] = t;
    if (!tip.any || u[k] > tip.max[k]) tip.max[k] = u[k], tip.max_time[k] = t;
  }
  tip.final = u;
  tip.any = true;
}

void SchemeRecorder::Drive(const Vec6& at_O) {
  Vec6 d = at_O;
  // About P, M_P = M_O + (O - P) x F; in orbit the reference turns about O (OrbitReference).
  if (!plan_.orbit) d.tail<3>() -= plan_.reference.P.cross(at_O.head<3>());
  scheme().drive.push_back(d);
}

void ThrowIfFailed(const integrate::IntegrationResult& res) {
  if (!res.ok)
    throw NumericalError("CVODE failed: " + res.message + " (last good time " + Fmt("%.6g", res.last_good_time) + " s)",
                         res.flag, res.last_good_time);
}

void AddStats(integrate::CvodeStats& sum, const integrate::CvodeStats& one) {
  sum.steps += one.steps;
  sum.rhs_evals += one.rhs_evals;
  sum.jac_evals += one.jac_evals;
  sum.lin_setups += one.lin_setups;
}

}  // namespace scole::sim::jobs
