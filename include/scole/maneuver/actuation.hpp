#pragma once
/// @file actuation.hpp
/// How the maneuver's forces are applied to the structure (Sec. VI, docs/theory.md Sec. 11).
/// Every scheme produces the zero-order resultant of the rigid maneuver exactly (Eqs. 44, 47,
/// 57: force and moment about O), so the rigid rows of the perturbation forcing stay zero; the
/// schemes differ in where the forces act, i.e. in the elastic generalised force Q_1 they add
/// to the maneuver's disturbance Q_0 (Eq. 46c):
///  - shuttle:     everything on the reference body: Q_1 = 0.
///  - distributed: Eq. 60 as printed (with 56, 61), for a general rigid motion: measured from
///                 the rotation point P, the force density
///                   m(p) (a_P + w' x r_P + (w . r_P) w),
///                 the mass times the translational and tangential rigid-body accelerations of
///                 p (Eqs. 60b, c, 61) plus Eq. 60a's axial density x m th'^2 along the axis,
///                 whose moment about P is the th'^2 part of Eq. 57. Independent of where O
///                 is. As consistent loads: M_full R_O [a_O; w'] plus fe::AssembleFieldLoads of
///                 w w^T r_P and of [w x]^2 (P - O). The body supplies the rest of the
///                 resultant. It leaves the radial density m |w|^2 r_P unbalanced (no moment
///                 about P): that part of the centrifugal load still drives the appendage.
///  - distributed_rigid: the force density m(p) times the rigid-body acceleration of p,
///                 m (a_O + w' x r + w x (w x r)) (the same from any body point): Eq. 60a read
///                 as the centripetal density that opposes the rigid-body centrifugal force. As
///                 consistent loads M_full R_O [a_O; w'] plus fe::AssembleFieldLoads of
///                 [w x]^2 r; the body supplies the rest (its own inertia, the sections' rotary
///                 gyroscopic moment). Cancels all of Q_0 on the appendage.
///  - distributed_tangential: the force density m(p) (a_O + w' x r) only (consistent nodal
///                 loads M_full R_O [a_O; w']); the body supplies the rest (the gyroscopic
///                 moment w x I w of Eq. 57 and the centrifugal force w x (w x S)). Cancels the
///                 translational and tangential parts of Q_0; its w^2 part depends on where O is
///                 (a_O holds O's centripetal acceleration).
///  - discrete:    forces along fixed body directions at named points and moments on the body;
///                 commands u(t) that produce the resultant exactly and come closest to the
///                 loads of the law `fits` (one of the three distributed laws) in the
///                 compliance norm of the appendage:
///                   min (E u - Q_d)^T K_A^-1 (E u - Q_d)  subject to  C u = b,
///                 E: elastic forces of unit commands, Q_d: the fitted law's Q_1,
///                 C: resultants of unit commands, b: the required resultant.
/// All loads are linear in g = [a_O (3) | w' (3) | w x (w x S) (3) | w x (I w) (3) |
/// w0^2, w1^2, w2^2, w0 w1, w0 w2, w1 w2 (6)], body frame, so each scheme is a constant
/// matrix, built once (docs/theory.md Sec. 11).
#include <array>
#include <string>
#include <vector>

#include "scole/core/enum_names.hpp"
#include "scole/core/types.hpp"
#include "scole/model/spacecraft.hpp"

