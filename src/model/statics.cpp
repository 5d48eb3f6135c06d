#include "scole/model/statics.hpp"

#include <Eigen/SparseCholesky>
#include <cmath>

#include "scole/core/error.hpp"
#include "scole/fe/assembly.hpp"
#include "scole/math/skew.hpp"

namespace scole::model {
namespace {

// Solves the diagonal block [i0, i0+n) of K for the right-hand side block.
Vec SolveBlock(const SpMat& K, const Vec& f, int i0, int n, const char* what) {
  if (n == 0) return Vec();
  const SpMat Kb = K.block(i0, i0, n, n);
  Eigen::SimplicialLDLT<SpMat> ldlt(Kb);
  if (ldlt.info() != Eigen::Success)
    throw NumericalError(std::string("static solution: the ") + what + " stiffness is singular",
                         "LDLT_FAILED");
  return ldlt.solve(f.segment(i0, n));
}

}  // namespace

GravityEquilibrium SolveGravityEquilibrium(const Spacecraft& sc, double g) {
  GravityEquilibrium eq;
  eq.gravity = g * (sc.suspended() ? sc.gravity_direction() : Vec3(-Vec3::UnitZ()));
  // Consistent gravity loads: f = M_full * (gravity as a translation of every DOF), Eq. 28.
  Vec field = Vec::Zero(sc.num_full());
  for (int i = 0; i < sc.mesh().num_nodes(); ++i) field.segment<3>(6 * i) = eq.gravity;
  field.segment<3>(sc.body_dof()) = eq.gravity;
  const Vec f = sc.T().transpose() * (sc.full_mass() * field);
  const SpMat& K = sc.K_elastic();
  eq.x = Vec::Zero(sc.num_hybrid());
  eq.x.segment(sc.q_offset(), sc.num_q()) = SolveBlock(K, f, sc.q_offset(), sc.num_q(), "appendage");
  if (sc.suspended())
    eq.x.head(sc.num_eta()) = SolveBlock(K, f, 0, sc.num_eta(), "suspension");
  const Vec u = sc.T_deform() * eq.x;
  eq.axial_force = fe::ElementAxialForces(sc.mesh(), u);
  const MassProperties mp = sc.Mass();
  eq.center_of_mass_undeformed = mp.center_of_mass;
  const Vec3 sag = sc.Phi_bar() * eq.x.segment(sc.q_offset(), sc.num_q());
  eq.center_of_mass_sagged = mp.center_of_mass + sag / mp.mass;
  eq.joint = sc.pivot();
  eq.joint_moment = mp.mass * (eq.center_of_mass_sagged - eq.joint).cross(eq.gravity);
  eq.tilt = std::acos(std::clamp(-eq.gravity.normalized().z(), -1.0, 1.0));
  return eq;
}

SpMat LinearizedStiffness(const Spacecraft& sc, const GravityEquilibrium& eq,
                          const LinearizationTerms& terms) {
  SpMat Kfull = sc.full_stiffness();
  if (terms.preload) Kfull += fe::AssembleGeometricStiffness(sc.mesh(), eq.axial_force, sc.num_full());
  SpMat K = sc.T_deform().transpose() * Kfull * sc.T_deform();
  if (!sc.suspended() || (!terms.rigid_gravity && !terms.rotation_coupling)) return K;

  // Gravity potential of body + appendage, V_g = -g . C(beta) (s + Phi_bar q) with
  // C(beta) = exp([beta x]) about B; second-order terms (docs/theory.md):
  //   K_bb = (g.s) I - (g s^T + s g^T)/2,  K_bq = [g x] Phi_bar,
  // s = first mass moment about B of the sagged structure.
  const MassProperties mp = sc.Mass();
  const Vec3 s = mp.mass * (eq.center_of_mass_sagged - eq.joint);
  const Vec3& gv = eq.gravity;
  const int b = sc.beta_offset(), q = sc.q_offset();
  std::vector<Triplet> t;
  if (terms.rigid_gravity) {
    const Mat3 Kbb = gv.dot(s) * Mat3::Identity() - 0.5 * (gv * s.transpose() + s * gv.transpose());
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) t.emplace_back(b + r, b + c, Kbb(r, c));
  }
  if (terms.rotation_coupling) {
    const Mat Kbq = math::Cross(gv) * sc.Phi_bar();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < sc.num_q(); ++c)
        if (Kbq(r, c) != 0.0) {
          t.emplace_back(b + r, q + c, Kbq(r, c));
          t.emplace_back(q + c, b + r, Kbq(r, c));
        }
  }
  SpMat G(K.rows(), K.cols());
  G.setFromTriplets(t.begin(), t.end());
  return K + G;
}

}  // namespace scole::model
