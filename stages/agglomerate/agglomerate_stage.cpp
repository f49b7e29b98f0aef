#include "stages/agglomerate/agglomerate_stage.h"

#include <nlohmann/json.hpp>

#include "pipeline/core/error.h"
#include "pipeline/core/names.h"
#include "pipeline/io/atomic_file.h"
#include "pipeline/io/descriptor_io.h"
#include "pipeline/io/ply.h"
#include "stages/agglomerate/agglomeration.h"

namespace aff {
namespace fs = std::filesystem;

StageInfo AgglomerateStage::registration() {
  return {"agglomerate.descriptors",
          "Agglomerates every trained descriptor on a uniform grid (paper Algorithm 1), for each cell size", false, 3,
          [] { return std::make_unique<AgglomerateStage>(); }};
}

void AgglomerateStage::declareOptions(OptionTable& o) {
  o.add("cell_sizes", &cellSizes_, {0.01},
        "Cell sizes e in metres; one agglomerated descriptor each (paper: 0.005, 0.0075, 0.01).")
      .atLeast(0.0005)
      .atMost(0.1)
      .nonEmpty();
  o.add("key", &key_, "affordance_orientation",
        "Keep, per cell, the closest keypoint of each affordance and orientation (each orientation keeps the "
        "keypoints near its rotation axis, where its contact is; not in the paper) or of each affordance (paper "
        "Algorithm 1, the authors' code: one of the eight turned copies of a keypoint near the axis survives).")
      .oneOf({"affordance", "affordance_orientation"});
  o.add("pairs", &pairs_, {}, "Pair names or shell globs to agglomerate; empty: every trained pair.");
}

void AgglomerateStage::checkOptions(StageCheck& check) {
  if (check.inputTypes() != std::vector<std::string>{"train.interaction"})
    check.inputError("needs exactly one input, a train.interaction stage");
}

void AgglomerateStage::process(StageContext& ctx) {
  const StageResult& trained = ctx.inputs().at(0);
  std::vector<const ItemRecord*> items;
  for (const auto& item : trained.items)
    if (item.ok() && item.file("descriptor") && matchesAny(item.name, pairs_)) items.push_back(&item);
  if (items.empty()) throw Error("no trained descriptor to agglomerate (input '" + trained.tag + "')");
  const AgglomerationKey key =
      key_ == "affordance" ? AgglomerationKey::Affordance : AgglomerationKey::AffordanceOrientation;
  std::vector<Descriptor> descriptors;  // loaded once, for the cell sizes that need redoing
  for (double e : cellSizes_) {
    const std::string name = agglomeratedName(e);
    Hasher h = ctx.keyFor(name);
    h.u64(std::uint64_t(e * 1e9));
    for (const auto* item : items) h.text(item->name).text(item->file("descriptor")->hash);
    const std::string itemKey = h.hex();
    if (ctx.reuse(name, itemKey)) continue;
    ctx.guard(name, [&] {
      if (descriptors.empty())
        for (const auto* item : items) descriptors.push_back(readDescriptor(ctx.resolve(*item->file("descriptor"))));
      const AgglomeratedDescriptor d = makeAgglomeratedDescriptor(descriptors, agglomerate(descriptors, e, key), key);
      const fs::path bin = ctx.dir() / (name + ".bin"), ply = ctx.dir() / (name + ".ply"),
                     json = ctx.dir() / (name + ".json");
      writeAgglomerated(bin, d);
      std::vector<Vec3f> positions;
      PlyScalar count{"keypoints", {}};
      for (const auto& c : d.grid.centroids) {
        positions.push_back(c.position);
        count.values.push_back(float(c.count));
      }
      writePointsPly(ply, positions, {count});
      nlohmann::json perPair = nlohmann::json::object();
      std::vector<std::size_t> keptPerPair(d.pairs.size(), 0);
      for (const auto& k : d.grid.kept) ++keptPerPair[k.pair];
      for (std::size_t p = 0; p < d.pairs.size(); ++p)
        perPair[d.pairs[p].name] = {{"before", descriptors[p].keypoints.size()}, {"kept", keptPerPair[p]}};
      const nlohmann::json summary = {{"cell_size", e},
                                      {"key", d.key},
                                      {"pairs", d.pairs.size()},
                                      {"keypoints_before", d.grid.keypointsBefore},
                                      {"centroids", d.grid.centroids.size()},
                                      {"keypoints_kept", d.grid.kept.size()},
                                      {"per_pair", perPair}};
      writeFileAtomic(json, summary.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
      ctx.done(name, itemKey, {{"agglomerated", bin}, {"centroids", ply}, {"summary", json}});
      char line[200];
      std::snprintf(line, sizeof line, "e = %.4f m: %zu keypoints of %zu pairs -> %zu centroids holding %zu keypoints",
                    e, d.grid.keypointsBefore, d.pairs.size(), d.grid.centroids.size(), d.grid.kept.size());
      info(line);
    });
  }
}

}  // namespace aff
