#include "pipeline/io/vdb_store.h"

#include <openvdb/openvdb.h>
#include <openvdb/points/PointConversion.h>
#include <openvdb/points/PointCount.h>

#include <cmath>
#include <mutex>

#include "pipeline/core/error.h"
#include "pipeline/core/hash.h"
#include "pipeline/io/atomic_file.h"

namespace aff {
namespace fs = std::filesystem;

void initializeVdb() {
  static std::once_flag once;
  std::call_once(once, [] { openvdb::initialize(); });
}

namespace {

// Offset of the 36-character UUID in an OpenVDB file header: magic (8 bytes), file version (4),
// library major and minor version (4 + 4), has-grid-offsets flag (1).
constexpr std::size_t kUuidOffset = 21;
constexpr std::size_t kUuidLength = 36;

bool looksLikeUuid(const std::string& bytes) {
  if (bytes.size() < kUuidOffset + kUuidLength) return false;
  for (std::size_t i = 0; i < kUuidLength; ++i) {
    const char c = bytes[kUuidOffset + i];
    const bool dash = (i == 8 || i == 13 || i == 18 || i == 23);
    if (dash ? c != '-' : !std::isxdigit(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

// Replaces the random UUID with one derived from the rest of the file, so equal grids give equal bytes.
void makeUuidDeterministic(std::string& bytes, const std::string& name) {
  if (!looksLikeUuid(bytes)) throw Error(name + ": unexpected OpenVDB header layout; cannot fix its UUID");
  std::string rest = bytes;
  rest.replace(kUuidOffset, kUuidLength, kUuidLength, '0');
  const std::string h = hashText(rest);
  const std::string uuid =
      h.substr(0, 8) + "-" + h.substr(8, 4) + "-" + h.substr(12, 4) + "-" + h.substr(16, 4) + "-" + h.substr(20, 12);
  bytes.replace(kUuidOffset, kUuidLength, uuid);
}

}  // namespace

void writeScenePoints(const fs::path& path, const PointCloud& cloud, double voxelSize) {
  initializeVdb();
  if (!(voxelSize > 0)) throw Error(path.string() + ": voxel size must be positive");
  std::vector<openvdb::Vec3R> positions(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i)
    positions[i] = openvdb::Vec3R(cloud.positions[i].x(), cloud.positions[i].y(), cloud.positions[i].z());
  std::vector<openvdb::Vec3f> colors(cloud.size(), openvdb::Vec3f(1.0f));
  if (cloud.hasColors())
    for (std::size_t i = 0; i < cloud.size(); ++i)
      colors[i] = openvdb::Vec3f(cloud.colors[i].r, cloud.colors[i].g, cloud.colors[i].b) / 255.0f;

  const openvdb::points::PointAttributeVector<openvdb::Vec3R> positionWrapper(positions);
  const openvdb::math::Transform::Ptr xform = openvdb::math::Transform::createLinearTransform(voxelSize);
  const auto index = openvdb::tools::createPointIndexGrid<openvdb::tools::PointIndexGrid>(positionWrapper, *xform);
  auto grid = openvdb::points::createPointDataGrid<openvdb::points::NullCodec, openvdb::points::PointDataGrid>(
      *index, positionWrapper, *xform);
  openvdb::points::appendAttribute<openvdb::Vec3f>(grid->tree(), "Cd");
  const openvdb::points::PointAttributeVector<openvdb::Vec3f> colorWrapper(colors);
  openvdb::points::populateAttribute<openvdb::points::PointDataTree, openvdb::tools::PointIndexTree,
                                     openvdb::points::PointAttributeVector<openvdb::Vec3f>>(grid->tree(), index->tree(),
                                                                                            "Cd", colorWrapper);
  grid->setName("points");
  grid->insertMeta("point_count", openvdb::Int64Metadata(static_cast<int64_t>(cloud.size())));

  // io::File needs a path; write next to the destination, fix the UUID, then commit atomically.
  AtomicFile out(path);
  const fs::path scratch = out.tempPath().string() + ".vdb";
  try {
    openvdb::io::File file(scratch.string());
    file.write(openvdb::GridPtrVec{grid});
    file.close();
    // OpenVDB does not report a short write (a full disk, a file-size limit): read the file back
    // and count its points before it may take the final name.
    {
      openvdb::points::PointDataGrid::Ptr back;
      try {
        openvdb::io::File check(scratch.string());
        check.open(false);
        if (check.hasGrid("points"))
          back = openvdb::gridPtrCast<openvdb::points::PointDataGrid>(check.readGrid("points"));
        check.close();
      } catch (const openvdb::Exception& e) {
        throw Error(path.string() +
                    ": writing the VDB failed: the written file does not read back (disk full or a "
                    "file-size limit?): " +
                    e.what());
      }
      const auto n = back ? openvdb::points::pointCount(back->tree()) : 0;
      if (!back || n != cloud.size())
        throw Error(path.string() + ": writing the VDB failed: it reads back " + std::to_string(n) + " of " +
                    std::to_string(cloud.size()) + " points (disk full or a file-size limit?)");
    }
    std::string bytes = readFile(scratch);
    fs::remove(scratch);
    makeUuidDeterministic(bytes, path.string());
    out.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.commit();
  } catch (const std::exception& e) {
    std::error_code ec;
    fs::remove(scratch, ec);
    if (dynamic_cast<const Error*>(&e)) throw;
    throw Error(path.string() + ": writing the VDB failed: " + e.what());
  }
}

ScenePoints readScenePoints(const fs::path& path) {
  initializeVdb();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw Error(path.string() + ": scene store file does not exist");
  openvdb::GridBase::Ptr base;
  try {
    openvdb::io::File file(path.string());
    // No delayed loading: it would copy the file into $TMPDIR (openvdb_temp_*) first, a copy a
    // failed read leaves behind, and nothing here reads a grid lazily.
    file.open(false);
    if (!file.hasGrid("points")) throw Error(path.string() + ": no grid named 'points' in the file");
    base = file.readGrid("points");
    file.close();
  } catch (const openvdb::Exception& e) {
    throw Error(path.string() + ": not a readable OpenVDB file: " + e.what());
  }
  const auto grid = openvdb::gridPtrCast<openvdb::points::PointDataGrid>(base);
  if (!grid) throw Error(path.string() + ": grid 'points' is not a points grid");
  ScenePoints out;
  out.voxelSize = grid->transform().voxelSize()[0];
  const auto count = openvdb::points::pointCount(grid->tree());
  out.points.positions.reserve(count);
  out.points.colors.reserve(count);
  const openvdb::math::Transform& xform = grid->transform();
  try {
    for (auto leaf = grid->tree().cbeginLeaf(); leaf; ++leaf) {
      const auto& desc = leaf->attributeSet().descriptor();
      if (desc.find("Cd") == openvdb::points::AttributeSet::INVALID_POS)
        throw Error(path.string() + ": points grid has no 'Cd' colour attribute");
      openvdb::points::AttributeHandle<openvdb::Vec3f> position(leaf->constAttributeArray("P"));
      openvdb::points::AttributeHandle<openvdb::Vec3f> color(leaf->constAttributeArray("Cd"));
      for (auto idx = leaf->beginIndexOn(); idx; ++idx) {
        const openvdb::Vec3d world = xform.indexToWorld(idx.getCoord().asVec3d() + openvdb::Vec3d(position.get(*idx)));
        out.points.positions.emplace_back(float(world.x()), float(world.y()), float(world.z()));
        const openvdb::Vec3f c = color.get(*idx) * 255.0f;
        auto byte = [](float v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 255.0f))); };
        out.points.colors.push_back(Rgba8{byte(c.x()), byte(c.y()), byte(c.z()), 255});
      }
    }
  } catch (const openvdb::Exception& e) {
    throw Error(path.string() + ": malformed points grid: " + e.what());
  }
  return out;
}

}  // namespace aff
