#pragma once
/// @file compiled_vector_ops.hpp
/// The arithmetic of SUNDIALS' serial N_Vector, compiled with this project's flags.
///
/// Debian 12's libsundials-nvecserial (6.4.1+dfsg1-3) is built without optimisation (its
/// N_VWSqrSumLocal_Serial keeps every local on the stack), and for the small systems of this
/// project (40 states quasi-modally) CVODE's vector operations were 60 % of a run. The serial
/// vector's content and memory stay SUNDIALS' own; only the function pointers of its
/// arithmetic (the standard, fused and vector-array operations of the N_Vector interface,
/// SUNDIALS User Guide Sec. 9.1) are replaced by the same operations written over Eigen maps.
/// Clones copy the table (N_VCloneEmpty), so every work vector CVODE makes uses them.
/// tests/integrate/compiled_vector_ops_test.cpp checks each against the library's own.
#include <nvector/nvector_serial.h>

namespace scole::integrate::detail {

/// Replaces the arithmetic operations of a serial vector (N_VNew_Serial) in place.
void InstallCompiledVectorOps(N_Vector serial);

}  // namespace scole::integrate::detail
