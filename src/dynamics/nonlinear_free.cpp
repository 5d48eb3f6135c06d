#include "scole/dynamics/nonlinear_free.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cassert>

#include "scole/math/skew.hpp"

namespace scole::dynamics {
namespace {
constexpr int Eps(int i, int k, int l) {
  return (i == k || k == l || i == l) ? 0 : (((k - i + 3) % 3 == 1) ? 1 : -1);
}
Mat3 Rot(const Eigen::Ref<const Vec>& y) {
  Eigen::Quaterniond q(y[3], y[4], y[5], y[6]);
  return q.normalized().toRotationMatrix();  // body -> inertial
}
}  // namespace

NonlinearFree::NonlinearFree(const InertiaIntegrals& ii, NonlinearFreeOptions options)
    : I_(ii), opt_(std::move(options)), n_(ii.n) {
  const Mat MA = Mat(I_.M_A);
  Eigen::LLT<Mat> llt(MA);
  Minv_ = llt.solve(Mat::Identity(n_, n_));
  Minv_PhiB_T_ = Minv_ * I_.Phi_bar.transpose();
  if (opt_.damping_ratio > 0) {
    // C = M X diag(2 zeta w) X^T M over the clamped appendage modes (X^T M X = 1).
    Eigen::GeneralizedSelfAdjointEigenSolver<Mat> es(Mat(I_.K_A), MA);
    const Vec w = es.eigenvalues().cwiseMax(0.0).cwiseSqrt();
    const Mat MX = MA * es.eigenvectors();
    C_damp_ = MX * (2 * opt_.damping_ratio * w).asDiagonal() * MX.transpose();
  }
  for (auto& v : Mq_) v.resize(n_);
  for (auto& v : Wqd_) v.resize(n_);
  B_.resize(6, n_);
  X_.resize(n_, 6);
  fq_.resize(n_);
  tmp_.resize(n_);
  loads_.q = Vec::Zero(n_);
}

void NonlinearFree::Configure(const Eigen::Ref<const Vec>& y) const {
  const auto q = y.segment(q_at(), n_);
  for (int kl = 0; kl < 9; ++kl) Mq_[kl].noalias() = I_.M_kl[kl] * q;
  S_.noalias() = I_.Phi_bar * q;
  S_ += I_.S0;
  J_ = I_.J0;
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 3; ++l)
      J_(k, l) += I_.a_kl[3 * k + l].dot(q) + I_.a_kl[3 * l + k].dot(q) + q.dot(Mq_[3 * k + l]);
  const Mat3 dJ = J_ - I_.J0;
  Iq_ = I_.I0 + dJ.trace() * Mat3::Identity() - dJ;
  B_.topRows(3) = I_.Phi_bar;
  B_.bottomRows(3) = I_.Phi_tilde;
  for (int i = 0; i < 3; ++i)  // Psi(q) row i = q^T W_i = -(W_i q)^T, W_i q = sum eps_ikl M_kl q
    for (int k = 0; k < 3; ++k)
      for (int l = 0; l < 3; ++l)
        if (const int e = Eps(i, k, l)) B_.row(3 + i) -= double(e) * Mq_[3 * k + l].transpose();
}

