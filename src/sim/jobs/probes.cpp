#include "probes.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <string_view>

#include "scole/math/skew.hpp"

namespace scole::sim::jobs {

Vec3 RotationVector(const Mat3& R) {
  Eigen::Quaterniond q(R);
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Vec3 v = q.vec();
  const double n = v.norm();
  if (n < 1e-300) return 2 * v;
  return (2 * std::atan2(n, q.w()) / n) * v;  // accurate for small angles too (no acos)
}

Mat3 RotationOf(const Vec3& v) {
  const double a = v.norm();
  if (a == 0) return Mat3::Identity();
  return Eigen::AngleAxisd(a, v / a).toRotationMatrix();
}

namespace {

// The right Jacobian of SO(3): exp([b x])^T d/dt exp([b x]) = [(J_r(b) b') x].
Mat3 RightJacobian(const Vec3& b) {
  const double t = b.norm();
  const Mat3 B = math::Cross(b);
  if (t < 1e-6) return Mat3::Identity() - 0.5 * B + (1.0 / 6) * B * B;  // series, error O(t^3)
  return Mat3::Identity() - (1 - std::cos(t)) / (t * t) * B + (t - std::sin(t)) / (t * t * t) * B * B;
}

}  // namespace

Eigen::Matrix<double, 3, 3> FreePivot(const Mat3& A0, const Vec3& R0, const Vec3& V0, const Vec3& dV0, const Vec3& w0,
                                      const Vec3& dw0, const Vec3& R1, const Vec3& dR1, const Vec3& ddR1) {
  // p = R_0 + A_0 R_1; d/dt (A_0 v) = A_0 (w_0 x v + v') for any body-frame v.
  const Vec3 v = V0 + w0.cross(R1) + dR1;
  Eigen::Matrix<double, 3, 3> p;
  p.col(0) = R0 + A0 * R1;
  p.col(1) = A0 * v;
  p.col(2) = A0 * (w0.cross(v) + dV0 + dw0.cross(R1) + w0.cross(dR1) + ddR1);
  return p;
}

void ComposeRigid(const Mat3& A0, const Vec3& w0, const Vec3& dw0, const Vec3& beta, const Vec3& dbeta,
                  const Vec3& ddbeta, const Eigen::Matrix<double, 3, 3>& p, const Vec3& c, model::MotionSample& s) {
  const Mat3 E = RotationOf(beta), J = RightJacobian(beta);
  s.attitude = A0 * E;
  s.planned_attitude = A0;
  const Vec3 w_ref = E.transpose() * w0, w_rel = J * dbeta;
  s.angular_velocity = w_ref + w_rel;
  // d/dt J_r(beta) along beta' by central differences: J_r is analytic, the step 1e-4 rad
  // leaves an error ~1e-8 of a term that is itself second order in the perturbation.
  Vec3 dJ_dbeta = Vec3::Zero();
  if (const double rate = dbeta.norm(); rate > 0) {
    const double h = 1e-4 / rate;
    dJ_dbeta = (RightJacobian(beta + h * dbeta) - RightJacobian(beta - h * dbeta)) * dbeta / (2 * h);
  }
  s.angular_acceleration = E.transpose() * dw0 - w_rel.cross(w_ref) + J * ddbeta + dJ_dbeta;
  const Vec3& w = s.angular_velocity;
  s.origin = p.col(0) - s.attitude * c;
  s.velocity = s.attitude.transpose() * p.col(1) - w.cross(c);
  s.acceleration = s.attitude.transpose() * p.col(2) - s.angular_acceleration.cross(c) - w.cross(w.cross(c));
}

namespace {

// [translation | rotation] at xi of a beam element per global element DOF: the translations of
// BeamElement::Shape (linear axial, Hermite-cubic bending); the rotations linear in torsion
// and the slopes of the bending shapes (theta_y = -dw/ds, theta_z = dv/ds, local axes).
Eigen::Matrix<double, 6, 12> StationShape(const fe::BeamElement& b, double x) {
  const double L = b.length();
  const double d1 = (6 * x * x - 6 * x) / L, d2 = 1 - 4 * x + 3 * x * x, d3 = (6 * x - 6 * x * x) / L,
               d4 = 3 * x * x - 2 * x;  // dH_k/ds of BeamElement::Shape's H1..H4
  Eigen::Matrix<double, 3, 12> Nr = Eigen::Matrix<double, 3, 12>::Zero();
  Nr(0, 3) = 1 - x;
  Nr(0, 9) = x;
  Nr(1, 2) = -d1, Nr(1, 4) = d2, Nr(1, 8) = -d3, Nr(1, 10) = d4;
  Nr(2, 1) = d1, Nr(2, 5) = d2, Nr(2, 7) = d3, Nr(2, 11) = d4;
  fe::Mat12 T = fe::Mat12::Zero();
  for (int k = 0; k < 4; ++k) T.block<3, 3>(3 * k, 3 * k) = b.rotation();
  Eigen::Matrix<double, 6, 12> N;
  N.topRows<3>() = b.Shape(x);
  N.bottomRows<3>() = b.rotation().transpose() * Nr * T;
  return N;
}

}  // namespace

Probes::Location Probes::PointLocation(const std::string& point) const {
  const model::PointSpec* ps = spec_.FindPoint(point);
  assert(ps);  // checked by the scenario reader
  Location at;
  at.x = ps->x;
  const double tol = 1e-9 * (1 + at.x.norm());
  for (int i = 0; i < sc_.mesh().num_nodes(); ++i) {
    const model::NodeRole role = sc_.roles()[i];
    if ((role == model::NodeRole::kAppendage || role == model::NodeRole::kBodyAttached) &&
        (sc_.mesh().nodes[i] - at.x).norm() <= tol)
      at.node = i;
  }
  return at;  // no node: a point of the reference body (moves rigidly with it)
}

Probes::Location Probes::StationLocation(const std::string& member, double fraction) const {
  int m = 0;
  while (spec_.members[m].name != member) ++m;  // checked by the scenario reader
  const Vec3 from = spec_.FindPoint(spec_.members[m].from)->x;
  std::vector<std::pair<double, int>> along;  // the member's elements from its `from` end
  const auto& elements = sc_.mesh().elements;
  for (int e = 0; e < static_cast<int>(elements.size()); ++e)
    if (elements[e].member == m)
      along.emplace_back((0.5 * (sc_.mesh().nodes[elements[e].n1] + sc_.mesh().nodes[elements[e].n2]) - from).norm(), e);
  std::sort(along.begin(), along.end());
  const int count = static_cast<int>(along.size());
  const int k = std::min(static_cast<int>(fraction * count), count - 1);
  Location at;
  at.element = along[k].second;
  const fe::MeshElement& el = elements[at.element];
  // xi from the element's node 1; an element cut the other way round runs backwards.
  const bool forward = (sc_.mesh().nodes[el.n1] - from).norm() <= (sc_.mesh().nodes[el.n2] - from).norm();
  const double local = fraction * count - k;
  at.xi = forward ? local : 1 - local;
  at.N = StationShape(el.beam, at.xi);
  at.x = (1 - at.xi) * sc_.mesh().nodes[el.n1] + at.xi * sc_.mesh().nodes[el.n2];
  return at;
}

Eigen::Matrix<double, 6, 1> Probes::Elastic(const Location& at, const Vec& u) const {
  if (at.node >= 0) return u.segment<6>(6 * at.node);
  if (at.element < 0) return Eigen::Matrix<double, 6, 1>::Zero();
  const fe::MeshElement& el = sc_.mesh().elements[at.element];
  fe::Vec12 d;
  d << u.segment<6>(6 * el.n1), u.segment<6>(6 * el.n2);
  return at.N * d;
}

bool Probes::NeedsPreload(const Scenario& scenario) {
  return !scenario.loads.empty() && scenario.simulation && scenario.simulation->consistent_stiffening;
}

Probes::Probes(const Scenario& scenario, const model::Spacecraft& spacecraft,
               std::shared_ptr<const model::InertialPreload> preload)
    : sc_(spacecraft), spec_(scenario.model) {
  for (const SensorConfig& c : scenario.sensors)
    sensors_.push_back({c, c.point ? PointLocation(*c.point) : StationLocation(*c.member, *c.at)});
  for (const PointingConfig& c : scenario.pointing) pointing_.push_back({c, PointLocation(c.point)});
  const std::vector<model::MemberStation> stations = model::ResolveLoadStations(spacecraft, scenario.loads);
  for (std::size_t i = 0; i < stations.size(); ++i) loads_.push_back({scenario.loads[i].name, stations[i]});
  if (NeedsPreload(scenario))
    preload_ = preload ? std::move(preload) : std::make_shared<const model::InertialPreload>(spacecraft);
  if (scenario.environment.type == EnvironmentType::kOrbit) earth_gm_ = scenario.model.units.earth_gm;
  AddColumns(scenario.model.units);
}

model::MemberLoadOptions Probes::LoadOptions(const model::MotionSample& s) const {
  model::MemberLoadOptions o;
  if (preload_) o.axial_preload = preload_->At(s);
  // Orbit: the members fall with O; the gravity at O (body components) offsets the orbital
  // acceleration of the sample (the gravity gradient over the structure is left out).
  const double r = s.origin.norm();
  if (earth_gm_ > 0 && r > 0) o.gravity = s.attitude.transpose() * (-earth_gm_ / (r * r * r) * s.origin);
  return o;
}

void Probes::AddColumns(const UnitSystem& u) {
  const char* comp[6] = {"x", "y", "z", "rx", "ry", "rz"};
  const std::string L = u.length;
  const std::string unit[3][2] = {{L, "rad"}, {L + "/s", "rad/s"}, {L + "/s^2", "rad/s^2"}};
  for (const Sensor& s : sensors_)
    for (int m = 0; m < 3; ++m) {
      if (!s.config.Measures(SensorConfig::kMeasures[m])) continue;
      for (const char* part : {"elastic", "total"})
        for (const char* frame : SensorConfig::kFrames) {
          if (!s.config.In(frame)) continue;
          for (int k = 0; k < 6; ++k) {
            const std::string key = std::string(SensorConfig::kMeasures[m]) + " " + part + " " + frame + " " + comp[k];
            columns_.push_back({s.config.name, s.config.name + " " + key, key, unit[m][k / 3], ProbeColumn::Kind::kSensor});
          }
        }
    }
  for (const Pointing& p : pointing_) {
    columns_.push_back({p.config.name, p.config.name + " error", "error", "rad", ProbeColumn::Kind::kPeak});
    for (int k = 0; k < 3; ++k)
      columns_.push_back({p.config.name, p.config.name + " error " + comp[k], std::string("error ") + comp[k], "rad",
                          ProbeColumn::Kind::kHistory});
  }
  const std::string F = u.force, M = u.force + " " + u.length;
  for (const LoadStation& l : loads_)
    for (const auto& [key, col_unit] : {std::pair{"axial", F}, {"shear_y", F}, {"shear_z", F}, {"torque", M},
                                    {"moment_y", M}, {"moment_z", M}})
      columns_.push_back({l.name, l.name + " " + key, key, col_unit, ProbeColumn::Kind::kLoad});
  if (pointing_.empty()) return;
  using K = ProbeColumn::Kind;
  for (int k = 0; k < 3; ++k) columns_.push_back({"attitude", std::string("attitude ") + comp[k], "", "rad", K::kHistory});
  for (int k = 0; k < 3; ++k) columns_.push_back({"attitude", std::string("rate ") + comp[k], "", "rad/s", K::kHistory});
  for (int k = 0; k < 3; ++k)
    columns_.push_back({"attitude", std::string("attitude error ") + comp[k], "", "rad", K::kHistory});
  columns_.push_back({"attitude", "attitude error", "error", "rad", K::kPeak});
}

void Probes::Add(const model::MotionSample& s, ProbeRecord& rec) const {
  if (rec.values.empty()) rec.values.resize(columns_.size());
  std::size_t c = 0;
  auto put = [&rec, &c](const Vec3& v) {
    for (int k = 0; k < 3; ++k) rec.values[c++].push_back(v[k]);
  };
  const Mat3& A = s.attitude;
  const Vec3 &w = s.angular_velocity, &dw = s.angular_acceleration;
  const bool first = !rec.started;
  rec.started = true;
  for (std::size_t i = 0; i < sensors_.size(); ++i) {
    const Sensor& sn = sensors_[i];
    const auto e = Elastic(sn.at, s.u), ed = Elastic(sn.at, s.u_dot), edd = Elastic(sn.at, s.u_ddot);
    const Vec3 rho = sn.at.x + e.head<3>(), th = e.tail<3>(), thd = ed.tail<3>();
    const Vec3 r = s.origin + A * rho;
    const Mat3 triad = A * RotationOf(th);
    if (first) rec.position0.push_back(r), rec.triad0.push_back(triad);
    // Per measure, [translation | rotation] body frame: elastic (relative to the body frame,
    // derivatives taken there) and total (absolute; the displacement from the first sample).
    Vec3 el[3][2] = {{e.head<3>(), th}, {ed.head<3>(), thd}, {edd.head<3>(), edd.tail<3>()}};
    Vec3 tot[3][2];
    tot[0][0] = A.transpose() * (r - rec.position0[i]);
    tot[0][1] = A.transpose() * RotationVector(triad * rec.triad0[i].transpose());
    tot[1][0] = s.velocity + w.cross(rho) + ed.head<3>();
    tot[1][1] = w + thd;
    tot[2][0] = s.acceleration + dw.cross(rho) + w.cross(w.cross(rho)) + 2 * w.cross(ed.head<3>()) + edd.head<3>();
    tot[2][1] = dw + edd.tail<3>() + w.cross(thd);
    for (int m = 0; m < 3; ++m) {
      if (!sn.config.Measures(SensorConfig::kMeasures[m])) continue;
      for (const auto* part : {el, tot})
        for (const char* frame : SensorConfig::kFrames) {
          if (!sn.config.In(frame)) continue;
          // By content: the same literal may have two addresses (literals are not merged across
          // translation units under AddressSanitizer).
          const bool body = std::string_view(frame) == SensorConfig::kFrames[0];
          put(body ? part[m][0] : Vec3(A * part[m][0]));
          put(body ? part[m][1] : Vec3(A * part[m][1]));
        }
    }
  }
  for (const Pointing& p : pointing_) {
    const Vec3 th = Elastic(p.at, s.u).tail<3>();
    const Vec3 actual = A * (RotationOf(th) * p.config.direction), planned = s.planned_attitude * p.config.direction;
    const Vec3 n = planned.cross(actual);
    const double angle = std::atan2(n.norm(), planned.dot(actual));
    rec.values[c++].push_back(angle);
    put(n.norm() > 0 ? Vec3(s.planned_attitude.transpose() * n * (angle / n.norm())) : Vec3::Zero());
  }
  if (!loads_.empty()) {
    const model::MemberLoadOptions options = LoadOptions(s);
    for (const LoadStation& l : loads_) {
      const model::InternalLoads f = model::MemberLoads(sc_, l.at, s, options);
      put(f.Force());
      put(f.Moment());
    }
  }
  if (pointing_.empty()) return;
  put(RotationVector(A));
  put(w);
  const Vec3 err = RotationVector(s.planned_attitude.transpose() * A);
  put(err);
  rec.values[c++].push_back(err.norm());
}

}  // namespace scole::sim::jobs
