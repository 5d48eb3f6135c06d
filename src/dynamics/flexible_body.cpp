#include "flexible_body.hpp"

#include "scole/math/skew.hpp"

namespace scole::dynamics {
namespace {
constexpr int Eps(int i, int k, int l) {
  return (i == k || k == l || i == l) ? 0 : (((k - i + 3) % 3 == 1) ? 1 : -1);
}
}  // namespace

FlexibleBody::FlexibleBody(const InertiaIntegrals& ii) : I_(ii), n_(ii.n) {
  for (auto& v : Mq_) v = Vec::Zero(n_);
  for (auto& v : Wqd_) v = Vec::Zero(n_);
  B_ = Mat::Zero(6, n_);
}

void FlexibleBody::Configure(const Eigen::Ref<const Vec>& q) {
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

Vec3 FlexibleBody::LinearMomentum(const Vec3& V, const Vec3& w, const Eigen::Ref<const Vec>& qd) const {
  return I_.m * V + w.cross(S_) + I_.Phi_bar * qd;
}

Vec3 FlexibleBody::AngularMomentum(const Vec3& V, const Vec3& w, const Eigen::Ref<const Vec>& qd) const {
  return S_.cross(V) + Iq_ * w + B_.bottomRows(3) * qd;
}

double FlexibleBody::KineticEnergy(const Vec3& V, const Vec3& w, const Eigen::Ref<const Vec>& qd) const {
  // T = 1/2 v^T M(q) v with M(q) = [m 1, -[S x], Phi_bar; [S x], I(q), B_rot; ., ., M_A].
  return 0.5 * I_.m * V.squaredNorm() + V.dot(w.cross(S_)) + 0.5 * w.dot(Iq_ * w) + V.dot(I_.Phi_bar * qd) +
         w.dot(B_.bottomRows(3) * qd) + 0.5 * qd.dot(I_.M_A * qd);
}

Mat6 FlexibleBody::RigidMass() const {
  Mat6 A;
  A.topLeftCorner<3, 3>() = I_.m * Mat3::Identity();
  A.topRightCorner<3, 3>() = -math::Cross(S_);
  A.bottomLeftCorner<3, 3>() = math::Cross(S_);
  A.bottomRightCorner<3, 3>() = Iq_;
  return A;
}

void FlexibleBody::AddInertialForces(const Vec3& V, const Vec3& w, const Eigen::Ref<const Vec>& qd, Vec6& f6,
                                     Eigen::Ref<Vec> fq) {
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
  // Elastic equation (docs/theory.md, Sec. 7): Coriolis, transport and centrifugal terms.
  for (int i = 0; i < 3; ++i) fq += (2 * w[i]) * Wqd_[i];
  fq.noalias() += I_.Phi_bar.transpose() * V.cross(w);
  const double w2 = w.squaredNorm();
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 3; ++l) {
      const double D = (k == l ? w2 : 0.0) - w[k] * w[l];
      if (D != 0.0) fq += D * (I_.a_kl[3 * k + l] + Mq_[3 * k + l]);
    }
  f6.head<3>() += -w.cross(p) - w.cross(Sd);
  f6.tail<3>() += -w.cross(h) - V.cross(p) - Sd.cross(V) - Id * w;
}

}  // namespace scole::dynamics
