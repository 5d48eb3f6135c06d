#pragma once
/// @file input_file.hpp
/// The one way the program reads a user's input file (scenario, model, reference values,
/// URDF, sweep file, visual mesh): opened once, without blocking, and only when it is a
/// regular file of bounded size (docs/config.md, "Size limits").
#include <cstddef>
#include <string>

namespace scole {

/// The largest input file read, in bytes (64 MiB): far above any real scenario, model, URDF or
/// mesh, low enough that an input cannot exhaust memory before its parser sees it.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{64} << 20;

/// The whole content of the input file `path`. The file is opened once, non-blocking (a FIFO
/// does not wait for a writer), and its open descriptor is checked: anything but a regular
/// file (a directory, FIFO, socket, character or block device such as /dev/zero) is refused,
/// and so is a file of more than `max_bytes` bytes (its size as stated and as read: a file
/// that grows while it is read is refused too). Throws InputError({path}, "", message, detail,
/// what is allowed) with message "cannot open file" (detail: the system's reason), "is a
/// directory, not a file", "not a regular file" (detail: its kind) or "the file is too large"
/// (detail: its size), or "cannot read file" for a read error.
std::string ReadInputFile(const std::string& path, std::size_t max_bytes = kMaxInputFileBytes);

}  // namespace scole
