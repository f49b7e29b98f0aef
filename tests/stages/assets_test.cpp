// The object library: CSG distances and meshes against analytic volumes and areas, parse errors with
// locations, and every object YAML of configs/objects built at its real size, closed, with volume.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>

#include "pipeline/core/mesh_measures.h"
#include "pipeline/engine/config.h"
#include "pipeline/engine/log.h"
#include "pipeline/engine/runner.h"
#include "pipeline/io/atomic_file.h"
#include "pipeline/io/obj.h"
#include "pipeline/io/ply.h"
#include "stages/assets/csg.h"
#include "stages/assets/object_library.h"
#include "stages/builtin.h"
#include "tests/csg_util.h"
#include "tests/test_util.h"

namespace aff {
namespace {

CsgNode csg(const std::string& yaml) { return test::csgFromYaml(yaml, "s.yaml", "object 't'"); }

std::string csgError(const std::string& yaml) {
  try {
    csg(yaml);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Csg, PrimitiveDistancesAreExact) {
  const CsgNode box = csg("{box: {size: [2, 4, 6], center: [1, 0, 0]}}");
  EXPECT_DOUBLE_EQ(box.distance(Vec3d(1, 0, 0)), -1.0);
  EXPECT_DOUBLE_EQ(box.distance(Vec3d(4, 0, 0)), 2.0);
  EXPECT_DOUBLE_EQ(box.distance(Vec3d(3, 3, 0)), std::sqrt(2.0));
  const CsgNode cyl = csg("{cylinder: {radius: 1, height: 2, rotate: [90, 0, 0]}}");  // axis along -y
  EXPECT_NEAR(cyl.distance(Vec3d(0, 3, 0)), 2.0, 1e-12);
  EXPECT_NEAR(cyl.distance(Vec3d(3, 0, 0)), 2.0, 1e-12);
  const CsgNode torus = csg("{torus: {major: 2, minor: 0.5}}");
  EXPECT_NEAR(torus.distance(Vec3d(2, 0, 0)), -0.5, 1e-12);
  EXPECT_NEAR(torus.distance(Vec3d(0, 0, 0)), 1.5, 1e-12);
  const CsgNode capsule = csg("{capsule: {a: [0, 0, 0], b: [0, 0, 1], radius: 0.25}}");
  EXPECT_NEAR(capsule.distance(Vec3d(1, 0, 0.5)), 0.75, 1e-12);
  EXPECT_NEAR(capsule.distance(Vec3d(0, 0, 2)), 0.75, 1e-12);
  const CsgNode cone = csg("{cone: {radius_bottom: 1, radius_top: 0, height: 2}}");
  EXPECT_NEAR(cone.distance(Vec3d(0, 0, -2)), 1.0, 1e-12);
  EXPECT_LT(cone.distance(Vec3d(0, 0, 0)), 0.0);
  // The slanted side of a cone, from both ends: the nearest point of the side line is inside the segment.
  EXPECT_NEAR(cone.distance(Vec3d(1, 0, 1)), std::sqrt(0.8), 1e-12);
  const CsgNode inverted = csg("{cone: {radius_bottom: 0, radius_top: 1, height: 2}}");
  EXPECT_NEAR(inverted.distance(Vec3d(0, 1, -1)), std::sqrt(0.8), 1e-12);
  const CsgNode ellipsoid = csg("{ellipsoid: {radii: [0.3, 0.2, 0.1]}}");
  EXPECT_NEAR(ellipsoid.distance(Vec3d(0.3, 0, 0)), 0.0, 1e-12);
  EXPECT_NEAR(ellipsoid.distance(Vec3d(0, 0, 0.1)), 0.0, 1e-12);
  const CsgNode rounded = csg("{box: {size: [1, 1, 1], round: 0.1}}");
  EXPECT_NEAR(rounded.distance(Vec3d(1, 1, 0)), std::sqrt(2 * 0.6 * 0.6) - 0.1, 1e-12);
  const CsgNode both = csg("{intersection: [{sphere: {radius: 1}}, {box: {size: [4, 4, 1]}}]}");
  EXPECT_NEAR(both.distance(Vec3d(0, 0, 0.9)), 0.4, 1e-12);
  const Aabb turned = csg("{box: {size: [0.1, 0.02, 0.04], rotate: [0, 0, 90]}}").bounds();
  EXPECT_NEAR(turned.max.x(), 0.01, 1e-12);
  EXPECT_NEAR(turned.max.y(), 0.05, 1e-12);
  EXPECT_NEAR(turned.max.z(), 0.02, 1e-12);
  const CsgNode ring = csg("{difference: [{sphere: {radius: 2}}, {sphere: {radius: 1}}]}");
  EXPECT_NEAR(ring.distance(Vec3d(0, 0, 0)), 1.0, 1e-12);
  EXPECT_NEAR(ring.distance(Vec3d(1.5, 0, 0)), -0.5, 1e-12);
}

TEST(Csg, MeshesHaveTheAnalyticVolumeAndAreClosed) {
  struct Case {
    const char* yaml;
    double volume, area;
  };
  const double pi = M_PI;
  const Case cases[] = {
      {"{sphere: {radius: 0.05}}", 4.0 / 3.0 * pi * std::pow(0.05, 3), 4 * pi * 0.05 * 0.05},
      {"{box: {size: [0.1, 0.06, 0.04]}}", 0.1 * 0.06 * 0.04, 2 * (0.1 * 0.06 + 0.1 * 0.04 + 0.06 * 0.04)},
      {"{cylinder: {radius: 0.03, height: 0.1}}", pi * 0.03 * 0.03 * 0.1, 2 * pi * 0.03 * (0.03 + 0.1)},
      {"{torus: {major: 0.05, minor: 0.01}}", 2 * pi * pi * 0.05 * 0.01 * 0.01, 4 * pi * pi * 0.05 * 0.01},
      {"{capsule: {a: [0, 0, 0], b: [0.03, 0.04, 0], radius: 0.01}}", pi * 1e-4 * 0.05 + 4.0 / 3.0 * pi * 1e-6,
       2 * pi * 0.01 * 0.05 + 4 * pi * 1e-4},
      {"{ellipsoid: {radii: [0.05, 0.03, 0.02]}}", 4.0 / 3.0 * pi * 0.05 * 0.03 * 0.02, 0.0},
      {"{shell: {thickness: 0.005, of: {sphere: {radius: 0.05}}}}",
       4.0 / 3.0 * pi * (std::pow(0.05, 3) - std::pow(0.045, 3)), 4 * pi * (0.05 * 0.05 + 0.045 * 0.045)},
  };
  for (const auto& c : cases) {
    const Mesh mesh = meshCsg(csg(c.yaml), 0.001);
    const MeshMeasures m = measure(mesh);
    EXPECT_TRUE(m.closed()) << c.yaml;
    EXPECT_NEAR(m.volume / c.volume, 1.0, 0.02) << c.yaml;
    if (c.area > 0) {
      EXPECT_NEAR(m.area / c.area, 1.0, 0.05) << c.yaml;  // a faceted surface is a little larger
    }
  }
}

TEST(Csg, ParseErrorsNameThePathAndLocation) {
  EXPECT_EQ(csgError("{sphere: {radius: -1}}"),
            "s.yaml:1:19: error: object 't': shape.sphere.radius: -1 is out of range (allowed: a number > 0)");
  EXPECT_EQ(
      csgError("{cilinder: {radius: 1, height: 1}}"),
      "s.yaml:1:2: error: object 't': shape: 'cilinder' is not a CSG node (allowed: box, capsule, cone, cylinder, "
      "difference, ellipsoid, intersection, shell, sphere, torus, union); did you mean 'cylinder'?");
  EXPECT_EQ(
      csgError("{box: {size: [1, 1]}}"),
      "s.yaml:1:14: error: object 't': shape.box.size: [1, 1] has 2 values (allowed: a list of 3 numbers, each > 0)");
  EXPECT_EQ(csgError("{union: [{sphere: {radius: 1, centre: [0, 0, 0]}}]}"),
            "s.yaml:1:31: error: object 't': shape.union[0].sphere.centre: unknown key 'centre' (allowed: radius, "
            "center, rotate); did you mean 'center'?");
  EXPECT_EQ(
      csgError("{box: {size: [-0.1, 0.1, 0.1]}}"),
      "s.yaml:1:14: error: object 't': shape.box.size: -0.1 is out of range (allowed: a list of 3 numbers, each > 0)");
  EXPECT_EQ(csgError("{cylinder: {radius: 1}}"),
            "s.yaml:1:12: error: object 't': shape.cylinder.height: required key is missing (allowed: a number > 0)");
}

TEST(Csg, SizesInTheWrongUnitsAreAClearError) {
  try {
    meshCsg(csg("{box: {size: [1200, 800, 740]}}"), 0.001);  // millimetres by mistake
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("too many voxels of 0.001000 m (check the units: metres)"), std::string::npos)
        << e.what();
  }
}

TEST(Csg, EmptySolidIsAnError) {
  EXPECT_THROW(meshCsg(csg("{difference: [{sphere: {radius: 1}}, {sphere: {radius: 2}}]}"), 0.05), Error);
}

// Every object of the shipped library: loads, builds, has its real size, encloses volume, is closed.
TEST(ObjectLibrary, EveryObjectBuildsAtItsRealSize) {
  const auto files = listObjectFiles(AFF_SOURCE_DIR "/configs/objects");
  ASSERT_GE(files.size(), 73u);
  for (const auto& f : files) {
    const ObjectSpec spec = loadObjectSpec(f);
    const Mesh mesh = buildProcedural(spec);
    const Aabb box = boundsOf(mesh);
    const Vec3d size = box.size();
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(size[k] / spec.dimensions[k], 1.0, 0.05) << spec.name << " axis " << k;
    EXPECT_NEAR(box.min.z(), 0.0, 1e-6) << spec.name;  // object frame: bottom at z = 0
    EXPECT_NEAR(box.min.x() + box.max.x(), 0.0, 1e-6) << spec.name;
    EXPECT_NEAR(box.min.y() + box.max.y(), 0.0, 1e-6) << spec.name;
    const MeshMeasures m = measure(mesh);
    EXPECT_GT(m.volume, 0.0) << spec.name;
    EXPECT_TRUE(m.closed()) << spec.name << ": " << m.boundaryEdges << " boundary edges";
    EXPECT_FALSE(spec.licence.empty()) << spec.name;
  }
}

TEST(ObjectLibrary, SpecErrorsNameTheFileAndKey) {
  test::TempDir dir;
  test::writeText(
      dir / "cup.yaml",
      "name: mug\nroles: [query, table]\ndimensions: [0.1, 0.1]\nlicence: CC0-1.0\nprocedural: {shape: {sphere: "
      "{radius: 0.05}}, colour: [1, 2, 3]}\n");
  try {
    loadObjectSpec(dir / "cup.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    const std::string f = (dir / "cup.yaml").string();
    EXPECT_EQ(
        std::string(e.what()),
        f + ":2:8: error: object 'cup': roles: 'table' is not allowed (allowed: a non-empty list of: query, scene, furniture)\n" +
            f +
            ":3:13: error: object 'cup': dimensions: [0.1, 0.1] has 2 values (allowed: a list of 3 numbers, each > "
            "0)\n" +
            f + ":1:7: error: object 'cup': name: 'mug' does not match the file name (allowed: 'cup')\n" + f +
            ":5:47: error: object 'cup': procedural.colour: unknown key 'colour' (allowed: voxel, color, shape); did "
            "you "
            "mean 'color'?");
  }
}

}  // namespace
}  // namespace aff

namespace aff {
namespace {

// A wedge in Y-up model units (cm): 20 wide (x), 10 tall (y), 40 deep (z), with a quad face.
const char* kWedgeObj =
    "# test model\nmtllib none.mtl\nv 0 0 0\nv 20 0 0\nv 20 0 40\nv 0 0 40\nv 0 10 0\nv 20 10 0\n"
    "f 1 2 3 4\nf 1 5 6 2\nf 4 3 6 5\nf 1 4 5\nf 2 6 3\n";

TEST(RealModels, ObjIsTurnedZUpAndScaledToItsCatalogueSize) {
  test::TempDir dir;
  test::writeText(dir / "wedge.obj", kWedgeObj);
  const Mesh raw = readObj(dir / "wedge.obj");
  EXPECT_EQ(raw.positions.size(), 6u);
  EXPECT_EQ(raw.faces.size(), 8u);  // the quads become two triangles each
  ObjectSpec spec;
  spec.name = "wedge";
  spec.dimensions = Vec3d(1, 1, 1);
  spec.real = RealModel{};
  spec.real->path = (dir / "wedge.obj").string();
  spec.real->size = Vec3d(0.2, 0.4, 0.1);  // width, depth, height in metres
  const Mesh mesh = buildReal(spec, dir.path());
  const Aabb box = boundsOf(mesh);
  EXPECT_NEAR(box.size().x(), 0.2, 1e-6);
  EXPECT_NEAR(box.size().y(), 0.4, 1e-6);  // the model's depth (z) is our y
  EXPECT_NEAR(box.size().z(), 0.1, 1e-6);  // the model's height (y) is our z
  EXPECT_NEAR(box.min.z(), 0.0, 1e-7);
  EXPECT_NEAR(box.min.y() + box.max.y(), 0.0, 1e-6);
  // The tall edge of the wedge is at the model's back (z = 0), which faces -Z there and +Y here.
  for (const auto& p : mesh.positions)
    if (p.z() > 0.05) {
      EXPECT_NEAR(p.y(), 0.2, 1e-6);
    }
}

TEST(RealModels, MaterialsSelectOneObjectOfASetAndItsVerticesOnly) {
  test::TempDir dir;
  // Two unit squares drawn with different materials, a relative index among them, and a shared vertex list.
  test::writeText(dir / "set.obj",
                  "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 5 5 5\nv 6 5 5\nv 6 6 5\nv 5 6 5\n"
                  "usemtl plate\nf 1 2 3 4\nusemtl lid\nf 5 6 7\nf -4 -2 -1\n");
  const Mesh all = readObj(dir / "set.obj");
  EXPECT_EQ(all.positions.size(), 8u);
  EXPECT_EQ(all.faces.size(), 4u);
  const Mesh lid = readObj(dir / "set.obj", {"lid"});
  ASSERT_EQ(lid.faces.size(), 2u);
  ASSERT_EQ(lid.positions.size(), 4u);  // only the lid's vertices
  const Aabb box = boundsOf(lid);
  EXPECT_EQ(box.min, Vec3d(5, 5, 5));
  EXPECT_EQ(box.max, Vec3d(6, 6, 5));
  EXPECT_EQ(readObj(dir / "set.obj", {"plate", "lid"}).faces.size(), 4u);
  try {
    readObj(dir / "set.obj", {"cup"});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "set.obj").string() + ": no faces with material cup (the file's materials: lid, plate)");
  }
  test::writeText(dir / "lib/lid.yaml",
                  "name: lid\nroles: [query]\ndimensions: [1, 1, 0.01]\nlicence: CC0-1.0\n"
                  "procedural: {shape: {box: {size: [1, 1, 0.01], center: [0, 0, 0.005]}}}\n"
                  "real: {package: none, path: x.obj, licence: CC0-1.0, materials: [lid, {a: 1}]}\n");
  try {
    loadObjectSpec(dir / "lib/lid.yaml");
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "lid.yaml:6:65: error: object 'lid': real.materials: item 1: {a: 1} is a map, not a string "
                  "(allowed: a list of strings)"),
              std::string::npos)
        << e.what();
  }
}

