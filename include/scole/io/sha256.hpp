#pragma once
/// @file sha256.hpp
/// SHA-256 digests (FIPS 180-4) of output and input files, as lowercase hex: the manifest of a
/// result directory (io/atomic_outputs.hpp) and the digest of a run's resolved inputs.
#include <optional>
#include <string>
#include <string_view>

namespace scole::io {

/// The SHA-256 of `bytes`, 64 lowercase hex digits.
std::string Sha256Hex(std::string_view bytes);

/// The SHA-256 and size of a regular file read whole (symlinks followed: an input the user
/// named), or nullopt when it is not a regular file or cannot be read.
struct FileDigest {
  std::string sha256;      ///< 64 lowercase hex digits
  unsigned long long size = 0;  ///< [bytes]
};
std::optional<FileDigest> Sha256OfFile(const std::string& path);

}  // namespace scole::io
