// Wavefront OBJ meshes (the format of the CAD models shipped in Debian packages), read with CGAL's
// OBJ reader as a polygon soup; polygons are split into triangle fans. Materials are ignored.
#pragma once

#include <filesystem>

#include "pipeline/core/types.h"

namespace aff {

/// Reads an OBJ file. Throws aff::Error naming the file when it cannot be read or holds no faces.
Mesh readObj(const std::filesystem::path& path);

}  // namespace aff
