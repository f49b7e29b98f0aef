// Whether a path names a file that can be read to its end: every reader asks before it opens one,
// because a FIFO named like a mesh blocks the read forever, /dev/zero never ends, and a folder or a
// symlink loop otherwise surfaces as a bare "read error".
#pragma once

#include <cstdint>
#include <filesystem>

namespace aff {

/// The size in bytes of `path` (symlinks followed) when it is a regular file. Otherwise throws
/// aff::Error "<path>: is a folder, not a file", "... is a FIFO (named pipe), not a regular file",
/// "... is a device, not a regular file", "... does not exist", or "... cannot be read: <reason>"
/// (a symlink loop, a name too long, a folder on the way that cannot be searched).
std::uintmax_t regularFileSize(const std::filesystem::path& path);

}  // namespace aff
