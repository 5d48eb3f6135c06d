#pragma once
// One simulation job (private to src/sim): the model, the planned rigid maneuver and the
// actuation schemes, built once by the constructor; one Run* per set of equations, each
// integrating every scheme and recording into the job's histories; Summarise() writes the
// results. The runs live in their own files:
//   run_nonlinear.cpp   RunLaboratory (Eq. 32), RunNonlinear (Eq. 18, free space and orbit)
//   run_linear.cpp      RunTabulated (orbit and laboratory, linearised), RunFirstOrder (Eqs. 50, 67)
//   simulation_job.cpp  RunSimulationJob (the dispatch) and Summarise
#include <chrono>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "scole/dynamics/first_order.hpp"
#include "scole/dynamics/inertia_integrals.hpp"
#include "scole/dynamics/linearize.hpp"
#include "scole/dynamics/nonlinear_free.hpp"
#include "scole/integrate/cvode_integrator.hpp"
#include "scole/io/json.hpp"
#include "scole/maneuver/actuation.hpp"
#include "scole/maneuver/profile.hpp"
#include "scole/model/spacecraft.hpp"
#include "scole/sim/build_cache.hpp"
#include "scole/sim/pictures.hpp"
#include "scole/sim/simulation_job.hpp"

namespace scole::sim::detail {

// The zero-order motion: rotation theta(t) about axis e through point P (body frame).
// Translation (Eq. 61): theta is the distance travelled along e, no rotation.
struct Reference {
  std::unique_ptr<maneuver::RotationProfile> profile;
  Vec3 e = Vec3::UnitX(), P = Vec3::Zero();
  bool translation = false;
  maneuver::AxisState At(double t) const { return profile ? profile->At(t) : maneuver::AxisState{}; }
  void Motion(double t, dynamics::ReferenceMotion& r) const;
};

// What every run records for one actuation scheme.
struct SchemeRecord {
  std::vector<double> energy, control;  // vibration energy; RSS modal force of the actuators
  double max_defl = 0, max_rot = 0;     // validity guard
  std::vector<std::pair<std::string, double>> peak_commands;  // discrete: largest |u_j|
  SchemeMotion motion;                  // for the pictures (when they draw motion)
};

// A double's exact bits ("%a"), for cache keys.
std::string KeyOf(double v);

// The spacecraft and its inertia integrals (shared through a BuildCache across runs).
struct BuiltModel {
  model::Spacecraft sc;
  dynamics::InertiaIntegrals ii;
};

class Job {
 public:
  Job(const Scenario& scenario, const ProgressFn& progress, BuildCache* cache);
  void RunLaboratory();
  void RunNonlinear();
  void RunTabulated();
  void RunFirstOrder();
  SimulationJobResult Summarise();

 private:
  // Recording, at each output time of scheme `cur`.
  void Row(double t, double evib, double etot, double H);
  void Track(const Vec& q_fe);  // validity guard, from the FE appendage coordinates
  double Vib(const Eigen::Ref<const Vec>& q, const Eigen::Ref<const Vec>& qd) const;
  void SetupDone();             // building the equations ends here
  // What `make` (returning std::shared_ptr<const T>) builds from the model, the cached one
  // when there is a cache; `what` names everything else it is built from.
  template <class T, class Make>
  std::shared_ptr<const T> Cached(const std::string& what, Make&& make) const {
    return cache ? cache->Get<T>(built_key + '\n' + what, make) : make();
  }
  void Add(const integrate::CvodeStats& st);
  // The shuttle's loads: the zero-order resultants (Eq. 44) on the body (about O, or B).
  std::function<void(double, const Eigen::Ref<const Vec>&, dynamics::Loads&)> ZeroOrder(
      const dynamics::InertiaIntegrals& in) const;
  // The rigid references of the linearisations.
  dynamics::RigidReference LabReference(double t) const;
  dynamics::RigidReference OrbitReference(double t) const;
  // Frozen eigenvalues at c.eigen_times (Tables 5-6); Matrix Market exports; both for the
  // linearised orbit/laboratory equations.
  void EigenHistory(const std::function<void(double, Mat&, Mat&, Mat&)>& matrices, int ndof);
  void ExportMatrices(double t, const Mat& M, const Mat& G, const Mat& KS, const Mat& KNS, const Vec& F,
                      const std::string& what_eq);
  void LinearizedOutputs(const std::function<dynamics::LinearizedMatrices(double)>& at, const std::string& what_eq);

  // The scenario and what is built from it (short names: the scenario s, its simulation c and
  // maneuver m, the spacecraft sc and its inertia integrals ii, as in docs/theory.md).
  const Scenario& s;
  const SimulationConfig& c;
  const ManeuverConfig& m;
  ProgressFn progress;
  std::chrono::steady_clock::time_point wall0;
  bool lab, orbit, nonlinear;
  BuildCache* cache;                        // may be null
  std::string built_key;                    // BuiltModel's key in the cache (empty: none)
  std::shared_ptr<const BuiltModel> built;
  const model::Spacecraft& sc;
  const dynamics::InertiaIntegrals& ii;
  model::MassProperties mp;
  Reference ref;
  double I_axis = 0;                        // the planning inertia (mass for a translation)
  const maneuver::BangBang* bang = nullptr;  // the profile, when bang-bang
  double t_man = 0, t_end = 0;
  int steps = 0;
  std::vector<double> times;                // output times after 0
  integrate::CvodeOptions co;
  dynamics::Stiffening stiff;
  std::vector<maneuver::SchemeSpec> schemes;
  bool record_motion = false;               // the pictures draw the deformed shapes
  SpMat Pq;                                 // FE appendage displacements of q (validity guard)
  double span = 0;                          // the appendage's span from the pivot
  Vec u_full;

  // Results.
  std::vector<SchemeRecord> rec;
  std::size_t cur = 0;                      // the scheme being integrated
  std::vector<double> out_t, tot_energy, momentum, tangential, centrifugal;
  double dE = 0, dH = 0, peak_rate = 0;
  integrate::IntegrationResult res;
  integrate::CvodeStats stats;
  double setup = 0;
  int dof = 0;
  std::string orbit_report;
  double lvlh_angle = 0;                    // orbit: largest angle from the LVLH frame [rad]
  io::Json eigen_json;
  Mat eig_re, eig_fr;
  std::ostringstream eigen_csv;
  std::vector<std::pair<std::string, std::string>> exported;  // matrices-*.mtx
};

}  // namespace scole::sim::detail
