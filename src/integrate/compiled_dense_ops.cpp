#include "compiled_dense_ops.hpp"

#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>

// The library's algorithms, operation for operation (see the header); -ffp-contract=off.

namespace scole::integrate::detail {
namespace {

using Real = sunrealtype;
using Index = sunindextype;

bool SameShape(SUNMatrix A, SUNMatrix B) {
  return SUNMatGetID(A) == SUNMATRIX_DENSE && SUNMatGetID(B) == SUNMATRIX_DENSE &&
         SM_ROWS_D(A) == SM_ROWS_D(B) && SM_COLUMNS_D(A) == SM_COLUMNS_D(B);
}

int Zero(SUNMatrix A) {
  std::fill_n(SM_DATA_D(A), SM_LDATA_D(A), Real(0));
  return SUNMAT_SUCCESS;
}

int Copy(SUNMatrix A, SUNMatrix B) {  // B = A
  if (!SameShape(A, B)) return SUNMAT_ILL_INPUT;
  std::copy_n(SM_DATA_D(A), SM_LDATA_D(A), SM_DATA_D(B));
  return SUNMAT_SUCCESS;
}

int ScaleAdd(Real c, SUNMatrix A, SUNMatrix B) {  // A = c A + B
  if (!SameShape(A, B)) return SUNMAT_ILL_INPUT;
  Real* a = SM_DATA_D(A);
  const Real* b = SM_DATA_D(B);
  for (Index k = 0, n = SM_LDATA_D(A); k < n; ++k) a[k] = c * a[k] + b[k];
  return SUNMAT_SUCCESS;
}

int ScaleAddI(Real c, SUNMatrix A) {  // A = c A + I
  const Index m = SM_ROWS_D(A), n = SM_COLUMNS_D(A);
  for (Index j = 0; j < n; ++j) {
    Real* col = SM_COLUMN_D(A, j);
    for (Index i = 0; i < m; ++i) col[i] *= c;
    if (j < m) col[j] += 1;
  }
  return SUNMAT_SUCCESS;
}

int Matvec(SUNMatrix A, N_Vector xv, N_Vector yv) {  // y = A x, column by column
  const Index m = SM_ROWS_D(A), n = SM_COLUMNS_D(A);
  if (N_VGetLength(xv) != n || N_VGetLength(yv) != m) return SUNMAT_ILL_INPUT;
  const Real* x = N_VGetArrayPointer(xv);
  Real* y = N_VGetArrayPointer(yv);
  std::fill_n(y, m, Real(0));
  for (Index j = 0; j < n; ++j) {
    const Real* col = SM_COLUMN_D(A, j);
    for (Index i = 0; i < m; ++i) y[i] += col[i] * x[j];
  }
  return SUNMAT_SUCCESS;
}

SUNMatrix Clone(SUNMatrix A) {
  SUNMatrix B = SUNMatClone_Dense(A);
  if (B) InstallCompiledDenseOps(B);
  return B;
}

// LU with partial pivoting, by columns, in place: P A = L U with unit L below the diagonal.
// Returns 0, or k + 1 when column k has no nonzero pivot.
Index Factor(Real** a, Index m, Index n, Index* p) {
  for (Index k = 0; k < n; ++k) {
    Real* ck = a[k];
    Index l = k;
    for (Index i = k + 1; i < m; ++i)
      if (std::abs(ck[i]) > std::abs(ck[l])) l = i;
    p[k] = l;
    if (ck[l] == 0) return k + 1;
    if (l != k)
      for (Index j = 0; j < n; ++j) std::swap(a[j][l], a[j][k]);
    const Real inv = 1 / ck[k];
    for (Index i = k + 1; i < m; ++i) ck[i] *= inv;
    for (Index j = k + 1; j < n; ++j) {
      Real* cj = a[j];
      const Real akj = cj[k];
      if (akj != 0)
        for (Index i = k + 1; i < m; ++i) cj[i] -= akj * ck[i];
    }
  }
  return 0;
}

void Substitute(Real** a, Index n, const Index* p, Real* b) {
  for (Index k = 0; k < n; ++k)
    if (p[k] != k) std::swap(b[k], b[p[k]]);
  for (Index k = 0; k + 1 < n; ++k) {  // L y = P b
    const Real* ck = a[k];
    for (Index i = k + 1; i < n; ++i) b[i] -= ck[i] * b[k];
  }
  for (Index k = n - 1; k > 0; --k) {  // U x = y
    const Real* ck = a[k];
    b[k] /= ck[k];
    for (Index i = 0; i < k; ++i) b[i] -= ck[i] * b[k];
  }
  b[0] /= a[0][0];
}

SUNLinearSolverContent_Dense Content(SUNLinearSolver S) {
  return static_cast<SUNLinearSolverContent_Dense>(S->content);
}

int Setup(SUNLinearSolver S, SUNMatrix A) {
  if (!A || !S) return SUNLS_MEM_NULL;
  if (SUNMatGetID(A) != SUNMATRIX_DENSE) return Content(S)->last_flag = SUNLS_ILL_INPUT;
  Content(S)->last_flag = Factor(SM_COLS_D(A), SM_ROWS_D(A), SM_COLUMNS_D(A), Content(S)->pivots);
  return Content(S)->last_flag > 0 ? SUNLS_LUFACT_FAIL : SUNLS_SUCCESS;
}

int Solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, Real) {
  if (!A || !S || !x || !b) return SUNLS_MEM_NULL;
  N_VScale(1, b, x);
  Substitute(SM_COLS_D(A), SM_ROWS_D(A), Content(S)->pivots, N_VGetArrayPointer(x));
  return Content(S)->last_flag = SUNLS_SUCCESS;
}

}  // namespace

void InstallCompiledDenseOps(SUNMatrix A) {
  A->ops->zero = Zero;
  A->ops->copy = Copy;
  A->ops->scaleadd = ScaleAdd;
  A->ops->scaleaddi = ScaleAddI;
  A->ops->matvec = Matvec;
  A->ops->clone = Clone;
}

void InstallCompiledDenseSolver(SUNLinearSolver S) {
  S->ops->setup = Setup;
  S->ops->solve = Solve;
}

}  // namespace scole::integrate::detail
