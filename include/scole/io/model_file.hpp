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

}  // namespace scole::io
