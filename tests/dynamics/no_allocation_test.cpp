// The CVODE right-hand sides must not allocate (they run thousands of times per simulation).
// Counts every malloc (Eigen allocates with malloc, not operator new) in this process while the
// right-hand sides run, through glibc's __libc_malloc. Skipped under AddressSanitizer, which
// owns malloc itself.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "scole/dynamics/first_order.hpp"
#include "scole/dynamics/linearize.hpp"
#include "scole/dynamics/nonlinear_free.hpp"
#include "scole/dynamics/nonlinear_lab.hpp"
#include "scole/dynamics/nonlinear_prescribed.hpp"
#include "scole/io/model_file.hpp"
#include "scole/maneuver/actuation.hpp"
#include "scole/model/statics.hpp"
#include "test_models.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// gcc defines __SANITIZE_ADDRESS__ under -fsanitize=address; clang answers __has_feature.
#if defined(__SANITIZE_ADDRESS__)
#define SCOLE_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SCOLE_ASAN 1
#endif
#endif

#if defined(SCOLE_ASAN)
#define SCOLE_COUNT_MALLOC 0
#else
#define SCOLE_COUNT_MALLOC 1
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_realloc(void*, std::size_t);
void* malloc(std::size_t n) {
  ++g_allocations;
  return __libc_malloc(n);
}
void* realloc(void* p, std::size_t n) {
  ++g_allocations;
  return __libc_realloc(p, n);
}
}
#endif

