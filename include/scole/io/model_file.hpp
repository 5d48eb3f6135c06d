#pragma once
/// @file model_file.hpp
/// Reads a structure description (docs/model-format.md). Strict: unknown keys, wrong types,
/// non-positive stiffness or mass, unknown points, sections or unit systems are InputErrors
/// naming file, line, key, the bad value and what is allowed.
#include <string>
#include <vector>

#include "scole/io/config_override.hpp"
#include "scole/model/model_spec.hpp"

namespace scole::io {

/// Loads and validates a model file.
model::ModelSpec LoadModel(const std::string& path);
/// The model file's text (what LoadModel reads); throws InputError as LoadModel does.
std::string ReadModelText(const std::string& path);
/// The model in `text`, the content of the file `path` (for its messages and the relative
/// paths it names): a file read once serves as a cache key and is parsed from the same text.
model::ModelSpec LoadModel(const std::string& path, const std::string& text);
/// The same with `overrides` applied to the file's tree first (the scenario's `model.*`
/// overrides with the `model.` removed: --set model.sections.mast.EI=1700, a sweep over a
/// model key); an error at an overridden key names the override's origin.
model::ModelSpec LoadModel(const std::string& path, const std::string& text,
                           const std::vector<ConfigOverride>& overrides);
/// The model file's text with `overrides` applied, as block YAML whose file paths
/// (rigid_parts.urdf) are absolute: the resolved model a case keeps as DIR/model.yaml and
/// reruns from. Throws InputError for a malformed override.
std::string ResolvedModelText(const std::string& path, const std::string& text,
                              const std::vector<ConfigOverride>& overrides);

}  // namespace scole::io
