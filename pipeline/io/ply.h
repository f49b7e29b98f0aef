// PLY meshes: ScanNet's exact layout (binary little-endian, float xyz, uchar rgba, `list uchar int`
// faces) plus the general format: ASCII and both binary byte orders, properties found by name in any
// order and of any numeric type, extra properties and elements skipped. Malformed files are rejected
// with an aff::Error that names the file and what is wrong; the reader never reads out of bounds.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "pipeline/core/types.h"

namespace aff {

enum class PlyFormat { Ascii, BinaryLittleEndian, BinaryBigEndian };

/// Reads a PLY file. Polygons with more than three corners are split into a triangle fan.
Mesh readPly(const std::filesystem::path& path);

/// Parses PLY bytes already in memory; `name` is used in error messages.
Mesh parsePly(const std::string& bytes, const std::string& name);

struct PlyWriteOptions {
  /// Binary little-endian (ScanNet's) by default.
  PlyFormat format = PlyFormat::BinaryLittleEndian;
  /// The header's comment line; ScanNet's tools write "VCGLIB generated". Empty: no comment line.
  std::string comment = "VCGLIB generated";
};

/// Writes `mesh` in ScanNet's layout: float x y z [float nx ny nz], uchar red green blue alpha (white
/// when the mesh has no colours), faces as `list uchar int vertex_indices`. Atomic.
void writePly(const std::filesystem::path& path, const Mesh& mesh, const PlyWriteOptions& options = {});

/// A named per-point scalar for writePointsPly.
struct PlyScalar {
  std::string name;
  std::vector<float> values;  // one per point
};

/// Reads a PLY file and the float value of each vertex property named in `scalars` (as
/// writePointsPly writes them: weights, provenance). Throws aff::Error naming the file and a
/// property the vertices lack.
Mesh readPly(const std::filesystem::path& path, std::vector<PlyScalar>& scalars);

/// Writes a point set (no faces) as binary little-endian PLY with float x y z and the given float
/// properties, which viewers such as CloudCompare show as scalar fields. Atomic.
void writePointsPly(const std::filesystem::path& path, const std::vector<Vec3f>& positions,
                    const std::vector<PlyScalar>& scalars);

/// The same bytes writePly would write.
std::string encodePly(const Mesh& mesh, const PlyWriteOptions& options = {});

}  // namespace aff
