#pragma once
/// @file modal.hpp
/// Lowest eigenpairs of K x = lambda M x (Eq. 64), K symmetric (possibly singular), M SPD.
#include "scole/core/types.hpp"

namespace scole::fe {

struct ModalResult {
  Vec eigenvalues;   ///< lambda = omega^2 [1/s^2], ascending
  Mat eigenvectors;  ///< columns, mass-normalised: X^T M X = I (Eq. 65a)
  int iterations = 0;
};

/// The `count` eigenpairs closest above `shift` (use a shift slightly below zero to get the
/// rigid-body modes). Shift-invert Lanczos (Spectra) on sparse matrices; dense for small n.
/// Throws NumericalError if the solver does not converge or M is not positive definite.
ModalResult LowestModes(const SpMat& K, const SpMat& M, int count, double shift);

/// The `count` lowest eigenpairs of K x = lambda (M - U U^T) x with K positive definite and
/// M - U U^T positive definite (U: n x r, r small): the flexible modes of a free structure
/// with its r rigid coordinates condensed out (K = K_A clamped, U U^T = M_qr M_rr^-1 M_rq).
/// Shift-invert Lanczos at 0 on a sparse Cholesky of K; vectors normalised in M - U U^T.
ModalResult LowestModesSpd(const SpMat& K, const SpMat& M, const Mat& U, int count);

/// Frequencies in Hz from eigenvalues; negative lambda (unstable) maps to -sqrt(|lambda|)/2pi.
Vec FrequenciesHz(const Vec& eigenvalues);

}  // namespace scole::fe
