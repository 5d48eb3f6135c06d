// Member internal loads (model/member_loads.hpp, docs/theory.md Sec. 13) against closed forms
// (a clamped beam under a static tip load, a spinning beam's centrifugal tension) and against
// the equilibrium of the whole appendage in a general motion that satisfies the FE equations.
// The FE equations of the tests are assembled here from the global matrices (fe::Assemble*),
// independently of the element-by-element sums of member_loads.cpp.
#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>
#include <cmath>
#include <random>

#include "../dynamics/test_models.hpp"
#include "scole/fe/assembly.hpp"
#include "scole/io/model_file.hpp"
#include "scole/math/skew.hpp"
#include "scole/model/member_loads.hpp"

namespace scole {
namespace {

using model::MemberLoads;
using model::MotionSample;
using Vec6 = Eigen::Matrix<double, 6, 1>;

model::Spacecraft Build(const model::ModelSpec& spec) { return model::Spacecraft::Build(spec, {}); }

SpMat AppendageSelector(const model::Spacecraft& sc) {
  return sc.T_deform().middleCols(sc.q_offset(), sc.num_q());
}

// Nodal positions with zero rotations: their interpolation is the undeformed structure.
Vec Positions(const model::Spacecraft& sc) {
  Vec pos = Vec::Zero(sc.num_full());
  for (int i = 0; i < sc.mesh().num_nodes(); ++i) pos.segment<3>(6 * i) = sc.mesh().nodes[i];
  return pos;
}

int NodeAt(const model::Spacecraft& sc, const Vec3& x) {
  for (int i = 0; i < sc.mesh().num_nodes(); ++i)
    if ((sc.mesh().nodes[i] - x).norm() < 1e-12) return i;
  ADD_FAILURE() << "no node at " << x.transpose();
  return 0;
}

MotionSample AtRest(const model::Spacecraft& sc) {
  MotionSample m;
  m.u = m.u_dot = m.u_ddot = Vec::Zero(sc.num_full());
  return m;
}

// Linear statics of the clamped appendage: K_A q = P^T f, u = P q.
Vec StaticDisplacement(const model::Spacecraft& sc, const SpMat& K, const Vec& f) {
  const SpMat P = AppendageSelector(sc);
  const SpMat KA = P.transpose() * K * P;
  Eigen::SimplicialLDLT<SpMat> ldlt(KA);
  EXPECT_EQ(ldlt.info(), Eigen::Success);
  return P * ldlt.solve(Vec(P.transpose() * f));
}

// Cut loads in body components: force, and moment about O.
struct Resultant {
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
};
Resultant ToBody(const model::InternalLoads& l) {
  const Vec3 F = l.axes.transpose() * l.Force();
  return {F, l.axes.transpose() * l.Moment() + l.point.cross(F)};
}

TEST(MemberLoads, ClampedBeamUnderStaticTipLoad) {
  // A cantilever along x0 clamped to the reference body at O (4 elements, L = 2; the reference
  // vector y0 makes the local axes the body axes), a static tip force F and moment C. The part
  // beyond a cut at x carries them: F_cut = F, M_cut = C + (L - x) e_x x F, so for F = -P e_z
  // the root moment is M_y = P L, the shear V_z = -P, and M_y = P L / 2 at mid-span.
  const double L = 2.0;
  const model::Spacecraft sc = Build(testing::HubCantilever(4, L));
  const Vec3 F(3.0, 5.0, -7.0), C(2.0, -1.5, 0.5);
  const int tip = NodeAt(sc, Vec3(L, 0, 0));
  Vec f = Vec::Zero(sc.num_full());
  f.segment<3>(6 * tip) = F;
  f.segment<3>(6 * tip + 3) = C;
  MotionSample m = AtRest(sc);
  m.u = StaticDisplacement(sc, sc.full_stiffness(), f);
  m.f_external = f;
  // 1e-11 relative: round-off only (measured 2e-14: the LDLT solve and the cancellation in
  // K_e u_e, |K_e| |u_e| / |F| ~ 1e3); the cubic shapes hold this load's exact solution.
  const double tol = 1e-11 * (F.norm() + C.norm());
  for (double at : {0.0, 0.3, 0.5, 0.8, 1.0}) {
    const auto l = MemberLoads(sc, model::ResolveMemberStation(sc, "beam", at), m);
    const double x = at * L;
    const Vec3 M = C + (L - x) * Vec3::UnitX().cross(F);
    EXPECT_NEAR(l.axial, F.x(), tol) << "at " << at;
    EXPECT_NEAR(l.shear_y, F.y(), tol) << "at " << at;
    EXPECT_NEAR(l.shear_z, F.z(), tol) << "at " << at;
    EXPECT_NEAR(l.torque, M.x(), tol) << "at " << at;
    EXPECT_NEAR(l.moment_y, M.y(), tol) << "at " << at;
    EXPECT_NEAR(l.moment_z, M.z(), tol) << "at " << at;
    EXPECT_NEAR(l.point.x(), x, 1e-15);
  }
  const auto root = MemberLoads(sc, model::ResolveMemberStation(sc, "beam", 0.0), m);
  const auto mid = MemberLoads(sc, model::ResolveMemberStation(sc, "beam", 0.5), m);
  EXPECT_NEAR(root.moment_y, 7.0 * L + C.y(), tol);  // P L (+ the applied tip moment)
  EXPECT_NEAR(mid.moment_y, 7.0 * L / 2 + C.y(), tol);
}

TEST(MemberLoads, ObliqueCantileverLoadsAreInTheMembersLocalAxes) {
  // The same tip load on a cantilever along an oblique direction with a reference vector: the
  // loads are R F and R (C + (tip - c) x F) with R the element's rotation (rows x, y, z: x
  // along the member, y the reference made normal to x, z = x * y). Tolerance as above.
  model::ModelSpec spec = testing::HubCantilever(3, 1.0);
  const Vec3 tip_x = Vec3(1.0, -2.0, 0.5);
  spec.points[1].x = tip_x;
  spec.members[0].reference = Vec3(0.3, 1.0, 2.0);
  const model::Spacecraft sc = Build(spec);
  const Vec3 ex = tip_x.normalized();
  Vec3 ey = Vec3(0.3, 1.0, 2.0) - Vec3(0.3, 1.0, 2.0).dot(ex) * ex;
  ey.normalize();
  Mat3 R;
  R.row(0) = ex;
  R.row(1) = ey;
  R.row(2) = ex.cross(ey);
  const Vec3 F(-1.0, 4.0, 2.5), C(0.7, 0.2, -1.1);
  const int tip = NodeAt(sc, tip_x);
  Vec f = Vec::Zero(sc.num_full());
  f.segment<3>(6 * tip) = F;
  f.segment<3>(6 * tip + 3) = C;
  MotionSample m = AtRest(sc);
  m.u = StaticDisplacement(sc, sc.full_stiffness(), f);
  const double tol = 1e-11 * (F.norm() + C.norm());
  for (double at : {0.0, 0.5, 1.0}) {
    const auto l = MemberLoads(sc, model::ResolveMemberStation(sc, "beam", at), m);
    EXPECT_LT((l.axes - R).norm(), 1e-15);
    EXPECT_LT((l.Force() - R * F).norm(), tol) << "at " << at;
    EXPECT_LT((l.Moment() - R * (C + (tip_x - at * tip_x).cross(F))).norm(), tol) << "at " << at;
  }
}

TEST(MemberLoads, CantileverUnderGravityCarriesItsWeight) {
  // Gravity g along -z0 on the cantilever of ClampedBeam... (m = 1 per length, L = 2), static
  // sag K u = int N^T m g; with the gravity option the weight is a distributed load, so the
  // part beyond x weighs m g (L - x): V_z = -m g (L - x), M_y = m g (L - x)^2 / 2, exact at
  // every station (the Hermite solution is nodally exact for a uniform load, the element ends
  // are exact, and the piece statics integrates the uniform load exactly). Without the option
  // (gravity only in the displacements and as nodal loads) the root misses the root element's
  // consistent share of the weight at the root node, m g h / 2 (docs/theory.md Sec. 13).
  const double L = 2.0, g = 9.81;
  const model::Spacecraft sc = Build(testing::HubCantilever(4, L));
  const Vec3 grav(0, 0, -g);
  const SpMat M = fe::AssembleMass(sc.mesh(), sc.num_full());
  Vec field = Vec::Zero(sc.num_full());
  for (int i = 0; i < sc.mesh().num_nodes(); ++i) field.segment<3>(6 * i) = grav;
  MotionSample m = AtRest(sc);
  m.u = StaticDisplacement(sc, sc.full_stiffness(), M * field);
  const model::MemberLoadOptions with_gravity{{}, grav};
  const double tol = 1e-11 * g * L * L;
  for (double at : {0.0, 0.3, 0.5, 0.9, 1.0}) {
    const auto l = MemberLoads(sc, model::ResolveMemberStation(sc, "beam", at), m, with_gravity);
    const double rest = L - at * L;
    EXPECT_NEAR(l.shear_z, -g * rest, tol) << "at " << at;
    EXPECT_NEAR(l.moment_y, g * rest * rest / 2, tol) << "at " << at;
    for (double v : {l.axial, l.shear_y, l.torque, l.moment_z}) EXPECT_NEAR(v, 0.0, tol);
  }
  const auto bare = MemberLoads(sc, model::ResolveMemberStation(sc, "beam", 0.0), m);
  EXPECT_NEAR(bare.shear_z, -g * L + g * (L / 4) / 2, tol);
}

TEST(MemberLoads, SpinningBeamRootAxialForceIsTheCentrifugalLoad) {
  // A beam along x0 from O spinning about z0 at Omega in its steady state: the elastic
  // equation K u + int N^T m (w x (w x (b + u))) = 0, solved exactly (the centrifugal load of
  // the stretch included). The tension at x is N(x) = int_x^L m Omega^2 (s + u_x(s)) ds; the
  // closed form m Omega^2 (L^2 - x^2) / 2 leaves out the stretch u_x, which bounds the
  // difference by m Omega^2 (L - x) max|u_x|. The centrifugal field is linear along the member,
  // so its interpolation and the piece statics are exact: the same for 1, 2 and 8 elements
  // (no mesh convergence to wait for); shears and moments vanish (the load is axial).
  const double L = 2.0, Omega = 3.0, rho = 1.0;
  for (int n : {1, 2, 8}) {
    const model::Spacecraft sc = Build(testing::HubCantilever(n, L));
    const Vec3 w(0, 0, Omega);
    const Mat3 A = math::Cross(w) * math::Cross(w);
    const SpMat P = AppendageSelector(sc);
    // (K + C) u = -C b with C the centrifugal field-load operator, column by column.
    Mat C(sc.num_q(), sc.num_q());
    for (int j = 0; j < sc.num_q(); ++j)
      C.col(j) = P.transpose() * fe::AssembleFieldLoads(sc.mesh(), A, Vec(P.col(j)));
    const Mat KA = Mat(P.transpose() * sc.full_stiffness() * P) + C;
    const Vec rhs = -(P.transpose() * fe::AssembleFieldLoads(sc.mesh(), A, Positions(sc)));
    MotionSample m = AtRest(sc);
    m.angular_velocity = w;
    m.u = P * Vec(KA.ldlt().solve(rhs));
    double max_ux = 0;
    for (int i = 0; i < sc.mesh().num_nodes(); ++i) max_ux = std::max(max_ux, std::abs(m.u[6 * i]));
    const double N0 = rho * Omega * Omega * L * L / 2;
    for (double at : {0.0, 0.25, 0.6, 1.0}) {
      const auto l = MemberLoads(sc, model::ResolveMemberStation(sc, "beam", at), m);
      const double x = at * L;
      const double bound = rho * Omega * Omega * (L - x) * max_ux;
      // The stretch bound plus 1e-12 of N0 for round-off.
      EXPECT_NEAR(l.axial, rho * Omega * Omega * (L * L - x * x) / 2, bound + 1e-12 * N0) << n << " elements, at " << at;
      // With the stretch: + m Omega^2 int_x^L u_x ds, u_x linear over each element (exact
      // trapezoids); then only round-off is left (1e-12 of N0).
      double stretch = 0;
      for (int k = 0; k < n; ++k) {
        const double a = std::max(x, k * L / n), b = (k + 1) * L / n;
        if (b <= a) continue;
        const int i1 = NodeAt(sc, Vec3(k * L / n, 0, 0)), i2 = NodeAt(sc, Vec3(b, 0, 0));
        auto ux = [&](double s) { return m.u[6 * i1] + (m.u[6 * i2] - m.u[6 * i1]) * (s - k * L / n) / (L / n); };
        stretch += 0.5 * (ux(a) + ux(b)) * (b - a);
      }
      EXPECT_NEAR(l.axial, rho * Omega * Omega * ((L * L - x * x) / 2 + stretch), 1e-12 * N0) << n << " elements, at " << at;
      for (double v : {l.shear_y, l.shear_z, l.torque, l.moment_y, l.moment_z}) EXPECT_NEAR(v, 0.0, 1e-12 * N0);
    }
    // The stretch is small (strain ~ N0 / EA = 1.8e-5): the test does compare the closed form.
    EXPECT_LT(rho * Omega * Omega * L * max_ux, 1e-4 * N0);
  }
}

// A general motion of FlexibleArms (two arms, one bent, a tip mass) that satisfies the FE
// equations of the appendage: random u, u', rigid motion and nodal loads, u'' solved from
//   P^T [(K + K_G) u + M (a_O field + alpha field + u'') + C(alpha, w) (b + u) + C(2[w x]) u' - f] = 0
// (C(A) v: fe::AssembleFieldLoads of A v; the alpha x b part is M times the rigid rotation
// field, which carries the sections' torsional inertia).
struct GeneralMotion {
  model::Spacecraft sc = Build(testing::FlexibleArms(4));
  MotionSample m;
  std::vector<double> N;  // preload per element (empty: none)
  Vec f_inertial;         // consistent inertial loads of elements and point masses
  SpMat KG;