TEST(RealModels, MissingOrBrokenModelsAreClearErrors) {
  test::TempDir dir;
  ObjectSpec spec;
  spec.file = "o.yaml";
  spec.name = "cup";
  spec.dimensions = Vec3d(0.1, 0.1, 0.1);
  spec.real = RealModel{};
  spec.real->package = "sweethome3d-furniture";
  spec.real->archive = "/usr/share/sweethome3d/furniture/Scopia.sh3f";
  spec.real->path = "scopia/cup/cup.obj";
  try {
    buildReal(spec, dir.path());
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "Scopia/scopia/cup/cup.obj").string() +
                                         ": real model of 'cup' is not installed (from package sweethome3d-furniture; "
                                         "run scripts/fetch-models.sh)");
  }
  test::writeText(dir / "bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n");
  EXPECT_THROW(readObj(dir / "bad.obj"), Error);
  test::writeText(dir / "empty.obj", "# nothing\n");
  EXPECT_THROW(readObj(dir / "empty.obj"), Error);
}

TEST(RealModels, AutoFallsBackToProceduralAndSaysSo) {
  test::TempDir dir;
  test::writeText(dir / "lib/ball.yaml",
                  "name: ball\nroles: [query]\ndimensions: [0.1, 0.1, 0.1]\nlicence: CC0-1.0\n"
                  "procedural: {shape: {sphere: {radius: 0.05}}}\n"
                  "real: {package: none, path: /nonexistent/ball.obj, size: [0.1, 0.1, 0.1], licence: CC0-1.0}\n");
  StageRegistry registry;
  registerBuiltinStages(registry);
  auto run = [&](const std::string& source) {
    const std::string config = "version: 1\nrun: {output: '" + (dir / "out").string() +
                               "'}\nstages:\n  - tag: objects\n    type: assets.objects\n    options: {library: '" +
                               (dir / "lib").string() + "', source: " + source + "}\n";
    Plan plan = makePlan(parseConfig(config, "t.yaml"), registry);
    return runPlan(plan, RunOptions{});
  };
  log::Capture capture;
  EXPECT_EQ(run("auto"), kExitOk);
  EXPECT_NE(capture.text().find("ball: real model /nonexistent/ball.obj is not installed; using the procedural model"),
            std::string::npos);
  EXPECT_EQ(run("real"), kExitItemsFailed);
  EXPECT_NE(capture.text().find("/nonexistent/ball.obj: real model of 'ball' is not installed"), std::string::npos);
}

