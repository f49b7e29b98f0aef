#include "stages/assets/furniture_spec.h"

#include <algorithm>

#include "pipeline/engine/options.h"

namespace aff {
namespace {

// A list of three numbers at `node`, or an error naming `what`.
std::optional<Vec3d> point(const ConfigNode& node, const std::string& what, Diagnostics& diag) {
  if (node.isSequence() && node.items.size() == 3) {
    Vec3d p;
    bool ok = true;
    for (int k = 0; k < 3; ++k) {
      const auto v = node.items[std::size_t(k)].number();
      ok &= bool(v);
      if (v) p[k] = *v;
    }
    if (ok) return p;
  }
  diag.error(node.loc, what + ": " + node.describe() + " is not a point (allowed: [x, y, z], metres)");
  return std::nullopt;
}

// The value of `key` in map `node`, or an error.
const ConfigNode* entry(const ConfigNode& node, const std::string& key, const std::string& what, Diagnostics& diag) {
  const ConfigEntry* e = node.isMap() ? node.find(key) : nullptr;
  if (!e) diag.error(node.loc, what + ": missing key '" + key + "'");
  return e ? &e->node : nullptr;
}

}  // namespace

FurnitureSpec readFurnitureSpec(const ConfigNode& node, const std::string& context, Diagnostics& diag) {
  FurnitureSpec f;
  ConfigNode bars, basin, surfaces;
  OptionTable t;
  t.add("kind", &f.kind, "", "What it is.").required().oneOf(furnitureKinds());
  t.add("model", &f.model, "", "The catalogue's id of the CAD model (archive#id).").required().nonEmpty();
  t.add("mount", &f.mount, "floor", "floor, or wall (hung with its back, +y, against a wall).")
      .oneOf({"floor", "wall"});
  t.add("mount_height", &f.mountHeight, 0.0, "wall: the height of its bottom, metres.").atLeast(0).atMost(2.5);
  t.add("against_wall", &f.againstWall, false, "floor: it stands with its back (+y) to a wall.");
  t.add("band", &f.band, {},
        "[lo, hi]: heights, metres, its afforded surfaces are looked for between (default: "
        "its kind's).")
      .atLeast(0)
      .atMost(3);
  t.add("min_area", &f.minArea, 0.0, "Smallest afforded surface, m^2 (0: its kind's).").atLeast(0).atMost(10);
  t.add("surfaces", &surfaces,
        "Its afforded horizontal surfaces marked by hand, in place of the search: a list of {min: [x, y], max: [x, y], "
        "height: z}, object frame.")
      .describedAs("a list of {min: [x, y], max: [x, y], height: z}");
  t.add("bars", &bars, "Hang: what things hang from, a list of {from, to} axes in the object frame.")
      .describedAs("a list of {from: [x, y, z], to: [x, y, z]}");
  t.add("basin", &basin, "Fill: the basin's box and the tap's outlet, object frame.")
      .describedAs("a map {min: [x, y, z], max: [x, y, z], outlet: [x, y, z]}");
  t.apply(node, node.loc, context, diag, "furniture", "key");
  const std::string where = context + ": furniture";
  if (!f.band.empty() && (f.band.size() != 2 || f.band[0] >= f.band[1]))
    diag.error(t.locationOf("band"), where + ": band: expected [lo, hi] with lo < hi");
  if (t.given("bars")) {
    if (!bars.isSequence() || bars.items.empty())
      diag.error(bars.loc, where + ".bars: " + bars.describe() + " is not a list of bars");
    for (std::size_t i = 0; bars.isSequence() && i < bars.items.size(); ++i) {
      const std::string what = where + ".bars[" + std::to_string(i) + "]";
      const ConfigNode* a = entry(bars.items[i], "from", what, diag);
      const ConfigNode* b = entry(bars.items[i], "to", what, diag);
      const auto p = a ? point(*a, what + ".from", diag) : std::nullopt;
      const auto q = b ? point(*b, what + ".to", diag) : std::nullopt;
      if (p && q) f.bars.emplace_back(*p, *q);
    }
  }
  if (t.given("surfaces")) {
    if (!surfaces.isSequence() || surfaces.items.empty())
      diag.error(surfaces.loc, where + ".surfaces: " + surfaces.describe() + " is not a list of surfaces");
    const SurfaceSearch search = defaultSurfaceSearch(f.kind.empty() ? "rack" : f.kind);
    for (std::size_t i = 0; surfaces.isSequence() && i < surfaces.items.size(); ++i) {
      const std::string what = where + ".surfaces[" + std::to_string(i) + "]";
      const ConfigNode& item = surfaces.items[i];
      const ConfigNode* lo = entry(item, "min", what, diag);
      const ConfigNode* hi = entry(item, "max", what, diag);
      const ConfigNode* height = entry(item, "height", what, diag);
      if (!lo || !hi || !height) continue;
      const auto z = height->number();
      if (!z) diag.error(height->loc, what + ".height: " + height->describe() + " is not a number (metres)");
      ConfigNode lo3 = *lo, hi3 = *hi;  // [x, y] with the height as z
      ConfigNode zNode = *height;
      lo3.items.push_back(zNode);
      hi3.items.push_back(zNode);
      const auto p = point(lo3, what + ".min", diag), q = point(hi3, what + ".max", diag);
      if (!p || !q || !z) continue;
      if (search.category.empty()) {
        diag.error(item.loc, what + ": a " + f.kind + " has no surfaces (allowed: bars, basin)");
        continue;
      }
      AffordedRegion r;
      r.category = search.category;
      r.min = p->cwiseMin(*q);
      r.max = p->cwiseMax(*q);
      f.surfaces.push_back(r);
    }
  }
  if (t.given("basin")) {
    const ConfigNode* lo = entry(basin, "min", where + ".basin", diag);
    const ConfigNode* hi = entry(basin, "max", where + ".basin", diag);
    const ConfigNode* out = entry(basin, "outlet", where + ".basin", diag);
    const auto p = lo ? point(*lo, where + ".basin.min", diag) : std::nullopt;
    const auto q = hi ? point(*hi, where + ".basin.max", diag) : std::nullopt;
    const auto o = out ? point(*out, where + ".basin.outlet", diag) : std::nullopt;
    if (p && q && o) {
      if ((p->array() >= q->array()).any())
        diag.error(basin.loc, where + ".basin: min must be below max on every axis");
      AffordedRegion r;
      r.category = "Fill";
      r.shape = "basin";
      r.min = *p;
      r.max = *q;
      r.outlet = *o;
      f.basin = r;
    }
  }
  if (f.kind == "rack" && !t.given("bars")) diag.error(node.loc, where + ": a rack needs bars");
  if (f.kind == "sink" && !t.given("basin")) diag.error(node.loc, where + ": a sink needs a basin");
  return f;
}

FurnitureModel furnitureOf(const std::string& name, const FurnitureSpec& spec, const Mesh& mesh) {
  FurnitureModel m;
  m.name = name;
  m.model = spec.model;
  m.kind = spec.kind;
  m.mount = spec.mount;
  m.mountHeight = spec.mountHeight;
  m.againstWall = spec.againstWall;
  m.size = boundsOf(mesh).size();
  SurfaceSearch search = defaultSurfaceSearch(spec.kind);
  if (spec.band.size() == 2) search.zLo = spec.band[0], search.zHi = spec.band[1];
  if (spec.minArea > 0) search.minArea = spec.minArea;
  m.regions = spec.surfaces.empty() ? findHorizontalSurfaces(mesh, search) : spec.surfaces;
  for (const auto& [from, to] : spec.bars) {
    AffordedRegion r;
    r.category = "Hang";
    r.shape = "bar";
    r.from = from;
    r.to = to;
    r.min = from.cwiseMin(to);
    r.max = from.cwiseMax(to);
    m.regions.push_back(r);
  }
  if (spec.basin) m.regions.push_back(*spec.basin);
  return m;
}

}  // namespace aff
