#pragma once
/// @file motion_sample.hpp
/// The structure's motion at one output instant, as the outputs read it (sensors, member
/// internal loads, attitude and pointing; docs/results.md): the reference body's rigid motion
/// and the elastic displacement of every FE node with its first two time derivatives. Every set
/// of equations fills one per output time (src/sim/jobs); the outputs never see a state vector.
#include "scole/core/types.hpp"

namespace scole::model {

struct MotionSample {
  double time = 0;  ///< [s]
  /// The reference body's frame x0 y0 z0: attitude (body components -> inertial components)
  /// and the position of O in the inertial frame [length]. The inertial frame: the body frame
  /// at t = 0 (free space), the laboratory (laboratory), the Earth-centred one (orbit).
  Mat3 attitude = Mat3::Identity();
  Vec3 origin = Vec3::Zero();
  /// Body-frame components: velocity and acceleration of O [length/s, length/s^2], angular
  /// velocity and angular acceleration of the body frame [rad/s, rad/s^2] (absolute).
  Vec3 velocity = Vec3::Zero(), acceleration = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero(), angular_acceleration = Vec3::Zero();
  /// The planned (zero-order) attitude at this time, as `attitude`: the pointing error is the
  /// rotation from it to `attitude`.
  Mat3 planned_attitude = Mat3::Identity();
  /// Elastic displacement of the mesh nodes relative to the body frame and its first and
  /// second time derivatives taken in the body frame, body components: size
  /// Spacecraft::num_full() (6 per node: 3 translations, 3 rotations; the body's 6 are zero)
  /// [length, rad].
  Vec u, u_dot, u_ddot;
  /// External forces and moments on the nodes (actuators, gravity), body components, same
  /// layout as u [force, force length]; empty: not given. Filled in free space: the actuation
  /// scheme's loads on the plan (maneuver::Actuation::Loads, the reference body's share at its
  /// DOFs; a prescribed drive: the drive's force and moment at O there). Empty in orbit and the
  /// laboratory (gravity is not included yet).
  Vec f_external;
};

}  // namespace scole::model