bool NonlinearFree::Rhs(double t, const Eigen::Ref<const Vec>& y, Eigen::Ref<Vec> ydot) {
  Configure(y);
  const Mat3 Rq = Rot(y);
  const auto q = y.segment(q_at(), n_);
  const Vec3 V = y.segment<3>(V_at()), w = y.segment<3>(w_at());
  const auto qd = y.segment(qd_at(), n_);

  loads_.force.setZero();
  loads_.moment.setZero();
  loads_.q.setZero();
  if (opt_.loads) opt_.loads(t, y, loads_);

  for (int i = 0; i < 3; ++i) Wqd_[i].noalias() = I_.W[i] * qd;
  Vec3 Sd, h;
  Sd.noalias() = I_.Phi_bar * qd;
  h.noalias() = B_.bottomRows(3) * qd;
  const Vec3 p = I_.m * V + w.cross(S_) + Sd;
  h += S_.cross(V) + Iq_ * w;
  Mat3 Jd;
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 3; ++l)
      Jd(k, l) = (I_.a_kl[3 * k + l] + I_.a_kl[3 * l + k] + Mq_[3 * k + l] + Mq_[3 * l + k]).dot(qd);
  const Mat3 Id = Jd.trace() * Mat3::Identity() - Jd;

  Vec3 F = loads_.force, Mo = loads_.moment;
  fq_ = loads_.q;
  fq_.noalias() -= I_.K_A * q;
  if (C_damp_.size()) fq_.noalias() -= C_damp_ * qd;
  if (opt_.earth_gm > 0) {
    // Point-mass gravity to second order in r/|R| (Eq. 11), body frame rho = C R.
    const Vec3 rho = Rq.transpose() * y.segment<3>(kR);
    const double d = rho.norm(), d2 = d * d, d3 = d2 * d, d5 = d3 * d2, d7 = d5 * d2;
    const double GM = opt_.earth_gm, trJ = J_.trace(), rJr = rho.dot(J_ * rho);
    const Vec3 dVdrho = -GM * (-I_.m * rho / d3 - S_ / d3 + 3 * rho.dot(S_) * rho / d5 +
                               (3 * J_ * rho - rho * trJ) / d5 - 2.5 * (3 * rJr - d2 * trJ) * rho / d7);
    F -= dVdrho;
    // Torque from the terms not parallel to rho only: rho x (c rho) is zero exactly but not in
    // floating point, and the central term is 1e14 times the gravity-gradient torque.
    Mo += (GM / d3) * rho.cross(S_) - (3 * GM / d5) * rho.cross(J_ * rho);
    // Q_g = GM [-Phi_bar^T rho / d^3 + sum_kl (3 rho_k rho_l - d^2 delta_kl)(a_kl + M_kl q) / d^5]
    fq_.noalias() -= (GM / d3) * (I_.Phi_bar.transpose() * rho);
    for (int k = 0; k < 3; ++k)
      for (int l = 0; l < 3; ++l) {
        const double G = (3 * rho[k] * rho[l] - (k == l ? d2 : 0.0)) * GM / d5;
        fq_ += G * (I_.a_kl[3 * k + l] + Mq_[3 * k + l]);
      }
  }
  // Elastic equation right side (docs/theory.md, Sec. 7).
  for (int i = 0; i < 3; ++i) fq_ += (2 * w[i]) * Wqd_[i];
  fq_.noalias() += I_.Phi_bar.transpose() * V.cross(w);
  const double w2 = w.squaredNorm();
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 3; ++l) {
      const double D = (k == l ? w2 : 0.0) - w[k] * w[l];
      if (D != 0.0) fq_ += D * (I_.a_kl[3 * k + l] + Mq_[3 * k + l]);
    }
  Eigen::Matrix<double, 6, 1> f6;
  f6.head<3>() = F - w.cross(p) - w.cross(Sd);
  f6.tail<3>() = Mo - w.cross(h) - V.cross(p) - Sd.cross(V) - Id * w;

  // Solve [A B; B^T M_A] [a; q''] = [f6; fq] by the Schur complement on M_A (constant).
  X_.leftCols(3) = Minv_PhiB_T_;
  X_.rightCols(3).noalias() = Minv_ * B_.bottomRows(3).transpose();
  Eigen::Matrix<double, 6, 6> A;
  A.topLeftCorner<3, 3>() = I_.m * Mat3::Identity();
  A.topRightCorner<3, 3>() = -math::Cross(S_);
  A.bottomLeftCorner<3, 3>() = math::Cross(S_);
  A.bottomRightCorner<3, 3>() = Iq_;
  A.noalias() -= B_ * X_;
  tmp_.noalias() = Minv_ * fq_;
  f6.noalias() -= B_ * tmp_;
  const Eigen::Matrix<double, 6, 1> a = A.ldlt().solve(f6);
  ydot.segment(qd_at(), n_) = tmp_;
  ydot.segment(qd_at(), n_).noalias() -= X_ * a;
  ydot.segment<3>(V_at()) = a.head<3>();
  ydot.segment<3>(w_at()) = a.tail<3>();

  ydot.segment<3>(kR) = Rq * V;
  const Eigen::Quaterniond Q(y[3], y[4], y[5], y[6]);
  const Eigen::Quaterniond dq = Q * Eigen::Quaterniond(0, w.x(), w.y(), w.z());
  ydot[3] = 0.5 * dq.w();
  ydot[4] = 0.5 * dq.x();
  ydot[5] = 0.5 * dq.y();
  ydot[6] = 0.5 * dq.z();
  ydot.segment(q_at(), n_) = qd;
  return true;
}

