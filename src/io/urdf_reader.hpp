#pragma once
// The rigid parts of a model read from a URDF file with urdfdom (private to src/io; the YAML
// key is rigid_parts.urdf, docs/model-format.md). urdfdom stays behind this header.
#include <string>
#include <vector>

#include "scole/core/error.hpp"
#include "scole/core/units.hpp"
#include "scole/model/model_spec.hpp"

namespace scole::io::detail {

/// What a URDF contributes to a model, in the model's units, in the body frame x0 y0 z0 (the
/// frame of the URDF's root link).
struct UrdfRigidParts {
  model::RigidBodySpec body;                         ///< the root link (`attached` left empty)
  std::vector<model::PointSpec> points;              ///< one per other link, at its frame origin
  std::vector<model::LumpedMassSpec> lumped_masses;  ///< the other links with <inertial>, on `body`
  std::vector<model::VisualMeshSpec> meshes;         ///< every <visual> with a <mesh>
};

/// The deepest nesting of XML elements in a URDF file (docs/config.md, "Size limits"): a URDF
/// needs about 5 levels; TinyXML recurses once per level.
inline constexpr std::size_t kMaxUrdfDepth = 100;
/// The most XML elements in a URDF file: far more than a spacecraft's rigid parts need.
inline constexpr std::size_t kMaxUrdfElements = 100000;

/// Reads the URDF at `path` (SI by definition) and converts it to `units`. Every link must hang
/// from the root by fixed joints. Errors are InputErrors at `where`/`key` (the YAML entry that
/// named the file) whose message names the URDF file, the element and the bad value. urdfdom's
/// console output is captured for that message, never printed. The file is read by
/// scole::ReadInputFile and its nesting and element count are checked before any parser sees it.
UrdfRigidParts ReadUrdfRigidParts(const std::string& path, const UnitSystem& units,
                                  const SourceLocation& where, const std::string& key);

}  // namespace scole::io::detail
