#include "scole/dynamics/linearize.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <functional>

namespace scole::dynamics {
namespace {

Eigen::Quaterniond Exp(const Vec3& beta) {
  const double a = beta.norm();
  return a > 0 ? Eigen::Quaterniond(Eigen::AngleAxisd(a, beta / a)) : Eigen::Quaterniond::Identity();
}

void SetQuat(Vec& y, int at, const Eigen::Quaterniond& Q) {
  y[at] = Q.w();
  y[at + 1] = Q.x();
  y[at + 2] = Q.y();
  y[at + 3] = Q.z();
}

// The linearisation shared by both systems: the residual of the nonlinear equations
//   r(x, x', x'') = M(y) a(x, x', x'') - z(y) - l,   y = the state of the perturbed motion,
// a = its accelerations, l = the zero-order loads, is linearised at x = x' = x'' = 0 (the
// accelerations of the perturbation set to zero, as in the hand derivation, so that nothing
// of second order, F* times a perturbation, enters the matrices): M = dr/dx'', G = dr/dx',
// K = dr/dx, F* = -r(0).
struct Problem {
  int N = 0;
  std::function<void(const Vec& x, const Vec& xd, Mat& M, Vec& z)> mass_forces;  // at the mapped state
  std::function<Vec(const Vec& x, const Vec& xd)> accelerations;  // a of the motion with x'' = 0
  std::vector<int> rigid_rows;   // rows of a where the zero-order loads act
  Vec step_x, step_v;            // difference steps per coordinate
};

// Also returns, in `loads`, the zero-order loads on every row (zero off the rigid rows).
LinearizedMatrices Solve(const Problem& p, Vec& loads) {
  const int N = p.N;
  Mat M0;
  Vec z0;
  const Vec zero = Vec::Zero(N);
  p.mass_forces(zero, zero, M0, z0);
  // Zero-order loads on the rigid rows: what makes the reference exact there (Eqs. 44, 47).
  const Vec a0 = p.accelerations(zero, zero);
  Vec l = Vec::Zero(N);
  const Vec need = M0 * a0 - z0;
  for (int r : p.rigid_rows) l[r] = need[r];
  auto residual = [&](const Vec& x, const Vec& xd) {
    Mat M;
    Vec z;
    p.mass_forces(x, xd, M, z);
    return Vec(M * p.accelerations(x, xd) - z - l);
  };
  LinearizedMatrices out;
  out.M = 0.5 * (M0 + M0.transpose());
  out.F = -residual(zero, zero);
  Mat K(N, N);
  out.G.resize(N, N);
  for (int j = 0; j < N; ++j) {
    Vec e = Vec::Zero(N);
    e[j] = p.step_x[j];
    K.col(j) = (residual(e, zero) - residual(-e, zero)) / (2 * p.step_x[j]);
    e[j] = p.step_v[j];
    out.G.col(j) = (residual(zero, e) - residual(zero, -e)) / (2 * p.step_v[j]);
  }
  out.K_S = 0.5 * (K + K.transpose());
  out.K_NS = 0.5 * (K - K.transpose());
  for (int r : p.rigid_rows) out.F[r] = 0;  // zero by construction; round-off removed
  loads = l;
  return out;
}

}  // namespace

LinearizedMatrices Linearize(NonlinearFree& sys, const RigidReference& ref) {
  const int n = sys.n(), N = 6 + n;
  Problem p;
  p.N = N;
  const Mat3 C0T = ref.attitude.normalized().toRotationMatrix();  // body -> inertial
  auto state = [&](const Vec& x, const Vec& xd) {
    const Vec3 R1 = x.head<3>(), beta = x.segment<3>(3), R1d = xd.head<3>(), betad = xd.segment<3>(3);
    Vec y = Vec::Zero(sys.size());
    y.segment<3>(NonlinearFree::kR) = ref.R + C0T * R1;
    SetQuat(y, NonlinearFree::kQuat, (ref.attitude * Exp(beta)).normalized());
    y.segment(sys.q_at(), n) = x.tail(n);
    y.segment<3>(sys.V_at()) = ref.V + R1d + ref.w.cross(R1) + ref.V.cross(beta);  // Eq. 38b
    y.segment<3>(sys.w_at()) = ref.w + betad + ref.w.cross(beta);
    y.segment(sys.qd_at(), n) = xd.tail(n);
    return y;
  };
  p.mass_forces = [&](const Vec& x, const Vec& xd, Mat& M, Vec& z) { sys.MassAndForces(0, state(x, xd), M, z); };
  p.accelerations = [&](const Vec& x, const Vec& xd) {  // Eq. 38b differentiated, x'' = 0
    const Vec3 R1 = x.head<3>(), beta = x.segment<3>(3), R1d = xd.head<3>(), betad = xd.segment<3>(3);
    Vec a = Vec::Zero(N);
    a.head<3>() = ref.dV + ref.dw.cross(R1) + ref.w.cross(R1d) + ref.dV.cross(beta) + ref.V.cross(betad);
    a.segment<3>(3) = ref.dw + ref.dw.cross(beta) + ref.w.cross(betad);
    return a;
  };
  p.rigid_rows = {0, 1, 2, 3, 4, 5};
  // Steps: translation 1e-4 of the distance to the attracting centre (orbit: the 1/r^3 field
  // is smooth on that scale, truncation ~1e-8; round-off of the central force stays below the
  // gravity-gradient terms) or 1e-5; rotations 1e-5 rad; elastic and rates 1e-5.
  p.step_x = Vec::Constant(N, 1e-5);
  p.step_x.head<3>().setConstant(std::max(1e-5, 1e-4 * ref.R.norm()));
  p.step_v = Vec::Constant(N, 1e-5);
  Vec loads;
  LinearizedMatrices out = Solve(p, loads);
  out.force = loads.head<3>();
  out.moment = loads.segment<3>(3);
  return out;
}

LinearizedMatrices Linearize(NonlinearLab& sys, const RigidReference& ref) {
  const int ne = sys.n_eta(), n = sys.n(), N = ne + 3 + n;
  Problem p;
  p.N = N;
  const Vec y_rest = sys.Equilibrium();
  auto state = [&](const Vec& x, const Vec& xd) {
    const Vec3 beta = x.segment<3>(ne), betad = xd.segment<3>(ne);
    Vec y = y_rest;
    y.segment(sys.eta_at(), ne) += x.head(ne);
    SetQuat(y, sys.quat_at(), (ref.attitude * Exp(beta)).normalized());
    y.segment(sys.q_at(), n) += x.tail(n);
    y.segment(sys.etad_at(), ne) = xd.head(ne);
    y.segment<3>(sys.w_at()) = ref.w + betad + ref.w.cross(beta);
    y.segment(sys.qd_at(), n) = xd.tail(n);
    return y;
  };
  p.mass_forces = [&](const Vec& x, const Vec& xd, Mat& M, Vec& z) { sys.MassAndForces(0, state(x, xd), M, z); };
  p.accelerations = [&](const Vec& x, const Vec& xd) {
    const Vec3 beta = x.segment<3>(ne), betad = xd.segment<3>(ne);
    Vec a = Vec::Zero(N);
    a.segment<3>(ne) = ref.dw + ref.dw.cross(beta) + ref.w.cross(betad);
    return a;
  };
  p.rigid_rows = {ne, ne + 1, ne + 2};  // the moment on the body; the joint carries the force
  p.step_x = Vec::Constant(N, 1e-5);
  p.step_v = Vec::Constant(N, 1e-5);
  Vec loads;
  LinearizedMatrices out = Solve(p, loads);
  out.moment = loads.segment<3>(ne);
  return out;
}

}  // namespace scole::dynamics

