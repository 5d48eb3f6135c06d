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

/// Frequencies in Hz from eigenvalues; negative lambda (unstable) maps to -sqrt(|lambda|)/2pi.
Vec FrequenciesHz(const Vec& eigenvalues);

}  // namespace scole::fe
