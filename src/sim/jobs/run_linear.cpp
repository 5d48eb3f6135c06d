// The first-order (perturbation) equations integrated with CVODE: in orbit and the laboratory
// linearised from the nonlinear ones and tabulated along the reference (linearize.hpp); in free
// space Eq. 50 at full FE order or its quasi-modal form Eq. 67 (first_order.hpp), one
// integration per actuation scheme (actuation.hpp).
#include <algorithm>
#include <cmath>

#include "probes.hpp"
#include "runs.hpp"
#include "scole/dynamics/linearize.hpp"
#include "scole/dynamics/nonlinear_free.hpp"
#include "scole/dynamics/nonlinear_lab.hpp"
#include "scole/model/statics.hpp"

namespace scole::sim::jobs {
namespace {

// The nonlinear equations of orbit or laboratory, bare (no loads), to be linearised, with
// where their appendage coordinates sit and the energy of those.
struct Linearisable {
  std::unique_ptr<dynamics::LabModel> lab;
  std::unique_ptr<dynamics::NonlinearLab> bare_lab;
  std::unique_ptr<dynamics::InertiaIntegrals> projected;
  std::unique_ptr<dynamics::NonlinearFree> bare_orbit;
  std::function<dynamics::LinearizedMatrices(double)> at;
  int q_at = 0, nq = 0;  // the appendage coordinates in x
  Mat Kq, Mq;            // their stiffness and mass (vibration energy)
  Mat Xq;                // q_FE = Xq q (empty: q are the FE coordinates)
};

void MakeLabLinearisable(const Plan& plan, const Built& built, Linearisable& L) {
  const SimulationConfig& c = plan.simulation();
  const model::GravityEquilibrium eqm =
      model::SolveGravityEquilibrium(built.spacecraft(), plan.scenario->environment.gravity);
  L.lab = std::make_unique<dynamics::LabModel>(dynamics::BuildLabModel(built.spacecraft(), eqm, {c.modes, c.cable_modes}));
  dynamics::NonlinearLabOptions o;
  o.stiffening = plan.stiffening;
  L.bare_lab = std::make_unique<dynamics::NonlinearLab>(*L.lab, o);
  L.at = [&plan, sys = L.bare_lab.get()](double t) { return dynamics::Linearize(*sys, LabReference(plan, t)); };
  L.q_at = L.bare_lab->n_eta() + 3;
  L.nq = L.bare_lab->n();
  L.Kq = Mat(L.lab->body.K_A) + L.lab->K_A_pre;
  L.Mq = Mat(L.lab->body.M_A);
  L.Xq = L.lab->basis;
}

void MakeOrbitLinearisable(const Plan& plan, const Built& built, Linearisable& L) {
  const SimulationConfig& c = plan.simulation();
  const dynamics::InertiaIntegrals& ii = built.integrals();
  if (c.modes > 0) L.Xq = dynamics::ClampedAppendageBasis(ii, c.modes);
  L.projected = std::make_unique<dynamics::InertiaIntegrals>(c.modes > 0 ? dynamics::Project(ii, L.Xq) : ii);
  dynamics::NonlinearFreeOptions o;
  o.earth_gm = plan.scenario->model.units.earth_gm;
  o.stiffening = plan.stiffening;
  L.bare_orbit = std::make_unique<dynamics::NonlinearFree>(*L.projected, o);
  L.at = [&plan, sys = L.bare_orbit.get()](double t) { return dynamics::Linearize(*sys, OrbitReference(plan, t)); };
  L.q_at = 6;
  L.nq = L.projected->n;
  L.Kq = Mat(L.projected->K_A);
  L.Mq = Mat(L.projected->M_A);
}

// The elastic rows and columns (from q_at, nq of them) of linearised matrices: the equations
// of a prescribed drive (the rigid coordinates held on the reference).
dynamics::LinearizedMatrices ElasticPart(dynamics::LinearizedMatrices m, int q_at, int nq) {
  m.M = Mat(m.M.block(q_at, q_at, nq, nq));
  m.G = Mat(m.G.block(q_at, q_at, nq, nq));
  m.K_S = Mat(m.K_S.block(q_at, q_at, nq, nq));
  m.K_NS = Mat(m.K_NS.block(q_at, q_at, nq, nq));
  m.F = Vec(m.F.segment(q_at, nq));
  return m;
}

// What a prescribed drive supplies in the linearised equations `m` (all coordinates) for the
// elastic state y = [q | q'] and its rate: the zero-order resultant and the rigid rows of
// M x'' + G x' + K x - F* at x = [0 | q] (the rigid coordinates are the first q_at).
Vec6 DriveOfLinearised(const dynamics::LinearizedMatrices& m, int q_at, const Vec& y, const Vec& ydot) {
  const int nq = static_cast<int>(y.size()) / 2;
  const auto q = y.head(nq), qd = y.tail(nq), qdd = ydot.tail(nq);
  const Mat K = m.K_S + m.K_NS;
  Vec6 d;
  d << m.force, m.moment;
  d += m.M.block(0, q_at, 6, nq) * qdd + m.G.block(0, q_at, 6, nq) * qd + K.block(0, q_at, 6, nq) * q -
       m.F.head<6>();
  return d;
}

// The sample of a linear run in free flight: the reference `r` (FreeReference, OrbitReference)
// composed with x = [R_1 | beta | ...] (Eqs. 37-42) and its rates; q_FE and its rates given.
void SampleFlight(const dynamics::RigidReference& r, double t, const Vec& x, const Vec& xd, const Vec& xdd,
                  const Vec& q, const Vec& qd, const Vec& qdd, SchemeRecorder& rec) {
  const Mat3 A0 = r.attitude.toRotationMatrix();
  const auto p = FreePivot(A0, r.R, r.V, r.dV, r.w, r.dw, x.head<3>(), xd.head<3>(), xdd.head<3>());
  ComposeRigid(A0, r.w, r.dw, x.segment<3>(3), xd.segment<3>(3), xdd.segment<3>(3), p, Vec3::Zero(), rec.sample());
  rec.SetElastic(q, qd, qdd);
  rec.Sample(t);
}

// The sample of a run whose rigid motion is the reference `r` itself (a prescribed drive).
void SampleOnReference(const dynamics::RigidReference& r, double t, const Vec& q, const Vec& qd, const Vec& qdd,
                       SchemeRecorder& rec) {
  const Vec none = Vec::Zero(6);  // R_1 = beta = 0: the rigid coordinates are held on the reference
  SampleFlight(r, t, none, none, none, q, qd, qdd, rec);
}

// The sample of the tabulated laboratory run: the reference about B composed with beta, B moved
// by psi_B eta (the cable's perturbation), q about the hanging state.
void SampleLab(const Plan& plan, const dynamics::LabModel& lab, const Vec3& pivot, double t, const Vec& x,
               const Vec& xd, const Vec& xdd, int q_at, SchemeRecorder& rec) {
  const dynamics::RigidReference r = LabReference(plan, t);
  const int ne = static_cast<int>(lab.psi_B.cols()), nq = static_cast<int>(x.size()) - q_at;
  Eigen::Matrix<double, 3, 3> p;
  p.col(0) = pivot + lab.psi_B * x.head(ne);
  p.col(1) = lab.psi_B * xd.head(ne);
  p.col(2) = lab.psi_B * xdd.head(ne);
  ComposeRigid(r.attitude.toRotationMatrix(), r.w, r.dw, x.segment<3>(ne), xd.segment<3>(ne), xdd.segment<3>(ne), p,
               pivot, rec.sample());
  auto fe = [&lab](const Vec& v) { return lab.basis.size() ? Vec(lab.basis * v) : v; };
  rec.SetElastic(fe(x.tail(nq)), fe(xd.tail(nq)), fe(xdd.tail(nq)));
  rec.Sample(t);
}

// The sample of the tabulated run's state y = [x | x'] (rates ydot): in the laboratory about
// B (SampleLab), in orbit from OrbitReference, a prescribed drive on the reference itself.
void SampleTabulated(const Plan& plan, const Built& built, const Linearisable& L, double t, const Vec& y,
                     const Vec& ydot, SchemeRecorder& rec) {
  const int N = static_cast<int>(y.size()) / 2, qa = plan.prescribed ? 0 : L.q_at;
  const Vec x = y.head(N), xd = y.tail(N), xdd = ydot.tail(N);
  if (plan.laboratory) return SampleLab(plan, *L.lab, built.spacecraft().pivot(), t, x, xd, xdd, L.q_at, rec);
  auto fe = [&L](const Vec& v) { return L.Xq.size() ? Vec(L.Xq * v) : v; };
  const Vec q = fe(x.segment(qa, L.nq)), qd = fe(xd.segment(qa, L.nq)), qdd = fe(xdd.segment(qa, L.nq));
  if (plan.prescribed) return SampleOnReference(OrbitReference(plan, t), t, q, qd, qdd, rec);
  SampleFlight(OrbitReference(plan, t), t, x, xd, xdd, q, qd, qdd, rec);
}

// The linearised matrices at the knots: two per output interval, and the maneuver resolved
// (TabulationTimes: a coarse output step must not interpolate them across the maneuver).
std::vector<dynamics::LinearizedMatrices> Tabulate(const Plan& plan, const Linearisable& L,
                                                   const std::vector<double>& knots) {
  const auto n_x = static_cast<std::size_t>(L.q_at) + static_cast<std::size_t>(L.nq);
  // Per knot M, G, K_S, K_NS here and M, G, K in TabulatedLinear: 7 N x N matrices.
  CheckRecordSize(plan, knots.size(), sizeof(double) * (7 * n_x * n_x + 8 * n_x),
                  "the linearised matrices tabulated along the maneuver (7 N x N per knot)");
  std::vector<dynamics::LinearizedMatrices> tab;
  tab.reserve(knots.size());
  for (double t : knots) tab.push_back(L.at(t));
  return tab;
}

}  // namespace

RunRecord RunTabulated(const Plan& plan, const Built& built, const ProgressFn& progress) {
  // The first-order equations of the nonlinear ones (linearize.hpp), in the nonlinear model's
  // reduced coordinates, tabulated along the rigid reference every half output step and
  // integrated as a linear time-varying system (matrices interpolated linearly).
  const SimulationConfig& c = plan.simulation();
  RunRecord record = NewRecord(plan);
  Linearisable L;
  if (plan.laboratory) {
    MakeLabLinearisable(plan, built, L);
    NoteLabCounts(c, *L.lab, record.notes);
  } else {
    MakeOrbitLinearisable(plan, built, L);
    if (c.modes > 0) NoteRaisedCount(record.notes, "simulation.modes", c.modes, static_cast<int>(L.Xq.cols()));
  }
  const std::vector<double> knots = TabulationTimes(plan, 2);
  const std::vector<dynamics::LinearizedMatrices> tab = Tabulate(plan, L, knots);
  // A prescribed drive: the rigid rows and columns dropped, x = q.
  const int qa = plan.prescribed ? 0 : L.q_at;
  auto reduced = [&L](dynamics::LinearizedMatrices m) { return ElasticPart(std::move(m), L.q_at, L.nq); };
  std::function<dynamics::LinearizedMatrices(double)> at = L.at;
  if (plan.prescribed) at = [&](double t) { return reduced(L.at(t)); };
  RecordLinearised(plan, at,
                   plan.laboratory ? "Eq. 52 (linearised from Eq. 32), x = [eta | beta | q]"
                   : plan.prescribed
                       ? "Eq. 50 with the orbit's gravity terms (linearised from Eq. 18), prescribed drive: x = q"
                       : "Eq. 50 with the orbit's gravity terms (linearised from Eq. 18), x = [R_1 | beta | q]",
                   record);
  std::vector<dynamics::LinearizedMatrices> integrated;
  if (plan.prescribed)
    for (const dynamics::LinearizedMatrices& m : tab) integrated.push_back(reduced(m));
  dynamics::TabulatedLinear sys(knots, plan.prescribed ? integrated : tab);
  record.setup_done = std::chrono::steady_clock::now();
  const int N = sys.size() / 2;
  record.dof = N;
  Vec y0 = Vec::Zero(2 * N);
  if (c.initial_mode_amplitude != 0) {  // the first clamped appendage mode, as the nonlinear runs
    const Mat X1 = dynamics::ClampedAppendageModes(plan.laboratory ? L.lab->body : *L.projected, 1);
    y0.segment(qa, L.nq) = c.initial_mode_amplitude * X1.col(0);
  }
  if (!plan.prescribed)
    y0.segment<3>(N + (plan.laboratory ? L.q_at - 3 : 3)) = c.initial_angular_velocity;  // beta' (relative rate)
  auto vibration = [&](const Vec& y) {
    const auto q = y.segment(qa, L.nq), qd = y.segment(N + qa, L.nq);
    return 0.5 * q.dot(L.Kq * q) + 0.5 * qd.dot(L.Mq * qd);
  };
  integrate::CvodeIntegrator cv(sys, plan.solver);
  SchemeRecorder rec(plan, built, record, 0, progress);
  Vec ydot(2 * N);
  auto drive = [&](double t, const Vec& y) {  // the zero-order resultant and the rigid rows' reaction
    if (!plan.prescribed) return;
    sys.Rhs(t, y, ydot);
    // The knot at t (every output time is one: TabulationTimes).
    auto k = static_cast<std::size_t>(std::lower_bound(knots.begin(), knots.end(), t) - knots.begin());
    if (k == knots.size() || (k > 0 && t - knots[k - 1] < knots[k] - t)) --k;
    rec.Drive(DriveOfLinearised(tab[k], L.q_at, y, ydot));
  };
  auto sample = [&](double t, const Vec& y) {  // the motion at t, for the sensors and pointing
    if (!rec.sampling()) return;
    sys.Rhs(t, y, ydot);
    SampleTabulated(plan, built, L, t, y, ydot, rec);
  };
  rec.Row(0, vibration(y0));
  drive(0, y0);
  sample(0, y0);
  const integrate::IntegrationResult res = cv.Integrate(0, y0, plan.output_times, [&](double t, const Vec& y) {
    rec.Row(t, vibration(y));
    drive(t, y);
    sample(t, y);
    const Vec qr = y.segment(qa, L.nq);
    rec.Track(t, L.Xq.size() ? Vec(L.Xq * qr) : qr);
  }, plan.step_bounds);
  ThrowIfFailed(res);
  AddStats(record.stats, cv.stats());
  return record;
}

namespace {

// The free-space perturbation operators of a run, built from the model and the simulation
// settings (shared with other runs through the cache), and what the recording needs of them.
struct FreeOperators {
  std::shared_ptr<const dynamics::FirstOrderFree> full;  // Eq. 50
  std::shared_ptr<const dynamics::QuasiModal> quasi;  // Eq. 67, when integrated
  std::shared_ptr<const dynamics::SingleAxisLinear> single_axis;  // what is integrated
  std::shared_ptr<const dynamics::QuasiModal> modal_basis;  // the pre-maneuver modes
  Mat Xf;      // their flexible part on q (Fig. 8b's modal forces)
  Mat Xq;      // quasi-modal: q = Xq u
  Mat Kv, Mv;  // quasi-modal: the vibration energy's matrices in u
  // Prescribed drive (PrescribedBase): x = q at full order, or u with q = Xc u on the clamped
  // appendage modes (quasi-modal); `base` is the operator on those coordinates' integrals,
  // whose rigid rows are the drive's reaction.
  std::shared_ptr<const dynamics::FirstOrderFree> base;
  Mat Xc;
};

// The free-space operators of a prescribed drive: the elastic rows of Eq. 50 (PrescribedBase)
// on the full FE coordinates, or on the lowest simulation.modes clamped appendage modes.
// `ops` holds the full-order operator.
FreeOperators MakePrescribedOperators(const Plan& plan, const Built& built, FreeOperators ops,
                                      const std::string& settings, const Vec3& e_rot, const Vec3& v_lin) {
  const SimulationConfig& c = plan.simulation();
  const dynamics::InertiaIntegrals& ii = built.integrals();
  const bool use_quasi = c.equations == SimulationConfig::Equations::kQuasiModal;
  const int n_modes = std::min(c.modes > 0 ? c.modes : 20, ii.n);
  const std::string modes_key = "clamped appendage modes " + std::to_string(n_modes);
  const Mat Xc = dynamics::ClampedAppendageModes(ii, n_modes);
  ops.base = ops.full;
  if (use_quasi) {
    auto projected = built.Cached<dynamics::InertiaIntegrals>(modes_key, [&] {
      return std::make_shared<const dynamics::InertiaIntegrals>(dynamics::Project(ii, Xc));
    });
    ops.base = std::make_shared<const dynamics::FirstOrderFree>(projected, plan.stiffening, c.damping_ratio);
    ops.Xc = Xc;
    ops.Kv = Mat(projected->K_A);
    ops.Mv = Mat(projected->M_A);
  }
  std::string axis_key = "prescribed " + (use_quasi ? modes_key : std::string("full order")) + " " + settings;
  for (int k = 0; k < 3; ++k) axis_key.append(" ").append(KeyOf(e_rot[k])).append(" ").append(KeyOf(v_lin[k]));
  ops.single_axis = built.Cached<dynamics::SingleAxisLinear>(axis_key, [&] {
    return std::make_shared<const dynamics::SingleAxisLinear>(dynamics::PrescribedBase(*ops.base), e_rot, v_lin);
  });
  ops.Xf = Xc;  // Fig. 8b's modal forces on the clamped appendage modes
  return ops;
}

FreeOperators MakeFreeOperators(const Plan& plan, const Built& built) {
  const SimulationConfig& c = plan.simulation();
  const dynamics::InertiaIntegrals& ii = built.integrals();
  const dynamics::Stiffening stiff = plan.stiffening;
  const std::string settings = std::string(stiff == dynamics::Stiffening::kConsistent ? "consistent" : "conventional") +
                               " damping " + KeyOf(c.damping_ratio);
  const int n_modes = c.modes > 0 ? c.modes : 20;
  FreeOperators ops;
  // Full order (Eq. 50) shares the model's integrals.
  ops.full = built.Cached<dynamics::FirstOrderFree>("first order " + settings, [&] {
    return std::make_shared<const dynamics::FirstOrderFree>(built.shared_integrals(), stiff, c.damping_ratio);
  });
  const bool use_quasi = c.equations == SimulationConfig::Equations::kQuasiModal;
  const std::string quasi_key = "quasi-modal " + std::to_string(n_modes) + " " + settings;
  if (use_quasi && !plan.prescribed)
    ops.quasi = built.Cached<dynamics::QuasiModal>(quasi_key, [&] {
      return std::make_shared<const dynamics::QuasiModal>(ii, stiff, n_modes, c.damping_ratio);
    });
  // The maneuver is a rotation about a fixed body axis through a fixed point (or a
  // translation): the matrices are affine in (rate, acceleration, rate^2), extracted once
  // (first_order.hpp); at full order the exact Jacobian lets BDF reuse one LU for many steps.
  const Reference& ref = plan.reference;
  const Vec3 e_rot = ref.translation ? Vec3::Zero() : ref.e;
  const Vec3 v_lin = ref.translation ? ref.e : Vec3(-ref.e.cross(ref.P));
  if (plan.prescribed) return MakePrescribedOperators(plan, built, std::move(ops), settings, e_rot, v_lin);
  std::string axis_key = use_quasi ? quasi_key : "first order " + settings;
  axis_key.append(" single axis");
  for (int k = 0; k < 3; ++k) axis_key.append(" ").append(KeyOf(e_rot[k])).append(" ").append(KeyOf(v_lin[k]));
  ops.single_axis = built.Cached<dynamics::SingleAxisLinear>(axis_key, [&] {
    return std::make_shared<const dynamics::SingleAxisLinear>(
        use_quasi ? static_cast<const dynamics::LinearizedEquations&>(*ops.quasi) : *ops.full, e_rot, v_lin);
  });
  // Modal forces (Fig. 8b) on the pre-maneuver flexible modes: X_q^T Q, root-sum-square.
  ops.modal_basis = ops.quasi;
  if (!ops.modal_basis)  // full order: the pre-maneuver modes, for the modal forces only
    ops.modal_basis = built.Cached<dynamics::QuasiModal>(quasi_key + " (modal forces)", [&] {
      return std::make_shared<const dynamics::QuasiModal>(ii, stiff, n_modes);
    });
  const Mat& Xmodes = ops.modal_basis->X();
  ops.Xf = Xmodes.bottomRows(ii.n).rightCols(Xmodes.cols() - 6);
  if (ops.quasi) {
    ops.Xq = ops.quasi->X().bottomRows(ii.n);
    ops.Kv = ops.Xq.transpose() * (ii.K_A * ops.Xq);
    ops.Mv = ops.Xq.transpose() * (ii.M_A * ops.Xq);
  }
  return ops;
}

// The appendage's vibration energy in the clamped frame, 1/2 q^T K_A q + 1/2 q'^T M_A q'.
double VibrationEnergy(const dynamics::InertiaIntegrals& ii, const Eigen::Ref<const Vec>& q,
                       const Eigen::Ref<const Vec>& qd) {
  return 0.5 * q.dot(ii.K_A * q) + 0.5 * qd.dot(ii.M_A * qd);
}

maneuver::RigidAcceleration RigidAccelerationOf(const dynamics::ReferenceMotion& r) {
  return maneuver::RigidAcceleration{r.dV + r.w.cross(r.V), r.w, r.dw};
}

// The deformed structure at t, for the pictures.
void RecordMotion(const Plan& plan, const model::Spacecraft& sc, double t, const Vec& x_full, SchemeMotion& motion) {
  const Reference& ref = plan.reference;
  const maneuver::AxisState a = ref.At(t);
  motion.times.push_back(t);
  motion.attitude.push_back(ref.translation ? Mat3::Identity() : Mat3(Eigen::AngleAxisd(a.angle, ref.e)));
  motion.origin.push_back(ref.translation ? Vec3(a.angle * ref.e) : Vec3(ref.P - Eigen::AngleAxisd(a.angle, ref.e) * ref.P));
  motion.displacement.push_back(sc.T() * x_full);
}

// The forces of one output time: the scheme's RSS modal force (Hf: on the modal-force basis),
// the first scheme's modal disturbance parts (Fig. 8b), the discrete commands' peaks.
void RecordForces(const FreeOperators& ops, const maneuver::Actuation& act, const Mat& Hf,
                  const dynamics::ReferenceMotion& r, SchemeRecorder& rec, RunRecord& record) {
  SchemeRecord& R = rec.scheme();
  const maneuver::BasisVec gt = act.Basis(RigidAccelerationOf(r));
  R.control.push_back((Hf * gt).norm());
  if (rec.first()) {
    const std::array<Vec, 3> parts = ops.full->DisturbanceParts(r);
    record.tangential.push_back((ops.Xf.transpose() * (parts[0] + parts[1])).norm());
    record.centrifugal.push_back((ops.Xf.transpose() * parts[2]).norm());
  }
  if (act.U().size()) {
    const Vec u = act.U() * gt;
    for (int j = 0; j < u.size(); ++j) R.peak_commands[j].second = std::max(R.peak_commands[j].second, std::abs(u[j]));
  }
}

// The elastic forces a scheme adds, H g(t), in the integrated coordinates: Hx, N x kBasisSize;
// none when the scheme adds no elastic force (shuttle). Writes g, the basis, at each call.
dynamics::FirstOrderOde::ForceFn SchemeForces(const maneuver::Actuation& act, const Mat& Hx,
                                              maneuver::BasisVec& g) {
  if (Hx.isZero(0)) return {};  // none (shuttle)
  return [&act, &Hx, &g](double, const dynamics::ReferenceMotion& r, const Eigen::Ref<const Vec>&, Eigen::Ref<Vec> f) {
    g = act.Basis(RigidAccelerationOf(r));
    f.noalias() += Hx * g;
  };
}

// One scheme of the free-space linear run: its elastic forces Q_1 = H g(t) added to the
// disturbance (actuation.hpp), in the integrated coordinates.
void IntegrateLinearScheme(const Plan& plan, const Built& built, const FreeOperators& ops, std::size_t k,
                           const ProgressFn& progress, RunRecord& record) {
  const dynamics::InertiaIntegrals& ii = built.integrals();
  const dynamics::LinearizedEquations& eq = *ops.single_axis;
  const int N = eq.dof();
  const maneuver::Actuation act(built.spacecraft(), plan.schemes[k], plan.reference.P);
  // Q_1 in the integrated coordinates: rows 6.. at full order, X_q^T Q_1 quasi-modally.
  Mat Hx = Mat::Zero(N, maneuver::kBasisSize);
  if (ops.quasi) Hx = ops.Xq.transpose() * act.H();
  else Hx.bottomRows(ii.n) = act.H();
  const Mat Hf = ops.Xf.transpose() * act.H();
  maneuver::BasisVec g;
  dynamics::FirstOrderOde ode(
      eq, [&plan](double t, dynamics::ReferenceMotion& r) { plan.reference.Motion(t, r); }, true,
      SchemeForces(act, Hx, g));
  integrate::CvodeIntegrator cv(ode, plan.solver);
  SchemeRecorder rec(plan, built, record, k, progress);
  SchemeRecord& R = rec.scheme();
  R.motion.scheme = plan.schemes[k].name;
  if (act.U().size())
    for (const auto& a : plan.schemes[k].actuators) R.peak_commands.emplace_back(a.name, 0.0);
  Vec ydot(ode.size());
  // Residual vibration on the pre-maneuver modes (quasi-modal: the integrated ones).
  ResidualMeter meter(ii, ops.full->M(), ops.modal_basis->X(), ops.modal_basis->Lambda(),
                      ops.quasi ? "the integrated pre-maneuver modes" : "the lowest pre-maneuver modes");
  R.residual = meter.NewRecord();
  auto on_output = [&](double t, const Vec& y) {
    Vec x_full;
    if (ops.quasi) {
      rec.Row(t, 0.5 * y.head(N).dot(ops.Kv * y.head(N)) + 0.5 * y.tail(N).dot(ops.Mv * y.tail(N)));
      x_full = ops.quasi->Expand(y.head(N));
      meter.RowModal(y.head(N).tail(N - 6), y.tail(N - 6), R.residual);  // u: the modes' own coordinates
    } else {
      rec.Row(t, VibrationEnergy(ii, y.segment(6, ii.n), y.segment(N + 6, ii.n)));
      x_full = y.head(N);
      meter.Row(y.segment(6, ii.n), y.tail(N), R.residual);
    }
    rec.Track(t, x_full.tail(ii.n));
    if (rec.sampling()) {
      dynamics::ReferenceMotion rm;
      plan.reference.Motion(t, rm);
      rec.sample().f_external = act.Loads(RigidAccelerationOf(rm));  // open loop: on the plan
      ode.Rhs(t, y, ydot);
      const Vec xd = ops.quasi ? ops.quasi->Expand(y.tail(N)) : Vec(y.tail(N));
      const Vec xdd = ops.quasi ? ops.quasi->Expand(ydot.tail(N)) : Vec(ydot.tail(N));
      SampleFlight(FreeReference(plan, t), t, x_full, xd, xdd, x_full.tail(ii.n), xd.tail(ii.n), xdd.tail(ii.n), rec);
    }
    dynamics::ReferenceMotion r;
    plan.reference.Motion(t, r);
    RecordForces(ops, act, Hf, r, rec, record);
    if (plan.record_motion) RecordMotion(plan, built.spacecraft(), t, x_full, R.motion);
  };
  on_output(0, Vec::Zero(ode.size()));
  ThrowIfFailed(cv.Integrate(0, Vec::Zero(ode.size()), plan.output_times, on_output, plan.step_bounds));
  AddStats(record.stats, cv.stats());
}


// What the drive supplies at (t, y) of a prescribed run: the zero-order resultant and the rigid
// rows of M x'' + G x' + K x (F*'s rigid rows are zero) of the operator on the integrated
// coordinates, at x = [0 | 0 | q or u].
class PrescribedDrive {
 public:
  PrescribedDrive(const dynamics::InertiaIntegrals& ii, const dynamics::FirstOrderFree& base, dynamics::FirstOrderOde& ode)
      : ii_(ii), base_(base), ode_(ode), data_(base.MakeData()) {
    x_ = xd_ = xdd_ = r_ = Vec::Zero(base.dof());
    ydot_.resize(ode.size());
  }
  Vec6 At(double t, const dynamics::ReferenceMotion& ref, const Vec& y) {
    const int n = base_.n();
    ode_.Rhs(t, y, ydot_);
    x_.tail(n) = y.head(n);
    xd_.tail(n) = y.tail(n);
    xdd_.tail(n) = ydot_.tail(n);
    base_.Residual(*data_, ref, x_, xd_, xdd_, r_);
    return ZeroOrderResultant(ii_, ref) + r_.head<6>();
  }

