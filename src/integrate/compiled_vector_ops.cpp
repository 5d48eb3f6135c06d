#include "integrate/compiled_vector_ops.hpp"

#include <algorithm>
#include <cmath>

// Each operation computes element by element what the library's serial one does, in the same
// order and with the same special cases (N_VLinearSum_Serial's a = +-1, a = +-b branches round
// differently from a x + b y), so results are bit-identical: reductions are sequential sums,
// and this file is compiled with -ffp-contract=off (no fused multiply-adds the library lacks).
// The rarely used tests (compare, invtest, constrmask, minquotient) stay the library's.

namespace scole::integrate::detail {
namespace {

using Real = sunrealtype;
inline Real* D(N_Vector v) { return NV_DATA_S(v); }
inline sunindextype Len(N_Vector v) { return NV_LENGTH_S(v); }

void Axpy(Real a, const Real* x, Real* y, sunindextype n) {  // y += a x
  if (a == 1) {
    for (sunindextype i = 0; i < n; ++i) y[i] += x[i];
  } else if (a == -1) {
    for (sunindextype i = 0; i < n; ++i) y[i] -= x[i];
  } else {
    for (sunindextype i = 0; i < n; ++i) y[i] += a * x[i];
  }
}

// The cases of N_VLinearSum_Serial with a coefficient of +-1 (none of them multiplies by
// it); false when neither is.
bool LinearSumUnit(Real a, const Real* x, Real b, const Real* y, Real* z, sunindextype n) {
  if (a == 1 && b == 1) {
    for (sunindextype i = 0; i < n; ++i) z[i] = x[i] + y[i];
    return true;
  }
  bool test = false;
  if ((test = (a == 1 && b == -1)) || (a == -1 && b == 1)) {  // z = v2 - v1
    const Real* v1 = test ? y : x;
    const Real* v2 = test ? x : y;
    for (sunindextype i = 0; i < n; ++i) z[i] = v2[i] - v1[i];
    return true;
  }
  if ((test = (a == 1)) || b == 1) {  // z = c v1 + v2
    const Real c = test ? b : a;
    const Real* v1 = test ? y : x;
    const Real* v2 = test ? x : y;
    for (sunindextype i = 0; i < n; ++i) z[i] = c * v1[i] + v2[i];
    return true;
  }
  if ((test = (a == -1)) || b == -1) {  // z = c v1 - v2
    const Real c = test ? b : a;
    const Real* v1 = test ? y : x;
    const Real* v2 = test ? x : y;
    for (sunindextype i = 0; i < n; ++i) z[i] = c * v1[i] - v2[i];
    return true;
  }
  return false;
}

void LinearSum(Real a, N_Vector xv, Real b, N_Vector yv, N_Vector zv) {
  const sunindextype n = Len(xv);
  const Real *x = D(xv), *y = D(yv);
  Real* z = D(zv);
  if (b == 1 && zv == yv) return Axpy(a, x, z, n);
  if (a == 1 && zv == xv) return Axpy(b, y, z, n);
  if (LinearSumUnit(a, x, b, y, z, n)) return;
  if (a == b) {
    for (sunindextype i = 0; i < n; ++i) z[i] = a * (x[i] + y[i]);
    return;
  }
  if (a == -b) {
    for (sunindextype i = 0; i < n; ++i) z[i] = a * (x[i] - y[i]);
    return;
  }
  for (sunindextype i = 0; i < n; ++i) z[i] = a * x[i] + b * y[i];
}

void Const(Real c, N_Vector zv) { std::fill_n(D(zv), Len(zv), c); }

void Prod(N_Vector xv, N_Vector yv, N_Vector zv) {
  const Real *x = D(xv), *y = D(yv);
  Real* z = D(zv);
  for (sunindextype i = 0, n = Len(xv); i < n; ++i) z[i] = x[i] * y[i];
}

void Div(N_Vector xv, N_Vector yv, N_Vector zv) {
  const Real *x = D(xv), *y = D(yv);
  Real* z = D(zv);
  for (sunindextype i = 0, n = Len(xv); i < n; ++i) z[i] = x[i] / y[i];
}

void Scale(Real c, N_Vector xv, N_Vector zv) {
  const sunindextype n = Len(xv);
  const Real* x = D(xv);
  Real* z = D(zv);
  if (zv == xv) {
    for (sunindextype i = 0; i < n; ++i) z[i] *= c;
  } else if (c == 1) {
    std::copy_n(x, n, z);
  } else if (c == -1) {
    for (sunindextype i = 0; i < n; ++i) z[i] = -x[i];
  } else {
    for (sunindextype i = 0; i < n; ++i) z[i] = c * x[i];
  }
}

void Abs(N_Vector xv, N_Vector zv) {
  const Real* x = D(xv);
  Real* z = D(zv);
  for (sunindextype i = 0, n = Len(xv); i < n; ++i) z[i] = std::abs(x[i]);
}

void Inv(N_Vector xv, N_Vector zv) {
  const Real* x = D(xv);
  Real* z = D(zv);
  for (sunindextype i = 0, n = Len(xv); i < n; ++i) z[i] = 1 / x[i];
}

void AddConst(N_Vector xv, Real b, N_Vector zv) {
  const Real* x = D(xv);
  Real* z = D(zv);
  for (sunindextype i = 0, n = Len(xv); i < n; ++i) z[i] = x[i] + b;
}

Real DotProd(N_Vector xv, N_Vector yv) {
  const Real *x = D(xv), *y = D(yv);
  Real s = 0;
  for (sunindextype i = 0, n = Len(xv); i < n; ++i) s += x[i] * y[i];
  return s;
}

Real MaxNorm(N_Vector xv) {
  const Real* x = D(xv);
  Real m = 0;
  for (sunindextype i = 0, n = Len(xv); i < n; ++i)
    if (std::abs(x[i]) > m) m = std::abs(x[i]);
  return m;
}

Real WSqrSum(N_Vector xv, N_Vector wv) {
  const Real *x = D(xv), *w = D(wv);
  Real s = 0;
  for (sunindextype i = 0, n = Len(xv); i < n; ++i) {
    const Real p = x[i] * w[i];
    s += p * p;
  }
  return s;
}

Real WSqrSumMask(N_Vector xv, N_Vector wv, N_Vector idv) {
  const Real *x = D(xv), *w = D(wv), *id = D(idv);
  Real s = 0;
  for (sunindextype i = 0, n = Len(xv); i < n; ++i)
    if (id[i] > 0) {
      const Real p = x[i] * w[i];
      s += p * p;
    }
  return s;
}

Real WrmsNorm(N_Vector xv, N_Vector wv) { return std::sqrt(WSqrSum(xv, wv) / Len(xv)); }
Real WrmsNormMask(N_Vector xv, N_Vector wv, N_Vector id) {
  return std::sqrt(WSqrSumMask(xv, wv, id) / Len(xv));
}
Real WL2Norm(N_Vector xv, N_Vector wv) { return std::sqrt(WSqrSum(xv, wv)); }

Real Min(N_Vector xv) {
  const Real* x = D(xv);
  Real m = x[0];
  for (sunindextype i = 1, n = Len(xv); i < n; ++i)
    if (x[i] < m) m = x[i];
  return m;
}

Real L1Norm(N_Vector xv) {
  const Real* x = D(xv);
  Real s = 0;
  for (sunindextype i = 0, n = Len(xv); i < n; ++i) s += std::abs(x[i]);
  return s;
}

// z = sum_j c_j X_j; z may be X_0 (as in the library, no other aliasing).
int LinearCombination(int nvec, Real* c, N_Vector* X, N_Vector zv) {
  if (nvec == 1) return Scale(c[0], X[0], zv), 0;
  if (nvec == 2) return LinearSum(c[0], X[0], c[1], X[1], zv), 0;
  const sunindextype n = Len(zv);
  Real* z = D(zv);
  if (X[0] == zv) {
    if (c[0] != 1)
      for (sunindextype k = 0; k < n; ++k) z[k] *= c[0];
  } else {
    const Real* x = D(X[0]);
    for (sunindextype k = 0; k < n; ++k) z[k] = c[0] * x[k];
  }
  for (int i = 1; i < nvec; ++i) {
    const Real* x = D(X[i]);
    for (sunindextype k = 0; k < n; ++k) z[k] += c[i] * x[k];
  }
  return 0;
}

// Z_j = a_j x + Y_j.
int ScaleAddMulti(int nvec, Real* a, N_Vector xv, N_Vector* Y, N_Vector* Z) {
  if (nvec == 1) return LinearSum(a[0], xv, 1, Y[0], Z[0]), 0;
  const sunindextype n = Len(xv);
  const Real* x = D(xv);
  for (int i = 0; i < nvec; ++i) {
    const Real* y = D(Y[i]);
    Real* z = D(Z[i]);
    for (sunindextype k = 0; k < n; ++k) z[k] = a[i] * x[k] + y[k];
  }
  return 0;
}

int DotProdMulti(int nvec, N_Vector xv, N_Vector* Y, Real* d) {
  for (int i = 0; i < nvec; ++i) d[i] = DotProd(xv, Y[i]);
  return 0;
}

int LinearSumVectorArray(int nvec, Real a, N_Vector* X, Real b, N_Vector* Y, N_Vector* Z) {
  for (int i = 0; i < nvec; ++i) LinearSum(a, X[i], b, Y[i], Z[i]);
  return 0;
}

int ScaleVectorArray(int nvec, Real* c, N_Vector* X, N_Vector* Z) {
  if (nvec == 1) return Scale(c[0], X[0], Z[0]), 0;
  for (int i = 0; i < nvec; ++i) {  // the library's array form never takes Scale's c = +-1 branches
    const sunindextype n = Len(X[i]);
    const Real* x = D(X[i]);
    Real* z = D(Z[i]);
    if (X == Z) {
      for (sunindextype k = 0; k < n; ++k) z[k] *= c[i];
    } else {
      for (sunindextype k = 0; k < n; ++k) z[k] = c[i] * x[k];
    }
  }
  return 0;
}

int ConstVectorArray(int nvec, Real c, N_Vector* Z) {
  for (int i = 0; i < nvec; ++i) Const(c, Z[i]);
  return 0;
}

int WrmsNormVectorArray(int nvec, N_Vector* X, N_Vector* W, Real* nrm) {
  for (int i = 0; i < nvec; ++i) nrm[i] = WrmsNorm(X[i], W[i]);
  return 0;
}

int WrmsNormMaskVectorArray(int nvec, N_Vector* X, N_Vector* W, N_Vector id, Real* nrm) {
  for (int i = 0; i < nvec; ++i) nrm[i] = WrmsNormMask(X[i], W[i], id);
  return 0;
}

// Z[j][i] = a_j X_i + Y[j][i].
int ScaleAddMultiVectorArray(int nvec, int nsum, Real* a, N_Vector* X, N_Vector** Y, N_Vector** Z) {
  for (int i = 0; i < nvec; ++i)
    for (int j = 0; j < nsum; ++j) {
      if (nsum == 1) {
        LinearSum(a[0], X[i], 1, Y[0][i], Z[0][i]);
        continue;
      }
      const sunindextype n = Len(X[i]);
      const Real *x = D(X[i]), *y = D(Y[j][i]);
      Real* z = D(Z[j][i]);
      for (sunindextype k = 0; k < n; ++k) z[k] = a[j] * x[k] + y[k];
    }
  return 0;
}

// Z_j = sum_i c_i X[i][j].
int LinearCombinationVectorArray(int nvec, int nsum, Real* c, N_Vector** X, N_Vector* Z) {
  N_Vector column[64];  // CVODE sums at most q_max + 1 = 13 arrays
  if (nsum > 64) return -1;
  for (int j = 0; j < nvec; ++j) {
    for (int i = 0; i < nsum; ++i) column[i] = X[i][j];
    LinearCombination(nsum, c, column, Z[j]);
  }
  return 0;
}

}  // namespace

void InstallCompiledVectorOps(N_Vector v) {
  N_Vector_Ops o = v->ops;
  o->nvlinearsum = LinearSum;
  o->nvconst = Const;
  o->nvprod = Prod;
  o->nvdiv = Div;
  o->nvscale = Scale;
  o->nvabs = Abs;
  o->nvinv = Inv;
  o->nvaddconst = AddConst;
  o->nvdotprod = DotProd;
  o->nvmaxnorm = MaxNorm;
  o->nvwrmsnorm = WrmsNorm;
  o->nvwrmsnormmask = WrmsNormMask;
  o->nvmin = Min;
  o->nvwl2norm = WL2Norm;
  o->nvl1norm = L1Norm;
  o->nvlinearcombination = LinearCombination;
  o->nvscaleaddmulti = ScaleAddMulti;
  o->nvdotprodmulti = DotProdMulti;
  o->nvlinearsumvectorarray = LinearSumVectorArray;
  o->nvscalevectorarray = ScaleVectorArray;
  o->nvconstvectorarray = ConstVectorArray;
  o->nvwrmsnormvectorarray = WrmsNormVectorArray;
  o->nvwrmsnormmaskvectorarray = WrmsNormMaskVectorArray;
  o->nvscaleaddmultivectorarray = ScaleAddMultiVectorArray;
  o->nvlinearcombinationvectorarray = LinearCombinationVectorArray;
  o->nvdotprodlocal = DotProd;
  o->nvmaxnormlocal = MaxNorm;
  o->nvminlocal = Min;
  o->nvl1normlocal = L1Norm;
  o->nvwsqrsumlocal = WSqrSum;
  o->nvwsqrsummasklocal = WSqrSumMask;
  o->nvdotprodmultilocal = DotProdMulti;
}

}  // namespace scole::integrate::detail
