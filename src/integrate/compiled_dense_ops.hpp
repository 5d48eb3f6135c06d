#pragma once
/// @file compiled_dense_ops.hpp
/// SUNDIALS' dense matrix and dense LU solver, compiled with this project's flags (as
/// compiled_vector_ops.hpp for the serial vector, and for the same reason: Debian's
/// libsundials-sunmatrixdense and -sunlinsoldense are built without optimisation, and the LU
/// of a 56 x 56 Newton matrix was half of a nonlinear laboratory run). The matrix and solver
/// objects stay SUNDIALS' own; only function pointers of their operations are replaced by the
/// same algorithms (right-looking LU with partial pivoting by columns, SUNDlsMat_denseGETRF /
/// GETRS; c A + I; copies) in the same order, so results are bit-identical.
/// tests/integrate/compiled_dense_ops_test.cpp checks each against the library's.
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

namespace scole::integrate::detail {

/// Replaces the operations of a dense matrix (SUNDenseMatrix) in place; its clones get them too.
void InstallCompiledDenseOps(SUNMatrix dense);
/// Replaces the setup (LU) and solve of a dense linear solver (SUNLinSol_Dense) in place.
void InstallCompiledDenseSolver(SUNLinearSolver dense);

}  // namespace scole::integrate::detail
