#pragma once
/// @file model_file.hpp
/// Reads a structure description (docs/model-format.md). Strict: unknown keys, wrong types,
/// non-positive stiffness or mass, unknown points, sections or unit systems are InputErrors
/// naming file, line, key, the bad value and what is allowed.
#include <string>

#include "scole/model/model_spec.hpp"

namespace scole::io {

/// Loads and validates a model file.
model::ModelSpec LoadModel(const std::string& path);
/// The model file's text (what LoadModel reads); throws InputError as LoadModel does.
std::string ReadModelText(const std::string& path);
/// The model in `text`, the content of the file `path` (for its messages and the relative
/// paths it names): a file read once serves as a cache key and is parsed from the same text.
model::ModelSpec LoadModel(const std::string& path, const std::string& text);

}  // namespace scole::io
