#pragma once
// What the outputs read of a run's motion (private to src/sim/jobs): the sensors and lines of
// sight of output.sensors / output.pointing and the reference body's attitude, evaluated on
// one model::MotionSample per output time (docs/results.md, "Sensors", "Attitude and
// pointing"). Every set of equations fills the samples (run_*.cpp); the probes never see a
// state vector. One more kind of probe (member internal loads) is one more column group here.
#include <string>
#include <vector>

#include <memory>

#include "scole/model/member_loads.hpp"
#include "scole/model/motion_sample.hpp"
#include "scole/model/spacecraft.hpp"
#include "scole/sim/scenario.hpp"

namespace scole::sim::jobs {

/// One history column a probe writes: its label (without the scheme), unit, and whether the
/// summary reports it as a sensor quantity (extremes) or a pointing error (peaks).
struct ProbeColumn {
  std::string group;  ///< the sensor, the line of sight, or "attitude"
  std::string label;  ///< the column's name in history.csv (before the scheme's name)
  std::string key;    ///< its key under the group in summary.json
  std::string unit;
  /// kSensor: extremes, end value, post-maneuver peak-to-peak; kPeak: peak, peak after the
  /// maneuver, end value; kHistory: history.csv only; kLoad: a member load, as kSensor (in
  /// summary.json `loads`).
  enum class Kind { kSensor, kPeak, kHistory, kLoad } kind = Kind::kSensor;
};

/// One scheme's probe histories: values[c][i] of column c at the record's i-th time.
struct ProbeRecord {
  std::vector<std::vector<double>> values;
  /// The sensors' positions and triads (inertial) at the first sample: the totals' origin.
  std::vector<Vec3> position0;
  std::vector<Mat3> triad0;
  bool started = false;
};

/// The sensors and lines of sight of a scenario, resolved on the built mesh: a mesh node, a
/// point moving with the reference body, or a member station (Hermite shape functions of its
/// element, fe/beam_element.hpp).
class Probes {
 public:
  /// With load stations and consistent stiffening, `preload` gives the axial forces of the
  /// rigid motion's inertial loads (built once per model: model::InertialPreload); null: built here.
  Probes(const Scenario& scenario, const model::Spacecraft& spacecraft,
         std::shared_ptr<const model::InertialPreload> preload = nullptr);
  /// The scenario's output.loads with consistent stiffening: the loads need an InertialPreload.
  static bool NeedsPreload(const Scenario& scenario);
  /// Something to sample: when false, no MotionSample is built (no cost).
  bool any() const { return !columns_.empty(); }
  const std::vector<ProbeColumn>& columns() const { return columns_; }
  /// Appends one value per column for the sample `s` to `into` (the first call fixes the
  /// origins of the totals).
  void Add(const model::MotionSample& s, ProbeRecord& into) const;

  /// Where a probe sits: node >= 0 (a mesh node), element >= 0 (a station at xi), else rigid.
  struct Location {
    int node = -1, element = -1;
    double xi = 0;
    Vec3 x = Vec3::Zero();  ///< undeformed position, body frame [length]
    /// element: [translation | rotation] at the station per element DOF (global, 6 x 12).
    Eigen::Matrix<double, 6, 12> N = Eigen::Matrix<double, 6, 12>::Zero();
  };
  /// The elastic [translation | rotation] at `where` from the nodal u (size num_full), body frame.
  Eigen::Matrix<double, 6, 1> Elastic(const Location& where, const Vec& u) const;
  /// The location of a model point or of a member's station (fraction of its length).
  Location PointLocation(const std::string& point) const;
  Location StationLocation(const std::string& member, double fraction) const;

 private:
  struct Sensor {
    SensorConfig config;
    Location at;
  };
  struct Pointing {
    PointingConfig config;
    Location at;
  };
  struct LoadStation {
    std::string name;
    model::MemberStation at;
  };
  /// The member loads' options at sample `s`: the preload (consistent stiffening), and in
  /// orbit the gravity at O (the free fall is not an inertial load of the members).
  model::MemberLoadOptions LoadOptions(const model::MotionSample& s) const;
  const model::Spacecraft& sc_;
  const model::ModelSpec& spec_;
  std::vector<Sensor> sensors_;
  std::vector<Pointing> pointing_;
  std::vector<LoadStation> loads_;
  std::shared_ptr<const model::InertialPreload> preload_;  // consistent stiffening, with loads_
  double earth_gm_ = 0;                                     // orbit: GM of the Earth, else 0
  std::vector<ProbeColumn> columns_;
  void AddColumns(const UnitSystem& u);
};

/// The rigid motion of a linear set's run at one instant: the zero-order reference (attitude
/// A_0 body -> inertial, its angular velocity and acceleration w_0, w_0' body frame) composed
/// with the small rigid perturbation, A = A_0 exp([beta x]) (the paper's C = exp(-[beta x]) C_0,
/// Eqs. 37-41), and the pivot's inertial position, velocity, acceleration `p` (three columns).
/// Fills the sample's attitude, angular velocity and acceleration (exact in beta: right
/// Jacobian of SO(3)) and origin, velocity and acceleration of O for the pivot at `c` (body
/// frame) [length]. planned_attitude is set to A_0.
void ComposeRigid(const Mat3& A0, const Vec3& w0, const Vec3& dw0, const Vec3& beta, const Vec3& dbeta,
                  const Vec3& ddbeta, const Eigen::Matrix<double, 3, 3>& p, const Vec3& c, model::MotionSample& s);
/// The pivot's inertial position, velocity and acceleration (columns) for the free-flight
/// reference (A_0, R_0, V_0, V_0', w_0, w_0'; body-frame rates) and the perturbation R_1 of
/// Eq. 42 (R = R_0 + A_0 R_1, R_1 in the reference body frame) with its rates.
Eigen::Matrix<double, 3, 3> FreePivot(const Mat3& A0, const Vec3& R0, const Vec3& V0, const Vec3& dV0, const Vec3& w0,
                                      const Vec3& dw0, const Vec3& R1, const Vec3& dR1, const Vec3& ddR1);

/// The rotation vector of R (the log map: axis times angle, |angle| <= pi).
Vec3 RotationVector(const Mat3& R);
/// The rotation exp([v x]) of the rotation vector v.
Mat3 RotationOf(const Vec3& v);

}  // namespace scole::sim::jobs
