#include "scole/fe/modal.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/MatOp/SymShiftInvert.h>
#include <Spectra/SymGEigsShiftSolver.h>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "scole/core/error.hpp"

namespace scole::fe {
namespace {

void SortAscending(ModalResult& r) {
  const int n = static_cast<int>(r.eigenvalues.size());
  std::vector<int> idx(n);
  for (int i = 0; i < n; ++i) idx[i] = i;
  std::sort(idx.begin(), idx.end(), [&](int a, int b) { return r.eigenvalues[a] < r.eigenvalues[b]; });
  Vec ev(n);
  Mat X(r.eigenvectors.rows(), n);
  for (int i = 0; i < n; ++i) {
    ev[i] = r.eigenvalues[idx[i]];
    X.col(i) = r.eigenvectors.col(idx[i]);
  }
  r.eigenvalues = ev;
  r.eigenvectors = X;
}

ModalResult Dense(const SpMat& K, const SpMat& M, int count, double shift) {
  // Solve (K - shift M)^{-1}-free: the generalized symmetric problem directly.
  const Mat Kd = Mat(K), Md = Mat(M);
  Eigen::GeneralizedSelfAdjointEigenSolver<Mat> es(0.5 * (Kd + Kd.transpose()),
                                                   0.5 * (Md + Md.transpose()));
  if (es.info() != Eigen::Success)
    throw NumericalError("dense generalized eigensolver failed (is M positive definite?)",
                         "EIGEN_NO_CONVERGENCE");
  ModalResult r;
  int first = 0;
  while (first < Kd.rows() && es.eigenvalues()[first] < shift) ++first;
  const int n = std::min<int>(count, static_cast<int>(Kd.rows()) - first);
  r.eigenvalues = es.eigenvalues().segment(first, n);
  r.eigenvectors = es.eigenvectors().middleCols(first, n);
  return r;
}

}  // namespace

ModalResult LowestModes(const SpMat& K, const SpMat& M, int count, double shift) {
  const int n = static_cast<int>(K.rows());
  count = std::min(count, n);
  if (n <= 3 * count + 20 || n <= 80) return Dense(K, M, count, shift);

  using Op = Spectra::SymShiftInvert<double, Eigen::Sparse, Eigen::Sparse>;
  using BOp = Spectra::SparseSymMatProd<double>;
  Op op(K, M);
  BOp bop(M);
  const int ncv = std::min(n, std::max(2 * count + 1, count + 30));
  Spectra::SymGEigsShiftSolver<Op, BOp, Spectra::GEigsMode::ShiftInvert> solver(op, bop, count, ncv,
                                                                                 shift);
  solver.init();
  const int nconv = solver.compute(Spectra::SortRule::LargestMagn, 1000, 1e-12);
  if (solver.info() != Spectra::CompInfo::Successful || nconv < count)
    throw NumericalError("shift-invert Lanczos did not converge (" + std::to_string(nconv) + " of " +
                             std::to_string(count) + " eigenpairs)",
                         "SPECTRA_NOT_CONVERGING");
  ModalResult r;
  r.eigenvalues = solver.eigenvalues();
  r.eigenvectors = solver.eigenvectors();
  r.iterations = static_cast<int>(solver.num_iterations());
  SortAscending(r);
  return r;
}

Vec FrequenciesHz(const Vec& ev) {
  Vec f(ev.size());
  for (Eigen::Index i = 0; i < ev.size(); ++i)
    f[i] = std::copysign(std::sqrt(std::abs(ev[i])), ev[i]) / (2 * std::numbers::pi);
  return f;
}

}  // namespace scole::fe