namespace scole::maneuver {

using Vec6 = Eigen::Matrix<double, 6, 1>;

/// One discrete actuator: a force along `direction` at `point` (a mesh node of the appendage,
/// or any point of the reference body), or a moment about `direction` on the reference body.
struct Actuator {
  std::string name;
  enum class Kind { kForce, kMoment } kind = Kind::kForce;
  Vec3 point = Vec3::Zero();          ///< body frame [length] (forces)
  Vec3 direction = Vec3::UnitX();     ///< unit, body frame
};

/// One actuation scheme: its type, and for a discrete one its actuators and the law it fits.
struct SchemeSpec {
  /// How the maneuver's forces are applied (file comment).
  enum class Type { kShuttle, kDistributed, kDistributedRigid, kDistributedTangential, kDiscrete };
  std::string name;
  Type type = Type::kShuttle;
  std::vector<Actuator> actuators;  ///< discrete only
  /// discrete only: the distributed law whose elastic forces the commands fit (kDistributed,
  /// kDistributedRigid or kDistributedTangential).
  Type fits = Type::kDistributed;
};
/// The names of SchemeSpec::Type in config files.
/// `reference_body` is the name written; `shuttle` (the paper's word for the reference body)
/// is still read.
constexpr std::array<EnumName<SchemeSpec::Type>, 6> EnumNameTable(SchemeSpec::Type) {
  using T = SchemeSpec::Type;
  return {{{T::kShuttle, "reference_body"},
           {T::kShuttle, "shuttle"},
           {T::kDistributed, "distributed"},
           {T::kDistributedRigid, "distributed_rigid"},
           {T::kDistributedTangential, "distributed_tangential"},
           {T::kDiscrete, "discrete"}}};
}
const char* ToString(SchemeSpec::Type t);  ///< NameOf(t)

/// Whether `t` is one of the three distributed laws (what a discrete scheme can fit).
constexpr bool IsDistributed(SchemeSpec::Type t) {
  return t == SchemeSpec::Type::kDistributed || t == SchemeSpec::Type::kDistributedRigid ||
         t == SchemeSpec::Type::kDistributedTangential;
}

/// Size of the load basis g (file comment).
inline constexpr int kBasisSize = 18;
/// The load basis g (file comment).
using BasisVec = Eigen::Matrix<double, kBasisSize, 1>;

/// The rigid maneuver at one instant, body frame: acceleration of O, angular velocity and
/// acceleration.
struct RigidAcceleration {
  Vec3 a_O = Vec3::Zero(), w = Vec3::Zero(), dw = Vec3::Zero();
};

class Actuation {
 public:
  /// `rotation_point`: P, body frame from O [length], the maneuver's fixed point, from which
  /// Eq. 60 is measured (only the `distributed` law, and a discrete one fitting it, use it).
  /// Throws InputError if a discrete set cannot produce every resultant (rank of C below 6) or
  /// an actuator's point is neither on the body nor at a node of the appendage.
  Actuation(const model::Spacecraft& spacecraft, const SchemeSpec& spec, const Vec3& rotation_point = Vec3::Zero());

  const SchemeSpec& spec() const { return spec_; }
  /// g of the file comment (kBasisSize).
  BasisVec Basis(const RigidAcceleration& r) const;
  /// Q_1 = H g: the elastic generalised force (num_q x kBasisSize) per unit g.
  const Mat& H() const { return H_; }
  /// Actuator commands u = U g (discrete; empty matrix otherwise) [force or moment].
  const Mat& U() const { return U_; }
  /// Every applied load at this instant as full-DOF nodal loads (body frame; the reference
  /// body's share at its DOFs): its rigid resultant about O is the required one.
  Vec Loads(const RigidAcceleration& r) const;
  /// The required zero-order resultant [force | moment about O] (Eqs. 44, 57).
  Vec6 Required(const RigidAcceleration& r) const;
  /// Rigid resultant [force | moment about O] of full-DOF loads.
  Vec6 Resultant(const Vec& loads) const;

 private:
  // Full-DOF loads per unit g of a distributed law (with the body's share).
  Mat DistributedLoads(SchemeSpec::Type law) const;
  // Discrete: B_ and the commands U_ that fit the loads `fitted` (n_full x kBasisSize).
  void Allocate(const Mat& fitted);

  const model::Spacecraft& sc_;
  SchemeSpec spec_;
  Vec3 P_;          // the rotation point of Eq. 60, from O
  Mat RO_;          // rigid field about O (n_full x 6)
  Eigen::Matrix<double, 6, 6> J_;  // R_O^T M R_O: rigid mass matrix about O
  Mat L_;           // full-DOF loads per unit g (n_full x kBasisSize): P = L g
  Mat B_;           // discrete: loads of unit commands (n_full x n_a)
  Mat H_, U_;
  SpMat Tq_;        // q columns of T (n_full x n_q)
};

}  // namespace scole::maneuver
