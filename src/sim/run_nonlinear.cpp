// The nonlinear equations of motion integrated with CVODE: the laboratory article (Eq. 32,
// nonlinear_lab.hpp) and the free or orbiting spacecraft (Eq. 18, nonlinear_free.hpp).
#include <algorithm>
#include <cmath>

#include "scole/dynamics/nonlinear_lab.hpp"
#include "scole/model/statics.hpp"
#include "sim/format.hpp"
#include "sim/job.hpp"

namespace scole::sim::detail {

void Job::RunLaboratory() {
  const model::GravityEquilibrium eqm = model::SolveGravityEquilibrium(sc, s.environment.gravity);
  const dynamics::LabModel L = dynamics::BuildLabModel(sc, eqm, {c.modes, c.cable_modes});
  dynamics::NonlinearLabOptions opt;
  opt.damping_ratio = c.damping_ratio;
  // Shuttle-only actuation in the laboratory: the moment that makes the rigid reference exact
  // for the hanging (sagged) structure (Eq. 47: inertia, gyroscopic and gravity terms), from
  // the linearisation's zero-order resultant, tabulated on the output grid and interpolated.
  dynamics::NonlinearLab bare(L, {});
  std::vector<double> mt;
  std::vector<Vec3> mm;
  if (ref.profile) {
    const Vec y_rest = bare.Equilibrium();
    for (int i = 0; i <= 4 * steps; ++i) {
      const double t = t_end * i / (4 * steps);
      const dynamics::RigidReference r = LabReference(t);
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
      mt.push_back(t);
      mm.push_back(M.block(ne, ne, 3, 3) * r.dw - z.segment<3>(ne));
    }
    opt.loads = [&mt, &mm](double t, const Eigen::Ref<const Vec>&, dynamics::Loads& l) {
      const double u = std::clamp(t, mt.front(), mt.back());
      const auto it = std::upper_bound(mt.begin(), mt.end(), u);
      const std::size_t k = std::min<std::size_t>(std::max<std::ptrdiff_t>(it - mt.begin(), 1), mt.size() - 1);
      const double frac = (u - mt[k - 1]) / (mt[k] - mt[k - 1]);
      l.moment = (1 - frac) * mm[k - 1] + frac * mm[k];
    };
  }
  LinearizedOutputs([&](double t) { return dynamics::Linearize(bare, LabReference(t)); },
                     "Eq. 52 (linearised from Eq. 32), x = [eta | beta | q]");
  dynamics::NonlinearLab sys(L, opt);
  SetupDone();
  dof = sys.n_eta() + 3 + sys.n();
  Vec y0 = sys.Equilibrium();
  if (c.initial_mode_amplitude != 0)
    y0.segment(sys.q_at(), sys.n()) += c.initial_mode_amplitude * dynamics::ClampedAppendageModes(L.body, 1).col(0);
  y0.segment<3>(sys.w_at()) = c.initial_angular_velocity;
  const double E_rest = sys.Energy(sys.Equilibrium()), E0 = sys.Energy(y0) - E_rest;
  integrate::CvodeIntegrator cv(sys, co);
  Row(0, sys.VibrationEnergy(y0), E0, sys.JointDisplacement(y0).norm());
  res = cv.Integrate(0, y0, times, [&](double t, const Vec& y) {
    const double E = sys.Energy(y) - E_rest;  // energy of the motion about the hanging state
    if (!ref.profile && E0 > 0) dE = std::max(dE, std::abs(E - E0) / E0);
    Row(t, sys.VibrationEnergy(y), E, sys.JointDisplacement(y).norm());
    const Vec qr = y.segment(sys.q_at(), sys.n());
    Track(L.basis.size() ? Vec(L.basis * qr) : qr);
  });
  stats = cv.stats();
}

void Job::RunNonlinear() {
  const Mat Xc = c.modes > 0 ? dynamics::ClampedAppendageModes(ii, c.modes) : Mat();
  const dynamics::InertiaIntegrals iin = c.modes > 0 ? dynamics::Project(ii, Xc) : ii;
  dynamics::NonlinearFreeOptions opt;
  opt.damping_ratio = c.damping_ratio;
  if (orbit) opt.earth_gm = s.model.units.earth_gm;
  if (ref.profile) opt.loads = ZeroOrder(iin);
  SetupDone();
  dof = 6 + iin.n;
  Vec q0 = Vec::Zero(iin.n);
  if (c.initial_mode_amplitude != 0) q0 = c.initial_mode_amplitude * dynamics::ClampedAppendageModes(iin, 1).col(0);
  Vec3 R0 = Vec3::Zero(), V0 = Vec3::Zero(), w0 = c.initial_angular_velocity;
  Eigen::Quaterniond att = Eigen::Quaterniond::Identity();
  if (orbit) {
    // At perigee: R along X, velocity along Y (inertial), orbit normal Z.
    const double GM = s.model.units.earth_gm, e = s.environment.eccentricity;
    const double rp = s.model.units.earth_radius + s.environment.altitude, vp = std::sqrt(GM * (1 + e) / rp);
    R0 = Vec3(rp, 0, 0);
    if (s.environment.attitude == OrbitAttitude::kLvlh) {
      // x0 along the velocity (Y), z0 toward the Earth (-X), y0 = z0 x x0 (-Z); turning at
      // the orbit's angular rate about -y0.
      Mat3 C;
      C.col(0) = Vec3::UnitY();
      C.col(2) = -Vec3::UnitX();
      C.col(1) = C.col(2).cross(C.col(0));
      att = Eigen::Quaterniond(C);
      w0 += Vec3(0, -vp / rp, 0);
    }
    V0 = att.toRotationMatrix().transpose() * Vec3(0, vp, 0);
    const double a_orb = rp / (1 - e);
    const double period = 2 * 3.14159265358979323846 * std::sqrt(a_orb * a_orb * a_orb / GM);
    orbit_report = "orbit: perigee altitude " + Fmt("%.6g", s.environment.altitude) + " " + s.model.units.length +
                   ", e = " + Fmt("%.4g", e) + ", period " + Fmt("%.2f", period) + " s\n";
  }
  if (orbit && (!c.export_times.empty() || !c.eigen_times.empty())) {
    dynamics::NonlinearFreeOptions bare_opt;
    bare_opt.earth_gm = s.model.units.earth_gm;
    auto bare = std::make_shared<dynamics::NonlinearFree>(iin, bare_opt);
    LinearizedOutputs([&](double t) { return dynamics::Linearize(*bare, OrbitReference(t)); },
                       "Eq. 50 with the orbit's gravity terms (linearised from Eq. 18), x = [R_1 | beta | q]");
  }
  // One integration per actuation scheme (free space): the zero-order resultant on the
  // body as for the shuttle, plus the scheme's elastic forces Q_1 = H g(t) on q (reduced by
  // the clamped modes), following the planned reference in time (open loop).
  for (cur = 0; cur < schemes.size(); ++cur) {
  const maneuver::Actuation act(sc, schemes[cur]);
  const Mat Hq = Xc.size() ? Mat(Xc.transpose() * act.H()) : act.H();
  opt.loads = ref.profile ? ZeroOrder(iin) : decltype(opt.loads)();
  if (ref.profile && schemes[cur].type != maneuver::SchemeSpec::Type::kShuttle)
    opt.loads = [&, base = ZeroOrder(iin)](double t, const Eigen::Ref<const Vec>& y, dynamics::Loads& L) {
      base(t, y, L);
      dynamics::ReferenceMotion r;
      ref.Motion(t, r);
      L.q.noalias() += Hq * act.Basis({r.dV + r.w.cross(r.V), r.w, r.dw});
    };
  dynamics::NonlinearFree sys(iin, opt);
  const Vec y0 = dynamics::MakeFreeState(sys, R0, att, q0, V0, w0, Vec());
  const double E0 = sys.Energy(y0);
  const Vec3 H0 = sys.AngularMomentum(y0);
  integrate::CvodeIntegrator cv(sys, co);
  Row(0, sys.VibrationEnergy(y0), E0, H0.norm());
  res = cv.Integrate(0, y0, times, [&](double t, const Vec& y) {
    const double E = sys.Energy(y);
    const Vec3 H = sys.AngularMomentum(y);
    if (orbit) {  // attitude against the local vertical/local horizontal frame
      const Mat3 Cib = Eigen::Quaterniond(y[3], y[4], y[5], y[6]).normalized().toRotationMatrix();
      const Vec3 R = y.segment<3>(dynamics::NonlinearFree::kR), Vi = Cib * y.segment<3>(sys.V_at());
      Mat3 Cl;
      Cl.col(2) = -R.normalized();
      Cl.col(1) = -R.cross(Vi).normalized();
      Cl.col(0) = Cl.col(1).cross(Cl.col(2));
      const double cos_angle = std::clamp(((Cl.transpose() * Cib).trace() - 1) / 2, -1.0, 1.0);
      lvlh_angle = std::max(lvlh_angle, std::acos(cos_angle));
    }
    if (!ref.profile) {
      dE = std::max(dE, std::abs(E - E0) / std::abs(E0));
      dH = std::max(dH, (H - H0).norm() / H0.norm());
    }
    Row(t, sys.VibrationEnergy(y), E, H.norm());
    const Vec qr = y.segment(sys.q_at(), sys.n());
    Track(Xc.size() ? Vec(Xc * qr) : qr);
  });
  if (!res.ok) break;
  Add(cv.stats());
  }
  cur = 0;
}

}  // namespace scole::sim::detail