  explicit GeneralMotion(bool with_preload) {
    std::mt19937 gen(14);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    auto rnd3 = [&] { return Vec3(U(gen), U(gen), U(gen)); };
    const int nf = sc.num_full(), nq = sc.num_q();
    const SpMat P = AppendageSelector(sc);
    Vec q(nq), qd(nq);
    for (int i = 0; i < nq; ++i) q[i] = 1e-2 * U(gen), qd[i] = 0.1 * U(gen);
    m = AtRest(sc);
    m.u = P * q;
    m.u_dot = P * qd;
    m.acceleration = rnd3();
    m.angular_acceleration = rnd3();
    m.angular_velocity = rnd3();
    m.f_external = Vec::Zero(nf);
    const int tip1 = NodeAt(sc, Vec3(3.0, 0.1, 0.2)), knee = NodeAt(sc, Vec3(-0.2, -2.5, 0.1));
    m.f_external.segment<6>(6 * tip1) << rnd3(), rnd3();
    m.f_external.segment<6>(6 * knee) << rnd3(), rnd3();
    KG = SpMat(nf, nf);
    if (with_preload) {
      N = model::InertialPreload(sc).At(m);
      KG = fe::AssembleGeometricStiffness(sc.mesh(), N, nf);
    }
    const SpMat M = fe::AssembleMass(sc.mesh(), nf);  // elements and point masses, no body
    const Mat E = sc.RigidField(Vec3::Zero());
    const Vec3& w = m.angular_velocity;
    const Mat3 W = math::Cross(w);
    Vec f0 = M * Vec(E.leftCols(3) * m.acceleration + E.rightCols(3) * m.angular_acceleration) +
             fe::AssembleFieldLoads(sc.mesh(), W * W, Positions(sc)) +
             fe::AssembleFieldLoads(sc.mesh(), math::Cross(m.angular_acceleration) + W * W, m.u) +
             fe::AssembleFieldLoads(sc.mesh(), 2.0 * W, m.u_dot);
    const Vec rhs = P.transpose() * (m.f_external - sc.full_stiffness() * m.u - KG * m.u - f0);
    Eigen::SimplicialLDLT<SpMat> ldlt(SpMat(P.transpose() * M * P));
    m.u_ddot = P * ldlt.solve(rhs);
    f_inertial = f0 + M * m.u_ddot;
  }
  model::MemberLoadOptions Preload() const { return {N, Vec3::Zero()}; }
  // Scale of the terms that cancel: the elastic forces.
  double Scale() const { return (sc.full_stiffness() * m.u).norm() + m.f_external.norm(); }
};

class AppendageEquilibrium : public ::testing::TestWithParam<bool> {};

TEST_P(AppendageEquilibrium, RootLoadsBalanceTheInertialAndExternalLoads) {
  // The loads the two arms exert on the body at their roots (A1, A2: the cuts at = 0, whose
  // `before` side is the body) equal the external loads on the appendage minus its inertial
  // force and moment about O (lever arms in the undeformed geometry, as the linear FE statics
  // takes them), minus, with a preload, E^T K_G u: the moment of the axial forces turned with
  // the bent members (its force part is zero). Exact when the FE equations hold, for any state
  // that satisfies them; a random u'' would not (the nodes' residuals would add to the roots).
  const GeneralMotion g(GetParam());
  const model::MemberLoadOptions pre = g.Preload();
  Resultant roots;
  for (const char* arm : {"arm1", "arm2a"}) {
    const Resultant r = ToBody(MemberLoads(g.sc, model::ResolveMemberStation(g.sc, arm, 0.0), g.m, pre));
    roots.force += r.force;
    roots.moment += r.moment;
  }
  const Mat E = g.sc.RigidField(Vec3::Zero());
  const Vec6 expected = E.transpose() * (g.m.f_external - g.f_inertial - g.KG * g.m.u);
  // 1e-12 of the elastic forces (|K u| + |f| ~ 1e3 here, the resultants ~ 2e2): round-off of
  // the solve for u'' and of the sums of K_e u_e over the elements (measured 5e-16 of it).
  const double tol = 1e-12 * g.Scale();
  EXPECT_LT((roots.force - expected.head<3>()).norm(), tol) << roots.force.transpose() << " vs " << expected.head<3>().transpose();
  EXPECT_LT((roots.moment - expected.tail<3>()).norm(), tol) << roots.moment.transpose() << " vs " << expected.tail<3>().transpose();
  // The inertial force by rigid-body kinematics: m a_O + alpha x S + w x (w x S) + 2 w x S' + S''
  // with S = int (b + u) dm over the appendage (E_tr^T M of the interpolated fields).
  const SpMat M = fe::AssembleMass(g.sc.mesh(), g.sc.num_full());
  const Mat Et = E.leftCols(3).transpose() * M;
  const double mass = (Et * E.leftCols(3))(0, 0);
  const Vec3 S = Et * (Positions(g.sc) + g.m.u), Sd = Et * g.m.u_dot, Sdd = Et * g.m.u_ddot;
  const Vec3& w = g.m.angular_velocity;
  const Vec3 inertial = mass * g.m.acceleration + g.m.angular_acceleration.cross(S) + w.cross(w.cross(S)) +
                        2.0 * w.cross(Sd) + Sdd;
  const Vec3 Fext = E.leftCols(3).transpose() * g.m.f_external;
  EXPECT_LT((roots.force - (Fext - inertial)).norm(), tol);
  // The test is not empty: the resultants are of order one.
  EXPECT_GT(inertial.norm(), 0.1);
}

INSTANTIATE_TEST_SUITE_P(WithAndWithoutPreload, AppendageEquilibrium, ::testing::Bool());

TEST_P(AppendageEquilibrium, LoadsAreContinuousAtANodeAndCarryTheNodalLoads) {
  // Between two elements of arm1 (no mass, no load at that node) the cut at the end of one
  // element and at the start of the next are the same loads: the nodal equation, with the
  // piece statics over the whole first element. At the tip of arm2b the loads are what the
  // tip node passes on: its external load minus the tip mass's inertial force (the node's
  // equation), expressed in the element's axes.
  const GeneralMotion g(GetParam());
  const model::MemberLoadOptions pre = g.Preload();
  // As in RootLoadsBalance...: round-off of the elastic forces (measured 1e-16 of them).
  const double tol = 1e-12 * g.Scale();
  const auto& els = g.sc.mesh().elements;
  const int arm1 = 0;
  int first = -1;
  for (std::size_t k = 0; k < els.size(); ++k)
    if (els[k].member == arm1 && first < 0) first = static_cast<int>(k);
  const auto before = model::ElementLoads(g.sc, first, 1.0, g.m, pre);
  const auto after = model::ElementLoads(g.sc, first + 1, 0.0, g.m, pre);
  EXPECT_LT((before.Force() - after.Force()).norm(), tol);
  EXPECT_LT((before.Moment() - after.Moment()).norm(), tol);
  EXPECT_GT(before.Force().norm(), 0.1);

  const auto tip = MemberLoads(g.sc, model::ResolveMemberStation(g.sc, "arm2b", 1.0), g.m, pre);
  const int node = NodeAt(g.sc, Vec3(-0.2, -2.5, 1.6));
  // The tip mass (0.3, no rotary inertia) at rho = b + u: m (a_O + alpha x rho + w x (w x rho)
  // + 2 w x u' + u'').
  const Vec3 rho = g.sc.mesh().nodes[node] + g.m.u.segment<3>(6 * node);
  const Vec3& w = g.m.angular_velocity;
  const Vec3 a = g.m.acceleration + g.m.angular_acceleration.cross(rho) + w.cross(w.cross(rho)) +
                 2.0 * w.cross(Vec3(g.m.u_dot.segment<3>(6 * node))) + g.m.u_ddot.segment<3>(6 * node);
  const Vec6 f = g.m.f_external.segment<6>(6 * node);
  EXPECT_LT((tip.axes.transpose() * tip.Force() - (f.head<3>() - 0.3 * a)).norm(), tol);
  EXPECT_LT((tip.axes.transpose() * tip.Moment() - f.tail<3>()).norm(), tol);
  EXPECT_GT(a.norm(), 0.1);
}

TEST(MemberLoads, ScoleMastRootCarriesTheAppendageUnderASteadyAcceleration) {
  // The SCOLE model (data/models/scole.yaml, free space) accelerated steadily at a_O (1 g
  // along -z0 and some x0): the appendage (mast, the antenna's spokes and rim, a closed and
  // statically indeterminate frame) in quasi-static equilibrium K u = -int N^T m a_O. The mast
  // root A is its only connection to the shuttle, so the loads at mast_upper's `at: 0` are
  // minus its mass times a_O, and their moment about O is -S_A x a_O (S_A its first moment,
  // undeformed). 1e-9 of m_A |a_O| |S_A / m_A|: round-off (measured 5e-11 on the moment: the
  // stiff axial terms of the mast and antenna, EA/h ~ 4e6 lb/ft, cancel down to loads of ~10
  // lb).
  const model::Spacecraft sc =
      model::Spacecraft::Build(io::LoadModel(std::string(SCOLE_SOURCE_DIR) + "/data/models/scole.yaml"), {});
  const Vec3 a(3.0, 0.0, -32.174);  // [ft/s^2]
  const SpMat M = fe::AssembleMass(sc.mesh(), sc.num_full());
  const Mat E = sc.RigidField(Vec3::Zero());
  MotionSample m = AtRest(sc);
  m.acceleration = a;
  m.u = StaticDisplacement(sc, sc.full_stiffness(), -(M * Vec(E.leftCols(3) * a)));
  const Mat Et = E.leftCols(3).transpose() * M;
  const double mass = (Et * E.leftCols(3))(0, 0);
  const Vec3 S = Et * Positions(sc);
  const Resultant r = ToBody(MemberLoads(sc, model::ResolveMemberStation(sc, "mast_upper", 0.0), m));
  const double scale = mass * a.norm() * (S.norm() / mass);
  EXPECT_LT((r.force + mass * a).norm(), 1e-9 * scale) << r.force.transpose();
  EXPECT_LT((r.moment + S.cross(a)).norm(), 1e-9 * scale) << r.moment.transpose();
  EXPECT_GT(mass, 0.2);  // the appendage: mast, antenna frame and the mast's extra mass [slug]
}

TEST(MemberLoads, StationsAreResolvedFromNamesWithInputErrors) {
  const model::Spacecraft sc = Build(testing::FlexibleArms(4));
  const auto s = model::ResolveMemberStation(sc, "arm2b", 0.25);
  EXPECT_EQ(s.member, 2);
  EXPECT_EQ(s.at, 0.25);
  try {
    model::ResolveMemberStation(sc, "arm3", 0.5, {"run.yaml", 7, 3}, "output.loads[0]");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "output.loads[0].member");
    EXPECT_EQ(e.value(), "arm3");
    EXPECT_EQ(e.allowed(), "arm1, arm2a, arm2b");
    EXPECT_EQ(e.where().line, 7);
  }
  try {
    model::ResolveMemberStation(sc, "arm1", 1.5, {}, "output.loads[1]");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "output.loads[1].at");
    EXPECT_EQ(e.value(), "1.5");
    EXPECT_EQ(e.allowed(), "a number in [0, 1]");
  }
}

