#pragma once
// The simulation pipeline's values (private to src/sim/jobs):
//   Built     the model built from a scenario (spacecraft, inertia integrals), and the cache
//             of what else is built from it (operators, bases), shared across a worker's runs
//   Plan      what the run will do, decided and checked before any integration (MakePlan)
// then runs.hpp (Run*: Plan -> RunRecord), analyses.hpp (extra tables), summarise.hpp.
#include <chrono>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "scole/dynamics/first_order.hpp"
#include "scole/dynamics/inertia_integrals.hpp"
#include "scole/integrate/cvode_integrator.hpp"
#include "scole/maneuver/actuation.hpp"
#include "scole/maneuver/profile.hpp"
#include "scole/model/spacecraft.hpp"
#include "scole/sim/build_cache.hpp"
#include "scole/sim/scenario.hpp"
#include "size_limits.hpp"

namespace scole::sim::jobs {

/// [force | moment] or [translation | rotation], body frame.
using Vec6 = Eigen::Matrix<double, 6, 1>;

/// A double's exact bits ("%a"), for cache keys.
std::string KeyOf(double v);

/// The spacecraft and its inertia integrals (about O, or B in the laboratory; Eqs. 9, 27).
struct BuiltModel {
  model::Spacecraft spacecraft;
  dynamics::InertiaIntegrals integrals;
};

/// The built model of a scenario, and the structures built from it: with a BuildCache (a
/// sweep worker's), each is built once per key (the model file's text, the environment, and
/// what `what` names), else built for this run alone.
class Built {
 public:
  Built(const Scenario& scenario, BuildCache* cache);
  const model::Spacecraft& spacecraft() const { return model_->spacecraft; }
  const dynamics::InertiaIntegrals& integrals() const { return model_->integrals; }
  const std::shared_ptr<const BuiltModel>& shared() const { return model_; }
  /// The integrals, sharing ownership of the model (an aliasing pointer).
  std::shared_ptr<const dynamics::InertiaIntegrals> shared_integrals() const { return {model_, &model_->integrals}; }
  /// What `make` (returning std::shared_ptr<const T>) builds from this model; `what` names
  /// everything else it is built from.
  template <class T, class Make>
  std::shared_ptr<const T> Cached(const std::string& what, Make&& make) const {
    return cache_ ? cache_->Get<T>(key_ + '\n' + what, make) : make();
  }

 private:
  BuildCache* cache_;  // null: nothing shared
  std::string key_;
  std::shared_ptr<const BuiltModel> model_;
};

/// The zero-order motion (Sec. VI): a rotation theta(t) about the body axis e through the
/// point P, or (Eq. 61) a translation by theta(t) along e.
struct Reference {
  std::shared_ptr<const maneuver::RotationProfile> profile;  ///< null: no maneuver
  Vec3 e = Vec3::UnitX(), P = Vec3::Zero();
  bool translation = false;
  maneuver::AxisState At(double t) const { return profile ? profile->At(t) : maneuver::AxisState{}; }
  /// V_0, V_0', w_0, w_0' at t (body frame; O turns about P).
  void Motion(double t, dynamics::ReferenceMotion& r) const;
};

/// The zero-order resultant (Eq. 44) that makes the rigid motion `r` exact for the undeformed
/// body of integrals `in`: [force at O | moment about O], body frame.
Vec6 ZeroOrderResultant(const dynamics::InertiaIntegrals& in, const dynamics::ReferenceMotion& r);

/// While a forcing acts, the solver's steps and the tabulation of tabulated inputs are at most
/// this fraction of its shortest time scale (RotationProfile::time_scale: a bang-bang phase,
/// the actuator's lag 1/lambda, a table's row spacing): ten points on the fastest change, so
/// that neither can step over it (docs/config.md, "Size limits").
inline constexpr double kForcedStepFraction = 0.1;

/// What a simulation run does, decided before any integration: every cross-field check of
/// the scenario has passed when MakePlan returns.
struct Plan {
  const Scenario* scenario = nullptr;  ///< what it was made from (outlives the plan)
  bool laboratory = false, orbit = false, nonlinear = false;
  Reference reference;
  const maneuver::BangBang* bang = nullptr;  ///< the profile, when bang-bang
  double planning_inertia = 0;  ///< about the axis through P (the mass, for a translation)
  double maneuver_end = 0;      ///< [s]
  double end_time = 0;          ///< [s]
  int steps = 0;                ///< output intervals
  std::vector<double> output_times;  ///< after 0, equally spaced to end_time
  /// The maneuver's breakpoints and time scales as step bounds (kForcedStepFraction of its
  /// time scale until its forcing ends; the output step after it).
  integrate::StepBounds step_bounds;
  integrate::CvodeOptions solver;
  dynamics::Stiffening stiffening = dynamics::Stiffening::kConsistent;
  /// The actuation schemes compared (one integration each); "shuttle" alone when none is set.
  std::vector<maneuver::SchemeSpec> schemes;
  bool record_motion = false;   ///< the pictures draw the deformed structure
  double span = 0;              ///< the appendage's largest distance from the pivot [length]
  int tip_node = -1;            ///< the appendage node at that distance (the tip; -1: none)
  /// The reference body follows the profile kinematically (maneuver.drive: prescribed).
  bool prescribed = false;
  /// Free-space rotations: Fig. 7's force distribution and Eq. 57's moments are reported.
  bool free_rotation = false;

  /// The scenario's warnings and the traps the plan sees (a run that stops before its
  /// maneuver ends): summary.json `warnings`.
  std::vector<std::string> warnings;

  const SimulationConfig& simulation() const { return *scenario->simulation; }
};

/// The instants at which a tabulated input (the laboratory's moment, the linearised matrices)
/// is evaluated: `per_output` points per output interval, at most kForcedStepFraction of the
/// maneuver's time scale apart until its forcing ends, and every breakpoint; ascending from 0
/// to end_time. Throws InputError when there would be more than kMaxOutputRows x per_output.
std::vector<double> TabulationTimes(const Plan& plan, int per_output);

/// Throws InputError when `count` items of `bytes_each` bytes (a tabulation, the pictures'
/// motion) exceed kMaxRecordBytes; `what` names them, `key` what the user can change.
void CheckRecordSize(const Plan& plan, std::size_t count, std::size_t bytes_each, const std::string& what);

/// Throws InputError, before the model is built, when the simulation's dense matrices
/// (kDenseCopies of N x N, N = 6 + model::EstimatedDofs) would exceed kMaxDenseBytes.
void CheckSimulationSize(const Scenario& scenario);

/// Plans the run of `scenario` (which has a simulation section) on its built model. Throws
/// InputError for a combination the run cannot do.
Plan MakePlan(const Scenario& scenario, const Built& built);

}  // namespace scole::sim::jobs
