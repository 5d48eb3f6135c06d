#pragma once
/// @file spacecraft.hpp
/// The built structure of Sec. II-III: the reference body (the "shuttle", frame x0 y0 z0), the
/// flexible appendage (members clamped to the body, elastic displacement u = Phi q relative to
/// the body frame, Eq. 7) and, in the laboratory, the suspension cable (w = psi eta in the
/// inertial frame, Eq. 25) joined to the body at B. Built once, immutable.
///
/// Full DOFs: 6 per mesh node (absolute small displacements, body axes), then 6 for the
/// reference body at the frame origin O. Hybrid coordinates (Eq. 51a / 52a):
///   free:       x = [R (3) | beta (3) | q]       pivot O
///   laboratory: x = [eta   | beta (3) | q]       pivot B (eta holds w_B)
/// Every hybrid matrix here is T^T (full matrix) T for the linear map u_full = T x, so the
/// inertia integrals S_0, I_0, Phi_bar, Phi_tilde, M_A, M_C, psi_B (Eqs. 3, 9, 13, 27, 33) are
/// exact for the discretisation (docs/theory.md, "Inertia integrals from the FE model").
#include <string>
#include <vector>

#include "scole/fe/mesh.hpp"
#include "scole/model/model_spec.hpp"

namespace scole::model {

enum class NodeRole { kBodyAttached, kAppendage, kSuspension, kSupport };

/// Mass, centre of mass and inertia of a set of parts (undeformed).
struct MassProperties {
  double mass = 0;
  Vec3 center_of_mass = Vec3::Zero();  ///< body frame [length]
  Mat3 inertia_com = Mat3::Zero();     ///< about the centre of mass, I_xy = -sum m x y
  /// Inertia about point p (parallel axes).
  Mat3 InertiaAbout(const Vec3& p) const;
};

/// Options for building the structure.
struct BuildOptions {
  bool with_suspension = false;  ///< laboratory: add the cable, the ceiling support, joint B
  double gravity = 0;            ///< |g| used to place B (laboratory) [length/s^2]
};

/// The largest model Spacecraft::Build makes, in degrees of freedom (6 per mesh node): the
/// sparse factorisations of the modes, statics and integrals grow faster than the DOF count
/// (docs/model-format.md, "Size limits": 24 000 DOFs took 2.4 GB and 200 s).
inline constexpr long long kMaxModelDofs = 30000;
/// An upper bound of the DOFs Build makes of `spec`, known before building: 6 per point and 6
/// per element (every member's elements times the refinement), counted in 64 bits.
long long EstimatedDofs(const ModelSpec& spec);

class Spacecraft {
 public:
  /// Builds mesh, partition and matrices. Throws InputError for a disconnected or
  /// under-constrained structure, and (before building anything) for a model whose
  /// EstimatedDofs exceed kMaxModelDofs.
  static Spacecraft Build(const ModelSpec& spec, const BuildOptions& options);

  const ModelSpec& spec() const { return spec_; }
  const fe::Mesh& mesh() const { return mesh_; }
  const std::vector<NodeRole>& roles() const { return roles_; }
  bool suspended() const { return suspended_; }

  int num_full() const { return n_full_; }
  int body_dof() const { return body_dof_; }  ///< first of the 6 body DOFs in the full vector
  int num_q() const { return n_q_; }          ///< appendage coordinates
  int num_eta() const { return n_eta_; }      ///< cable coordinates (laboratory), else 0
  int num_hybrid() const { return n_first_ + 3 + n_q_; }
  int beta_offset() const { return n_first_; }        ///< index of beta in x
  int q_offset() const { return n_first_ + 3; }       ///< index of q in x

  /// Pivot of the hybrid coordinates: O (free) or the joint B (laboratory) [length].
  const Vec3& pivot() const { return pivot_; }
  /// Gravity direction used to place B and hang the cable, body frame (unit; zero if free).
  const Vec3& gravity_direction() const { return g_dir_; }

  const SpMat& full_mass() const { return M_full_; }
  const SpMat& full_stiffness() const { return K_full_; }
  /// u_full = T x, rigid motion included (kinetic energy, Eqs. 8, 26).
  const SpMat& T() const { return T_; }
  /// The deformation part of T: what strains the members (potential energy, Eqs. 12, 28).
  const SpMat& T_deform() const { return T_def_; }
  /// Hybrid mass matrix M (Eq. 51c / 52c, the omega_0 = 0 parts).
  const SpMat& M() const { return M_; }
  /// Hybrid elastic stiffness diag(K_C, 0, K_A) (Eqs. 13a, 29b), preload not included.
  const SpMat& K_elastic() const { return K_; }
  /// Rigid displacement field about point p: n_full x 6, columns [translation | rotation],
  /// zero on suspension DOFs.
  Mat RigidField(const Vec3& p) const;
  /// Phi_bar (Eq. 9a): 3 x num_q, integral of u dm per unit q, body frame.
  const Mat& Phi_bar() const { return Phi_bar_; }

  /// Undeformed mass properties of the body and appendage (no cable), from the FE mass matrix.
  MassProperties Mass() const;
  /// Mass properties of one reporting group ("body" for the reference body and its masses).
  MassProperties MassOfGroup(const std::string& group) const;
  /// Reporting groups: the body name, then member groups in order, then "lumped_masses".
  const std::vector<std::string>& groups() const { return groups_; }
  /// Kinetic-energy share of each reporting group in the hybrid mode shape x (sums to 1).
  Vec EnergyShares(const Vec& x) const;

 private:
  struct SuspensionGeometry {
    Vec3 joint, top, g_dir;  // B, ceiling point, unit gravity direction; body frame
  };
  struct Assembly;  // builds one (spacecraft.cpp): mesh, FE matrices, hybrid coordinates
  friend struct Assembly;

  ModelSpec spec_;
  fe::Mesh mesh_;
  std::vector<NodeRole> roles_;
  bool suspended_ = false;
  int n_full_ = 0, body_dof_ = 0, n_q_ = 0, n_eta_ = 0, n_first_ = 3;
  Vec3 pivot_ = Vec3::Zero();
  Vec3 g_dir_ = Vec3::Zero();
  Eigen::Matrix<double, 6, 6> body_mass_ = Eigen::Matrix<double, 6, 6>::Zero();
  SpMat M_full_, K_full_, T_, T_def_, M_, K_;
  Mat Phi_bar_;
  std::vector<std::string> groups_;
  std::vector<int> element_group_;     // per mesh element
  std::vector<int> point_mass_group_;  // per mesh point mass
};

}  // namespace scole::model