// A unit cube whose faces all wind inwards, stretched to 10 cm by its catalogue size.
void writeInsideOutCube(const test::TempDir& dir) {
  // A unit cube whose faces all wind inwards: closed, but with negative signed volume.
  std::string obj;
  for (int i = 0; i < 8; ++i)
    obj +=
        "v " + std::to_string(i & 1) + " " + std::to_string((i >> 1) & 1) + " " + std::to_string((i >> 2) & 1) + "\n";
  obj +=
      "f 1 2 3\nf 2 4 3\nf 5 7 6\nf 6 7 8\nf 1 5 2\nf 2 5 6\nf 3 4 7\nf 4 8 7\nf 1 3 5\nf 3 7 5\n"
      "f 2 6 4\nf 4 6 8\n";
  test::writeText(dir / "models/box.obj", obj);
  test::writeText(dir / "lib/box.yaml",
                  "name: box\nroles: [query]\ndimensions: [0.1, 0.1, 0.1]\nlicence: CC0-1.0\n"
                  "procedural: {shape: {box: {size: [0.1, 0.1, 0.1], center: [0, 0, 0.05]}}}\n"
                  "real: {package: none, path: '" +
                      (dir / "models/box.obj").string() +
                      "', up: z, size: [0.1, 0.1, 0.1], licence: CC-BY-3.0, creator: someone}\n");
}

