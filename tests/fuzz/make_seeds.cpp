// Writes the binary seeds of the descriptor and agglomerated-descriptor harnesses with the project's
// own writers (small, valid files: 2 orientations of 3 keypoints, all kept in one centroid), so the
// corpus follows the formats when they change.  make_seeds OUTPUT_FOLDER
#include <cstdio>
#include <filesystem>

#include "pipeline/io/descriptor_io.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_seeds OUTPUT_FOLDER\n");
    return 1;
  }
  const std::filesystem::path out = argv[1];
  std::filesystem::create_directories(out / "descriptor");
  std::filesystem::create_directories(out / "agglomerated");
  aff::Descriptor d;
  d.pair = "Place-mug";
  d.category = "Place";
  d.query = "mug";
  d.queryDiagonal = 0.15;
  d.reference = aff::Vec3f(0.1f, 0.2f, 0.7f);
  d.orientations = 2;
  d.perOrientation = 3;
  for (int o = 0; o < 2; ++o)
    for (int k = 0; k < 3; ++k) {
      const float s = o == 0 ? 1.f : -1.f;
      d.keypoints.push_back({aff::Vec3f(s * 0.01f * float(k + 1), 0.02f, 0.03f * float(k)),
                             aff::Vec3f(0.f, 0.f, -0.01f * float(k + 1)), 0.25f * float(k + 1)});
    }
  aff::writeDescriptor(out / "descriptor" / "seed.desc", d);

  aff::AgglomeratedDescriptor a;
  a.key = "affordance";
  a.pairs.push_back(aff::pairInfoOf(d));
  a.grid.cellSize = 0.01;
  a.grid.keypointsBefore = d.keypoints.size();
  a.grid.origin = aff::Vec3f(-0.03f, 0.02f, 0.f);
  aff::Centroid c;
  c.position = aff::Vec3f::Zero();
  c.first = 0;
  c.count = std::uint32_t(d.keypoints.size());
  for (std::size_t k = 0; k < d.keypoints.size(); ++k) {
    const auto& kp = d.keypoints[k];
    a.grid.kept.push_back({0, std::uint16_t(k / d.perOrientation), kp.position, kp.provenance, kp.weight});
    c.position += kp.position / float(d.keypoints.size());
  }
  a.grid.centroids.push_back(c);
  aff::writeAgglomerated(out / "agglomerated" / "seed.bin", a);
  // Read back: a seed the reader refuses would teach the fuzzer nothing about the accepted format.
  (void)aff::readDescriptor(out / "descriptor" / "seed.desc");
  (void)aff::readAgglomerated(out / "agglomerated" / "seed.bin");
  return 0;
}
