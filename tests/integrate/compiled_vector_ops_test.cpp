// The serial N_Vector arithmetic compiled here (src/integrate/compiled_vector_ops.cpp) against
// the library's own: every replaced operation, every special case of N_VLinearSum, aliasing,
// and whole CVODE integrations (BDF with the compiled dense LU too). Tolerance: none. The operations are the library's element
// by element and in the same order, so results must be bit-identical; any difference in an
// integration (a step count, a last bit of a state) would show a changed operation.
#include <cvode/cvode.h>
#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "integrate/compiled_dense_ops.hpp"
#include "integrate/compiled_vector_ops.hpp"
#include "sundials_context.hpp"

namespace {

constexpr int kN = 37;  // odd: vectorised loops have a remainder

using scole::integrate::testing::Context;

// The same random vectors twice: `lib` with the library's operations, `ours` with ours.
struct Pair {
  std::vector<N_Vector> lib, ours;
  Pair(SUNContext ctx, int count, unsigned seed) {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(-2, 2);
    N_Vector a = N_VNew_Serial(kN, ctx), b = N_VNew_Serial(kN, ctx);
    N_VEnableFusedOps_Serial(a, SUNTRUE);
    N_VEnableFusedOps_Serial(b, SUNTRUE);
    scole::integrate::detail::InstallCompiledVectorOps(b);
    for (int k = 0; k < count; ++k) {
      lib.push_back(N_VClone(a));
      ours.push_back(N_VClone(b));
      for (int i = 0; i < kN; ++i) {
        double v = u(gen);
        if (i == 3) v = 0;  // a zero (masks, Inv tests)
        NV_Ith_S(lib.back(), i) = NV_Ith_S(ours.back(), i) = v;
      }
    }
    N_VDestroy(a);
    N_VDestroy(b);
  }
  ~Pair() {
    for (auto v : lib) N_VDestroy(v);
    for (auto v : ours) N_VDestroy(v);
  }
  // Every vector bit-identical between the two sets.
  void ExpectSame(const char* what) const {
    for (size_t k = 0; k < lib.size(); ++k)
      EXPECT_EQ(0, std::memcmp(NV_DATA_S(lib[k]), NV_DATA_S(ours[k]), kN * sizeof(double)))
          << what << ": vector " << k;
  }
};

void ExpectSameBits(double a, double b, const char* what) {
  EXPECT_EQ(0, std::memcmp(&a, &b, sizeof a)) << what << ": " << a << " vs " << b;
}

TEST(CompiledVectorOps, ClonesInheritTheOperations) {
  Context ctx;
  N_Vector v = N_VNew_Serial(kN, ctx);
  N_Vector lib = N_VNew_Serial(kN, ctx);
  scole::integrate::detail::InstallCompiledVectorOps(v);
  N_Vector c = N_VClone(v);
  EXPECT_EQ(c->ops->nvwrmsnorm, v->ops->nvwrmsnorm);
  EXPECT_EQ(c->ops->nvlinearsum, v->ops->nvlinearsum);
  EXPECT_NE(c->ops->nvlinearsum, lib->ops->nvlinearsum);
  N_VDestroy(c);
  N_VDestroy(v);
  N_VDestroy(lib);
}

TEST(CompiledVectorOps, LinearSumEveryBranchAndAliasing) {
  Context ctx;
  const double coeff[] = {1, -1, 2, -2, 0.3, 0};
  for (double a : coeff)
    for (double b : coeff)
      for (int alias = 0; alias < 3; ++alias) {  // z separate, z = x, z = y
        Pair p(ctx, 3, 7);
        auto run = [&](std::vector<N_Vector>& v) {
          N_Vector z = alias == 0 ? v[2] : alias == 1 ? v[0] : v[1];
          N_VLinearSum(a, v[0], b, v[1], z);
        };
        run(p.lib);
        run(p.ours);
        p.ExpectSame("N_VLinearSum");
      }
}

TEST(CompiledVectorOps, ElementwiseOperations) {
  Context ctx;
  Pair p(ctx, 4, 11);
  for (auto* v : {&p.lib, &p.ours}) {
    auto& x = *v;
    N_VProd(x[0], x[1], x[2]);
    N_VDiv(x[2], x[1], x[3]);  // x[1] has a zero: inf/nan where the library has them
    N_VScale(1.0, x[0], x[3]);
    N_VScale(-1.0, x[1], x[2]);
    N_VScale(0.7, x[2], x[2]);
    N_VScale(1.3, x[0], x[1]);
    N_VAbs(x[1], x[2]);
    N_VInv(x[0], x[3]);
    N_VAddConst(x[2], 0.25, x[2]);
    N_VConst(0.5, x[0]);
  }
  p.ExpectSame("elementwise");
}

TEST(CompiledVectorOps, Reductions) {
  Context ctx;
  Pair p(ctx, 3, 13);
  auto& l = p.lib;
  auto& o = p.ours;
  ExpectSameBits(N_VDotProd(l[0], l[1]), N_VDotProd(o[0], o[1]), "DotProd");
  ExpectSameBits(N_VMaxNorm(l[0]), N_VMaxNorm(o[0]), "MaxNorm");
  ExpectSameBits(N_VWrmsNorm(l[0], l[1]), N_VWrmsNorm(o[0], o[1]), "WrmsNorm");
  ExpectSameBits(N_VWrmsNormMask(l[0], l[1], l[2]), N_VWrmsNormMask(o[0], o[1], o[2]), "WrmsNormMask");
  ExpectSameBits(N_VMin(l[0]), N_VMin(o[0]), "Min");
  ExpectSameBits(N_VWL2Norm(l[0], l[1]), N_VWL2Norm(o[0], o[1]), "WL2Norm");
  ExpectSameBits(N_VL1Norm(l[0]), N_VL1Norm(o[0]), "L1Norm");
  ExpectSameBits(N_VWSqrSumLocal(l[0], l[1]), N_VWSqrSumLocal(o[0], o[1]), "WSqrSumLocal");
  ExpectSameBits(N_VWSqrSumMaskLocal(l[0], l[1], l[2]), N_VWSqrSumMaskLocal(o[0], o[1], o[2]), "WSqrSumMaskLocal");
  ExpectSameBits(N_VDotProdLocal(l[0], l[1]), N_VDotProdLocal(o[0], o[1]), "DotProdLocal");
  ExpectSameBits(N_VMaxNormLocal(l[2]), N_VMaxNormLocal(o[2]), "MaxNormLocal");
  ExpectSameBits(N_VMinLocal(l[2]), N_VMinLocal(o[2]), "MinLocal");
  ExpectSameBits(N_VL1NormLocal(l[2]), N_VL1NormLocal(o[2]), "L1NormLocal");
}

TEST(CompiledVectorOps, FusedOperations) {
  Context ctx;
  for (int nvec : {1, 2, 3, 6}) {
    for (int alias = 0; alias < 2; ++alias) {  // z separate, z = X[0]
      for (double c0 : {1.0, 0.6}) {
        Pair p(ctx, 2 * nvec + 2, 17);
        std::vector<double> c(nvec);
        for (int i = 0; i < nvec; ++i) c[i] = i == 0 ? c0 : 0.3 * (i + 1) * (i % 2 ? -1 : 1);
        for (auto* v : {&p.lib, &p.ours}) {
          auto& x = *v;
          N_Vector z = alias ? x[0] : x[nvec];
          N_VLinearCombination(nvec, c.data(), x.data(), z);
          // Z_j = c_j x + Y_j, Z separate and Z = Y.
          N_VScaleAddMulti(nvec, c.data(), x[2 * nvec + 1], x.data(), x.data() + nvec);
          N_VScaleAddMulti(nvec, c.data(), x[2 * nvec], x.data() + nvec, x.data() + nvec);
        }
        p.ExpectSame("fused");
        std::vector<double> dl(nvec), dour(nvec);
        N_VDotProdMulti(nvec, p.lib[2 * nvec], p.lib.data(), dl.data());
        N_VDotProdMulti(nvec, p.ours[2 * nvec], p.ours.data(), dour.data());
        for (int i = 0; i < nvec; ++i) ExpectSameBits(dl[i], dour[i], "DotProdMulti");
      }
    }
  }
}

TEST(CompiledVectorOps, VectorArrayOperations) {
  Context ctx;
  for (int nvec : {1, 3}) {
    for (int nsum : {1, 2, 4}) {
      const int count = nvec * (2 * nsum + 3);
      Pair p(ctx, count, 19);
      std::vector<double> c(std::max(nvec, nsum));
      for (size_t i = 0; i < c.size(); ++i) c[i] = i == 0 ? 1.0 : -0.4 * i;
      std::vector<double> nl(nvec), no(nvec);
      for (auto* v : {&p.lib, &p.ours}) {
        auto& x = *v;
        N_Vector* X = x.data();              // nvec
        N_Vector* W = X + nvec;              // nvec
        N_Vector* Z = W + nvec;              // nvec
        N_Vector* Yb = Z + nvec;             // nsum * nvec
        N_Vector* Zb = Yb + nsum * nvec;     // nsum * nvec
        std::vector<N_Vector*> Y(nsum), ZZ(nsum);
        for (int j = 0; j < nsum; ++j) {
          Y[j] = Yb + j * nvec;
          ZZ[j] = Zb + j * nvec;
        }
        N_VLinearSumVectorArray(nvec, 0.7, X, -1.0, W, Z);
        N_VLinearSumVectorArray(nvec, 0.7, X, 0.7, W, Z);
        N_VScaleVectorArray(nvec, c.data(), X, Z);
        N_VScaleVectorArray(nvec, c.data(), Z, Z);
        N_VScaleAddMultiVectorArray(nvec, nsum, c.data(), X, Y.data(), ZZ.data());
        N_VScaleAddMultiVectorArray(nvec, nsum, c.data(), W, ZZ.data(), ZZ.data());
        N_VLinearCombinationVectorArray(nvec, nsum, c.data(), Y.data(), Z);
        N_VLinearCombinationVectorArray(nvec, nsum, c.data(), ZZ.data(), ZZ[0]);
        N_VWrmsNormVectorArray(nvec, Z, W, v == &p.lib ? nl.data() : no.data());
        N_VConstVectorArray(nvec, 0.125, W);
      }
      p.ExpectSame("vector arrays");
      for (int i = 0; i < nvec; ++i) ExpectSameBits(nl[i], no[i], "WrmsNormVectorArray");
    }
  }
}

// y' = A y: 20 lightly damped oscillators (1 to 30 rad/s, coupled), 40 states, from a kick.
struct Oscillators {
  static int Rhs(sunrealtype, N_Vector y, N_Vector yd, void*) {
    const int n = kOsc;
    const double* q = NV_DATA_S(y);
    double* d = NV_DATA_S(yd);
    for (int i = 0; i < n; ++i) {
      const double w = 1.0 + 29.0 * i / (n - 1);
      const double coupling = 0.1 * (i > 0 ? q[i - 1] : 0.0);
      d[i] = q[n + i];
      d[n + i] = -w * w * q[i] - 0.02 * w * q[n + i] - coupling;
    }
    return 0;
  }
  static constexpr int kOsc = 20;
};

struct RunResult {
  std::vector<double> y;
  long steps = 0, rhs = 0;
};

RunResult Integrate(bool compiled, int method) {
  Context ctx;
  const int n = 2 * Oscillators::kOsc;
  N_Vector y = N_VNew_Serial(n, ctx);
  N_VEnableFusedOps_Serial(y, SUNTRUE);
  if (compiled) scole::integrate::detail::InstallCompiledVectorOps(y);
  for (int i = 0; i < n; ++i) NV_Ith_S(y, i) = i < n / 2 ? 0.0 : 1.0 / (1 + i);
  void* mem = CVodeCreate(method, ctx);
  CVodeInit(mem, &Oscillators::Rhs, 0.0, y);
  CVodeSStolerances(mem, 1e-8, 1e-10);
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  SUNNonlinearSolver NLS = nullptr;
  if (method == CV_BDF) {
    A = SUNDenseMatrix(n, n, ctx);
    LS = SUNLinSol_Dense(y, A, ctx);
    if (compiled) {  // and the dense matrix and LU (compiled_dense_ops.hpp)
      scole::integrate::detail::InstallCompiledDenseOps(A);
      scole::integrate::detail::InstallCompiledDenseSolver(LS);
    }
    CVodeSetLinearSolver(mem, LS, A);
  } else {
    NLS = SUNNonlinSol_FixedPoint(y, 0, ctx);
    CVodeSetNonlinearSolver(mem, NLS);
  }
  RunResult r;
  sunrealtype t = 0;
  for (int k = 1; k <= 20; ++k)
    if (CVode(mem, 0.1 * k, y, &t, CV_NORMAL) < 0) break;
  r.y.assign(NV_DATA_S(y), NV_DATA_S(y) + n);
  CVodeGetNumSteps(mem, &r.steps);
  CVodeGetNumRhsEvals(mem, &r.rhs);
  CVodeFree(&mem);
  if (LS) SUNLinSolFree(LS);
  if (A) SUNMatDestroy(A);
  if (NLS) SUNNonlinSolFree(NLS);
  N_VDestroy(y);
  return r;
}

TEST(CompiledVectorOps, CvodeRunsAreBitIdentical) {
  for (int method : {CV_ADAMS, CV_BDF}) {
    const RunResult lib = Integrate(false, method), ours = Integrate(true, method);
    ASSERT_GT(lib.steps, 100) << "the integration must be non-trivial";
    EXPECT_EQ(lib.steps, ours.steps);
    EXPECT_EQ(lib.rhs, ours.rhs);
    ASSERT_EQ(lib.y.size(), ours.y.size());
    EXPECT_EQ(0, std::memcmp(lib.y.data(), ours.y.data(), lib.y.size() * sizeof(double)))
        << (method == CV_ADAMS ? "Adams" : "BDF");
  }
}

}  // namespace
