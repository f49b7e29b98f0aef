#include "stages/render/render_pairs_stage.h"

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>

#include "pipeline/core/error.h"
#include "pipeline/core/names.h"
#include "pipeline/io/atomic_file.h"
#include "pipeline/io/descriptor_io.h"
#include "pipeline/io/ply.h"

namespace aff {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const char* kPairStage = "assets.pairs";
const char* kTrainStage = "train.interaction";
const Rgb kProvenance = {0.75f, 0.1f, 0.1f};

}  // namespace

StageInfo RenderPairsStage::registration() {
  return {"render.pairs",
          "Renders each trained pair's Interaction Tensor (paper Figs. 2-3): objects at the training pose, IBS points "
          "by weight, keypoints with provenance vectors; and a montage of all pairs",
          false, 2, [] { return std::make_unique<RenderPairsStage>(); }};
}

void RenderPairsStage::declareOptions(OptionTable& o) {
  settings_.width = 960;
  settings_.height = 720;
  settings_.elevation = 50;
  settings_.rayOffset = 0.001;
  settings_.shadowReach = 1000;
  settings_.aoRadius = 0.05;
  settings_.declare(o);
  o.add("ibs_points", &ibsPoints_, 20000, "At most this many IBS points are drawn (every k-th of them).")
      .atLeast(0)
      .atMost(10000000);
  o.add("montage_columns", &montageColumns_, 8, "Pairs per row of the montage.").atLeast(1).atMost(64);
  o.add("thumbnail_width", &thumbnailWidth_, 320, "Width of each pair's picture in the montage, pixels.")
      .atLeast(32)
      .atMost(2048);
  o.add("pairs", &pairs_, {}, "Pair names or shell globs; empty: every trained pair.");
}

void RenderPairsStage::checkOptions(StageCheck& check) {
  check.requireInputs("render.pairs", {kPairStage, kTrainStage});
}

void RenderPairsStage::process(StageContext& ctx) {
  const StageResult& poses = ctx.inputOfType(kPairStage);
  const StageResult& trained = ctx.inputOfType(kTrainStage);
  const std::string ext = "." + settings_.format;
  for (const auto& item : trained.items) {
    if (!item.ok() || !item.file("descriptor") || !item.file("tensor") || !matchesAny(item.name, pairs_)) continue;
    const ItemRecord* pose = poses.item(item.name);
    if (!pose || !pose->ok() || !pose->file("preview")) {
      ctx.fail(item.name, "stage '" + poses.tag + "' has no posed objects for this pair");
      continue;
    }
    const std::string key = ctx.keyFor(item.name)
                                .text(item.file("descriptor")->hash)
                                .text(item.file("tensor")->hash)
                                .text(pose->file("preview")->hash)
                                .hex();
    const fs::path image = ctx.dir() / (item.name + ext), meta = ctx.dir() / (item.name + ".json");
    if (ctx.reuse(item.name, key)) continue;
    ctx.guard(item.name, [&] {
      const Mesh objects = readPly(ctx.resolve(*pose->file("preview")));
      const Descriptor d = readDescriptor(ctx.resolve(*item.file("descriptor")));
      std::vector<PlyScalar> weight{{"weight", {}}};
      const Mesh ibs = readPly(ctx.resolve(*item.file("tensor")), weight);
      PointMarks ibsMarks;
      ibsMarks.radiusPixels = 1.2f;
      const std::size_t step =
          ibsPoints_ == 0 ? 0 : std::max<std::size_t>(1, (ibs.positions.size() + ibsPoints_ - 1) / ibsPoints_);
      for (std::size_t i = 0; step && i < ibs.positions.size(); i += step) {
        ibsMarks.positions.push_back(ibs.positions[i]);
        ibsMarks.colors.push_back(viridisLike(weight[0].values[i]));
      }
      PointMarks keypoints;
      keypoints.radiusPixels = 3;
      LineMarks provenance;
      provenance.widthPixels = 1.5f;
      Aabb box;
      for (std::uint32_t k = 0; k < d.perOrientation && k < d.keypoints.size(); ++k) {
        const Keypoint& kp = d.keypoints[k];  // orientation 0: unrotated, relative to the reference point
        const Vec3f at = kp.position + d.reference;
        keypoints.positions.push_back(at);
        keypoints.colors.push_back(viridisLike(kp.weight));
        provenance.segments.push_back({at, at + kp.provenance});
        provenance.colors.push_back(kProvenance);
        box.extend(at.cast<double>());
        box.extend((at + kp.provenance).cast<double>());
      }
      const Vec3d margin = box.size() * 0.15 + Vec3d::Constant(0.01);
      box.extend(box.min - margin);
      box.extend(box.max + margin);
      const Camera camera =
          framingCamera(box, settings_.azimuth, settings_.elevation, settings_.fov, settings_.width, settings_.height);
      const Image picture = render({{objects, std::nullopt, false}}, camera, settings_.renderOptions(),
                                   {ibsMarks, keypoints}, {provenance});
      const std::string caption = item.name + " (" + d.category + "): " + std::to_string(ibs.positions.size()) +
                                  " IBS points by weight (purple 0, yellow 1), " +
                                  std::to_string(keypoints.positions.size()) + " keypoints with provenance (red)";
      writeImage(image, withCaption(picture, {{{}, caption}}));
      writeFileAtomic(meta,
                      json({{"pair", item.name}, {"caption", caption}, {"camera", cameraJson(camera)}}).dump(2) + "\n");
      ctx.done(item.name, key, {{"image", image}, {"summary", meta}});
    });
  }
  // The montage of every pair rendered or reused in this run (not a stale image of an earlier one),
  // in name order, keyed by those images' hashes.
  std::vector<std::pair<std::string, fs::path>> present;
  Hasher montageKey = ctx.keyFor("montage");
  for (const auto& record : ctx.items())
    if (record.ok() && record.name != "montage")
      if (const FileRecord* f = record.file("image")) {
        present.push_back({record.name, ctx.resolve(*f)});
        montageKey.text(record.name).text(f->hash);
      }
  if (present.empty()) return;
  const std::string key = montageKey.hex();
  if (ctx.reuse("montage", key)) return;
  ctx.guard("montage", [&] {
    const int columns = std::min<int>(montageColumns_, int(present.size()));
    const int rows = (int(present.size()) + columns - 1) / columns;
    const int tw = thumbnailWidth_, th = tw * settings_.height / settings_.width, label = std::max(14, tw / 14) + 8;
    Image montage(columns * tw, rows * (th + label), {1, 1, 1});
    for (std::size_t i = 0; i < present.size(); ++i) {
      Image full = readImage(present[i].second);
      full.height = std::min(full.height, settings_.height);  // drop the caption strip
      full.pixels.resize(3 * std::size_t(full.width) * std::size_t(full.height));
      const Image thumb = resized(full, tw, th);
      const int x0 = int(i) % columns * tw, y0 = int(i) / columns * (th + label);
      for (int y = 0; y < th; ++y) std::copy(thumb.at(0, y), thumb.at(0, y) + 3 * tw, montage.at(x0, y0 + y));
      drawText(montage, x0 + 4, y0 + th + label - 6, present[i].first, label - 8, {0.1f, 0.1f, 0.1f});
    }
    const fs::path path = ctx.dir() / ("montage" + std::string(".") + settings_.format);
    writeImage(path, montage);
    ctx.done("montage", key, {{"image", path}});
    info("montage of " + std::to_string(present.size()) + " pairs: " + path.filename().string());
  });
}

}  // namespace aff
