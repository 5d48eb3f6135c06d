#include "scole/sim/simulation_job.hpp"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <sstream>

#include "sim/format.hpp"

#include "scole/dynamics/first_order.hpp"
#include "scole/dynamics/nonlinear_free.hpp"
#include "scole/dynamics/linearize.hpp"
#include "scole/dynamics/nonlinear_lab.hpp"
#include "scole/model/statics.hpp"
#include "scole/maneuver/actuation.hpp"
#include "scole/maneuver/profile.hpp"
#include "scole/sim/pictures.hpp"

namespace scole::sim {
namespace {

using detail::Fmt;

// The zero-order motion: rotation theta(t) about axis e through point P (body frame).
// Translation (Eq. 61): theta is the distance travelled along e, no rotation.
struct Reference {
  std::unique_ptr<maneuver::RotationProfile> profile;
  Vec3 e = Vec3::UnitX(), P = Vec3::Zero();
  bool translation = false;
  maneuver::AxisState At(double t) const { return profile ? profile->At(t) : maneuver::AxisState{}; }
  void Motion(double t, dynamics::ReferenceMotion& r) const {
    const maneuver::AxisState a = At(t);
    if (translation) {
      r.w.setZero();
      r.dw.setZero();
      r.V = a.rate * e;
      r.dV = a.accel * e;
      return;
    }
    r.w = a.rate * e;
    r.dw = a.accel * e;
    r.V = -r.w.cross(P);  // O turns about P
    r.dV = -r.dw.cross(P);
  }
};

// Matrix Market "array" (dense, column-major) with a comment line.
std::string MatrixMarket(const Mat& A, const std::string& comment) {
  std::string s = "%%MatrixMarket matrix array real general\n% " + comment + "\n";
  s += std::to_string(A.rows()) + " " + std::to_string(A.cols()) + "\n";
  char b[40];
  for (Eigen::Index c = 0; c < A.cols(); ++c)
    for (Eigen::Index r = 0; r < A.rows(); ++r) {
      std::snprintf(b, sizeof b, "%.17g\n", A(r, c));
      s += b;
    }
  return s;
}

}  // namespace

SimulationJobResult RunSimulationJob(const Scenario& s, const ProgressFn& progress) {
  const SimulationConfig& c = *s.simulation;
  const auto wall0 = std::chrono::steady_clock::now();  // setup (model, integrals, modes) included
  const bool lab = s.environment.type == EnvironmentType::kLaboratory;
  const bool orbit = s.environment.type == EnvironmentType::kOrbit;
  const model::Spacecraft sc = model::Spacecraft::Build(s.model, {lab, s.environment.gravity});
  // About O, or B; the stiffening basis only when consistent stiffening is asked for.
  const dynamics::InertiaIntegrals ii = dynamics::ComputeInertiaIntegrals(sc, c.consistent_stiffening);
  const model::MassProperties mp = sc.Mass();

  Reference ref;
  const ManeuverConfig& m = s.maneuver;
  ref.e = m.axis;
  ref.P = (m.about == "center_of_mass") ? mp.center_of_mass : s.model.FindPoint(m.about)->x;
  if (lab) ref.P = sc.pivot();  // the joint B (placed by the model's suspension)
  ref.translation = m.translation;
  // The rigid inertia the profile drives: about the axis through P, or the mass (translation).
  const double I_axis = m.translation ? mp.mass : m.axis.dot(mp.InertiaAbout(ref.P) * m.axis);
  const maneuver::BangBang* bang = nullptr;
  if (m.type == ManeuverConfig::Type::kBangBang) {
    auto b = std::make_unique<maneuver::BangBang>(I_axis, m.angle, m.max_moment, m.actuator_rate, m.sample_period);
    bang = b.get();
    ref.profile = std::move(b);
  }
  if (m.type == ManeuverConfig::Type::kCycloid)
    ref.profile = std::make_unique<maneuver::Cycloid>(I_axis, m.angle, m.duration);
  else if (m.type == ManeuverConfig::Type::kTable)
    ref.profile = std::make_unique<maneuver::TableProfile>(I_axis, m.table_time, m.table_angle);
  const double t_man = ref.profile ? ref.profile->final_time() : 0.0;
  const double t_end = c.duration > 0 ? c.duration : t_man + 2.0;

  integrate::CvodeOptions co;
  co.method = c.method == "adams" ? integrate::Method::kAdams : integrate::Method::kBdf;
  co.rtol = c.rtol;
  co.atol = c.atol;
  co.max_order = c.max_order;
  co.Validate();
  const dynamics::Stiffening stiff =
      c.consistent_stiffening ? dynamics::Stiffening::kConsistent : dynamics::Stiffening::kConventional;

  std::vector<double> times;
  const int steps = std::max(1, static_cast<int>(std::round(t_end / c.output_step)));
  for (int i = 1; i <= steps; ++i) times.push_back(t_end * i / steps);

  const bool nonlinear = c.equations == SimulationConfig::Equations::kNonlinear;
  // The actuation schemes compared on this maneuver (one integration each); "shuttle" alone
  // when none is configured. The nonlinear and linearised orbit/laboratory runs are shuttle-only.
  std::vector<maneuver::SchemeSpec> schemes = s.actuation.schemes;
  if (schemes.empty()) schemes.push_back({"shuttle", maneuver::SchemeSpec::Type::kShuttle, {}});
  // What every run records at each output time, per scheme (index `cur`).
  struct SchemeRecord {
    std::vector<double> energy, control;  // vibration energy; RSS modal force of the actuators
    double max_defl = 0, max_rot = 0;     // validity guard
    double peak_command = 0;              // discrete: largest |u_j|
    std::vector<std::pair<std::string, double>> peak_commands;
    SchemeMotion motion;                  // for the pictures
  };
  std::vector<SchemeRecord> rec(schemes.size());
  // The deformed shapes are kept only for pictures that draw them.
  const bool record_motion = s.pictures && (!s.pictures->timelapse.times.empty() ||
                                            !s.pictures->frames.times.empty() || s.pictures->paraview);
  std::size_t cur = 0;
  std::vector<double> out_t, tot_energy, momentum, tangential, centrifugal;
  double dE = 0, dH = 0, peak_rate = 0;
  auto row = [&](double t, double evib, double etot, double H) {
    if (cur == 0) {
      out_t.push_back(t);
      tot_energy.push_back(etot);
      momentum.push_back(H);
      peak_rate = std::max(peak_rate, std::abs(ref.At(t).rate));
    }
    rec[cur].energy.push_back(evib);
    if (progress) progress(t + cur * t_end, t_end * schemes.size());
  };
  integrate::IntegrationResult res;
  integrate::CvodeStats stats;
  double setup = 0;  // building the equations (modes, projections), before integration
  int dof = 0;
  // Validity guard: the largest elastic translation and rotation of any appendage node over
  // the run, from the FE coordinates q (the equations assume both small).
  const SpMat Pq = sc.T_deform().middleCols(sc.q_offset(), sc.num_q());
  double span = 0;
  for (int i = 0; i < sc.mesh().num_nodes(); ++i)
    if (sc.roles()[i] == model::NodeRole::kAppendage) span = std::max(span, (sc.mesh().nodes[i] - sc.pivot()).norm());
  Vec u_full(sc.num_full());
  auto track = [&](const Vec& q_fe) {
    u_full = Pq * q_fe;
    for (int i = 0; i < sc.mesh().num_nodes(); ++i) {
      if (sc.roles()[i] != model::NodeRole::kAppendage) continue;
      rec[cur].max_defl = std::max(rec[cur].max_defl, u_full.segment<3>(6 * i).norm());
      rec[cur].max_rot = std::max(rec[cur].max_rot, u_full.segment<3>(6 * i + 3).norm());
    }
  };
  auto vib = [&](const Eigen::Ref<const Vec>& q, const Eigen::Ref<const Vec>& qd) {
    return 0.5 * q.dot(ii.K_A * q) + 0.5 * qd.dot(ii.M_A * qd);
  };
  // Shuttle-only actuation: the zero-order resultants (Eq. 44) of the rigid maneuver, on the
  // body (about the pivot: O, or B in the laboratory where V = 0).
  auto zero_order = [&](const dynamics::InertiaIntegrals& in) {
    return [&ref, &in](double t, const Eigen::Ref<const Vec>&, dynamics::Loads& L) {
      dynamics::ReferenceMotion r;
      ref.Motion(t, r);
      const Vec3 p0 = in.m * r.V + r.w.cross(in.S0), h0 = in.S0.cross(r.V) + in.I0 * r.w;
      L.force = in.m * r.dV - in.S0.cross(r.dw) + r.w.cross(p0);
      L.moment = in.S0.cross(r.dV) + in.I0 * r.dw + r.w.cross(h0) + r.V.cross(p0);
    };
  };
  // The rigid references of the linearisations. Laboratory: the article turning about B,
  // attitude exp(theta e).
  auto lab_reference = [&ref](double t) {
    const maneuver::AxisState a = ref.At(t);
    dynamics::RigidReference r;
    r.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(a.angle, ref.e));
    r.w = a.rate * ref.e;
    r.dw = a.accel * ref.e;
    return r;
  };
  // Orbit: O on the Keplerian orbit through the initial state (perigee at t = 0), the body on
  // the LVLH (or inertial) frame turned by the maneuver theta(t) e.
  auto orbit_reference = [&]() {
    // The rigid reference: O on the Keplerian orbit through the initial state (perigee at
    // t = 0), the body on the LVLH (or inertial) frame turned by the maneuver theta(t) e.
    const double GM = s.model.units.earth_gm, e = s.environment.eccentricity;
    const double rp = s.model.units.earth_radius + s.environment.altitude, a_orb = rp / (1 - e);
    const double p_orb = a_orb * (1 - e * e), n_mean = std::sqrt(GM / (a_orb * a_orb * a_orb)),
                 h = std::sqrt(GM * p_orb);
    const bool lvlh = s.environment.attitude == "lvlh";
    return [=, &ref](double t) {
      double E = n_mean * t;  // Kepler's equation by Newton
      for (int it = 0; it < 50; ++it) {
        const double step = (E - e * std::sin(E) - n_mean * t) / (1 - e * std::cos(E));
        E -= step;
        if (std::abs(step) < 1e-15) break;
      }
      const double nu = 2 * std::atan2(std::sqrt(1 + e) * std::sin(E / 2), std::sqrt(1 - e) * std::cos(E / 2));
      const double r = p_orb / (1 + e * std::cos(nu)), vr = std::sqrt(GM / p_orb);
      const Vec3 R(r * std::cos(nu), r * std::sin(nu), 0), Rd(-vr * std::sin(nu), vr * (e + std::cos(nu)), 0);
      const Vec3 Rdd = -GM * R / (r * r * r);
      const double rdot = vr * e * std::sin(nu), wo = h / (r * r), dwo = -2 * h * rdot / (r * r * r);
      Mat3 Cl = Mat3::Identity();  // LVLH -> inertial: x along the local horizontal, z down
      Vec3 wl = Vec3::Zero(), dwl = Vec3::Zero();
      if (lvlh) {
        Cl.col(2) = -R.normalized();
        Cl.col(1) = -Vec3::UnitZ();
        Cl.col(0) = Cl.col(1).cross(Cl.col(2));
        wl = Vec3(0, -wo, 0);
        dwl = Vec3(0, -dwo, 0);
      }
      const maneuver::AxisState man = ref.At(t);
      const Mat3 Rm = Eigen::AngleAxisd(man.angle, ref.e).toRotationMatrix();
      dynamics::RigidReference out;
      out.attitude = Eigen::Quaterniond(Cl * Rm);
      out.R = R;
      const Mat3 Cbi = (Cl * Rm).transpose();
      out.w = Rm.transpose() * wl + man.rate * ref.e;
      out.dw = Rm.transpose() * dwl - (man.rate * ref.e).cross(Rm.transpose() * wl) + man.accel * ref.e;
      out.V = Cbi * Rd;
      out.dV = Cbi * Rdd - out.w.cross(out.V);
      return out;
    };
  }();
  std::string orbit_report;
  io::Json eigen_json;            // eigen_history (first-order runs with eigenvalues_at)
  Mat eig_re, eig_fr;             // and its tables, for the plots
  std::ostringstream eigen_csv;
  double lvlh_angle = 0;  // orbit: largest angle between the body and the LVLH frame [rad]
  std::vector<std::pair<std::string, std::string>> exported;  // matrices-*.mtx
  // Frozen eigenvalues at c.eigen_times from the matrices at each time (Tables 5-6).
  auto eigen_history = [&](const std::function<void(double, Mat&, Mat&, Mat&)>& matrices, int ndof) {
    const int nt = static_cast<int>(c.eigen_times.size());
    Mat re = Mat::Constant(nt, c.eigen_count, std::numeric_limits<double>::quiet_NaN()), fr = re;
    Mat M, G, K;
    for (int it = 0; it < nt; ++it) {
      const double t = c.eigen_times[it];
      matrices(t, M, G, K);
      const dynamics::ModalEigenvalues ev = dynamics::FrozenEigenvalues(M, G, K, c.eigen_count);
      re.row(it).head(ev.real_parts.size()) = ev.real_parts.transpose();
      fr.row(it).head(ev.frequencies_hz.size()) = ev.frequencies_hz.transpose();
      eigen_csv << Fmt("%.6g", t);
      for (int i = 0; i < ev.real_parts.size(); ++i)
        eigen_csv << "," << Fmt("%.9g", ev.real_parts[i]) << "," << Fmt("%.9g", ev.frequencies_hz[i]);
      eigen_csv << "\n";
    }
    eig_re = re;
    eig_fr = fr;
    eigen_json["times"] = c.eigen_times;
    eigen_json["real_parts"] = re;
    eigen_json["frequencies_hz"] = fr;
    eigen_json["equations"] = ToString(c.equations);
    eigen_json["dof"] = ndof;
  };
  // Matrix Market files of Eq. 50 at time t.
  auto export_matrices = [&](double t, const Mat& M, const Mat& G, const Mat& KS, const Mat& KNS, const Vec& F,
                             const std::string& what_eq) {
    const std::string tag = "matrices-t" + Fmt("%.4f", t) + "-";
    const std::string what = " of " + what_eq + " at t = " + Fmt("%.6g", t) + " s, " + s.model.units.name;
    exported.emplace_back(tag + "M.mtx", MatrixMarket(M, "M" + what));
    exported.emplace_back(tag + "G.mtx", MatrixMarket(G, "G" + what));
    exported.emplace_back(tag + "K_S.mtx", MatrixMarket(KS, "K_S" + what));
    exported.emplace_back(tag + "K_NS.mtx", MatrixMarket(KNS, "K_NS" + what));
    exported.emplace_back(tag + "F.mtx", MatrixMarket(F, "F* (maneuver forcing)" + what));
  };
  // The nonlinear equations linearised along the rigid reference (linearize.hpp): exports and
  // eigenvalues in orbit and in the laboratory.
  auto linearized_outputs = [&](const std::function<dynamics::LinearizedMatrices(double)>& at,
                                const std::string& what_eq) {
    for (double t : c.export_times) {
      const dynamics::LinearizedMatrices L = at(t);
      export_matrices(t, L.M, L.G, L.K_S, L.K_NS, L.F, what_eq);
    }
    if (!c.eigen_times.empty())
      eigen_history(
          [&](double t, Mat& M, Mat& G, Mat& K) {
            const dynamics::LinearizedMatrices L = at(t);
            M = L.M;
            G = L.G;
            K = L.K_S + L.K_NS;
          },
          0);
  };
  if (nonlinear && lab) {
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
        const dynamics::RigidReference r = lab_reference(t);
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
    linearized_outputs([&](double t) { return dynamics::Linearize(bare, lab_reference(t)); },
                       "Eq. 52 (linearised from Eq. 32), x = [eta | beta | q]");
    dynamics::NonlinearLab sys(L, opt);
    setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    dof = sys.n_eta() + 3 + sys.n();
    Vec y0 = sys.Equilibrium();
    if (c.initial_mode_amplitude != 0)
      y0.segment(sys.q_at(), sys.n()) += c.initial_mode_amplitude * dynamics::ClampedAppendageModes(L.body, 1).col(0);
    y0.segment<3>(sys.w_at()) = c.initial_angular_velocity;
    const double E_rest = sys.Energy(sys.Equilibrium()), E0 = sys.Energy(y0) - E_rest;
    integrate::CvodeIntegrator cv(sys, co);
    row(0, sys.VibrationEnergy(y0), E0, sys.JointDisplacement(y0).norm());
    res = cv.Integrate(0, y0, times, [&](double t, const Vec& y) {
      const double E = sys.Energy(y) - E_rest;  // energy of the motion about the hanging state
      if (!ref.profile && E0 > 0) dE = std::max(dE, std::abs(E - E0) / E0);
      row(t, sys.VibrationEnergy(y), E, sys.JointDisplacement(y).norm());
      const Vec qr = y.segment(sys.q_at(), sys.n());
      track(L.basis.size() ? Vec(L.basis * qr) : qr);
    });
    stats = cv.stats();
  } else if (nonlinear) {
    const Mat Xc = c.modes > 0 ? dynamics::ClampedAppendageModes(ii, c.modes) : Mat();
    const dynamics::InertiaIntegrals iin = c.modes > 0 ? dynamics::Project(ii, Xc) : ii;
    dynamics::NonlinearFreeOptions opt;
    opt.damping_ratio = c.damping_ratio;
    if (orbit) opt.earth_gm = s.model.units.earth_gm;
    if (ref.profile) opt.loads = zero_order(iin);
    setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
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
      if (s.environment.attitude == "lvlh") {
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
      linearized_outputs([&](double t) { return dynamics::Linearize(*bare, orbit_reference(t)); },
                         "Eq. 50 with the orbit's gravity terms (linearised from Eq. 18), x = [R_1 | beta | q]");
    }
    // One integration per actuation scheme (free space): the zero-order resultant on the
    // body as for the shuttle, plus the scheme's elastic forces Q_1 = H g(t) on q (reduced by
    // the clamped modes), following the planned reference in time (open loop).
    for (cur = 0; cur < schemes.size(); ++cur) {
    const maneuver::Actuation act(sc, schemes[cur]);
    const Mat Hq = Xc.size() ? Mat(Xc.transpose() * act.H()) : act.H();
    opt.loads = ref.profile ? zero_order(iin) : decltype(opt.loads)();
    if (ref.profile && schemes[cur].type != maneuver::SchemeSpec::Type::kShuttle)
      opt.loads = [&, base = zero_order(iin)](double t, const Eigen::Ref<const Vec>& y, dynamics::Loads& L) {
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
    row(0, sys.VibrationEnergy(y0), E0, H0.norm());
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
      row(t, sys.VibrationEnergy(y), E, H.norm());
      const Vec qr = y.segment(sys.q_at(), sys.n());
      track(Xc.size() ? Vec(Xc * qr) : qr);
    });
    if (!res.ok) break;
    const integrate::CvodeStats st = cv.stats();
    stats.steps += st.steps;
    stats.rhs_evals += st.rhs_evals;
    stats.jac_evals += st.jac_evals;
    stats.lin_setups += st.lin_setups;
    }
    cur = 0;
  } else if (lab || orbit) {
    // The first-order equations of the nonlinear ones (linearize.hpp), in the nonlinear model's
    // reduced coordinates, tabulated along the rigid reference every half output step and
    // integrated as a linear time-varying system (matrices interpolated linearly).
    std::unique_ptr<dynamics::LabModel> L;
    std::unique_ptr<dynamics::NonlinearLab> bare_lab;
    std::unique_ptr<dynamics::InertiaIntegrals> iin;
    std::unique_ptr<dynamics::NonlinearFree> bare_orbit;
    std::function<dynamics::LinearizedMatrices(double)> at;
    int q_at = 0, nq = 0;
    Mat Kq, Mq;  // vibration energy of the appendage coordinates
    if (lab) {
      const model::GravityEquilibrium eqm = model::SolveGravityEquilibrium(sc, s.environment.gravity);
      L = std::make_unique<dynamics::LabModel>(dynamics::BuildLabModel(sc, eqm, {c.modes, c.cable_modes}));
      bare_lab = std::make_unique<dynamics::NonlinearLab>(*L, dynamics::NonlinearLabOptions{});
      at = [&](double t) { return dynamics::Linearize(*bare_lab, lab_reference(t)); };
      q_at = bare_lab->n_eta() + 3;
      nq = bare_lab->n();
      Kq = Mat(L->body.K_A) + L->K_A_pre;
      Mq = Mat(L->body.M_A);
    } else {
      iin = std::make_unique<dynamics::InertiaIntegrals>(
          c.modes > 0 ? dynamics::Project(ii, dynamics::ClampedAppendageModes(ii, c.modes)) : ii);
      dynamics::NonlinearFreeOptions o;
      o.earth_gm = s.model.units.earth_gm;
      bare_orbit = std::make_unique<dynamics::NonlinearFree>(*iin, o);
      at = [&](double t) { return dynamics::Linearize(*bare_orbit, orbit_reference(t)); };
      q_at = 6;
      nq = iin->n;
      Kq = Mat(iin->K_A);
      Mq = Mat(iin->M_A);
    }
    std::vector<double> knots;
    std::vector<dynamics::LinearizedMatrices> tab;
    for (int i = 0; i <= 2 * steps; ++i) {
      knots.push_back(t_end * i / (2 * steps));
      tab.push_back(at(knots.back()));
    }
    const std::string what = lab ? "Eq. 52 (linearised from Eq. 32), x = [eta | beta | q]"
                                 : "Eq. 50 with the orbit's gravity terms (linearised from Eq. 18), x = [R_1 | beta | q]";
    linearized_outputs(at, what);
    dynamics::TabulatedLinear sys(knots, tab);
    setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const int N = sys.size() / 2;
    dof = N;
    Vec y0 = Vec::Zero(2 * N);
    if (c.initial_mode_amplitude != 0) {  // the first clamped appendage mode, as the nonlinear runs
      const Mat X1 = dynamics::ClampedAppendageModes(lab ? L->body : *iin, 1);
      y0.segment(q_at, nq) = c.initial_mode_amplitude * X1.col(0);
    }
    y0.segment<3>(N + (lab ? q_at - 3 : 3)) = c.initial_angular_velocity;  // beta' (relative rate)
    auto vibration = [&](const Vec& y) {
      const auto q = y.segment(q_at, nq), qd = y.segment(N + q_at, nq);
      return 0.5 * q.dot(Kq * q) + 0.5 * qd.dot(Mq * qd);
    };
    integrate::CvodeIntegrator cv(sys, co);
    row(0, vibration(y0), 0, 0);
    const Mat Xq = lab ? L->basis : (c.modes > 0 ? dynamics::ClampedAppendageModes(ii, c.modes) : Mat());
    res = cv.Integrate(0, y0, times, [&](double t, const Vec& y) {
      row(t, vibration(y), 0, 0);
      const Vec qr = y.segment(q_at, nq);
      track(Xq.size() ? Vec(Xq * qr) : qr);
    });
    stats = cv.stats();
  } else {
    // Free space, first-order (Eq. 50) or quasi-modal (Eq. 67): one integration per actuation
    // scheme, the scheme's elastic forces Q_1 = H g(t) added to the disturbance (actuation.hpp).
    std::unique_ptr<dynamics::LinearizedEquations> eq;
    std::unique_ptr<dynamics::QuasiModal> quasi;
    std::unique_ptr<dynamics::FirstOrderFree> full;
    full = std::make_unique<dynamics::FirstOrderFree>(ii, stiff, c.damping_ratio);
    if (c.equations == SimulationConfig::Equations::kQuasiModal)
      quasi = std::make_unique<dynamics::QuasiModal>(ii, stiff, c.modes > 0 ? c.modes : 20, c.damping_ratio);
    // The maneuver is a rotation about a fixed body axis through a fixed point (or a
    // translation): the matrices are affine in (rate, acceleration, rate^2), extracted once
    // (first_order.hpp); at full order the exact Jacobian lets BDF reuse one LU for many steps.
    const Vec3 e_rot = m.translation ? Vec3::Zero() : ref.e;
    const Vec3 v_lin = m.translation ? ref.e : Vec3(-ref.e.cross(ref.P));
    if (quasi)
      eq = std::make_unique<dynamics::SingleAxisLinear>(*quasi, e_rot, v_lin);
    else
      eq = std::make_unique<dynamics::SingleAxisLinear>(*full, e_rot, v_lin);
    const auto* sa = static_cast<const dynamics::SingleAxisLinear*>(eq.get());
    dof = eq->dof();
    const int N = dof;
    if (!c.eigen_times.empty())  // frozen eigenvalues of the integrated equations (Tables 5-6)
      eigen_history(
          [&](double t, Mat& M, Mat& G, Mat& K) {
            dynamics::ReferenceMotion r;
            ref.Motion(t, r);
            M = sa->M();
            sa->Matrices(r, G, K);
          },
          N);
    // Modal forces (Fig. 8b) on the pre-maneuver flexible modes: X_q^T Q, root-sum-square.
    const Mat Xmodes = quasi ? quasi->X() : dynamics::QuasiModal(ii, stiff, c.modes > 0 ? c.modes : 20).X();
    const Mat Xf = Xmodes.bottomRows(ii.n).rightCols(Xmodes.cols() - 6);
    // Vibration energy and the map to the nodal displacements, in the integrated coordinates.
    const Mat Xq = quasi ? Mat(quasi->X().bottomRows(ii.n)) : Mat();
    Mat Kv, Mv;
    if (quasi) {
      Kv = Xq.transpose() * (ii.K_A * Xq);
      Mv = Xq.transpose() * (ii.M_A * Xq);
    }
    auto to_rigid_accel = [](const dynamics::ReferenceMotion& r) {
      return maneuver::RigidAcceleration{r.dV + r.w.cross(r.V), r.w, r.dw};
    };
    setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    for (cur = 0; cur < schemes.size(); ++cur) {
      const maneuver::Actuation act(sc, schemes[cur]);
      // Q_1 in the integrated coordinates: rows 6.. at full order, X_q^T Q_1 quasi-modally.
      Mat Hx = Mat::Zero(N, 12);
      if (quasi) Hx = Xq.transpose() * act.H();
      else Hx.bottomRows(ii.n) = act.H();
      const Mat Hf = Xf.transpose() * act.H();
      Eigen::Matrix<double, 12, 1> g;
      dynamics::FirstOrderOde ode(
          *eq, [&](double t, dynamics::ReferenceMotion& r) { ref.Motion(t, r); }, true,
          [&](double t, const Eigen::Ref<const Vec>&, Eigen::Ref<Vec> f) {
            dynamics::ReferenceMotion r;
            ref.Motion(t, r);
            g = act.Basis(to_rigid_accel(r));
            f.noalias() += Hx * g;
          });
      integrate::CvodeIntegrator cv(ode, co);
      SchemeRecord& R = rec[cur];
      R.motion.scheme = schemes[cur].name;
      auto record = [&](double t, const Vec& y) {
        Vec x_full;
        if (quasi) {
          row(t, 0.5 * y.head(N).dot(Kv * y.head(N)) + 0.5 * y.tail(N).dot(Mv * y.tail(N)), 0, 0);
          x_full = quasi->Expand(y.head(N));
        } else {
          row(t, vib(y.segment(6, ii.n), y.segment(N + 6, ii.n)), 0, 0);
          x_full = y.head(N);
        }
        track(x_full.tail(ii.n));
        dynamics::ReferenceMotion r;
        ref.Motion(t, r);
        const Eigen::Matrix<double, 12, 1> gt = act.Basis(to_rigid_accel(r));
        R.control.push_back((Hf * gt).norm());
        if (cur == 0) {
          const std::array<Vec, 3> parts = full->DisturbanceParts(r);
          tangential.push_back((Xf.transpose() * (parts[0] + parts[1])).norm());
          centrifugal.push_back((Xf.transpose() * parts[2]).norm());
        }
        if (act.U().size()) {
          const Vec u = act.U() * gt;
          if (R.peak_commands.empty())
            for (const auto& a : schemes[cur].actuators) R.peak_commands.emplace_back(a.name, 0.0);
          for (int k = 0; k < u.size(); ++k)
            R.peak_commands[k].second = std::max(R.peak_commands[k].second, std::abs(u[k]));
        }
        if (!record_motion) return;
        const maneuver::AxisState a = ref.At(t);
        R.motion.times.push_back(t);
        R.motion.attitude.push_back(m.translation ? Mat3::Identity() : Mat3(Eigen::AngleAxisd(a.angle, ref.e)));
        R.motion.origin.push_back(m.translation ? Vec3(a.angle * ref.e) : Vec3(ref.P - Eigen::AngleAxisd(a.angle, ref.e) * ref.P));
        R.motion.displacement.push_back(sc.T() * x_full);
      };
      record(0, Vec::Zero(ode.size()));
      res = cv.Integrate(0, Vec::Zero(ode.size()), times, record);
      if (!res.ok) break;
      const integrate::CvodeStats st = cv.stats();
      stats.steps += st.steps;
      stats.rhs_evals += st.rhs_evals;
      stats.jac_evals += st.jac_evals;
      stats.lin_setups += st.lin_setups;
    }
    cur = 0;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (!res.ok)
    throw NumericalError("CVODE failed: " + res.message + " (last good time " + Fmt("%.6g", res.last_good_time) + " s)",
                         res.flag, res.last_good_time);

  SimulationJobResult out;
  io::Json& j = out.summary;
  j["units"] = s.model.units.name;
  j["scenario"] = s.file;
  j["environment"] = ToString(s.environment.type);
  io::Json& js = j["simulation"];
  js["equations"] = ToString(c.equations);
  js["dof"] = dof;
  js["steps"] = static_cast<int>(stats.steps);
  js["rhs_evals"] = static_cast<int>(stats.rhs_evals);
  js["jacobian_evals"] = static_cast<int>(stats.jac_evals);
  js["linear_solver_setups"] = static_cast<int>(stats.lin_setups);
  js["wall_time_s"] = wall;
  js["setup_time_s"] = setup;
  js["integration_time_s"] = wall - setup;
  js["end_time"] = t_end;
  js["stiffening"] = c.consistent_stiffening ? "consistent" : "conventional";
  js["solver"]["method"] = c.method;
  js["solver"]["rtol"] = c.rtol;
  js["solver"]["atol"] = c.atol;
  // Per scheme: final and peak vibration energy, actuator peaks (discrete schemes).
  for (std::size_t k = 0; k < schemes.size(); ++k) {
    const SchemeRecord& R = rec[k];
    const std::string& name = schemes[k].name;
    j["energy"]["final"][name] = R.energy.empty() ? 0.0 : R.energy.back();
    j["energy"]["peak"][name] = R.energy.empty() ? 0.0 : *std::max_element(R.energy.begin(), R.energy.end());
    j["actuation"][name]["type"] = maneuver::ToString(schemes[k].type);
    for (const auto& [an, v] : R.peak_commands) j["actuation"][name]["peak_commands"][an] = v;
  }
  if (ref.profile) {
    j["maneuver"]["final_time"] = t_man;
    j["maneuver"]["switch_times"] = ref.profile->switch_times();
    j["maneuver"]["peak_rate"] = peak_rate;
    j["maneuver"]["motion"] = m.translation ? "translation" : "rotation";
    j["maneuver"][m.translation ? "mass" : "inertia_about_axis"] = I_axis;
    if (bang && m.sample_period > 0) {
      const maneuver::AxisState err = bang->final_error();
      j["maneuver"]["sample_period"] = m.sample_period;
      j["maneuver"]["final_error"] = err.angle;  // overshoot past the target [rad or length]
      j["maneuver"]["final_rate"] = err.rate;    // at final_time
      j["maneuver"]["residual_rate"] = bang->residual_rate();  // kept once the moment has decayed
    }
  } else if (nonlinear) {
    j["conservation"]["energy_rel_drift"] = dE;
    if (!lab) j["conservation"]["momentum_rel_drift"] = dH;  // gravity and the ceiling act in the lab
  }
  // Small-motion range: elastic rotations of 0.1 rad (the linear kinematics u = Phi q err by
  // ~theta^2/6 = 0.2 %) or deflections of 5 % of the appendage's span.
  // Over all schemes, and per scheme under validity.by_scheme.
  constexpr double kMaxRotation = 0.1, kMaxDeflectionShare = 0.05;
  double max_defl = 0, max_rot = 0;
  std::string outside;  // schemes outside the range
  for (std::size_t k = 0; k < schemes.size(); ++k) {
    const SchemeRecord& R = rec[k];
    const bool ok = R.max_rot <= kMaxRotation && R.max_defl <= kMaxDeflectionShare * span;
    io::Json& v = j["validity"]["by_scheme"][schemes[k].name];
    v["max_deflection"] = R.max_defl;
    v["max_rotation_rad"] = R.max_rot;
    v["small_motion"] = ok;
    if (!ok) outside += (outside.empty() ? "" : ", ") + schemes[k].name;
    max_defl = std::max(max_defl, R.max_defl);
    max_rot = std::max(max_rot, R.max_rot);
  }
  const bool small = outside.empty();
  j["validity"]["max_deflection"] = max_defl;
  j["validity"]["max_rotation_rad"] = max_rot;
  j["validity"]["span"] = span;
  j["validity"]["small_motion"] = small;
  std::ostringstream rep;
  rep << "scole-sim: " << s.model.name << ", " << ToString(s.environment.type) << ", " << ToString(c.equations)
      << " equations, " << dof << " DOFs, " << stats.steps << " steps, " << stats.rhs_evals << " RHS evaluations, "
      << Fmt("%.3f", wall) << " s\n";
  if (ref.profile) {
    rep << "maneuver: "
        << (m.translation ? Fmt("%.4g", m.angle) + " " + s.model.units.length
                          : Fmt("%.1f", m.angle * 180 / 3.14159265358979323846) + " deg")
        << ", ends " << Fmt("%.4f", t_man) << " s";
    for (double ts : ref.profile->switch_times()) rep << ", switch " << Fmt("%.4f", ts) << " s";
    rep << ", peak rate " << Fmt("%.4f", peak_rate) << (m.translation ? " " + s.model.units.length + "/s" : std::string(" rad/s"));
    if (bang && m.sample_period > 0)
      rep << "; sampled every " << Fmt("%.4g", m.sample_period) << " s: ends " << Fmt("%.3g", bang->final_error().angle)
          << (m.translation ? " " + s.model.units.length : std::string(" rad")) << " past the target";
    rep << "\n";
  } else if (nonlinear && lab) {
    rep << "conservation: energy of the motion about the hanging state " << Fmt("%.2e", dE) << " (max relative drift)\n";
  } else if (nonlinear) {
    rep << "conservation: energy " << Fmt("%.2e", dE) << ", angular momentum " << Fmt("%.2e", dH) << " (max relative drift)\n";
  }
  if (orbit) {
    j["orbit"]["max_angle_from_lvlh_deg"] = lvlh_angle * 180 / 3.14159265358979323846;
    orbit_report += "attitude: at most " + Fmt("%.4f", lvlh_angle * 180 / 3.14159265358979323846) +
                    " deg from the LVLH frame\n";
  }
  rep << orbit_report;
  if (!small)
    rep << "warning: the elastic motion leaves the small-motion range the equations assume (" << outside
        << "): deflection "
        << Fmt("%.3g", max_defl) << " " << s.model.units.length << " (" << Fmt("%.1f", 100 * max_defl / span)
        << " % of the " << Fmt("%.4g", span) << "-" << s.model.units.length << " span; limit "
        << Fmt("%.0f", 100 * kMaxDeflectionShare) << " %), rotation " << Fmt("%.3g", max_rot) << " rad (limit "
        << Fmt("%.2g", kMaxRotation) << ")\n";
  const std::string energy_unit = s.model.units.force + " " + s.model.units.length;
  for (std::size_t k = 0; k < schemes.size(); ++k)
    rep << "vibration energy" << (schemes.size() > 1 ? " (" + schemes[k].name + ")" : std::string()) << ": final "
        << Fmt("%.6g", rec[k].energy.empty() ? 0.0 : rec[k].energy.back()) << ", peak "
        << Fmt("%.6g", rec[k].energy.empty() ? 0.0 : *std::max_element(rec[k].energy.begin(), rec[k].energy.end()))
        << " [" << energy_unit << "]\n";
  if (!c.export_times.empty() && s.environment.type == EnvironmentType::kSpace) {
    // Eq. 50 at each export time, full order: x = [R_1 | beta | q] (body frame, units of the model).
    const dynamics::FirstOrderFree full(ii, stiff);
    for (double t : c.export_times) {
      dynamics::ReferenceMotion r;
      ref.Motion(t, r);
      const auto mats = full.Assemble(r);
      Vec F(full.dof());
      full.Forcing(r, F);
      export_matrices(t, mats.M, mats.G, mats.K_S, mats.K_NS, F, "Eq. 50, x = [R_1 | beta | q]");
    }
  }
  if (!exported.empty()) {
    out.matrices = exported;
    j["simulation"]["exported_matrices"] = static_cast<int>(out.matrices.size());
  }
  // Fig. 7: the distributed scheme's force over the structure per unit angular acceleration
  // (a rotation in free space): nodal loads of m(p) (w' x r) about the maneuver's pivot.
  std::vector<Vec3> force_distribution;
  if (ref.profile && !m.translation && s.environment.type == EnvironmentType::kSpace) {
    const maneuver::Actuation dist(sc, {"distributed", maneuver::SchemeSpec::Type::kDistributed, {}});
    const Vec P = dist.Loads({-ref.e.cross(ref.P), Vec3::Zero(), ref.e});
    std::ostringstream f;
    const std::string& L = s.model.units.length;
    const std::string fu = s.model.units.force + "/(rad/s^2)";
    f << "node,x [" << L << "],y [" << L << "],z [" << L << "],f_x [" << fu << "],f_y [" << fu << "],f_z [" << fu
      << "],part\n";
    for (int i = 0; i < sc.mesh().num_nodes(); ++i) {
      const Vec3& x = sc.mesh().nodes[i];
      const Vec3 fi = P.segment<3>(6 * i);
      force_distribution.push_back(fi);
      if (sc.roles()[i] != model::NodeRole::kAppendage) continue;
      f << i << "," << Fmt("%.6g", x[0]) << "," << Fmt("%.6g", x[1]) << "," << Fmt("%.6g", x[2]) << ","
        << Fmt("%.8g", fi[0]) << "," << Fmt("%.8g", fi[1]) << "," << Fmt("%.8g", fi[2]) << ",appendage\n";
    }
    const Vec3 Fb = P.segment<3>(sc.body_dof()), Mb = P.segment<3>(sc.body_dof() + 3);
    f << "body,0,0,0," << Fmt("%.8g", Fb[0]) << "," << Fmt("%.8g", Fb[1]) << "," << Fmt("%.8g", Fb[2])
      << ",body force at O (its moment: " << Fmt("%.6g", Mb[0]) << " " << Fmt("%.6g", Mb[1]) << " "
      << Fmt("%.6g", Mb[2]) << ")\n";
    out.matrices.emplace_back("force-distribution.csv", f.str());
  }
  if (!c.eigen_times.empty()) {
    j["eigen_history"] = eigen_json;
    std::ostringstream head;
    head << "time [s]";
    for (int i = 1; i <= c.eigen_count; ++i) head << ",mode " << i << " real part [1/s],mode " << i << " frequency [Hz]";
    out.matrices.emplace_back("eigen-history.csv", head.str() + "\n" + eigen_csv.str());
    rep << "eigenvalues: " << c.eigen_times.size() << " instants, " << c.eigen_count
        << " modes each (summary.json eigen_history, eigen-history.csv)\n";
  }
  // history.csv: the reference, then per scheme its vibration energy (and, for the free-space
  // linear runs, the modal forces of Fig. 8b), the nonlinear runs' conservation columns.
  std::ostringstream csv;
  const std::string moment_unit = m.translation ? s.model.units.force : s.model.units.force + " " + s.model.units.length;
  const std::string angle_unit = m.translation ? s.model.units.length : "rad";
  csv << "time [s],theta_ref [" << angle_unit << "],rate_ref [" << angle_unit << "/s],accel_ref [" << angle_unit
      << "/s^2],moment_ref [" << moment_unit << "]";
  const bool several = schemes.size() > 1 || !s.actuation.schemes.empty();
  for (const auto& sc_k : schemes)
    csv << ",vibration energy" << (several ? " " + sc_k.name : std::string()) << " [" << energy_unit << "]";
  const bool modal = !tangential.empty();
  if (modal) {
    csv << ",modal force tangential [rss],modal force centrifugal [rss]";
    for (const auto& sc_k : schemes) csv << ",modal force control " << sc_k.name << " [rss]";
  }
  // Free space: the three components of the zero-order moment about the rotation point (Eq. 57:
  // a rotation about a non-principal axis needs moments about the other two axes too).
  const bool moments = ref.profile && !m.translation && s.environment.type == EnvironmentType::kSpace;
  const maneuver::Actuation zero_order_loads(sc, {"shuttle", maneuver::SchemeSpec::Type::kShuttle, {}});
  if (moments)
    for (const char* a : {"x", "y", "z"}) csv << ",M_0" << a << " [" << moment_unit << "]";
  if (nonlinear) csv << ",total energy [" << energy_unit << "]"
                     << (lab ? ",|w_B| [" + s.model.units.length + "]" : std::string(",|H| [angular momentum]"));
  csv << "\n";
  for (std::size_t i = 0; i < out_t.size(); ++i) {
    const maneuver::AxisState a = ref.At(out_t[i]);
    csv << Fmt("%.6g", out_t[i]) << "," << Fmt("%.10g", a.angle) << "," << Fmt("%.10g", a.rate) << ","
        << Fmt("%.10g", a.accel) << "," << Fmt("%.8g", a.moment);
    for (const SchemeRecord& R : rec) csv << "," << Fmt("%.8g", i < R.energy.size() ? R.energy[i] : NAN);
    if (modal) {
      csv << "," << Fmt("%.8g", tangential[i]) << "," << Fmt("%.8g", centrifugal[i]);
      for (const SchemeRecord& R : rec) csv << "," << Fmt("%.8g", i < R.control.size() ? R.control[i] : NAN);
    }
    if (moments) {
      dynamics::ReferenceMotion r;
      ref.Motion(out_t[i], r);
      const maneuver::Vec6 b = zero_order_loads.Required({r.dV + r.w.cross(r.V), r.w, r.dw});
      const Vec3 MP = b.tail<3>() - ref.P.cross(b.head<3>());  // about P
      for (int k = 0; k < 3; ++k) csv << "," << Fmt("%.8g", MP[k]);
    }
    if (nonlinear) csv << "," << Fmt("%.12g", tot_energy[i]) << "," << Fmt("%.12g", momentum[i]);
    csv << "\n";
  }
  out.history_csv = csv.str();
  if (s.pictures) {  // the output: section (pictures.hpp)
    if (record_motion && rec.front().motion.times.empty())
      throw InputError({}, "output",
                       "time-lapses, frames and ParaView series draw the first-order deformation of a free-space run",
                       std::string(ToString(c.equations)) + " in " + ToString(s.environment.type),
                       "environment.type: space with simulation.equations: first_order or quasi_modal, or plots only");
    PlotData pd;
    pd.length_unit = s.model.units.length;
    pd.force_unit = s.model.units.force;
    for (double t : out_t) {
      const maneuver::AxisState a = ref.At(t);
      pd.time.push_back(t);
      pd.theta.push_back(a.angle);
      pd.rate.push_back(a.rate);
      pd.accel.push_back(a.accel);
      pd.moment.push_back(a.moment);
    }
    std::vector<SchemeMotion> motions;
    for (std::size_t k = 0; k < schemes.size(); ++k) {
      PlotData::Scheme ps;
      ps.scheme = schemes[k].name;
      ps.energy = rec[k].energy;
      if (!tangential.empty()) {
        ps.tangential = tangential;
        ps.centrifugal = centrifugal;
        ps.control = rec[k].control;
      }
      pd.schemes.push_back(std::move(ps));
      if (record_motion) motions.push_back(std::move(rec[k].motion));
    }
    pd.force_distribution = force_distribution;
    if (!c.eigen_times.empty()) {
      pd.eigen_times = c.eigen_times;
      pd.eigen_real_parts = eig_re;
      pd.eigen_frequencies_hz = eig_fr;
    }
    for (auto& f : MakePictures(*s.pictures, sc, motions, pd)) out.matrices.push_back(std::move(f));
  }
  out.report = rep.str();
  return out;
}

}  // namespace scole::sim
