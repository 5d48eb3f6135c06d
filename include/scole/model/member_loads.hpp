#pragma once
/// @file member_loads.hpp
/// Member internal loads at a station along a member (docs/theory.md Sec. 13, docs/results.md
/// "Member internal loads"): axial force, two shears, torque and two bending moments in the
/// element's local axes, from the element's own equilibrium at one motion sample,
///   P_e = K_e u_e + M_e a_e  (+ K_G,e(N_e) u_e with an axial preload; - the weight with gravity),
/// u_e the element's elastic nodal displacements and a_e the absolute acceleration of its
/// material points, a = a_O + alpha x rho + omega x (omega x rho) + 2 omega x u' + u'',
/// rho = b + u (b undeformed), integrated with the element's shape functions.
///
/// Sign convention: the loads are the force and moment that the part of the member beyond the
/// cut (toward its `to` point) exerts on the part before it (toward `from`), in the local axes
/// of the element at the cut: x along the member from `from` to `to`, y the member's reference
/// vector made normal to x, z = x * y (fe::BeamElement). So the axial force is tension
/// positive, and for a cantilever from `from` to a free `to` end with a tip force P along -z,
/// shear_z = -P and moment_y = +P (L - s) at distance s from the root.
#include <string>
#include <vector>

#include "scole/core/error.hpp"
#include "scole/model/motion_sample.hpp"
#include "scole/model/spacecraft.hpp"

namespace scole::model {

/// A cut through one member: `at` is the fraction of the member's length from its `from` end.
/// The loads are those of the element that contains the cut; a cut on a node between two
/// elements belongs to the element beyond it (toward `to`), except at = 1, which belongs to the
/// last element: concentrated loads and masses at a node are on the `from` side of a cut there.
struct MemberStation {
  int member = 0;  ///< index into Spacecraft::spec().members
  double at = 0;   ///< [0, 1]
};

/// The station of member `member` (a name of spec().members) at fraction `at`. Throws
/// InputError at `where` for the key `key` (then `key`.member or `key`.at) naming the bad
/// value and what is allowed: an unknown member (the members of this structure), a member
/// that is not part of the structure in this environment (a suspension member outside the
/// laboratory), `at` outside [0, 1].
MemberStation ResolveMemberStation(const Spacecraft& sc, const std::string& member, double at,
                                   const SourceLocation& where = {}, const std::string& key = "station");

/// The six internal loads at a cut (MemberStation's convention), with the local axes they are
/// expressed in.
struct InternalLoads {
  double axial = 0;    ///< N: tension positive [force]
  double shear_y = 0;  ///< V_y [force]
  double shear_z = 0;  ///< V_z [force]
  double torque = 0;   ///< T about local x [force length]
  double moment_y = 0; ///< M_y about local y [force length]
  double moment_z = 0; ///< M_z about local z [force length]
  /// Rows: the local axes x, y, z in body components (fe::BeamElement::rotation()).
  Mat3 axes = Mat3::Identity();
  /// The cut's undeformed position, body frame [length].
  Vec3 point = Vec3::Zero();
  /// Force [N, V_y, V_z] and moment [T, M_y, M_z], local components.
  Vec3 Force() const { return {axial, shear_y, shear_z}; }
  Vec3 Moment() const { return {torque, moment_y, moment_z}; }
};

/// What, beyond the motion sample, the loads take into account (docs/theory.md Sec. 13).
struct MemberLoadOptions {
  /// Axial forces whose geometric stiffness K_G (fe::BeamElement::GeometricStiffness) is added
  /// to the elements' end loads, as the consistent-stiffening equations of motion add it to
  /// the elastic equation (docs/theory.md Sec. 7a): per mesh element, tension positive
  /// [force] (InertialPreload::At). Empty: none (the conventional equations).
  std::vector<double> axial_preload;
  /// A uniform gravity field acting on the members' material, body components
  /// [length/s^2] (the laboratory: GravityEquilibrium::gravity). It enters as a distributed
  /// load, exactly (a - gravity in place of a); gravity given as nodal forces in
  /// MotionSample::f_external is not seen by the loads (nodal loads act on the nodes).
  Vec3 gravity = Vec3::Zero();
};

/// The member axial forces of the clamped appendage under the d'Alembert loads of a rigid
/// motion, -(a_O + alpha x b + omega x (omega x b)) per unit mass: the preload of the
/// consistent stiffening K_G[-a] (docs/theory.md Sec. 7a; dynamics' KG_basis is built from
/// the same 12 static solutions). Built once (12 solves); At() combines them per sample.
class InertialPreload {
 public:
  /// Throws NumericalError if the appendage stiffness is singular.
  explicit InertialPreload(const Spacecraft& sc);
  /// The preload for the rigid motion of `sample` (its acceleration, angular acceleration and
  /// angular velocity), for MemberLoadOptions::axial_preload: per mesh element, zero on
  /// elements outside the appendage [force].
  std::vector<double> At(const MotionSample& sample) const;

 private:
  std::vector<std::vector<double>> basis_;  // 12 x elements: a_O (3), alpha (3), w_k w_l (6)
};

/// Internal loads in mesh element `element` at xi = s / length in [0, 1] from its node n1
/// (same convention as MemberLoads). At the element's ends the loads are the end loads P_e of
/// the element's equilibrium; inside, the statics of the piece [0, xi] under the element's
/// inertial loads (the K_G part interpolated linearly: docs/theory.md Sec. 13).
/// `sample.u`, `u_dot`, `u_ddot` have size sc.num_full(); `sample.f_external` is not used
/// (concentrated nodal loads act on the nodes, not on the elements). Throws
/// std::invalid_argument for an element or xi out of range or vectors of the wrong size.
InternalLoads ElementLoads(const Spacecraft& sc, int element, double xi, const MotionSample& sample,
                           const MemberLoadOptions& options = {});

/// Internal loads at `station` for the motion `sample` (file comment): ElementLoads of the
/// element that contains the station.
InternalLoads MemberLoads(const Spacecraft& sc, const MemberStation& station, const MotionSample& sample,
                          const MemberLoadOptions& options = {});

}  // namespace scole::model
