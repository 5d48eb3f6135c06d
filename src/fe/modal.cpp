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
  // Shift-invert in dense form, for the accuracy of the LOW modes when the stiffness spans
  // many decades (a stiff cable on a soft pendulum): with L L^T = K - shift M,
  //   L^{-1} M L^{-T} y = mu y,  mu = 1 / (lambda - shift),  x = L^{-T} y,
  // so the wanted modes are the largest mu and their error is relative to them.
  const Mat Kd = 0.5 * (Mat(K) + Mat(K).transpose());
  const Mat Md = 0.5 * (Mat(M) + Mat(M).transpose());
  const Eigen::LLT<Mat> llt(Kd - shift * Md);
  ModalResult r;
  if (llt.info() == Eigen::Success) {
    const Mat Li_M = llt.matrixL().solve(Md);
    const Mat A = llt.matrixL().solve(Li_M.transpose());  // L^{-1} M L^{-T}
    Eigen::SelfAdjointEigenSolver<Mat> es(0.5 * (A + A.transpose()));
    if (es.info() != Eigen::Success)
      throw NumericalError("dense eigensolver failed", "EIGEN_NO_CONVERGENCE");
    const int n = std::min<int>(count, static_cast<int>(A.rows()));
    r.eigenvalues.resize(n);
    r.eigenvectors.resize(A.rows(), n);
    for (int k = 0; k < n; ++k) {
      const int j = static_cast<int>(A.rows()) - 1 - k;  // largest mu first
      r.eigenvalues[k] = shift + 1.0 / es.eigenvalues()[j];
      Vec x = llt.matrixU().solve(es.eigenvectors().col(j));
      x /= std::sqrt(x.dot(Md * x));
      r.eigenvectors.col(k) = x;
    }
    SortAscending(r);
    return r;
  }
  // K - shift M is indefinite (an unstable mode below the shift): plain generalized problem.
  Eigen::GeneralizedSelfAdjointEigenSolver<Mat> es(Kd, Md);
  if (es.info() != Eigen::Success)
    throw NumericalError("dense generalized eigensolver failed (is M positive definite?)",
                         "EIGEN_NO_CONVERGENCE");
  const int n = std::min<int>(count, static_cast<int>(Kd.rows()));
  r.eigenvalues = es.eigenvalues().head(n);
  r.eigenvectors = es.eigenvectors().leftCols(n);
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
