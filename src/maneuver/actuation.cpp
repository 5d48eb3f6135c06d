#include "scole/maneuver/actuation.hpp"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <Eigen/SparseCholesky>
#include <cmath>

#include "scole/core/error.hpp"

namespace scole::maneuver {

const char* ToString(SchemeSpec::Type t) { return NameOf(t); }

namespace {

// The appendage node at x, or -1 (the point is then taken to be on the reference body).
int AppendageNodeAt(const model::Spacecraft& sc, const Vec3& x) {
  const double tol = 1e-9 * (1 + x.norm());
  for (int i = 0; i < sc.mesh().num_nodes(); ++i)
    if (sc.roles()[i] == model::NodeRole::kAppendage && (sc.mesh().nodes[i] - x).norm() <= tol) return i;
  return -1;
}

}  // namespace

Actuation::Actuation(const model::Spacecraft& sc, const SchemeSpec& spec) : sc_(sc), spec_(spec) {
  const int nf = sc.num_full(), nq = sc.num_q(), bd = sc.body_dof();
  RO_ = sc.RigidField(Vec3::Zero());
  const Mat MR = sc.full_mass() * RO_;
  J_ = RO_.transpose() * MR;
  Pd_ = MR;  // consistent loads of m(p) (a_O + w' x r): M_full times the rigid field
  Tq_ = sc.T().middleCols(sc.q_offset(), nq);
  const Mat Qd = Tq_.transpose() * Pd_;  // nq x 6
  H_ = Mat::Zero(nq, 12);
  if (spec.type == SchemeSpec::Type::kDistributed) H_.leftCols(6) = Qd;
  if (spec.type != SchemeSpec::Type::kDiscrete) return;

  const int na = static_cast<int>(spec.actuators.size());
  B_ = Mat::Zero(nf, na);
  for (int j = 0; j < na; ++j) {
    const Actuator& a = spec.actuators[j];
    const Vec3 d = a.direction.normalized();
    if (a.kind == Actuator::Kind::kMoment) {
      B_.block<3, 1>(bd + 3, j) = d;
      continue;
    }
    const int node = AppendageNodeAt(sc, a.point);
    if (node >= 0) {
      B_.block<3, 1>(6 * node, j) = d;
    } else {  // on the rigid body: the force at O and its moment about O
      B_.block<3, 1>(bd, j) = d;
      B_.block<3, 1>(bd + 3, j) = a.point.cross(d);
    }
  }
  const Mat C = RO_.transpose() * B_;  // 6 x na
  const Mat E = Tq_.transpose() * B_;  // nq x na
  // Compliance weighting K_A^-1 (the clamped appendage is statically determinate on the body).
  const SpMat KA = sc.K_elastic().bottomRightCorner(nq, nq);
  Eigen::SimplicialLDLT<SpMat> ldlt(KA);
  if (ldlt.info() != Eigen::Success)
    throw NumericalError("actuation: the appendage stiffness is singular", "ALLOCATION_SINGULAR");
  const Mat Y = ldlt.solve(E);
  Mat N = E.transpose() * Y;            // na x na
  Mat R = Mat::Zero(na + 6, 12);        // right-hand sides per unit g
  R.topLeftCorner(na, 6) = Y.transpose() * Qd;
  R.block(na, 0, 6, 6) = J_;
  R.block(na, 6, 6, 6).setIdentity();
  const double s = N.norm() > 0 ? N.norm() : 1.0;  // scale the cost: same minimiser
  Mat Kkt = Mat::Zero(na + 6, na + 6);
  Kkt.topLeftCorner(na, na) = N / s;
  Kkt.topRightCorner(na, 6) = C.transpose();
  Kkt.bottomLeftCorner(6, na) = C;
  R.topRows(na) /= s;
  Eigen::FullPivHouseholderQR<Mat> qr(C);
  if (qr.rank() < 6)
    throw InputError({}, "actuators",
                     "the actuators cannot produce every force and moment the maneuver needs",
                     "rank " + std::to_string(qr.rank()) + " of 6",
                     "forces and moments whose resultants span all six directions (e.g. the shuttle's six)");
  const Eigen::CompleteOrthogonalDecomposition<Mat> cod(Kkt);
  U_ = cod.solve(R).topRows(na);
  H_ = E * U_;
}

Eigen::Matrix<double, 12, 1> Actuation::Basis(const RigidAcceleration& r) const {
  const Vec3 S(J_(5, 1), J_(3, 2), J_(4, 0));  // J's force-rotation block is -[S x]
  const Mat3 I = J_.bottomRightCorner<3, 3>();
  Eigen::Matrix<double, 12, 1> g;
  g << r.a_O, r.dw, r.w.cross(r.w.cross(S)), r.w.cross(I * r.w);
  return g;
}

Vec6 Actuation::Required(const RigidAcceleration& r) const {
  const Eigen::Matrix<double, 12, 1> g = Basis(r);
  return J_ * g.head<6>() + g.tail<6>();
}

Vec6 Actuation::Resultant(const Vec& loads) const { return RO_.transpose() * loads; }

Vec Actuation::Loads(const RigidAcceleration& r) const {
  const Eigen::Matrix<double, 12, 1> g = Basis(r);
  const int bd = sc_.body_dof();
  Vec P = Vec::Zero(sc_.num_full());
  switch (spec_.type) {
    case SchemeSpec::Type::kShuttle:
      P.segment<6>(bd) = Required(r);
      break;
    case SchemeSpec::Type::kDistributed:
      P = Pd_ * g.head<6>();
      P.segment<6>(bd) += g.tail<6>();  // the gyroscopic and centrifugal remainder, on the body
      break;
    case SchemeSpec::Type::kDiscrete:
      P = B_ * (U_ * g);
      break;
  }
  return P;
}

}  // namespace scole::maneuver
