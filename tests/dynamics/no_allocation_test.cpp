// The CVODE right-hand sides must not allocate (they run thousands of times per simulation).
// Counts every operator new in this process while the RHS runs.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "scole/dynamics/first_order.hpp"
#include "scole/dynamics/nonlinear_free.hpp"
#include "test_models.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace scole::dynamics {
namespace {

TEST(NoAllocation, RightHandSides) {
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

  const long before = g_allocations.load();
  for (int i = 0; i < 10; ++i) {
    nl.Rhs(0.1 * i, y, yd);
    fode.Rhs(0.1 * i, x, xd);
    qode.Rhs(0.1 * i, u, ud);
  }
  EXPECT_EQ(g_allocations.load() - before, 0) << "allocations inside the right-hand sides";
  // The counter does count: a heap vector is seen.
  const long probe = g_allocations.load();
  Vec v(1000);
  v.setZero();
  EXPECT_GT(g_allocations.load(), probe);
}

}  // namespace
}  // namespace scole::dynamics