namespace scole::dynamics {

TabulatedLinear::TabulatedLinear(std::vector<double> times, const std::vector<LinearizedMatrices>& knots)
    : n_(static_cast<int>(knots.front().M.rows())), t_(std::move(times)), llt_(n_) {
  for (const auto& k : knots) {
    M_.push_back(k.M);
    G_.push_back(k.G);
    K_.push_back(k.K_S + k.K_NS);
    F_.push_back(k.F);
  }
  Mi_ = Mat::Zero(n_, n_);
  Gi_ = Mat::Zero(n_, n_);
  Ki_ = Mat::Zero(n_, n_);
  Fi_ = Vec::Zero(n_);
}

bool TabulatedLinear::Rhs(double t, const Eigen::Ref<const Vec>& y, Eigen::Ref<Vec> ydot) {
  const double u = std::clamp(t, t_.front(), t_.back());
  const auto it = std::upper_bound(t_.begin(), t_.end(), u);
  const std::size_t k = std::clamp<std::size_t>(static_cast<std::size_t>(it - t_.begin()), 1, t_.size() - 1);
  const double s = (u - t_[k - 1]) / (t_[k] - t_[k - 1]), r = 1 - s;
  Mi_ = r * M_[k - 1] + s * M_[k];
  Gi_ = r * G_[k - 1] + s * G_[k];
  Ki_ = r * K_[k - 1] + s * K_[k];
  Fi_ = r * F_[k - 1] + s * F_[k];
  Fi_.noalias() -= Gi_ * y.tail(n_);
  Fi_.noalias() -= Ki_ * y.head(n_);
  llt_.compute(Mi_);
  if (llt_.info() != Eigen::Success) return false;
  llt_.solveInPlace(Fi_);
  ydot.head(n_) = y.tail(n_);
  ydot.tail(n_) = Fi_;
  return true;
}

}  // namespace scole::dynamics
