// The inertia integrals (Eqs. 3, 9, 13) against the hybrid mass matrix T^T M_full T built by
// the model, and the component matrices against the element consistent mass.
#include <gtest/gtest.h>

#include "scole/dynamics/inertia_integrals.hpp"
#include "scole/fe/assembly.hpp"
#include "scole/math/skew.hpp"
#include "scole/sim/scenario.hpp"

namespace scole::dynamics {
namespace {

const sim::Scenario& Space() {
  static const sim::Scenario s =
      sim::LoadScenario(std::string(SCOLE_SOURCE_DIR) + "/data/configs/scole-space.yaml");
  return s;
}

TEST(InertiaIntegrals, ComponentShapesRebuildTheConsistentMass) {
  fe::BeamSection s{1e6, 300, 500, 200, 0.7, 0.01};
  const fe::BeamElement e(Vec3(0.1, -0.2, 0.3), Vec3(1.3, 0.4, -0.5), s, Vec3(0, 0, 1));
  fe::Mat12 m = e.RotaryMass();
  // 4-point Gauss is exact for products of cubics (degree 6).
  const double x[4] = {0.0694318442029737, 0.3300094782075719, 0.6699905217924281, 0.9305681557970263};
  const double w[4] = {0.1739274225687269, 0.3260725774312731, 0.3260725774312731, 0.1739274225687269};
  for (int g = 0; g < 4; ++g) {
    const auto N = e.Shape(x[g]);
    m += (s.mass_per_length * e.length() * w[g]) * N.transpose() * N;
  }
  // Round-off only: the two are the same polynomial integrals.
  EXPECT_LT((m - e.Mass()).norm(), 1e-13 * e.Mass().norm());
}

TEST(InertiaIntegrals, BlocksEqualTheHybridMassMatrix) {
  const model::Spacecraft sc = model::Spacecraft::Build(Space().model, {false, 0.0});
  const InertiaIntegrals I = ComputeInertiaIntegrals(sc);
  const Mat M = Mat(sc.M());
  const int q = sc.q_offset(), n = I.n;
  // Eq. 51c: [m 1, -[S0 x], Phi_bar; [S0 x], I0, Phi_tilde; ., ., M_A], to round-off.
  const double tol = 1e-12 * M.norm();
  EXPECT_LT((M.block<3, 3>(0, 0) - I.m * Mat3::Identity()).norm(), tol);
  EXPECT_LT((M.block<3, 3>(0, 3) + math::Cross(I.S0)).norm(), tol);
  EXPECT_LT((M.block<3, 3>(3, 3) - I.I0).norm(), tol);
  EXPECT_LT((M.block(0, q, 3, n) - I.Phi_bar).norm(), tol);
  EXPECT_LT((M.block(3, q, 3, n) - I.Phi_tilde).norm(), tol);
  EXPECT_LT((M.block(q, q, n, n) - Mat(I.M_A)).norm(), tol);
  for (int i = 0; i < 3; ++i) EXPECT_LT(Mat(SpMat(I.W[i] + SpMat(I.W[i].transpose()))).norm(), tol);
}

TEST(InertiaIntegrals, CentrifugalLoadEqualsDirectQuadrature) {
  // int Phi^T (w x (w x b)) dm from the quadratic form sum_kl ([w x]^2)_kl a_kl, against a
  // direct evaluation: Gauss quadrature of N(s)^T [w x]^2 b(s) with b(s) the straight element
  // between its end positions (independent of the nodal representation of b), plus the point
  // masses. (The acceleration field is linear but not a rigid one, so it cannot be written as
  // nodal values with one rotation per node; hence quadrature.)
  const model::Spacecraft sc = model::Spacecraft::Build(Space().model, {false, 0.0});
  const InertiaIntegrals I = ComputeInertiaIntegrals(sc);
  const Vec3 w(0.3, -0.7, 1.1);
  const Mat3 W2 = math::Cross(w) * math::Cross(w);
  Vec f = Vec::Zero(I.n);
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 3; ++l) f += W2(k, l) * I.a_kl[3 * k + l];
  const double x[4] = {0.0694318442029737, 0.3300094782075719, 0.6699905217924281, 0.9305681557970263};
  const double gw[4] = {0.1739274225687269, 0.3260725774312731, 0.3260725774312731, 0.1739274225687269};
  Vec full = Vec::Zero(sc.num_full());
  for (const auto& e : sc.mesh().elements) {
    const auto d = fe::ElementDofs(e);
    const Vec3 x1 = sc.mesh().nodes[e.n1], x2 = sc.mesh().nodes[e.n2];
    for (int g = 0; g < 4; ++g) {
      const Vec3 b = x1 + x[g] * (x2 - x1);
      const fe::Vec12 fe_ = (e.beam.section().mass_per_length * e.beam.length() * gw[g]) *
                            e.beam.Shape(x[g]).transpose() * (W2 * b);
      for (int a = 0; a < 12; ++a) full[d[a]] += fe_[a];
    }
  }
  for (const auto& p : sc.mesh().point_masses) full.segment<3>(6 * p.node) += p.mass * W2 * sc.mesh().nodes[p.node];
  const SpMat Pq = sc.T_deform().middleCols(sc.q_offset(), sc.num_q());
  const Vec g = Pq.transpose() * full;
  EXPECT_LT((f - g).norm(), 1e-12 * g.norm());
}

}  // namespace
}  // namespace scole::dynamics
