#pragma once
/// @file model_spec.hpp
/// The description of a structure as read from a model file (docs/model-format.md): plain data,
/// validated by io::LoadModel, turned into matrices by model::Spacecraft.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "scole/core/error.hpp"
#include "scole/core/types.hpp"
#include "scole/core/units.hpp"
#include "scole/fe/beam_element.hpp"

namespace scole::model {

struct PointSpec {
  std::string name;
  Vec3 x = Vec3::Zero();  ///< position in the body frame x0 y0 z0 [length]
};

struct SectionSpec {
  std::string name;
  fe::BeamSection section;
};

struct MemberSpec {
  std::string name;
  std::string group;          ///< reporting group (kinetic-energy shares); default: the name
  std::string from, to;       ///< point names
  std::string section;        ///< section name
  int elements = 1;           ///< elements along the member (times the model's refinement)
  std::optional<Vec3> reference;  ///< local-y reference vector; default: z0, or x0 if parallel
  SourceLocation where;
};

struct RigidBodySpec {
  std::string name;
  double mass = 0;
  Vec3 center_of_mass = Vec3::Zero();
  Mat3 inertia = Mat3::Zero();          ///< about its own centre of mass, body axes
  std::vector<std::string> attached;    ///< points rigidly attached to the body
  SourceLocation where;
};

/// A point mass: on a rigid body (then it adds to the body's mass properties) or at a point of
/// the structure (then it is a node mass of the mesh).
struct LumpedMassSpec {
  std::string name;
  std::string point;
  double mass = 0;
  std::string body;  ///< empty: on the structure
  SourceLocation where;
};

/// A visual mesh of a rigid part (a URDF <visual> with a <mesh>), kept for a renderer; the
/// mesh file itself is not read. A mesh vertex v maps to the body frame as
/// position + rotation * scale.cwiseProduct(v).
struct VisualMeshSpec {
  std::string link;                      ///< the URDF link it belongs to
  std::string file;                      ///< the mesh file, resolved against the URDF's directory
  Vec3 scale = Vec3::Ones();             ///< URDF scale / length unit in m: mesh -> model lengths
  Vec3 position = Vec3::Zero();          ///< mesh origin in the body frame [length]
  Mat3 rotation = Mat3::Identity();      ///< mesh axes to body axes
};

/// Rotations a connection leaves free, about the body axes x0, y0, z0.
using FreeRotations = std::array<bool, 3>;

enum class ConnectionType { kClamp, kPin, kUniversal };

/// A connection of the member ends at `point` to a rigid body (joint) or to the ground
/// (support). Translations are always shared; `free` says which rotations are not.
struct ConnectionSpec {
  std::string point;
  std::string body;  ///< joints only
  ConnectionType type = ConnectionType::kClamp;
  FreeRotations free{false, false, false};
  SourceLocation where;
};

/// How the laboratory suspension places its joint B.
enum class JointPlacement {
  kAsGiven,  ///< B where the model puts it (the structure may hang tilted)
  kLevel,    ///< B straight above the sagged centre of mass at `joint_height`: hangs level
};

/// The laboratory suspension (Sec. III): cable members from a ground support to a joint on the
/// reference body. Ignored in free space and in orbit.
struct SuspensionSpec {
  std::vector<std::string> members;
  ConnectionSpec support;  ///< at the ceiling
  ConnectionSpec joint;    ///< universal joint B on the reference body
  JointPlacement placement = JointPlacement::kLevel;
  double joint_height = 0;  ///< height of B above the sagged centre of mass (kLevel) [length]
};

/// A value the paper prints, for side-by-side reports.
struct PaperValue {
  std::string quantity;
  std::vector<double> values;
};

struct ModelSpec {
  std::string name;
  std::string file;  ///< where it was read from
  UnitSystem units;
  int refinement = 1;  ///< multiplies every member's element count
  std::vector<PointSpec> points;
  std::vector<SectionSpec> sections;
  std::vector<MemberSpec> members;
  std::vector<RigidBodySpec> bodies;
  std::vector<LumpedMassSpec> lumped_masses;
  std::string reference_body;  ///< the body that carries the frame x0 y0 z0
  std::optional<SuspensionSpec> suspension;
  std::string rigid_parts_urdf;  ///< the URDF the rigid parts came from (empty: all from YAML)
  std::vector<VisualMeshSpec> visual_meshes;  ///< from the URDF

  const PointSpec* FindPoint(const std::string& n) const;
  const SectionSpec* FindSection(const std::string& n) const;
  const RigidBodySpec* FindBody(const std::string& n) const;
};

}  // namespace scole::model
