#include "residual.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace scole::sim::jobs {

ResidualMeter::ResidualMeter(const dynamics::InertiaIntegrals& ii, const Mat& M, const Mat& X, const Vec& lambda,
                             std::string basis)
    : ii_(ii), M_(M), Mrr_(M.topLeftCorner(6, 6)), basis_(std::move(basis)) {
  const Eigen::Index nf = std::max<Eigen::Index>(X.cols() - 6, 0);
  XtM_ = X.rightCols(nf).transpose() * M;
  lambda_ = lambda.tail(nf);
  x_ = Vec::Zero(M.rows());
  Mv_.resize(M.rows());
}

ResidualRecord ResidualMeter::NewRecord() const {
  ResidualRecord r;
  r.frequencies_hz = lambda_.cwiseMax(0.0).cwiseSqrt() / (2 * std::numbers::pi);
  r.basis = basis_;
  return r;
}

void ResidualMeter::Row(const Eigen::Ref<const Vec>& q, const Eigen::Ref<const Vec>& v, ResidualRecord& r) {
  Mv_.noalias() = M_ * v;
  const Eigen::Matrix<double, 6, 1> p = Mv_.head<6>();
  const double kinetic = 0.5 * v.dot(Mv_) - 0.5 * p.dot(Mrr_.solve(p));
  r.energy.push_back(kinetic + 0.5 * q.dot(ii_.K_A * q));
  x_.tail(ii_.n) = q;  // the rigid coordinates drop out of phi_k^T M x (M-orthogonality)
  r.eta = XtM_ * x_;
  r.eta_dot = XtM_ * v;
}

void ResidualMeter::RowModal(const Eigen::Ref<const Vec>& eta, const Eigen::Ref<const Vec>& eta_dot,
                             ResidualRecord& r) const {
  r.energy.push_back(0.5 * (eta_dot.squaredNorm() + eta.dot(lambda_.cwiseProduct(eta))));
  r.eta = eta;
  r.eta_dot = eta_dot;
}

std::shared_ptr<const dynamics::QuasiModal> PreManeuverModes(const Built& built, int count) {
  // Conventional stiffening: only the modes are used (Eq. 64 does not depend on it).
  return built.Cached<dynamics::QuasiModal>("pre-maneuver modes " + std::to_string(count), [&] {
    return std::make_shared<const dynamics::QuasiModal>(built.integrals(), dynamics::Stiffening::kConventional, count);
  });
}

ResidualMeter MakeResidualMeter(const Built& built, int count, std::string basis) {
  const std::shared_ptr<const dynamics::QuasiModal> modes = PreManeuverModes(built, count);
  const dynamics::FirstOrderFree op(built.shared_integrals(), dynamics::Stiffening::kConventional);
  return ResidualMeter(built.integrals(), op.M(), modes->X(), modes->Lambda(), std::move(basis));
}

}  // namespace scole::sim::jobs
