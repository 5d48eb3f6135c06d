#pragma once
/// @file actuation.hpp
/// How the maneuver's forces are applied to the structure (Sec. VI, docs/theory.md Sec. 11).
/// Every scheme produces the zero-order resultant of the rigid maneuver exactly (Eqs. 44, 47,
/// 57: force and moment about O), so the rigid rows of the perturbation forcing stay zero; the
/// schemes differ in where the forces act, i.e. in the elastic generalised force Q_1 they add
/// to the maneuver's disturbance Q_0 (Eq. 46c):
///  - shuttle:     everything on the reference body: Q_1 = 0.
///  - distributed: force density m(p) (a_O + w' x r) (Eqs. 56, 60, 61: mass times the
///                 translational and rotational rigid-body modes), as consistent nodal loads
///                 M_full R_O [a_O; w']; the body supplies the rest (the gyroscopic moment
///                 w x I w of Eq. 57 and the centrifugal force w x (w x S)). Cancels the
///                 translational and tangential parts of Q_0 exactly.
///  - discrete:    forces along fixed body directions at named points and moments on the body;
///                 commands u(t) that produce the resultant exactly and come closest to the
///                 distributed loads in the compliance norm of the appendage:
///                   min (E u - Q_d)^T K_A^-1 (E u - Q_d)  subject to  C u = b,
///                 E: elastic forces of unit commands, Q_d: the distributed scheme's Q_1,
///                 C: resultants of unit commands, b: the required resultant.
/// All loads are linear in g = [a_O (3) | w' (3) | w x (w x S) (3) | w x (I w) (3)], body
/// frame, so each scheme is a constant matrix, built once.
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

struct SchemeSpec {
  std::string name;
  enum class Type { kShuttle, kDistributed, kDiscrete } type = Type::kShuttle;
  std::vector<Actuator> actuators;  ///< discrete only
};
/// The names of SchemeSpec::Type in config files.
constexpr std::array<EnumName<SchemeSpec::Type>, 3> EnumNameTable(SchemeSpec::Type) {
  using T = SchemeSpec::Type;
  return {{{T::kShuttle, "shuttle"}, {T::kDistributed, "distributed"}, {T::kDiscrete, "discrete"}}};
}
const char* ToString(SchemeSpec::Type t);  ///< NameOf(t)

/// The rigid maneuver at one instant, body frame: acceleration of O, angular velocity and
/// acceleration.
struct RigidAcceleration {
  Vec3 a_O = Vec3::Zero(), w = Vec3::Zero(), dw = Vec3::Zero();
};

class Actuation {
 public:
  /// Throws InputError if a discrete set cannot produce every resultant (rank of C below 6) or
  /// an actuator's point is neither on the body nor at a node of the appendage.
  Actuation(const model::Spacecraft& spacecraft, const SchemeSpec& spec);

  const SchemeSpec& spec() const { return spec_; }
  /// g of the file comment (12).
  Eigen::Matrix<double, 12, 1> Basis(const RigidAcceleration& r) const;
  /// Q_1 = H g: the elastic generalised force (size num_q) per unit g.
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
  const model::Spacecraft& sc_;
  SchemeSpec spec_;
  Mat RO_;          // rigid field about O (n_full x 6)
  Eigen::Matrix<double, 6, 6> J_;  // R_O^T M R_O: rigid mass matrix about O
  Mat Pd_;          // distributed loads per unit [a_O; w'] (n_full x 6)
  Mat B_;           // discrete: loads of unit commands (n_full x n_a)
  Mat H_, U_;
  SpMat Tq_;        // q columns of T (n_full x n_q)
};

}  // namespace scole::maneuver
