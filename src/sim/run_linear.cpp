// The first-order (perturbation) equations integrated with CVODE: in orbit and the laboratory
// linearised from the nonlinear ones and tabulated along the reference (linearize.hpp); in free
// space Eq. 50 at full FE order or its quasi-modal form Eq. 67 (first_order.hpp), one
// integration per actuation scheme (actuation.hpp).
#include <algorithm>
#include <cmath>

#include "scole/dynamics/nonlinear_lab.hpp"
#include "scole/model/statics.hpp"
#include "format.hpp"
#include "job.hpp"

namespace scole::sim::detail {

void Job::RunTabulated() {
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
    at = [&](double t) { return dynamics::Linearize(*bare_lab, LabReference(t)); };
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
    at = [&](double t) { return dynamics::Linearize(*bare_orbit, OrbitReference(t)); };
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
  LinearizedOutputs(at, what);
  dynamics::TabulatedLinear sys(knots, tab);
  SetupDone();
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
  Row(0, vibration(y0), 0, 0);
  const Mat Xq = lab ? L->basis : (c.modes > 0 ? dynamics::ClampedAppendageModes(ii, c.modes) : Mat());
  res = cv.Integrate(0, y0, times, [&](double t, const Vec& y) {
    Row(t, vibration(y), 0, 0);
    const Vec qr = y.segment(q_at, nq);
    Track(Xq.size() ? Vec(Xq * qr) : qr);
  });
  stats = cv.stats();
}

void Job::RunFirstOrder() {
  // Free space, first-order (Eq. 50) or quasi-modal (Eq. 67): one integration per actuation
  // scheme, the scheme's elastic forces Q_1 = H g(t) added to the disturbance (actuation.hpp).
  // The operators are built from the model and the simulation settings alone, the single-axis
  // matrices also from the axis: all shared with other runs through the cache, if any.
  const std::string settings = std::string(stiff == dynamics::Stiffening::kConsistent ? "consistent" : "conventional") +
                               " damping " + KeyOf(c.damping_ratio);
  const int n_modes = c.modes > 0 ? c.modes : 20;
  // Full order (Eq. 50) holds a reference to the integrals: its entry keeps them alive.
  struct FullOrder {
    std::shared_ptr<const BuiltModel> keep;
    dynamics::FirstOrderFree op;
  };
  const auto full_entry = Cached<FullOrder>("first order " + settings, [&] {
    return std::shared_ptr<const FullOrder>(new FullOrder{built, dynamics::FirstOrderFree(ii, stiff, c.damping_ratio)});
  });
  const dynamics::FirstOrderFree* full = &full_entry->op;
  const bool use_quasi = c.equations == SimulationConfig::Equations::kQuasiModal;
  const std::string quasi_key = "quasi-modal " + std::to_string(n_modes) + " " + settings;
  std::shared_ptr<const dynamics::QuasiModal> quasi;
  if (use_quasi)
    quasi = Cached<dynamics::QuasiModal>(quasi_key, [&] {
      return std::make_shared<const dynamics::QuasiModal>(ii, stiff, n_modes, c.damping_ratio);
    });
  // The maneuver is a rotation about a fixed body axis through a fixed point (or a
  // translation): the matrices are affine in (rate, acceleration, rate^2), extracted once
  // (first_order.hpp); at full order the exact Jacobian lets BDF reuse one LU for many steps.
  const Vec3 e_rot = m.translation ? Vec3::Zero() : ref.e;
  const Vec3 v_lin = m.translation ? ref.e : Vec3(-ref.e.cross(ref.P));
  std::string axis_key = use_quasi ? quasi_key : "first order " + settings;
  axis_key.append(" single axis");
  for (int k = 0; k < 3; ++k) axis_key.append(" ").append(KeyOf(e_rot[k])).append(" ").append(KeyOf(v_lin[k]));
  const auto sa_ptr = Cached<dynamics::SingleAxisLinear>(axis_key, [&] {
    return std::make_shared<const dynamics::SingleAxisLinear>(
        use_quasi ? static_cast<const dynamics::LinearizedEquations&>(*quasi) : *full, e_rot, v_lin);
  });
  const dynamics::SingleAxisLinear* sa = sa_ptr.get();
  const dynamics::LinearizedEquations* eq = sa;
  dof = eq->dof();
  const int N = dof;
  if (!c.eigen_times.empty())  // frozen eigenvalues of the integrated equations (Tables 5-6)
    EigenHistory(
        [&](double t, Mat& M, Mat& G, Mat& K) {
          dynamics::ReferenceMotion r;
          ref.Motion(t, r);
          M = sa->M();
          sa->Matrices(r, G, K);
        },
        N);
  // Modal forces (Fig. 8b) on the pre-maneuver flexible modes: X_q^T Q, root-sum-square.
  std::shared_ptr<const dynamics::QuasiModal> modal_basis = quasi;
  if (!modal_basis)  // full order: the pre-maneuver modes, for the modal forces only
    modal_basis = Cached<dynamics::QuasiModal>(quasi_key + " (modal forces)", [&] {
      return std::make_shared<const dynamics::QuasiModal>(ii, stiff, n_modes);
    });
  const Mat& Xmodes = modal_basis->X();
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
  SetupDone();
  for (cur = 0; cur < schemes.size(); ++cur) {
    const maneuver::Actuation act(sc, schemes[cur]);
    // Q_1 in the integrated coordinates: rows 6.. at full order, X_q^T Q_1 quasi-modally.
    Mat Hx = Mat::Zero(N, 12);
    if (quasi) Hx = Xq.transpose() * act.H();
    else Hx.bottomRows(ii.n) = act.H();
    const Mat Hf = Xf.transpose() * act.H();
    Eigen::Matrix<double, 12, 1> g;
    dynamics::FirstOrderOde::ForceFn forces;  // none when the scheme adds no elastic force (shuttle)
    if (!Hx.isZero(0))
      forces = [&](double, const dynamics::ReferenceMotion& r, const Eigen::Ref<const Vec>&, Eigen::Ref<Vec> f) {
        g = act.Basis(to_rigid_accel(r));
        f.noalias() += Hx * g;
      };
    dynamics::FirstOrderOde ode(
        *eq, [&](double t, dynamics::ReferenceMotion& r) { ref.Motion(t, r); }, true, forces);
    integrate::CvodeIntegrator cv(ode, co);
    SchemeRecord& R = rec[cur];
    R.motion.scheme = schemes[cur].name;
    auto record = [&](double t, const Vec& y) {
      Vec x_full;
      if (quasi) {
        Row(t, 0.5 * y.head(N).dot(Kv * y.head(N)) + 0.5 * y.tail(N).dot(Mv * y.tail(N)), 0, 0);
        x_full = quasi->Expand(y.head(N));
      } else {
        Row(t, Vib(y.segment(6, ii.n), y.segment(N + 6, ii.n)), 0, 0);
        x_full = y.head(N);
      }
      Track(x_full.tail(ii.n));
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
    Add(cv.stats());
  }
  cur = 0;
}

}  // namespace scole::sim::detail