double NonlinearFree::Energy(const Vec& y) const {
  Configure(y);
  const auto q = y.segment(q_at(), n_);
  const Vec3 V = y.segment<3>(V_at()), w = y.segment<3>(w_at());
  const Vec qd = y.segment(qd_at(), n_);
  // T = 1/2 v^T M(q) v with M(q) = [m 1, -[S x], Phi_bar; [S x], I(q), B_rot; ., ., M_A].
  double T = 0.5 * I_.m * V.squaredNorm() + V.dot(w.cross(S_)) + 0.5 * w.dot(Iq_ * w) +
             V.dot(I_.Phi_bar * qd) + w.dot(B_.bottomRows(3) * qd) + 0.5 * qd.dot(I_.M_A * qd);
  double U = 0.5 * q.dot(I_.K_A * q);
  if (opt_.earth_gm > 0) {
    const Vec3 rho = Rot(y).transpose() * y.segment<3>(kR);
    const double d = rho.norm(), d2 = d * d;
    U -= opt_.earth_gm * (I_.m / d - rho.dot(S_) / (d2 * d) +
                          (3 * rho.dot(J_ * rho) - d2 * J_.trace()) / (2 * d2 * d2 * d));
  }
  return T + U;
}

Vec3 NonlinearFree::LinearMomentum(const Vec& y) const {
  Configure(y);
  const Vec3 V = y.segment<3>(V_at()), w = y.segment<3>(w_at());
  const Vec3 p = I_.m * V + w.cross(S_) + I_.Phi_bar * y.segment(qd_at(), n_);
  return Rot(y) * p;
}

Vec3 NonlinearFree::AngularMomentum(const Vec& y) const {
  Configure(y);
  const Vec3 V = y.segment<3>(V_at()), w = y.segment<3>(w_at());
  const auto qd = y.segment(qd_at(), n_);
  const Vec3 p = I_.m * V + w.cross(S_) + I_.Phi_bar * qd;
  const Vec3 h = S_.cross(V) + Iq_ * w + B_.bottomRows(3) * qd;
  const Mat3 Rq = Rot(y);
  return y.segment<3>(kR).cross(Rq * p) + Rq * h;
}

double NonlinearFree::VibrationEnergy(const Vec& y) const {
  const auto q = y.segment(q_at(), n_);
  const auto qd = y.segment(qd_at(), n_);
  return 0.5 * q.dot(I_.K_A * q) + 0.5 * qd.dot(I_.M_A * qd);
}

Vec MakeFreeState(const NonlinearFree& sys, const Vec3& R, const Eigen::Quaterniond& att,
                  const Vec& q, const Vec3& V, const Vec3& omega, const Vec& qdot) {
  Vec y = Vec::Zero(sys.size());
  y.segment<3>(NonlinearFree::kR) = R;
  const Eigen::Quaterniond a = att.normalized();
  y[3] = a.w();
  y[4] = a.x();
  y[5] = a.y();
  y[6] = a.z();
  if (q.size()) y.segment(sys.q_at(), sys.n()) = q;
  y.segment<3>(sys.V_at()) = V;
  y.segment<3>(sys.w_at()) = omega;
  if (qdot.size()) y.segment(sys.qd_at(), sys.n()) = qdot;
  return y;
}

}  // namespace scole::dynamics