TEST(MemberLoads, SpinningBeamLoadsNeedTheCentrifugalTension) {
  // The beam along x0 spinning about z0 at Omega (centrifugal tension N0 = m Omega^2 L^2 / 2,
  // N0 L^2 / EI = 1.44: strong stiffening) with a static tip force -P z0 out of its plane, in
  // the steady state of the consistently stiffened equations: (K + C) u = -C b in plane,
  // (K + K_G[N]) u = f out of plane, N = InertialPreload.
  // Shear: the part beyond mid-span has no z load but the tip force, so the z force at the cut,
  // in the undeformed local axes, is V_z = -P: exact with the preload's K_G (round-off, 1e-9).
  // Without it the loads miss the tension's transverse component N w' (30 % of P here): their
  // V_z is about the shear normal to the bent axis, -P + N |w'|, to 10 % of N w' (8 % at 4
  // elements, 0.4 % at 16: the consistent K_G's error, second order in h).
  // Moment: in the deformed geometry the root carries the tip force's moment and that of the
  // centrifugal forces at the bent positions,
  //   M_y(0) = P (L + u_x(L)) + int m Omega^2 (s + u_x) w(s) ds    (w < 0: less than P L);
  // EI kappa of the elements gives it with or without K_G, converging as h^2; the K_G end
  // moments make the error 3.7 times smaller (2.1e-3, 5.2e-4, 1.4e-4 of P L for 4, 8, 16
  // elements, against 7.2e-3, 1.9e-3, 5.0e-4 without).
  const double L = 2.0, Omega = 3.0, P = 0.5;
  const Vec3 w(0, 0, Omega);
  const Mat3 A = math::Cross(w) * math::Cross(w);
  double previous = 1.0;
  for (int n : {4, 8, 16}) {
    const model::Spacecraft sc = Build(testing::HubCantilever(n, L));
    const SpMat Pq = AppendageSelector(sc);
    MotionSample m = AtRest(sc);
    m.angular_velocity = w;
    const std::vector<double> N = model::InertialPreload(sc).At(m);
    Mat C(sc.num_q(), sc.num_q());
    for (int j = 0; j < sc.num_q(); ++j)
      C.col(j) = Pq.transpose() * fe::AssembleFieldLoads(sc.mesh(), A, Vec(Pq.col(j)));
    const SpMat K = sc.full_stiffness() + fe::AssembleGeometricStiffness(sc.mesh(), N, sc.num_full());
    const int tip = NodeAt(sc, Vec3(L, 0, 0));
    Vec f = -fe::AssembleFieldLoads(sc.mesh(), A, Positions(sc));
    f[6 * tip + 2] -= P;
    m.u = Pq * Vec((Mat(Pq.transpose() * K * Pq) + C).ldlt().solve(Pq.transpose() * f));
    double centrifugal = 0;  // int m Omega^2 (s + u_x) w ds, exact Gauss on the cubic field
    for (const auto& e : sc.mesh().elements) {
      fe::Vec12 x = fe::Vec12::Zero(), ue;
      x.segment<3>(0) = sc.mesh().nodes[e.n1];
      x.segment<3>(6) = sc.mesh().nodes[e.n2];
      const auto d = fe::ElementDofs(e);
      for (int k = 0; k < 12; ++k) ue[k] = m.u[d[k]];
      for (double xi : {0.0694318442029737, 0.3300094782075719, 0.6699905217924281, 0.9305681557970263}) {
        const double wt = (xi < 0.2 || xi > 0.8) ? 0.1739274225687269 : 0.3260725774312731;
        const Vec3 r = e.beam.Shape(xi) * (x + ue);
        centrifugal += wt * e.beam.length() * Omega * Omega * r.x() * r.z();
      }
    }
    EXPECT_LT(centrifugal, -0.1 * P * L);  // the stiffening is strong here
    const model::MemberLoadOptions stiffened{N, Vec3::Zero()};
    const auto root = model::ResolveMemberStation(sc, "beam", 0.0);
    const double expected = P * (L + m.u[6 * tip]) + centrifugal;
    const double error = std::abs(MemberLoads(sc, root, m, stiffened).moment_y - expected) / (P * L);
    const double error_without = std::abs(MemberLoads(sc, root, m).moment_y - expected) / (P * L);
    EXPECT_LT(error, previous / 3) << n << " elements";
    EXPECT_LT(error, 0.5 * error_without) << n << " elements";
    previous = error;

    const auto mid = model::ResolveMemberStation(sc, "beam", 0.5);
    const int node = NodeAt(sc, Vec3(L / 2, 0, 0));
    const double Nw = Omega * Omega * (L * L - L * L / 4) / 2 * (-m.u[6 * node + 4]);  // N w', w' = -th_y
    const double V = MemberLoads(sc, mid, m, stiffened).shear_z, V_without = MemberLoads(sc, mid, m).shear_z;
    EXPECT_NEAR(V, -P, 1e-9 * P);
    EXPECT_NEAR(V_without - V, -Nw, 0.1 * std::abs(Nw)) << n << " elements";
    EXPECT_GT(std::abs(Nw), 0.2 * P);
  }
}

