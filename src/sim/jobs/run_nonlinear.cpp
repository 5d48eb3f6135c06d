// The nonlinear equations of motion integrated with CVODE: the laboratory article (Eq. 32,
// nonlinear_lab.hpp) and the free or orbiting spacecraft (Eq. 18, nonlinear_free.hpp).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "probes.hpp"
#include "runs.hpp"
#include "scole/dynamics/linearize.hpp"
#include "scole/dynamics/nonlinear_free.hpp"
#include "scole/dynamics/nonlinear_lab.hpp"
#include "scole/dynamics/nonlinear_prescribed.hpp"
#include "scole/model/statics.hpp"

namespace scole::sim::jobs {
namespace {

// The pre-maneuver modes the nonlinear free-space runs list in summary.json residual.modes:
// the six rigid ones and 14 flexible, as the linear runs' default simulation.modes.
constexpr int kResidualModes = 20;

// A moment history tabulated on a grid and interpolated linearly (clamped at the ends).
struct MomentTable {
  std::vector<double> t;
  std::vector<Vec3> moment;
  Vec3 At(double time) const {
    const double u = std::clamp(time, t.front(), t.back());
    const auto it = std::upper_bound(t.begin(), t.end(), u);
    const std::size_t k = std::min<std::size_t>(std::max<std::ptrdiff_t>(it - t.begin(), 1), t.size() - 1);
    const double frac = (u - t[k - 1]) / (t[k] - t[k - 1]);
    return (1 - frac) * moment[k - 1] + frac * moment[k];
  }
};

// Shuttle-only actuation in the laboratory: the moment that makes the rigid reference exact
// for the hanging (sagged) structure (Eq. 47: inertia, gyroscopic and gravity terms), from the
// linearisation's zero-order resultant, on four points per output interval and at least ten
// per time scale of the maneuver (TabulationTimes).
MomentTable LabShuttleMoment(const Plan& plan, dynamics::NonlinearLab& bare) {
  MomentTable table;
  const Vec y_rest = bare.Equilibrium();
  for (const double t : TabulationTimes(plan, 4)) {  // the maneuver resolved, whatever the output step
    const dynamics::RigidReference r = LabReference(plan, t);
    Vec y = y_rest;
    y[bare.quat_at()] = r.attitude.w();
    y[bare.quat_at() + 1] = r.attitude.x();
    y[bare.quat_at() + 2] = r.attitude.y();
    y[bare.quat_at() + 3] = r.attitude.z();
    y.segment<3>(bare.w_at()) = r.w;
    Mat M;
    Vec z;
    bare.MassAndForces(t, y, M, z);
    const int ne = bare.n_eta();
    table.t.push_back(t);
    table.moment.push_back(M.block(ne, ne, 3, 3) * r.dw - z.segment<3>(ne));
  }
  return table;
}

// The sample of the nonlinear laboratory state y (rates ydot): the exact rigid motion (B moved
// by psi_B (eta - eta_0), the attitude of the quaternion), q about the hanging state q_0.
void SampleLab(const Plan& plan, const dynamics::LabModel& lab, const Vec3& pivot, const dynamics::NonlinearLab& sys,
               double t, const Vec& y, const Vec& ydot, SchemeRecorder& rec) {
  model::MotionSample& s = rec.sample();
  const int ne = sys.n_eta(), n = sys.n();
  const Eigen::Quaterniond quat(y[sys.quat_at()], y[sys.quat_at() + 1], y[sys.quat_at() + 2], y[sys.quat_at() + 3]);
  s.attitude = quat.normalized().toRotationMatrix();
  s.planned_attitude = LabReference(plan, t).attitude.toRotationMatrix();
  const Vec3 w = y.segment<3>(sys.w_at()), dw = ydot.segment<3>(sys.w_at());
  s.angular_velocity = w;
  s.angular_acceleration = dw;
  const Vec3 B = pivot + sys.JointDisplacement(y), dB = lab.psi_B * y.segment(sys.etad_at(), ne),
             ddB = lab.psi_B * ydot.segment(sys.etad_at(), ne);
  s.origin = B - s.attitude * pivot;
  s.velocity = s.attitude.transpose() * dB - w.cross(pivot);
  s.acceleration = s.attitude.transpose() * ddB - dw.cross(pivot) - w.cross(w.cross(pivot));
  auto fe = [&lab](const Vec& v) { return lab.basis.size() ? Vec(lab.basis * v) : v; };
  rec.SetElastic(fe(y.segment(sys.q_at(), n) - lab.q0), fe(y.segment(sys.qd_at(), n)), fe(ydot.segment(sys.qd_at(), n)));
  rec.Sample(t);
}

// The sample of the nonlinear free or orbiting state y (rates ydot of NonlinearFree), exact.
void SampleFree(const Plan& plan, const dynamics::NonlinearFree& sys, const Mat& Xc, double t, const Vec& y,
                const Vec& ydot, SchemeRecorder& rec) {
  model::MotionSample& s = rec.sample();
  const int n = sys.n();
  s.attitude = Eigen::Quaterniond(y[3], y[4], y[5], y[6]).normalized().toRotationMatrix();
  s.planned_attitude = (plan.orbit ? OrbitReference(plan, t) : FreeReference(plan, t)).attitude.toRotationMatrix();
  s.origin = y.segment<3>(dynamics::NonlinearFree::kR);
  const Vec3 V = y.segment<3>(sys.V_at()), w = y.segment<3>(sys.w_at());
  s.velocity = V;
  s.angular_velocity = w;
  s.acceleration = ydot.segment<3>(sys.V_at()) + w.cross(V);  // V is the body-frame velocity of O
  s.angular_acceleration = ydot.segment<3>(sys.w_at());
  auto fe = [&Xc](const Vec& v) { return Xc.size() ? Vec(Xc * v) : v; };
  rec.SetElastic(fe(y.segment(sys.q_at(), n)), fe(y.segment(sys.qd_at(), n)), fe(ydot.segment(sys.qd_at(), n)));
  rec.Sample(t);
}

}  // namespace

RunRecord RunLaboratory(const Plan& plan, const Built& built, const ProgressFn& progress) {
  const Scenario& s = *plan.scenario;
  const SimulationConfig& c = plan.simulation();
  RunRecord record = NewRecord(plan);
  const model::GravityEquilibrium eqm = model::SolveGravityEquilibrium(built.spacecraft(), s.environment.gravity);
  const dynamics::LabModel L = dynamics::BuildLabModel(built.spacecraft(), eqm, {c.modes, c.cable_modes});
  NoteLabCounts(c, L, record.notes);
  dynamics::NonlinearLabOptions opt;
  opt.damping_ratio = c.damping_ratio;
  opt.stiffening = plan.stiffening;
  dynamics::NonlinearLabOptions bare_opt;
  bare_opt.stiffening = plan.stiffening;
  dynamics::NonlinearLab bare(L, bare_opt);
  MomentTable moments;
  if (plan.reference.profile) {
    moments = LabShuttleMoment(plan, bare);
    opt.loads = [&moments](double t, const Eigen::Ref<const Vec>&, dynamics::Loads& l) { l.moment = moments.At(t); };
  }
  RecordLinearised(plan, [&](double t) { return dynamics::Linearize(bare, LabReference(plan, t)); },
                   "Eq. 52 (linearised from Eq. 32), x = [eta | beta | q]", record);
  dynamics::NonlinearLab sys(L, opt);
  record.setup_done = std::chrono::steady_clock::now();
  record.dof = sys.n_eta() + 3 + sys.n();
  Vec y0 = sys.Equilibrium();
  if (c.initial_mode_amplitude != 0)
    y0.segment(sys.q_at(), sys.n()) += c.initial_mode_amplitude * dynamics::ClampedAppendageModes(L.body, 1).col(0);
  y0.segment<3>(sys.w_at()) = c.initial_angular_velocity;
  const double E_rest = sys.Energy(sys.Equilibrium()), E0 = sys.Energy(y0) - E_rest;
  integrate::CvodeIntegrator cv(sys, plan.solver);
  SchemeRecorder rec(plan, built, record, 0, progress);
  Vec ydot(sys.size());
  auto sample = [&](double t, const Vec& y) {
    if (!rec.sampling()) return;
    sys.Rhs(t, y, ydot);
    SampleLab(plan, L, built.spacecraft().pivot(), sys, t, y, ydot, rec);
  };
  rec.Row(0, sys.VibrationEnergy(y0), E0, sys.JointDisplacement(y0).norm());
  sample(0, y0);
  const integrate::IntegrationResult res = cv.Integrate(0, y0, plan.output_times, [&](double t, const Vec& y) {
    const double E = sys.Energy(y) - E_rest;  // energy of the motion about the hanging state
    if (!plan.reference.profile && E0 > 0) record.energy_drift = std::max(record.energy_drift, std::abs(E - E0) / E0);
    rec.Row(t, sys.VibrationEnergy(y), E, sys.JointDisplacement(y).norm());
    sample(t, y);
    const Vec qr = y.segment(sys.q_at(), sys.n());
    rec.Track(t, L.basis.size() ? Vec(L.basis * qr) : qr);
  }, plan.step_bounds);
  ThrowIfFailed(res);
  AddStats(record.stats, cv.stats());
  return record;
}

namespace {

// The free body's initial state: at rest in free space, or at perigee (R along X, velocity
// along Y inertial, orbit normal Z), on the LVLH frame and turning with it, or inertial.
struct FreeStart {
  Vec3 R = Vec3::Zero(), V = Vec3::Zero(), w = Vec3::Zero();
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();
  double period = 0;
};

FreeStart StartOf(const Plan& plan) {
  const Scenario& s = *plan.scenario;
  FreeStart st;
  st.w = plan.simulation().initial_angular_velocity;
  if (!plan.orbit) return st;
  const double GM = s.model.units.earth_gm, e = s.environment.eccentricity;
  const double rp = s.model.units.earth_radius + s.environment.altitude, vp = std::sqrt(GM * (1 + e) / rp);
  st.R = Vec3(rp, 0, 0);
  if (s.environment.attitude == OrbitAttitude::kLvlh) {
    // x0 along the velocity (Y), z0 toward the Earth (-X), y0 = z0 x x0 (-Z); turning at the
    // orbit's angular rate about -y0.
    Mat3 C;
    C.col(0) = Vec3::UnitY();
    C.col(2) = -Vec3::UnitX();
    C.col(1) = C.col(2).cross(C.col(0));
    st.attitude = Eigen::Quaterniond(C);
    st.w += Vec3(0, -vp / rp, 0);
  }
  st.V = st.attitude.toRotationMatrix().transpose() * Vec3(0, vp, 0);
  const double a_orb = rp / (1 - e);
  st.period = 2 * std::numbers::pi * std::sqrt(a_orb * a_orb * a_orb / GM);
  return st;
}

// The angle of the body axes from the local vertical/local horizontal frame of state y.
double AngleFromLvlh(const dynamics::NonlinearFree& sys, const Vec& y) {
  const Mat3 Cib = Eigen::Quaterniond(y[3], y[4], y[5], y[6]).normalized().toRotationMatrix();
  const Vec3 R = y.segment<3>(dynamics::NonlinearFree::kR), Vi = Cib * y.segment<3>(sys.V_at());
  Mat3 Cl;
  Cl.col(2) = -R.normalized();
  Cl.col(1) = -R.cross(Vi).normalized();
  Cl.col(0) = Cl.col(1).cross(Cl.col(2));
  const double cos_angle = std::clamp(((Cl.transpose() * Cib).trace() - 1) / 2, -1.0, 1.0);
  return std::acos(cos_angle);
}

using LoadsFn = std::function<void(double, const Eigen::Ref<const Vec>&, dynamics::Loads&)>;

// The shuttle's loads: the zero-order resultants (Eq. 44) on the body, about O.
LoadsFn ZeroOrderLoads(const Plan& plan, const dynamics::InertiaIntegrals& in) {
  return [&plan, &in](double t, const Eigen::Ref<const Vec>&, dynamics::Loads& L) {
    dynamics::ReferenceMotion r;
    plan.reference.Motion(t, r);
    const Vec6 f = ZeroOrderResultant(in, r);
    L.force = f.head<3>();
    L.moment = f.tail<3>();
  };
}

// A scheme's loads: the zero-order resultant on the body as for the shuttle, plus the
// scheme's elastic forces Q_1 = H g(t) on q (reduced by the clamped modes), following the
// planned reference (open loop).
LoadsFn SchemeLoads(const Plan& plan, const dynamics::InertiaIntegrals& in, std::size_t k,
                    const maneuver::Actuation& act, const Mat& Hq) {
  if (!plan.reference.profile) return {};
  if (plan.schemes[k].type == maneuver::SchemeSpec::Type::kShuttle) return ZeroOrderLoads(plan, in);
  return [&plan, &act, &Hq, base = ZeroOrderLoads(plan, in)](double t, const Eigen::Ref<const Vec>& y,
                                                             dynamics::Loads& L) {
    base(t, y, L);
    dynamics::ReferenceMotion r;
    plan.reference.Motion(t, r);
    L.q.noalias() += Hq * act.Basis({r.dV + r.w.cross(r.V), r.w, r.dw});
  };
}

// One scheme of the nonlinear free-space or orbit run.
void IntegrateFreeScheme(const Plan& plan, const Built& built, const dynamics::InertiaIntegrals& iin, const Mat& Xc,
                         const FreeStart& st, const Vec& q0, std::size_t k, const ProgressFn& progress,
                         RunRecord& record) {
  const maneuver::Actuation act(built.spacecraft(), plan.schemes[k], plan.reference.P);
  const Mat Hq = Xc.size() ? Mat(Xc.transpose() * act.H()) : act.H();
  dynamics::NonlinearFreeOptions opt;
  opt.damping_ratio = plan.simulation().damping_ratio;
  opt.stiffening = plan.stiffening;
  if (plan.orbit) opt.earth_gm = plan.scenario->model.units.earth_gm;
  opt.loads = SchemeLoads(plan, iin, k, act, Hq);
  dynamics::NonlinearFree sys(iin, opt);
  const Vec y0 = dynamics::MakeFreeState(sys, st.R, st.attitude, q0, st.V, st.w, Vec());
  const double E0 = sys.Energy(y0);
  const Vec3 H0 = sys.AngularMomentum(y0);
  integrate::CvodeIntegrator cv(sys, plan.solver);
  SchemeRecorder rec(plan, built, record, k, progress);
  Vec ydot(sys.size());
  auto sample = [&](double t, const Vec& y) {
    if (!rec.sampling()) return;
    if (!plan.orbit) {  // the scheme's loads, open loop on the plan (in orbit gravity acts too: not given)
      dynamics::ReferenceMotion r;
      plan.reference.Motion(t, r);
      rec.sample().f_external = act.Loads({r.dV + r.w.cross(r.V), r.w, r.dw});
    }
    sys.Rhs(t, y, ydot);
    SampleFree(plan, sys, Xc, t, y, ydot, rec);
  };
  rec.Row(0, sys.VibrationEnergy(y0), E0, H0.norm());
  // Residual vibration (free space): the state in hybrid coordinates, v = [V | omega | q'].
  std::optional<ResidualMeter> meter;
  if (!plan.orbit) meter.emplace(MakeResidualMeter(built, kResidualModes, "the lowest pre-maneuver modes"));
  if (meter) rec.scheme().residual = meter->NewRecord();
  Vec v(6 + built.integrals().n);
  auto residual = [&](const Vec& y) {
    if (!meter) return;
    const auto qr = y.segment(sys.q_at(), sys.n()), qrd = y.segment(sys.qd_at(), sys.n());
    v << y.segment<3>(sys.V_at()), y.segment<3>(sys.w_at()), Xc.size() ? Vec(Xc * qrd) : Vec(qrd);
    meter->Row(Xc.size() ? Vec(Xc * qr) : Vec(qr), v, rec.scheme().residual);
  };
  residual(y0);
  sample(0, y0);
  const integrate::IntegrationResult res = cv.Integrate(0, y0, plan.output_times, [&](double t, const Vec& y) {
    residual(y);
    sample(t, y);
    const double E = sys.Energy(y);
    const Vec3 H = sys.AngularMomentum(y);
    if (plan.orbit) record.orbit->max_lvlh_angle = std::max(record.orbit->max_lvlh_angle, AngleFromLvlh(sys, y));
    if (!plan.reference.profile) {
      record.energy_drift = std::max(record.energy_drift, std::abs(E - E0) / std::abs(E0));
      record.momentum_drift = std::max(record.momentum_drift, (H - H0).norm() / H0.norm());
    }
    rec.Row(t, sys.VibrationEnergy(y), E, H.norm());
    const Vec qr = y.segment(sys.q_at(), sys.n());
    rec.Track(t, Xc.size() ? Vec(Xc * qr) : qr);
  }, plan.step_bounds);
  ThrowIfFailed(res);
  AddStats(record.stats, cv.stats());
}

// One scheme of a nonlinear run with a prescribed drive: the elastic state under the rigid
// motion given (free space: FreeReference; orbit: OrbitReference), the scheme's elastic forces
// Q_1 = H g(t) on q; the drive supplies the rest, recorded.
void IntegratePrescribedScheme(const Plan& plan, const Built& built, const dynamics::InertiaIntegrals& iin,
                               const Mat& Xc, const Vec& q0, std::size_t k, const ProgressFn& progress,
                               RunRecord& record) {
  const maneuver::Actuation act(built.spacecraft(), plan.schemes[k]);
  const Mat Hq = Xc.size() ? Mat(Xc.transpose() * act.H()) : act.H();
  dynamics::NonlinearFreeOptions opt;
  opt.damping_ratio = plan.simulation().damping_ratio;
  opt.stiffening = plan.stiffening;
  if (plan.orbit) opt.earth_gm = plan.scenario->model.units.earth_gm;
  if (plan.schemes[k].type != maneuver::SchemeSpec::Type::kShuttle)
    opt.loads = [&plan, &act, &Hq](double t, const Eigen::Ref<const Vec>&, dynamics::Loads& L) {
      dynamics::ReferenceMotion r;
      plan.reference.Motion(t, r);
      L.q.noalias() += Hq * act.Basis({r.dV + r.w.cross(r.V), r.w, r.dw});
    };
  dynamics::NonlinearPrescribed sys(iin, opt, [&plan](double t, dynamics::RigidReference& r) {
    r = plan.orbit ? OrbitReference(plan, t) : FreeReference(plan, t);
  });
  Vec y0 = Vec::Zero(sys.size());
  y0.head(sys.n()) = q0;
  integrate::CvodeIntegrator cv(sys, plan.solver);
  SchemeRecorder rec(plan, built, record, k, progress);
  Vec full, ydot(sys.size());
  auto row = [&](double t, const Vec& y) {
    sys.FullState(t, y, full);
    const dynamics::NonlinearFree& free = sys.free();
    rec.Row(t, free.VibrationEnergy(full), free.Energy(full), free.AngularMomentum(full).norm());
    const Vec6 at_O = sys.Drive(t, y);
    rec.Drive(at_O);
    if (!rec.sampling()) return;
    if (!plan.orbit) {  // the scheme's loads on the structure; on the body, the drive's at O
      dynamics::ReferenceMotion m;
      plan.reference.Motion(t, m);
      rec.sample().f_external = act.Loads({m.dV + m.w.cross(m.V), m.w, m.dw});
      rec.sample().f_external.segment<6>(built.spacecraft().body_dof()) = at_O;
    }
    // The rigid motion is the reference itself; the elastic accelerations from the right side.
    const dynamics::RigidReference r = plan.orbit ? OrbitReference(plan, t) : FreeReference(plan, t);
    model::MotionSample& s = rec.sample();
    s.attitude = s.planned_attitude = r.attitude.toRotationMatrix();
    s.origin = r.R;
    s.velocity = r.V;
    s.acceleration = r.dV + r.w.cross(r.V);
    s.angular_velocity = r.w;
    s.angular_acceleration = r.dw;
    sys.Rhs(t, y, ydot);
    const int n = sys.n();
    auto fe = [&Xc](const Vec& v) { return Xc.size() ? Vec(Xc * v) : v; };
    rec.SetElastic(fe(y.head(n)), fe(y.tail(n)), fe(ydot.tail(n)));
    rec.Sample(t);
  };
  row(0, y0);
  const integrate::IntegrationResult res = cv.Integrate(0, y0, plan.output_times, [&](double t, const Vec& y) {
    row(t, y);
    if (plan.orbit) record.orbit->max_lvlh_angle = std::max(record.orbit->max_lvlh_angle, AngleFromLvlh(sys.free(), full));
    const Vec qr = y.head(sys.n());
    rec.Track(t, Xc.size() ? Vec(Xc * qr) : qr);
  }, plan.step_bounds);
  ThrowIfFailed(res);
  AddStats(record.stats, cv.stats());
}

}  // namespace

RunRecord RunNonlinear(const Plan& plan, const Built& built, const ProgressFn& progress) {
  const SimulationConfig& c = plan.simulation();
  const dynamics::InertiaIntegrals& ii = built.integrals();
  RunRecord record = NewRecord(plan);
  const Mat Xc = c.modes > 0 ? dynamics::ClampedAppendageBasis(ii, c.modes) : Mat();
  if (c.modes > 0) NoteRaisedCount(record.notes, "simulation.modes", c.modes, static_cast<int>(Xc.cols()));
  const dynamics::InertiaIntegrals iin = c.modes > 0 ? dynamics::Project(ii, Xc) : ii;
  record.setup_done = std::chrono::steady_clock::now();
  record.dof = plan.prescribed ? iin.n : 6 + iin.n;  // prescribed: the rigid motion is given
  Vec q0 = Vec::Zero(iin.n);
  if (c.initial_mode_amplitude != 0) q0 = c.initial_mode_amplitude * dynamics::ClampedAppendageModes(iin, 1).col(0);
  const FreeStart start = StartOf(plan);
  if (plan.orbit) {
    record.orbit = RunRecord::Orbit{start.period, 0.0};
    if (!c.export_times.empty() || !c.eigen_times.empty()) {
      dynamics::NonlinearFreeOptions bare_opt;
      bare_opt.earth_gm = plan.scenario->model.units.earth_gm;
      bare_opt.stiffening = plan.stiffening;
      dynamics::NonlinearFree bare(iin, bare_opt);
      RecordLinearised(plan, [&](double t) { return dynamics::Linearize(bare, OrbitReference(plan, t)); },
                       "Eq. 50 with the orbit's gravity terms (linearised from Eq. 18), x = [R_1 | beta | q]", record);
    }
  }
  for (std::size_t k = 0; k < plan.schemes.size(); ++k)
    if (plan.prescribed) IntegratePrescribedScheme(plan, built, iin, Xc, q0, k, progress, record);
    else IntegrateFreeScheme(plan, built, iin, Xc, start, q0, k, progress, record);
  return record;
}

}  // namespace scole::sim::jobs
