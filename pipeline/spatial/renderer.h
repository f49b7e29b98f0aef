// Offline rendering with Embree: meshes in their vertex colours (or one colour each), shaded by a
// key light with shadows plus ambient occlusion so that shape reads in a scan, supersampled, with
// point and line marks drawn over them where they are not hidden. Meshes marked `cutAway` lose the
// faces turned away from the camera: a room seen from outside loses its near walls and its ceiling,
// so its inside shows (the scans' faces point into the room, towards the camera that saw them).
// Every pixel's samples are seeded by the pixel, so an image has the same bytes at any thread count.
#pragma once

#include <array>
#include <limits>
#include <optional>
#include <vector>

#include "pipeline/core/types.h"
#include "pipeline/io/image.h"

namespace aff {

/// A pinhole camera. Pixel coordinates: x right, y down, (0, 0) the top-left corner of the image.
struct Camera {
  Vec3d eye = Vec3d(0, -3, 2);
  Vec3d target = Vec3d::Zero();
  Vec3d up = Vec3d::UnitZ();  // the image's up, projected; must not be parallel to target - eye
  double fovDegrees = 40;     // vertical field of view
  int width = 1024, height = 768;

  /// The unit direction of the ray through (px, py).
  Vec3d rayDirection(double px, double py) const;
  /// Where `p` appears: pixel coordinates and the distance from the eye; nullopt behind the eye.
  std::optional<Vec3d> project(const Vec3d& p) const;
  /// Throws aff::Error naming the field that is invalid.
  void check() const;
};

/// A camera that sees all of `box` from the direction given by `azimuthDegrees` (about +Z, from +X)
/// and `elevationDegrees` (above the horizon; 90 looks straight down, with +Y up in the image).
Camera framingCamera(const Aabb& box, double azimuthDegrees, double elevationDegrees, double fovDegrees, int width,
                     int height);

struct RenderMesh {
  Mesh mesh;
  std::optional<Rgb> color;  // all faces in this colour; otherwise the vertex colours (grey if none)
  bool cutAway = false;      // drop the faces turned away from the camera
};

/// Points drawn as discs of `radiusPixels`.
struct PointMarks {
  std::vector<Vec3f> positions;
  std::vector<Rgb> colors;  // one per point
  float radiusPixels = 2;
};

/// Segments drawn `widthPixels` wide.
struct LineMarks {
  std::vector<std::array<Vec3f, 2>> segments;
  std::vector<Rgb> colors;  // one per segment
  float widthPixels = 1;
};

struct RenderOptions {
  Rgb background = {1, 1, 1};
  /// Towards the key light (normalised when used).
  Vec3d lightDirection = Vec3d(-0.25, -0.35, 1.0);
  /// How much of a surface's colour ambient light gives (scaled by ambient occlusion) and the key
  /// light adds (scaled by the cosine to the light, zero in shadow).
  double ambient = 0.5, diffuse = 0.55;
  /// Shadow rays towards the key light, and how far they look, metres: a room with its ceiling cut
  /// away would otherwise have its walls shade the floor beside them.
  bool shadows = true;
  double shadowReach = std::numeric_limits<double>::infinity();
  /// Ambient occlusion rays per sample (0: none) and how far they look, metres.
  int aoSamples = 4;
  double aoRadius = 0.25;
  /// How far, metres, shadow and occlusion rays start off the surface along its normal: above the
  /// surface's roughness (a scan's noise), or its bumps shadow themselves in speckles.
  double rayOffset = 0.001;
  /// The cut-away judges a face by the summed normal of the faces in its cell of this size, metres,
  /// so that a noisy scanned wall goes as a whole rather than leaving the facets its noise turns
  /// towards the camera (0: each face by its own normal).
  double cutCell = 0.1;
  /// Samples per pixel along each axis (2: 4 rays per pixel).
  int supersampling = 2;
  /// How much nearer than the surface a mark must be to show, relative to its distance (marks on a
  /// surface show through this tolerance).
  double markTolerance = 0.01;

  /// Throws aff::Error naming the option and its value when one is out of range.
  void check() const;
};

/// Renders `meshes` (at least one face among them after the cut, or the image is the background)
/// with the marks over them. Runs in parallel over rows (TBB).
Image render(const std::vector<RenderMesh>& meshes, const Camera& camera, const RenderOptions& options,
             const std::vector<PointMarks>& points = {}, const std::vector<LineMarks>& lines = {});

/// Colour maps for scalar marks: t in [0, 1] from dark blue through green to yellow.
Rgb viridisLike(double t);

}  // namespace aff
