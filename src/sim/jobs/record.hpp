#pragma once
// What a run records (private to src/sim/jobs): RunRecord, typed, filled by one Run* of
// runs.hpp, read by summarise.hpp and the pictures; SchemeRecorder appends one scheme's rows.
#include <chrono>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "plan.hpp"
#include "probes.hpp"
#include "residual.hpp"
#include "scole/sim/pictures.hpp"
#include "scole/sim/simulation_job.hpp"

namespace scole::sim::jobs {

/// The elastic displacement of the tip (Plan::tip_node) over the output times after 0, body
/// frame [length]: per component its least and largest value and when, and the last value.
struct TipRecord {
  bool any = false;  ///< a value was tracked
  Vec3 min = Vec3::Zero(), max = Vec3::Zero(), final = Vec3::Zero();
  Vec3 min_time = Vec3::Zero(), max_time = Vec3::Zero();  ///< [s]
};

/// One actuation scheme's histories (at RunRecord::times) and extremes.
struct SchemeRecord {
  std::string name;
  std::vector<double> energy;   ///< vibration energy [force length]
  std::vector<double> control;  ///< RSS modal force of the scheme's elastic forces (free space, linear)
  double max_deflection = 0;    ///< largest elastic translation of an appendage node [length]
  double max_rotation = 0;      ///< largest elastic rotation [rad]
  std::vector<std::pair<std::string, double>> peak_commands;  ///< discrete: largest |u_j|
  TipRecord tip;                ///< the tip's elastic displacement
  /// Prescribed drive: what it supplies at the record's times, [force | moment about P (orbit: O)], body frame.
  std::vector<Vec6> drive;
  SchemeMotion motion;          ///< for the pictures (when Plan::record_motion)
  ProbeRecord probes;           ///< sensors, lines of sight, attitude (RunRecord::probe_columns)
  ResidualRecord residual;      ///< free-free flexible energy (free space; empty elsewhere)
};

/// The matrices of Eq. 50 (or its linearised orbit/laboratory counterpart) at one instant.
struct MatrixSet {
  double time = 0;
  Mat M, G, K_S, K_NS;
  Vec F;                  ///< F*, the maneuver's forcing
  std::string equations;  ///< what they are the matrices of (the files' comment line)
};

/// Frozen eigenvalues (Tables 5-6) at Plan's eigen times; NaN where a mode does not exist.
struct EigenHistory {
  std::vector<double> times;
  Mat real_parts, frequencies_hz;  ///< times x eigen_count
  int dof = 0;                     ///< of the equations they belong to (0: the linearised ones)
};

struct RunRecord {
  std::vector<double> times;                  ///< 0 and the output times
  std::vector<SchemeRecord> schemes;          ///< in Plan::schemes' order
  std::vector<double> total_energy, momentum; ///< nonlinear (first scheme): conserved quantities
  std::vector<double> tangential, centrifugal;  ///< free space, linear: RSS modal disturbance (Fig. 8b)
  double energy_drift = 0, momentum_drift = 0;  ///< nonlinear, no maneuver: max relative drifts
  struct Orbit {
    double period = 0;           ///< [s]
    double max_lvlh_angle = 0;   ///< largest angle of the body axes from the LVLH frame [rad]
  };
  std::optional<Orbit> orbit;    ///< nonlinear orbit runs
  integrate::CvodeStats stats;   ///< summed over the schemes
  int dof = 0;
  std::chrono::steady_clock::time_point setup_done;  ///< building the equations ended
  std::optional<EigenHistory> eigen;
  std::vector<MatrixSet> matrices;  ///< exported (orbit, laboratory: from the linearisation)
  std::vector<std::string> notes;   ///< summary.json `notes` and stderr (NoteRaisedCount)
  std::vector<ProbeColumn> probe_columns;  ///< what SchemeRecord::probes holds (empty: nothing sampled)
};

/// An empty record with one SchemeRecord per scheme of the plan, named.
RunRecord NewRecord(const Plan& plan);

/// Appends the rows of one scheme to a RunRecord and reports progress; the first scheme also
/// writes the shared columns (times, conserved quantities).
class SchemeRecorder {
 public:
  SchemeRecorder(const Plan& plan, const Built& built, RunRecord& record, std::size_t scheme,
                 const ProgressFn& progress);
  /// One output time: the vibration energy, and (nonlinear) the total energy and |H| or |w_B|.
  void Row(double t, double vibration_energy, double total_energy = 0, double momentum = 0);
  /// The validity guard and the tip at output time t, from the FE appendage coordinates q
  /// (size integrals().n).
  void Track(double t, const Vec& q_fe);
  /// Prescribed drive: what it supplies at this row, [force at O | moment about O] (body frame).
  void Drive(const Vec6& at_O);
  SchemeRecord& scheme() { return record_.schemes[index_]; }
  bool first() const { return index_ == 0; }
  /// The scenario asks for sensors or pointing: build a MotionSample per output time (else
  /// not: no cost). The run fills sample() (SetElastic for u, u', u'') and calls Sample().
  bool sampling() const { return probes_.any(); }
  model::MotionSample& sample() { return sample_; }
  /// The sample's u, u', u'' from the FE appendage coordinates and their rates (size integrals().n).
  void SetElastic(const Vec& q_fe, const Vec& qd_fe, const Vec& qdd_fe);
  /// Records the sample at time t (probes.hpp).
  void Sample(double t);

 private:
  const Plan& plan_;
  const model::Spacecraft& spacecraft_;
  RunRecord& record_;
  std::size_t index_;
  const ProgressFn& progress_;
  SpMat Pq_;  // FE appendage displacements of q
  Vec u_full_;
  Probes probes_;
  model::MotionSample sample_;
};

/// Adds the note of a mode count raised from `asked` to `used` to keep a cluster of equal
/// frequencies whole (fe::kClusterTolerance); nothing when they are equal.
void NoteRaisedCount(std::vector<std::string>& notes, const std::string& key, int asked, int used);

/// Throws NumericalError for a failed integration (the CVODE flag and the last good time).
void ThrowIfFailed(const integrate::IntegrationResult& result);

/// Adds one integration's counters to `sum`.
void AddStats(integrate::CvodeStats& sum, const integrate::CvodeStats& one);

}  // namespace scole::sim::jobs
