#include "sim/job.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "sim/format.hpp"

namespace scole::sim::detail {
namespace {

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

void Reference::Motion(double t, dynamics::ReferenceMotion& r) const {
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

std::string KeyOf(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%a", v);
  return b;
}

namespace {

std::shared_ptr<const BuiltModel> Build(const Scenario& s, BuildCache* cache, const std::string& key) {
  auto make = [&] {
    model::Spacecraft sc = model::Spacecraft::Build(
        s.model, {s.environment.type == EnvironmentType::kLaboratory, s.environment.gravity});
    // About O, or B; the stiffening basis only when consistent stiffening is asked for.
    dynamics::InertiaIntegrals ii = dynamics::ComputeInertiaIntegrals(sc, s.simulation->consistent_stiffening);
    return std::make_shared<const BuiltModel>(BuiltModel{std::move(sc), std::move(ii)});
  };
  return key.empty() ? make() : cache->Get<BuiltModel>(key, make);
}
}  // namespace

Job::Job(const Scenario& scenario, const ProgressFn& progress_fn, BuildCache* cache_in)
    : s(scenario),
      c(*scenario.simulation),
      m(scenario.maneuver),
      progress(progress_fn),
      wall0(std::chrono::steady_clock::now()),  // setup (model, integrals, modes) included
      lab(scenario.environment.type == EnvironmentType::kLaboratory),
      orbit(scenario.environment.type == EnvironmentType::kOrbit),
      nonlinear(c.equations == SimulationConfig::Equations::kNonlinear),
      cache(scenario.model_key.empty() ? nullptr : cache_in),
      built_key(cache ? s.model_key + "\nenvironment " + ToString(s.environment.type) + " " +
                            KeyOf(s.environment.gravity) + " stiffening basis " +
                            (c.consistent_stiffening ? "yes" : "no")
                      : std::string()),
      built(Build(s, cache, built_key)),
      sc(built->sc),
      ii(built->ii),
      mp(sc.Mass()) {
  ref.e = m.axis;
  ref.P = (m.about == "center_of_mass") ? mp.center_of_mass : s.model.FindPoint(m.about)->x;
  if (lab) ref.P = sc.pivot();  // the joint B (placed by the model's suspension)
  ref.translation = m.translation;
  I_axis = m.translation ? mp.mass : m.axis.dot(mp.InertiaAbout(ref.P) * m.axis);
  if (m.type == ManeuverConfig::Type::kBangBang) {
    auto b = std::make_unique<maneuver::BangBang>(I_axis, m.angle, m.max_moment, m.actuator_rate, m.sample_period);
    bang = b.get();
    ref.profile = std::move(b);
  } else if (m.type == ManeuverConfig::Type::kCycloid) {
    ref.profile = std::make_unique<maneuver::Cycloid>(I_axis, m.angle, m.duration);
  } else if (m.type == ManeuverConfig::Type::kTable) {
    ref.profile = std::make_unique<maneuver::TableProfile>(I_axis, m.table_time, m.table_angle);
  }
  t_man = ref.profile ? ref.profile->final_time() : 0.0;
  t_end = c.duration > 0 ? c.duration : t_man + 2.0;

  co.method = c.solver.method;
  co.rtol = c.solver.rtol;
  co.atol = c.solver.atol;
  co.max_order = c.solver.max_order;
  co.Validate();
  stiff = c.consistent_stiffening ? dynamics::Stiffening::kConsistent : dynamics::Stiffening::kConventional;

  steps = std::max(1, static_cast<int>(std::round(t_end / c.output_step)));
  for (int i = 1; i <= steps; ++i) times.push_back(t_end * i / steps);

  // The actuation schemes compared on this maneuver (one integration each); "shuttle" alone
  // when none is configured.
  schemes = s.actuation.schemes;
  if (schemes.empty()) schemes.push_back({"shuttle", maneuver::SchemeSpec::Type::kShuttle, {}});
  rec.resize(schemes.size());
  record_motion = s.pictures && (!s.pictures->timelapse.times.empty() || !s.pictures->frames.times.empty() ||
                                 s.pictures->paraview);
  Pq = sc.T_deform().middleCols(sc.q_offset(), sc.num_q());
  for (int i = 0; i < sc.mesh().num_nodes(); ++i)
    if (sc.roles()[i] == model::NodeRole::kAppendage) span = std::max(span, (sc.mesh().nodes[i] - sc.pivot()).norm());
  u_full.resize(sc.num_full());
}

void Job::Row(double t, double evib, double etot, double H) {
  if (cur == 0) {
    out_t.push_back(t);
    tot_energy.push_back(etot);
    momentum.push_back(H);
    peak_rate = std::max(peak_rate, std::abs(ref.At(t).rate));
  }
  rec[cur].energy.push_back(evib);
  if (progress) progress(t + cur * t_end, t_end * schemes.size());
}

void Job::Track(const Vec& q_fe) {
  // The largest elastic translation and rotation of any appendage node over the run (the
  // equations assume both small).
  u_full = Pq * q_fe;
  for (int i = 0; i < sc.mesh().num_nodes(); ++i) {
    if (sc.roles()[i] != model::NodeRole::kAppendage) continue;
    rec[cur].max_defl = std::max(rec[cur].max_defl, u_full.segment<3>(6 * i).norm());
    rec[cur].max_rot = std::max(rec[cur].max_rot, u_full.segment<3>(6 * i + 3).norm());
  }
}

double Job::Vib(const Eigen::Ref<const Vec>& q, const Eigen::Ref<const Vec>& qd) const {
  return 0.5 * q.dot(ii.K_A * q) + 0.5 * qd.dot(ii.M_A * qd);
}

void Job::SetupDone() { setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(); }

void Job::Add(const integrate::CvodeStats& st) {
  stats.steps += st.steps;
  stats.rhs_evals += st.rhs_evals;
  stats.jac_evals += st.jac_evals;
  stats.lin_setups += st.lin_setups;
}

std::function<void(double, const Eigen::Ref<const Vec>&, dynamics::Loads&)> Job::ZeroOrder(
    const dynamics::InertiaIntegrals& in) const {
  return [this, &in](double t, const Eigen::Ref<const Vec>&, dynamics::Loads& L) {
    dynamics::ReferenceMotion r;
    ref.Motion(t, r);
    const Vec3 p0 = in.m * r.V + r.w.cross(in.S0), h0 = in.S0.cross(r.V) + in.I0 * r.w;
    L.force = in.m * r.dV - in.S0.cross(r.dw) + r.w.cross(p0);
    L.moment = in.S0.cross(r.dV) + in.I0 * r.dw + r.w.cross(h0) + r.V.cross(p0);
  };
}

dynamics::RigidReference Job::LabReference(double t) const {
  // The article turning about B, attitude exp(theta e).
  const maneuver::AxisState a = ref.At(t);
  dynamics::RigidReference r;
  r.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(a.angle, ref.e));
  r.w = a.rate * ref.e;
  r.dw = a.accel * ref.e;
  return r;
}

dynamics::RigidReference Job::OrbitReference(double t) const {
  // O on the Keplerian orbit through the initial state (perigee at t = 0), the body on the
  // LVLH (or inertial) frame turned by the maneuver theta(t) e.
  const double GM = s.model.units.earth_gm, e = s.environment.eccentricity;
  const double rp = s.model.units.earth_radius + s.environment.altitude, a_orb = rp / (1 - e);
  const double p_orb = a_orb * (1 - e * e), n_mean = std::sqrt(GM / (a_orb * a_orb * a_orb)), h = std::sqrt(GM * p_orb);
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
  if (s.environment.attitude == OrbitAttitude::kLvlh) {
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
}

void Job::EigenHistory(const std::function<void(double, Mat&, Mat&, Mat&)>& matrices, int ndof) {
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
}

void Job::ExportMatrices(double t, const Mat& M, const Mat& G, const Mat& KS, const Mat& KNS, const Vec& F,
                         const std::string& what_eq) {
  const std::string tag = "matrices-t" + Fmt("%.4f", t) + "-";
  const std::string what = " of " + what_eq + " at t = " + Fmt("%.6g", t) + " s, " + s.model.units.name;
  exported.emplace_back(tag + "M.mtx", MatrixMarket(M, "M" + what));
  exported.emplace_back(tag + "G.mtx", MatrixMarket(G, "G" + what));
  exported.emplace_back(tag + "K_S.mtx", MatrixMarket(KS, "K_S" + what));
  exported.emplace_back(tag + "K_NS.mtx", MatrixMarket(KNS, "K_NS" + what));
  exported.emplace_back(tag + "F.mtx", MatrixMarket(F, "F* (maneuver forcing)" + what));
}

void Job::LinearizedOutputs(const std::function<dynamics::LinearizedMatrices(double)>& at, const std::string& what_eq) {
  // The nonlinear equations linearised along the rigid reference (linearize.hpp): exports and
  // eigenvalues in orbit and in the laboratory.
  for (double t : c.export_times) {
    const dynamics::LinearizedMatrices L = at(t);
    ExportMatrices(t, L.M, L.G, L.K_S, L.K_NS, L.F, what_eq);
  }
  if (!c.eigen_times.empty())
    EigenHistory(
        [&](double t, Mat& M, Mat& G, Mat& K) {
          const dynamics::LinearizedMatrices L = at(t);
          M = L.M;
          G = L.G;
          K = L.K_S + L.K_NS;
        },
        0);
}

}  // namespace scole::sim::detail
