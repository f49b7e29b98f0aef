// Wavefront OBJ meshes (the format of the CAD models shipped in Debian packages), read with CGAL's
// OBJ reader as a polygon soup; polygons are split into triangle fans. Materials are ignored.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "pipeline/core/types.h"

namespace aff {

/// Reads an OBJ file. Throws aff::Error naming the file when it cannot be read or holds no faces.
/// With `materials`, only the faces drawn with one of those materials (`usemtl`) are kept, with
/// just the vertices they use: one object of a set modelled in one file (a fruit of a fruit bowl).
Mesh readObj(const std::filesystem::path& path, const std::vector<std::string>& materials = {});

}  // namespace aff
