#pragma once
// Residual vibration (private to src/sim/jobs): the energy of the free-free flexible modes of
// the free structure (docs/theory.md, "Residual vibration"), which a maneuver leaves behind
// and which, unlike the clamped-frame energy, no longer changes once the maneuver is over
// (without damping). Filled by the free-space runs (run_linear.cpp, run_nonlinear.cpp), read
// by summarise.cpp.
#include <Eigen/Cholesky>
#include <memory>
#include <string>
#include <vector>

#include "plan.hpp"
#include "scole/core/types.hpp"
#include "scole/dynamics/first_order.hpp"
#include "scole/dynamics/inertia_integrals.hpp"

namespace scole::sim::jobs {

/// One scheme's free-free flexible energy at the record's times, and the listed modes at the
/// last of them. Empty `energy`: not reported (`not_reported` says why).
struct ResidualRecord {
  std::vector<double> energy;  ///< sum over all flexible free-free modes [force length]
  Vec frequencies_hz;          ///< the listed flexible modes (the lowest ones)
  Vec eta, eta_dot;            ///< their modal coordinates at the last row (mass-normalised)
  std::string basis;           ///< what the listed modes are (summary.json residual.basis)
  std::string not_reported;    ///< why there is no residual (summary.json notes)
};

/// E_flex(x, x') = 1/2 x'^T M x' - 1/2 p^T M_rr^-1 p + 1/2 q^T K_A q with p = M_r* x' (the
/// momentum of the six rigid coordinates): the sum over every flexible free-free mode of
/// 1/2 (eta_k'^2 + omega_k^2 eta_k^2), eta_k = phi_k^T M x, the rigid modes dropping out by
/// M-orthogonality (docs/theory.md). M is Eq. 51c of the full-order integrals (pivot O).
class ResidualMeter {
 public:
  /// @param ii the full-order integrals (kept by reference: must outlive the meter)
  /// @param M  Eq. 51c, N x N (N = 6 + ii.n)
  /// @param X  pre-maneuver modes (N x m, the six rigid first, X^T M X = 1), listed from column 6
  /// @param lambda their eigenvalues (m)
  ResidualMeter(const dynamics::InertiaIntegrals& ii, const Mat& M, const Mat& X, const Vec& lambda,
                std::string basis);
  /// The flexible energy of the state q (FE appendage coordinates, n) and the hybrid velocity
  /// v = [v_O | omega | q'] (N, body frame), appended to `r`; the listed modes' coordinates kept.
  void Row(const Eigen::Ref<const Vec>& q, const Eigen::Ref<const Vec>& v, ResidualRecord& r);
  /// The same from the listed flexible modes' own coordinates (quasi-modal: the integrated u
  /// after the six rigid ones), E = sum 1/2 (eta'^2 + lambda eta^2): equal to Row when the
  /// modes not listed hold nothing, as in a quasi-modal run; a few flops per mode.
  void RowModal(const Eigen::Ref<const Vec>& eta, const Eigen::Ref<const Vec>& eta_dot, ResidualRecord& r) const;
  /// An empty record with the listed modes' frequencies and the basis named.
  ResidualRecord NewRecord() const;

 private:
  const dynamics::InertiaIntegrals& ii_;
  Mat M_;                  // N x N
  Eigen::LLT<Mat> Mrr_;    // of the rigid block
  Mat XtM_;                // listed flexible modes: X_f^T M, m_f x N
  Vec lambda_;             // their eigenvalues
  std::string basis_;
  Vec x_, Mv_;             // workspaces
};

/// The lowest `count` pre-maneuver modes of the free structure (Eq. 64: the six rigid ones and
/// the flexible ones, QuasiModal's), shared through the model's cache.
std::shared_ptr<const dynamics::QuasiModal> PreManeuverModes(const Built& built, int count);

/// A meter on the lowest `count` pre-maneuver modes of the built model (the full-order integrals).
ResidualMeter MakeResidualMeter(const Built& built, int count, std::string basis);

}  // namespace scole::sim::jobs
