// Actuation schemes (maneuver/actuation.hpp) on a small flexible structure with no symmetry:
// every scheme produces the maneuver's resultant exactly (Eqs. 44, 57); the distributed loads
// cancel the translational and tangential disturbance on the appendage (Eq. 56); the discrete
// allocation meets its constraint exactly and fits the distributed loads better than none.
#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>

#include "../dynamics/test_models.hpp"
#include "scole/core/error.hpp"
#include "scole/dynamics/first_order.hpp"
#include "scole/dynamics/inertia_integrals.hpp"
#include "scole/maneuver/actuation.hpp"
#include "scole/model/spacecraft.hpp"

namespace scole::maneuver {
namespace {

using Type = SchemeSpec::Type;

// Round-off bound: the loads are sums over ~100 DOFs of products of O(1) numbers.
constexpr double kRoundOff = 1e-11;

struct Fixture {
  model::Spacecraft sc = model::Spacecraft::Build(testing::FlexibleArms(4), {});
  dynamics::InertiaIntegrals ii = dynamics::ComputeInertiaIntegrals(sc, false);
};

RigidAcceleration Sample() {
  RigidAcceleration r;
  r.a_O = Vec3(0.3, -0.7, 0.2);
  r.w = Vec3(0.9, -0.4, 0.6);
  r.dw = Vec3(-0.5, 1.1, 0.8);
  return r;
}

SchemeSpec Discrete(bool with_arm_thrusters) {
  SchemeSpec s{"discrete", Type::kDiscrete, {}};
  for (int k = 0; k < 3; ++k) {
    s.actuators.push_back({"f", Actuator::Kind::kForce, Vec3(0.1, 0.2, 0.3), Vec3::Unit(k)});
    s.actuators.push_back({"m", Actuator::Kind::kMoment, Vec3::Zero(), Vec3::Unit(k)});
  }
  if (with_arm_thrusters)
    for (int k = 0; k < 3; ++k) {
      s.actuators.push_back({"t1", Actuator::Kind::kForce, Vec3(3.0, 0.1, 0.2), Vec3::Unit(k)});
      s.actuators.push_back({"t2", Actuator::Kind::kForce, Vec3(-0.2, -2.5, 1.6), Vec3::Unit(k)});
    }
  return s;
}

TEST(Actuation, RequiredResultantIsTheZeroOrderOneOfEq44) {
  // The resultant from the FE rigid mass (R_O^T M R_O) against Eq. 44 written with the inertia
  // integrals (S_0, I_0), for a general motion; and Eq. 57 for a roll about x0 (a non-principal
  // axis of this structure): M = (I11 th'', I21 th'' - I31 th'^2, I31 th'' + I21 th'^2).
  Fixture f;
  const Actuation a(f.sc, {"shuttle", Type::kShuttle, {}});
  const RigidAcceleration r = Sample();
  // Eq. 44 with V = 0 at this instant (a_O = V'): the forms agree for any V through a_O.
  const Vec3 F = f.ii.m * r.a_O - f.ii.S0.cross(r.dw) + r.w.cross(r.w.cross(f.ii.S0));
  const Vec3 M = f.ii.S0.cross(r.a_O) + f.ii.I0 * r.dw + r.w.cross(f.ii.I0 * r.w);
  const Vec6 req = a.Required(r);
  EXPECT_LT((req.head<3>() - F).norm(), kRoundOff * F.norm());
  EXPECT_LT((req.tail<3>() - M).norm(), kRoundOff * M.norm());
  const double th1 = 0.7, th2 = -1.3;  // theta', theta''
  const Vec6 roll = a.Required({Vec3::Zero(), th1 * Vec3::UnitX(), th2 * Vec3::UnitX()});
  const Mat3& I = f.ii.I0;  // I_21 = I(1, 0) = -sum m x y (the matrix convention)
  EXPECT_NEAR(roll[3], I(0, 0) * th2, kRoundOff);
  EXPECT_NEAR(roll[4], I(1, 0) * th2 - I(2, 0) * th1 * th1, kRoundOff);
  EXPECT_NEAR(roll[5], I(2, 0) * th2 + I(1, 0) * th1 * th1, kRoundOff);
  ASSERT_GT(std::abs(I(1, 0)) + std::abs(I(2, 0)), 1e-3);  // the axis is not principal
}

TEST(Actuation, EveryScheme) {
  Fixture f;
  const RigidAcceleration r = Sample();
  for (const SchemeSpec& spec : {SchemeSpec{"shuttle", Type::kShuttle, {}}, SchemeSpec{"distributed", Type::kDistributed, {}},
                                 Discrete(false), Discrete(true)}) {
    SCOPED_TRACE(spec.name + (spec.actuators.size() > 6 ? " + arm thrusters" : ""));
    const Actuation a(f.sc, spec);
    const Vec P = a.Loads(r);
    const Vec6 req = a.Required(r);
    // The resultant is exact (the rigid rows of the perturbation equations stay unforced).
    EXPECT_LT((a.Resultant(P) - req).norm(), kRoundOff * req.norm());
    // Q_1 = H g equals the elastic generalised force of the loads, T_q^T P.
    const Vec Q1 = f.sc.T().middleCols(f.sc.q_offset(), f.sc.num_q()).transpose() * P;
    EXPECT_LT((a.H() * a.Basis(r) - Q1).norm(), kRoundOff * (1 + Q1.norm()));
  }
}

TEST(Actuation, DistributedCancelsTheTangentialDisturbance) {
  // Eq. 56: the loads m(p) (a_O + w' x r), from the FE mass matrix, against the disturbance
  // Q_0 of the first-order equations, from the inertia integrals: the translational and
  // tangential parts cancel to round-off, so with the centrifugal part switched off no
  // flexible mode is forced; the centrifugal part is left (it is what shakes Fig. 8a).
  Fixture f;
  const Actuation a(f.sc, {"distributed", Type::kDistributed, {}});
  const dynamics::FirstOrderFree eq(f.ii, dynamics::Stiffening::kConventional);
  dynamics::ReferenceMotion ref;
  ref.dV = Vec3(0.3, -0.7, 0.2);  // V = 0: a_O = V'
  ref.w = Vec3(0.9, -0.4, 0.6);
  ref.dw = Vec3(-0.5, 1.1, 0.8);
  const auto parts = eq.DisturbanceParts(ref);
  const Vec Q1 = a.H() * a.Basis({ref.dV, ref.w, ref.dw});
  const Vec residual = parts[0] + parts[1] + Q1;
  const double scale = (parts[0] + parts[1]).norm();
  ASSERT_GT(scale, 0.1);
  EXPECT_LT(residual.norm(), kRoundOff * scale);
  EXPECT_GT(parts[2].norm(), 1e-3 * scale);
  // In modal terms: the flexible modes of the structure receive nothing from the maneuver's
  // translational and tangential loads plus the distributed actuation.
  const dynamics::QuasiModal qm(f.ii, dynamics::Stiffening::kConventional, 12);
  const Mat Xf = qm.X().bottomRows(f.ii.n).rightCols(6);
  EXPECT_LT((Xf.transpose() * residual).norm(), kRoundOff * (Xf.transpose() * (parts[0] + parts[1])).norm() + 1e-14);
}

TEST(Actuation, DiscreteAllocationFitsTheDistributedLoads) {
  // The allocation minimises (E u - Q_d)^T K_A^-1 (E u - Q_d) with the resultant exact. With
  // shuttle actuators only the mismatch is all of Q_d; thrusters on the arms reduce it; and the
  // optimum is stationary: no feasible direction (C du = 0) lowers the cost.
  Fixture f;
  const RigidAcceleration r = Sample();
  const Actuation dist(f.sc, {"distributed", Type::kDistributed, {}});
  const Vec Qd = dist.H() * dist.Basis(r);
  const SpMat KA = f.sc.K_elastic().bottomRightCorner(f.sc.num_q(), f.sc.num_q());
  const Eigen::SimplicialLDLT<SpMat> K(KA);
  auto cost = [&](const Vec& Q) { return (Q - Qd).dot(K.solve(Vec(Q - Qd))); };
  const Actuation six(f.sc, Discrete(false)), twelve(f.sc, Discrete(true));
  const double c6 = cost(six.H() * six.Basis(r)), c12 = cost(twelve.H() * twelve.Basis(r));
  EXPECT_NEAR(c6, Qd.dot(K.solve(Qd)), 1e-9 * c6);  // no elastic force from the body's actuators
  EXPECT_LT(c12, 0.5 * c6);
  // Stationarity: perturb the commands along the constraint's null space (a thruster force
  // balanced by the body's actuators); the cost rises for either sign.
  const Vec u = twelve.U() * twelve.Basis(r);
  const Vec P = twelve.Loads(r);
  const Mat Tq = Mat(f.sc.T().middleCols(f.sc.q_offset(), f.sc.num_q()));
  Vec Pn = Vec::Zero(f.sc.num_full());  // +1 along y at the tip of arm 1, cancelled on the body
  int tip = -1;
  for (int i = 0; i < f.sc.mesh().num_nodes(); ++i)
    if ((f.sc.mesh().nodes[i] - Vec3(3.0, 0.1, 0.2)).norm() < 1e-12) tip = i;
  ASSERT_GE(tip, 0);
  Pn[6 * tip + 1] = 1;
  Pn.segment<6>(f.sc.body_dof()) = -dist.Resultant(Pn);
  for (double h : {1e-3, -1e-3}) EXPECT_GT(cost(Tq.transpose() * (P + h * Pn)), c12);
  EXPECT_EQ(u.size(), 12);
}

TEST(Actuation, TooFewActuatorsIsAnInputError) {
  Fixture f;
  SchemeSpec s{"torquers", Type::kDiscrete, {}};
  for (int k = 0; k < 3; ++k) s.actuators.push_back({"m", Actuator::Kind::kMoment, Vec3::Zero(), Vec3::Unit(k)});
  try {
    const Actuation a(f.sc, s);
    FAIL() << "three torquers cannot make a force";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rank 3 of 6"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace scole::maneuver