TEST(MemberLoads, InertialPreloadIsTheCentrifugalTension) {
  // The preload of a spin Omega about z0 for the beam along x0 from O: the static tension of
  // the clamped beam under the centrifugal load of the undeformed positions, m Omega^2 (L^2 -
  // x^2) / 2, constant over an element: EA (u2 - u1) / L, which is exactly the mean of the
  // tension over the element (linear axial elements are nodally exact in 1-D). 1e-11: round-off
  // of the solve (measured below 1e-15).
  const double L = 2.0, Omega = 3.0;
  const int n = 4;
  const model::Spacecraft sc = Build(testing::HubCantilever(n, L));
  MotionSample m = AtRest(sc);
  m.angular_velocity = Vec3(0, 0, Omega);
  const auto N = model::InertialPreload(sc).At(m);
  ASSERT_EQ(N.size(), static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double x1 = k * L / n, x2 = (k + 1) * L / n;
    // Mean of m Omega^2 (L^2 - x^2) / 2 over [x1, x2].
    const double mean = Omega * Omega / 2 * (L * L - (x1 * x1 + x1 * x2 + x2 * x2) / 3);
    EXPECT_NEAR(N[k], mean, 1e-11 * Omega * Omega * L * L) << "element " << k;
  }
}

}  // namespace
}  // namespace scole