 private:
  const dynamics::InertiaIntegrals& ii_;
  const dynamics::FirstOrderFree& base_;
  dynamics::FirstOrderOde& ode_;
  std::unique_ptr<dynamics::LinearizedEquations::Data> data_;
  Vec x_, xd_, xdd_, r_, ydot_;
};

// One scheme of the free-space linear run with a prescribed drive (PrescribedBase): y = [q | q']
// at full order, [u | u'] on the clamped modes; the drive's force and moment recorded.
void IntegratePrescribedScheme(const Plan& plan, const Built& built, const FreeOperators& ops, std::size_t k,
                               const ProgressFn& progress, RunRecord& record) {
  const dynamics::InertiaIntegrals& ii = built.integrals();
  const int N = ops.single_axis->dof();
  const maneuver::Actuation act(built.spacecraft(), plan.schemes[k]);
  const Mat Hx = ops.Xc.size() ? Mat(ops.Xc.transpose() * act.H()) : act.H();
  const Mat Hf = ops.Xf.transpose() * act.H();
  maneuver::BasisVec g;
  dynamics::FirstOrderOde ode(
      *ops.single_axis, [&plan](double t, dynamics::ReferenceMotion& r) { plan.reference.Motion(t, r); }, true,
      SchemeForces(act, Hx, g));
  integrate::CvodeIntegrator cv(ode, plan.solver);
  PrescribedDrive drive(ii, *ops.base, ode);
  SchemeRecorder rec(plan, built, record, k, progress);
  SchemeRecord& R = rec.scheme();
  R.motion.scheme = plan.schemes[k].name;
  if (act.U().size())
    for (const auto& a : plan.schemes[k].actuators) R.peak_commands.emplace_back(a.name, 0.0);
  Vec ydot(ode.size());
  auto on_output = [&](double t, const Vec& y) {
    const auto u = y.head(N), ud = y.tail(N);
    rec.Row(t, ops.Xc.size() ? 0.5 * u.dot(ops.Kv * u) + 0.5 * ud.dot(ops.Mv * ud) : VibrationEnergy(ii, u, ud));
    const Vec q = ops.Xc.size() ? Vec(ops.Xc * u) : Vec(u);
    rec.Track(t, q);
    dynamics::ReferenceMotion r;
    plan.reference.Motion(t, r);
    const Vec6 at_O = drive.At(t, r, y);
    rec.Drive(at_O);
    if (rec.sampling()) {
      // The scheme's loads on the structure; on the body, the drive's force and moment at O.
      rec.sample().f_external = act.Loads(RigidAccelerationOf(r));
      rec.sample().f_external.segment<6>(built.spacecraft().body_dof()) = at_O;
      ode.Rhs(t, y, ydot);
      const Vec qd = ops.Xc.size() ? Vec(ops.Xc * ud) : Vec(ud);
      const Vec qdd = ops.Xc.size() ? Vec(ops.Xc * ydot.tail(N)) : Vec(ydot.tail(N));
      SampleOnReference(FreeReference(plan, t), t, q, qd, qdd, rec);
    }
    RecordForces(ops, act, Hf, r, rec, record);
    if (plan.record_motion) {
      Vec x_full = Vec::Zero(6 + ii.n);
      x_full.tail(ii.n) = q;
      RecordMotion(plan, built.spacecraft(), t, x_full, R.motion);
    }
  };
  on_output(0, Vec::Zero(ode.size()));
  ThrowIfFailed(cv.Integrate(0, Vec::Zero(ode.size()), plan.output_times, on_output, plan.step_bounds));
  AddStats(record.stats, cv.stats());
}

}  // namespace

RunRecord RunFirstOrder(const Plan& plan, const Built& built, const ProgressFn& progress) {
  RunRecord record = NewRecord(plan);
  const FreeOperators ops = MakeFreeOperators(plan, built);
  record.dof = ops.single_axis->dof();
  const int asked = plan.simulation().modes > 0 ? plan.simulation().modes : 20;
  // The basis asked for: pre-maneuver modes, or (a prescribed drive) clamped appendage modes.
  const bool integrated = ops.quasi || (plan.prescribed && plan.simulation().equations == SimulationConfig::Equations::kQuasiModal);
  NoteRaisedCount(record.notes, integrated ? "simulation.modes" : "simulation.modes (the modal forces' basis)", asked,
                  ops.modal_basis ? ops.modal_basis->dof() : static_cast<int>(ops.Xf.cols()));
  if (!plan.simulation().eigen_times.empty())  // frozen eigenvalues of the integrated equations (Tables 5-6)
    record.eigen = FrozenEigenHistory(
        plan,
        [&](double t, Mat& M, Mat& G, Mat& K) {
          dynamics::ReferenceMotion r;
          plan.reference.Motion(t, r);
          M = ops.single_axis->M();
          ops.single_axis->Matrices(r, G, K);
        },
        record.dof);
  record.setup_done = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < plan.schemes.size(); ++k)
    if (plan.prescribed) IntegratePrescribedScheme(plan, built, ops, k, progress, record);
    else IntegrateLinearScheme(plan, built, ops, k, progress, record);
  return record;
}

}  // namespace scole::sim::jobs