int runObjects(const test::TempDir& dir, const std::string& options) {
  StageRegistry registry;
  registerBuiltinStages(registry);
  const std::string config = "version: 1\nrun: {output: '" + (dir / "out").string() +
                             "'}\nstages:\n  - tag: objects\n    type: assets.objects\n    options: {library: '" +
                             (dir / "lib").string() + "'" + options + "}\n";
  Plan plan = makePlan(parseConfig(config, "t.yaml"), registry);
  return runPlan(plan, RunOptions{});
}

TEST(RealModels, AnInsideOutModelIsRemeshedClosedAndOutward) {
  test::TempDir dir;
  writeInsideOutCube(dir);
  log::Capture capture;
  ASSERT_EQ(runObjects(dir, ""), kExitOk);
  EXPECT_NE(capture.text().find("box: real, repaired (0 open, 0 non-manifold edges, -1 l) at 0.69 mm, 0.100 x 0.100 x "
                                "0.100 m, 1.00 l, closed"),
            std::string::npos)
      << capture.text();
  const auto summary = nlohmann::json::parse(readFile(dir / "out/objects/box.json"));
  EXPECT_EQ(summary["source"], "real");
  EXPECT_EQ(summary["licence"], "CC-BY-3.0");
  EXPECT_TRUE(summary["closed"].get<bool>());
  // Stretched back to 10 cm: the shell's rounded edges take a little off the full litre.
  EXPECT_NEAR(summary["volume"].get<double>(), 0.001, 0.00005);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(summary["size"][k].get<double>(), 0.1, 1e-6);
  EXPECT_NE(
      readFile(dir / "out/objects/ATTRIBUTION.md")
          .find("| box | query | real (none), remeshed watertight at 0.69 mm | 0.100 x 0.100 x 0.100 | CC-BY-3.0 | "
                "someone |"),
      std::string::npos)
      << readFile(dir / "out/objects/ATTRIBUTION.md");
  const Mesh mesh = readPly(dir / "out/objects/box.ply");
  const MeshMeasures m = measure(mesh);
  EXPECT_TRUE(m.closed());
  EXPECT_GT(m.volume, 0.00095);
}