namespace scole::dynamics {
namespace {

TEST(NoAllocation, RightHandSides) {
  if (!SCOLE_COUNT_MALLOC) GTEST_SKIP() << "malloc is AddressSanitizer's in this build";
  const model::Spacecraft sc = model::Spacecraft::Build(testing::FlexibleArms(3), {false, 0.0});
  const InertiaIntegrals ii = ComputeInertiaIntegrals(sc);
  NonlinearFreeOptions opt;
  opt.earth_gm = 3.986004418e14;  // exercise the orbit terms too
  NonlinearFree nl(ii, opt);
  Vec y = MakeFreeState(nl, Vec3(7e6, 0, 0), Eigen::Quaterniond::Identity(), Vec::Constant(ii.n, 1e-3),
                        Vec3(0, 7000, 0), Vec3(0.1, 0.2, 0.3), Vec::Constant(ii.n, 1e-2));
  Vec yd(y.size());
  nl.Rhs(0, y, yd);  // first call may size workspaces
  FirstOrderFree fo(ii, Stiffening::kConsistent);
  auto ref = [](double t, ReferenceMotion& r) {
    r.w = Vec3(0.1 * t, 0.2, 0.3);
    r.dw = Vec3(0.1, 0, 0);
    r.V = Vec3(0.01, 0, 0);
    r.dV.setZero();
  };
  FirstOrderOde fode(fo, ref, true);
  QuasiModal qm(ii, Stiffening::kConsistent, 12);
  FirstOrderOde qode(qm, ref, true);
  Vec x = Vec::Constant(fode.size(), 1e-3), xd(fode.size());
  Vec u = Vec::Constant(qode.size(), 1e-3), ud(qode.size());
  fode.Rhs(0, x, xd);
  qode.Rhs(0, u, ud);

  long before = g_allocations.load();
  for (int i = 0; i < 10; ++i) nl.Rhs(0.1 * i, y, yd);
  EXPECT_EQ(g_allocations.load() - before, 0) << "allocations in the nonlinear right-hand side";
  before = g_allocations.load();
  for (int i = 0; i < 10; ++i) fode.Rhs(0.1 * i, x, xd);
  EXPECT_EQ(g_allocations.load() - before, 0) << "allocations in the first-order right-hand side";
  before = g_allocations.load();
  for (int i = 0; i < 10; ++i) qode.Rhs(0.1 * i, u, ud);
  EXPECT_EQ(g_allocations.load() - before, 0) << "allocations in the quasi-modal right-hand side";
  // The prescribed base motion: its Data holds the full operator's (first_order.hpp).
  const PrescribedBase pb(fo);
  FirstOrderOde pode(pb, ref, true);
  Vec p = Vec::Constant(pode.size(), 1e-3), pd(pode.size());
  pode.Rhs(0, p, pd);
  before = g_allocations.load();
  for (int i = 0; i < 10; ++i) pode.Rhs(0.1 * i, p, pd);
  EXPECT_EQ(g_allocations.load() - before, 0) << "allocations in the prescribed-base right-hand side";
  // The nonlinear equations under a prescribed rigid motion (nonlinear_prescribed.hpp), in orbit.
  NonlinearPrescribed np(ii, opt, [](double t, RigidReference& r) {
    r.R = Vec3(7e6, 0, 0);
    r.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(0.1 * t, Vec3::UnitZ()));
    r.V = Vec3(0, 7000, 0);
    r.w = Vec3(0, 0, 0.1 * t);
    r.dw = Vec3(0, 0, 0.1);
  });
  Vec e = Vec::Constant(np.size(), 1e-3), ed(np.size());
  np.Rhs(0, e, ed);
  (void)np.Drive(0, e);
  before = g_allocations.load();
  for (int i = 0; i < 10; ++i) np.Rhs(0.1 * i, e, ed);
  EXPECT_EQ(g_allocations.load() - before, 0) << "allocations in the prescribed nonlinear right-hand side";
  // A model's Residual on a Data made once (what the right-hand sides above call).
  const std::unique_ptr<LinearizedEquations::Data> qdata = qm.MakeData();
  Vec res(qm.dof());
  ReferenceMotion rm;
  ref(0.3, rm);
  qm.Residual(*qdata, rm, u.head(qm.dof()), u.tail(qm.dof()), u.head(qm.dof()), res);
  before = g_allocations.load();
  for (int i = 0; i < 10; ++i) qm.Residual(*qdata, rm, u.head(qm.dof()), u.tail(qm.dof()), u.head(qm.dof()), res);
  EXPECT_EQ(g_allocations.load() - before, 0) << "allocations in the quasi-modal residual";
  SingleAxisLinear sa(qm, Vec3::UnitX(), Vec3(0, 0.1, 0));
  FirstOrderOde sode(sa, [](double t, ReferenceMotion& r) {
    r.w = Vec3(t, 0, 0);
    r.dw = Vec3(1, 0, 0);
    r.V = Vec3(0, 0.1 * t, 0);
    r.dV = Vec3(0, 0.1, 0);
  }, true);
  sode.Rhs(0, u, ud);
  before = g_allocations.load();
  for (int i = 0; i < 10; ++i) sode.Rhs(0.1 * i, u, ud);
  EXPECT_EQ(g_allocations.load() - before, 0) << "allocations in the single-axis right-hand side";
  // With the elastic forces of an actuation scheme, as the quasi-modal runs add them
  // (src/sim/jobs/run_linear.cpp): Q_1 = X_q^T H g(t).
  const maneuver::Actuation act(sc, {"distributed", maneuver::SchemeSpec::Type::kDistributed, {}});
  const Mat Hx = qm.X().bottomRows(ii.n).transpose() * act.H();
  maneuver::BasisVec g;
  auto roll = [](double t, ReferenceMotion& r) {
    r.w = Vec3(t, 0, 0);
    r.dw = Vec3(1, 0, 0);
    r.V = Vec3(0, 0.1 * t, 0);
    r.dV = Vec3(0, 0.1, 0);
  };
  FirstOrderOde aode(
      sa, roll, true, [&](double, const ReferenceMotion& r, const Eigen::Ref<const Vec>&, Eigen::Ref<Vec> f) {
        g = act.Basis({r.dV + r.w.cross(r.V), r.w, r.dw});
        f.noalias() += Hx * g;
      });
  aode.Rhs(0, u, ud);
  before = g_allocations.load();
  for (int i = 0; i < 10; ++i) aode.Rhs(0.1 * i, u, ud);
  EXPECT_EQ(g_allocations.load() - before, 0) << "allocations in the right-hand side with actuation forces";
  EXPECT_GT(Hx.cwiseAbs().maxCoeff(), 0) << "the distributed scheme adds elastic forces";
  // The N x N Newton solver of the single-axis system.
  Vec bx = Vec::Constant(sode.size(), 1e-3);
  sode.NewtonSetup(0.5, u, 1e-3);
  before = g_allocations.load();
  for (int i = 0; i < 10; ++i) {
    sode.NewtonSetup(0.1 * i, u, 1e-3 * (i + 1));
    sode.NewtonSolve(bx);
  }
  EXPECT_EQ(g_allocations.load() - before, 0) << "allocations in the Newton solver";
  // The laboratory equations (the small hanging structure of the CLI tests, SI) and the
  // tabulated linear system.
  const model::ModelSpec hanging = io::LoadModel(std::string(SCOLE_SOURCE_DIR) + "/tests/cli/data/hanging-si-model.yaml");
  const model::Spacecraft lab = model::Spacecraft::Build(hanging, {true, 9.80665});
  const model::GravityEquilibrium eq = model::SolveGravityEquilibrium(lab, 9.80665);
  const LabModel L = BuildLabModel(lab, eq, {4, 2});
  NonlinearLab nlab(L, {});
  Vec yl = nlab.Equilibrium();
  yl.segment(nlab.w_at(), 3) = Vec3(0.1, 0.2, 0.3);
  Vec yld(yl.size());
  nlab.Rhs(0, yl, yld);
  before = g_allocations.load();
  for (int i = 0; i < 10; ++i) nlab.Rhs(0.1 * i, yl, yld);
  EXPECT_EQ(g_allocations.load() - before, 0) << "allocations in the laboratory right-hand side";
  RigidReference rr;
  rr.w = Vec3(0, 0, 0.1);
  TabulatedLinear tl({0.0, 1.0}, {Linearize(nlab, RigidReference{}), Linearize(nlab, rr)});
  Vec z = Vec::Constant(tl.size(), 1e-3), zd(tl.size());
  tl.Rhs(0.5, z, zd);
  before = g_allocations.load();
  for (int i = 0; i < 10; ++i) tl.Rhs(0.1 * i, z, zd);
  EXPECT_EQ(g_allocations.load() - before, 0) << "allocations in the tabulated linear right-hand side";
  // The counter does count: a heap vector is seen.
  const long probe = g_allocations.load();
  Vec v(1000);
  v.setZero();
  EXPECT_GT(g_allocations.load(), probe);
}

}  // namespace
}  // namespace scole::dynamics
