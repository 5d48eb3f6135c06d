// The dense matrix operations and dense LU compiled here (src/integrate/compiled_dense_ops.cpp)
// against the library's SUNDenseMatrix and SUNLinSol_Dense. Tolerance: none; the algorithms
// are the library's operation for operation, so every result must be bit-identical (the
// whole-run comparison is in compiled_vector_ops_test.cpp, CvodeRunsAreBitIdentical).
#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cstring>
#include <random>
#include <tuple>
#include <vector>

#include "integrate/compiled_dense_ops.hpp"
#include "sundials_context.hpp"

namespace {

using scole::integrate::detail::InstallCompiledDenseOps;
using scole::integrate::detail::InstallCompiledDenseSolver;

using scole::integrate::testing::Context;

bool SameBits(const double* a, const double* b, long n) { return std::memcmp(a, b, n * sizeof(double)) == 0; }

// The same n x n problem twice: A with the library's dense LU (lib), B with ours.
struct SolverPair {
  SUNMatrix A, B;
  N_Vector y;
  SUNLinearSolver lib, ours;
  SolverPair(SUNContext ctx, int n)
      : A(SUNDenseMatrix(n, n, ctx)), B(SUNDenseMatrix(n, n, ctx)), y(N_VNew_Serial(n, ctx)),
        lib(SUNLinSol_Dense(y, A, ctx)), ours(SUNLinSol_Dense(y, B, ctx)) {
    InstallCompiledDenseOps(B);
    InstallCompiledDenseSolver(ours);
  }
  ~SolverPair() {
    N_VDestroy(y);
    SUNLinSolFree(lib);
    SUNLinSolFree(ours);
    SUNMatDestroy(A);
    SUNMatDestroy(B);
  }
  SolverPair(const SolverPair&) = delete;
  SolverPair& operator=(const SolverPair&) = delete;
};

void Fill(SUNMatrix A, unsigned seed, double diagonal) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  const long n = SUNDenseMatrix_Columns(A);
  for (long j = 0; j < n; ++j)
    for (long i = 0; i < n; ++i) SM_ELEMENT_D(A, i, j) = u(gen) + (i == j ? diagonal : 0.0);
}

TEST(CompiledDenseOps, LuSolveIsTheLibrarys) {
  Context ctx;
  for (int n : {1, 2, 7, 40}) {
    for (double diagonal : {0.0, 3.0}) {  // 0: pivoting is exercised
      SolverPair s(ctx, n);
      auto [A, B, y, lib, ours] = std::tie(s.A, s.B, s.y, s.lib, s.ours);
      Fill(A, 5 + n, diagonal);
      Fill(B, 5 + n, diagonal);
      ASSERT_EQ(SUNLinSolSetup(lib, A), SUNLinSolSetup(ours, B));
      EXPECT_TRUE(SameBits(SUNDenseMatrix_Data(A), SUNDenseMatrix_Data(B), n * n)) << "LU factors, n = " << n;
      N_Vector b = N_VNew_Serial(n, ctx), x1 = N_VNew_Serial(n, ctx), x2 = N_VNew_Serial(n, ctx);
      for (int i = 0; i < n; ++i) NV_Ith_S(b, i) = 0.1 * i - 1;
      SUNLinSolSolve(lib, A, x1, b, 0);
      SUNLinSolSolve(ours, B, x2, b, 0);
      EXPECT_TRUE(SameBits(NV_DATA_S(x1), NV_DATA_S(x2), n)) << "solution, n = " << n;
      EXPECT_EQ(SUNLinSolLastFlag(lib), SUNLinSolLastFlag(ours));
      for (N_Vector v : {b, x1, x2}) N_VDestroy(v);
    }
  }
}

TEST(CompiledDenseOps, SingularMatrixFailsAtTheSameColumn) {
  Context ctx;
  const int n = 5;
  SolverPair s(ctx, n);
  auto [A, B, lib, ours] = std::tie(s.A, s.B, s.lib, s.ours);
  Fill(A, 3, 2.0);
  Fill(B, 3, 2.0);
  for (int i = 0; i < n; ++i) SM_ELEMENT_D(A, i, 2) = SM_ELEMENT_D(B, i, 2) = 2 * SM_ELEMENT_D(A, i, 0);
  EXPECT_EQ(SUNLinSolSetup(lib, A), SUNLS_LUFACT_FAIL);
  EXPECT_EQ(SUNLinSolSetup(ours, B), SUNLS_LUFACT_FAIL);
  EXPECT_EQ(SUNLinSolLastFlag(lib), SUNLinSolLastFlag(ours)) << "the column without a pivot, plus one";
}

TEST(CompiledDenseOps, MatrixOperationsAndClones) {
  Context ctx;
  const int n = 9;
  SUNMatrix A = SUNDenseMatrix(n, n, ctx), B = SUNDenseMatrix(n, n, ctx);
  SUNMatrix A2 = SUNDenseMatrix(n, n, ctx), B2 = SUNDenseMatrix(n, n, ctx);
  InstallCompiledDenseOps(A2);
  SUNMatrix C2 = SUNMatClone(A2);  // a clone of ours is ours
  EXPECT_EQ(C2->ops->scaleaddi, A2->ops->scaleaddi);
  EXPECT_NE(C2->ops->scaleaddi, A->ops->scaleaddi);
  SUNMatrix C = SUNMatClone(A);
  Fill(A, 1, 0.5);
  Fill(A2, 1, 0.5);
  Fill(B, 2, 0);
  Fill(B2, 2, 0);
  for (auto [X, Y, Z] : {std::tuple{A, B, C}, std::tuple{A2, B2, C2}}) {
    SUNMatScaleAddI(-0.37, X);
    SUNMatScaleAdd(1.7, X, Y);
    SUNMatCopy(X, Z);
    SUNMatScaleAdd(-2.0, Z, Y);
  }
  EXPECT_TRUE(SameBits(SUNDenseMatrix_Data(A), SUNDenseMatrix_Data(A2), n * n));
  EXPECT_TRUE(SameBits(SUNDenseMatrix_Data(C), SUNDenseMatrix_Data(C2), n * n));
  N_Vector x = N_VNew_Serial(n, ctx), y1 = N_VNew_Serial(n, ctx), y2 = N_VNew_Serial(n, ctx);
  for (int i = 0; i < n; ++i) NV_Ith_S(x, i) = 1.0 / (i + 1);
  SUNMatMatvec(C, x, y1);
  SUNMatMatvec(C2, x, y2);
  EXPECT_TRUE(SameBits(NV_DATA_S(y1), NV_DATA_S(y2), n));
  SUNMatZero(C2);
  for (int i = 0; i < n * n; ++i) EXPECT_EQ(SUNDenseMatrix_Data(C2)[i], 0.0);
  for (N_Vector v : {x, y1, y2}) N_VDestroy(v);
  for (SUNMatrix M : {A, B, C, A2, B2, C2}) SUNMatDestroy(M);
}

}  // namespace