TEST(RealModels, AModelThatEnclosesNoVolumeGivesWayToTheProceduralOneWithoutRepair) {
  test::TempDir dir;
  writeInsideOutCube(dir);
  log::Capture capture;
  ASSERT_EQ(runObjects(dir, ", repair: false"), kExitOk);
  EXPECT_NE(capture.text().find("box: real model " + (dir / "models/box.obj").string() +
                                " encloses no volume (-1 l); using the procedural model"),
            std::string::npos)
      << capture.text();
  const auto summary = nlohmann::json::parse(readFile(dir / "out/objects/box.json"));
  EXPECT_EQ(summary["source"], "procedural");
  EXPECT_EQ(summary["licence"], "CC0-1.0");
  EXPECT_GT(summary["volume"].get<double>(), 0.0009);
}

}  // namespace
}  // namespace aff

namespace aff {
namespace {

// The real models listed in configs/objects, where scripts/fetch-models.sh has installed them.
TEST(RealModels, EveryInstalledModelBuildsAtItsCatalogueSize) {
  const std::filesystem::path cache = AFF_SOURCE_DIR "/.cache/models";
  int built = 0, listed = 0;
  for (const auto& f : listObjectFiles(AFF_SOURCE_DIR "/configs/objects")) {
    const ObjectSpec spec = loadObjectSpec(f);
    if (!spec.real) continue;
    ++listed;
    if (!std::filesystem::exists(realModelFile(*spec.real, cache))) continue;
    const Mesh mesh = buildReal(spec, cache);
    const Vec3d size = boundsOf(mesh).size();
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(size[k] / realSize(spec)[k], 1.0, 1e-4) << spec.name;
    // Stretched to the catalogue size, and that size is close to the object's real dimensions.
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(realSize(spec)[k] / spec.dimensions[k], 1.0, 0.25) << spec.name;
    EXPECT_FALSE(spec.real->licence.empty()) << spec.name;
    // Closed with positive volume, as shipped or once repaired as assets.objects repairs it.
    const MeshMeasures raw = measure(mesh);
    const Mesh closed = raw.closed() && raw.volume > 0 ? mesh : repairReal(mesh, repairVoxel(size, 250));
    const MeshMeasures m = measure(closed);
    EXPECT_TRUE(m.closed()) << spec.name << ": " << m.boundaryEdges << " open edges";
    EXPECT_GT(m.volume, 0.0) << spec.name;
    const Vec3d repairedSize = boundsOf(closed).size();
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(repairedSize[k] / size[k], 1.0, 1e-4) << spec.name;
    ++built;
  }
  EXPECT_GE(listed, 26);
  if (built == 0) GTEST_SKIP() << listed << " real models listed, none installed (run scripts/fetch-models.sh)";
}

}  // namespace
}  // namespace aff
