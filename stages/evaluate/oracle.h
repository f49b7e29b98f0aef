// The geometric oracle: a judge of physical plausibility in place of the paper's crowd study. It
// places the query object's closed mesh at a predicted pose among the scene's points and checks, in
// this order, that the object does not penetrate the scene (its signed distance field), that it does
// not reach under the floor, that it lies in free space (not behind a scanned surface: inside a
// sofa's body, through a wall or a table top; the scan's oriented faces tell which side), that what
// the category needs is there (Place and Sit: support under most of the object's base and free space
// above it; Fill: something above the opening, the tap, and not a broad overhang (a seat, a table
// top: the scene at that height all around the opening's axis); Hang: a part of the scene with the
// object's material straight above it, the bar (through a hook, under a crown; a strip of upward
// faces no wider than a rail, not a table's edge), and free space under
// the object (not a wall's top going on down through it); Ride: both feet on something (pegs, the
// ground) and a seat touching it), and, where the training relation is known, that the scene comes as near the object
// where the training scene object did (the near field); it gives the first reason it fails as a short code.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/core/prediction.h"
#include "pipeline/core/types.h"
#include "pipeline/engine/options.h"
#include "pipeline/spatial/collision.h"
#include "pipeline/spatial/nn_index.h"
#include "pipeline/spatial/point_box_index.h"
#include "pipeline/spatial/ray_caster.h"
#include "pipeline/spatial/signed_distance.h"

namespace aff {

/// The oracle's tolerances. The initialisers are evaluate.affordances' defaults.
struct OracleOptions {
  double penetrationDepth = 0.01;     // metres a scene point may lie inside the object (scan noise)
  std::size_t penetrationPoints = 5;  // how many deeper points are still allowed (stray noise)
  double supportGap = 0.03;           // metres below the object's base that count as support
  std::size_t supportPoints = 1;      // scene points under a base point that support it
  double supportRadius = 0.015;       // metres around a base point (horizontally) they are looked for in
  double supportShare = 0.6;          // the share of the base points that must be supported
  double feetShare = 0.1;             // Ride: the share of each foot's base points that must be supported
  double headroom = 0.03;             // Place, Sit: free space needed over the object's top, metres
  std::size_t enclosurePoints = 3;    // scene points in that space that may make the object enclosed
  double enclosureShare = 0.25;       // ... where they lie over this share of its top
  double tapReach = 0.5;              // Fill: how far above the opening the tap may be, metres
  double outletRing = 0.25;           // Fill: how far around the opening's axis a broad overhang is looked for, metres
  int outletSectors = 5;              // Fill: of 8 directions, how many scene points at the outlet's height may fill
  double floorTolerance = 0.02;       // how far under the floor the object may reach (scan noise), metres
  double behindDepth = 0.01;          // a surface sample this far behind the scanned surface is out of free space
  double behindFoot = 0.03;           // ... where a scan vertex lies this near the sample's foot on the surface
  double behindShare = 0.15;          // the share of the samples behind it that puts the object out of free space
  std::size_t freeSpacePoints = 64;   // surface samples of the object tested for free space
  double hangClearance = 0.1;         // Hang: free space needed under the object's lowest point, metres
  double barThickness = 0.05;         // Hang: ... from this far under it (a bar may be there), metres
  double barWidth = 0.14;             // Hang: how wide across what it hangs from may be (a rail, a hook), metres
  double hangSupportShare = 0.04;     // Hang: the share of its base resting on upward faces that props it
  double boardMargin = 0.03;          // Hang: how near a ground truth's top a point is on that board, not a bar, metres
  std::size_t barPoints = 1;          // Hang: scene points on a bar under its material that it hangs from
  double seatGap = 0.03;              // Ride: how near the seat must come to the object, metres
  double sdfVoxel = 0.004;            // resolution of the objects' distance fields, metres
  double contactDistance = 0.02;      // near field: query surface this near the training scene object
  double nearFieldTolerance = 0.02;   // ... must have the test scene within its training distance plus this
  double minNearField = 0.5;          // the share of the near field that must, else no_contact
  std::size_t nearFieldPoints = 64;   // at most this many contact points tested per prediction

  void declare(OptionTable& table);
  void check() const;
};

/// The reasons a prediction fails, as written in the oracle tables.
namespace reason {
inline const char* const kValid = "valid";
inline const char* const kPenetration = "penetration";
inline const char* const kBelowFloor = "below_floor";
inline const char* const kBehindSurface = "behind_surface";
inline const char* const kNoSupport = "no_support";
inline const char* const kEnclosed = "enclosed";
inline const char* const kNoTap = "no_tap";
inline const char* const kNoBar = "no_bar";
inline const char* const kPropped = "propped";
inline const char* const kNoSeat = "no_seat";
inline const char* const kNoContact = "no_contact";
}  // namespace reason

/// A query object as the oracle uses it: its mesh in the object frame and its distance field.
class OracleObject {
 public:
  OracleObject(Mesh mesh, const OracleOptions& options);
  const Mesh& mesh() const { return mesh_; }
  const Aabb& box() const { return object_->box(); }  // in the object frame
  const SignedDistanceField& sdf() const { return object_->sdf(); }
  /// Points of the object's underside (object frame): surface samples within the lowest 2 % of its
  /// height (at least 5 mm), at most 48, spread over it; what it stands on must be under most of them.
  const std::vector<Vec3d>& base() const { return base_; }
  /// Surface samples (object frame, freeSpacePoints of them, seeded) tested for free space.
  const std::vector<Vec3d>& samples() const { return samples_; }
  /// Vertices of the mesh (at most 1024, evenly strided, and its lowest): its lowest point under a pose.
  const std::vector<Vec3d>& hull() const { return hull_; }

 private:
  Mesh mesh_;
  std::vector<Vec3d> base_, samples_, hull_;
  std::unique_ptr<CollisionObject> object_;  // the box and field, built as prediction's collision test builds them
};

/// The training relation of a pair: points of the query's surface (object frame) that lay within
/// contactDistance of the training scene object at the training pose, with their distances there.
struct NearField {
  std::vector<Vec3f> points;
  std::vector<float> distances;
};
/// The distance field of a training scene object that nearFieldOf reads.
std::unique_ptr<SignedDistanceField> contactField(const Mesh& scene, const OracleOptions& options);
/// The near field of `query` (object frame) posed by `pose` against the training scene object whose
/// contactField is `scene`: of `samples` surface samples (seeded), those that came within
/// contactDistance. Deterministic.
NearField nearFieldOf(const Mesh& query, const Mat4d& pose, const SignedDistanceField& scene,
                      const OracleOptions& options, std::size_t samples = 4000);

/// The scanned surface with its free-space side: a scan mesh's vertices and their normals (the
/// area-weighted normals of their faces, which a scan's reconstruction turns toward the sensor),
/// and where that side can be trusted: where the surface is flat around the vertex. A bar, a
/// post or an edge thinner than a few scan voxels has normals all round it, so which side of it a
/// point near it lies on says nothing of free space (a coat-hanger under a rail's bar).
struct OrientedSurface {
  std::vector<Vec3f> points;
  std::vector<Vec3f> normals;  // unit, one per point
  std::vector<bool> flat;      // the normals of its neighbours within two rings of faces agree
  Mesh mesh;                   // the scan itself: rays from a sample tell which side of it they leave by
};
/// The vertices of `mesh` that some face uses, with their normals and flatness (the mean of the
/// unit normals over two rings at least `flatness` long). Deterministic.
OrientedSurface orientedSurfaceOf(const Mesh& mesh, double flatness = 0.9);

/// A broad top that the scene's ground truth names (a table top, a shelf board, a seat), in the
/// aligned frame. Where the scan lost such a top (a shelf board above the sensor, seen only from
/// below and in front), the board's front edge is a ribbon of upward faces as narrow as a rail's.
struct KnownTop {
  Eigen::Vector2d min = Eigen::Vector2d::Zero(), max = Eigen::Vector2d::Zero();  // its x-y extent
  double height = 0;                                                             // z of the top
};

/// What the oracle measured for one prediction.
struct Verdict {
  const char* reason = reason::kValid;  // the first check that fails, or "valid"
  bool valid() const { return std::string(reason) == reason::kValid; }
  std::size_t inside = 0;   // scene points deeper inside the object than penetrationDepth
  double deepest = 0;       // the deepest scene point's depth inside the object, metres (0: none inside)
  std::size_t support = 0;  // base points with scene points under them (Place, Sit, Fill, Ride)
  std::size_t above = 0;    // scene points in the space above (Place, Sit) or over the opening (Fill)
  double covered = 0;       // Place, Sit: the share of its top those points lie over (0: not measured)
  int outletSectors = 0;    // Fill: of 8 directions around the opening's axis, those with scene at the outlet's height
  std::size_t bar = 0;      // Hang: scene points the object rests on from above without touching them
  std::size_t under = 0;    // Hang: scene points in the free space under it
  std::size_t seat = 0;     // Ride: scene points touching the object above its lowest part
  double nearField = -1;    // the share of the near field the scene matches; -1: not checked
  double lowest = 0;        // the object's lowest point above the floor, metres (0 where no floor is known)
  std::size_t behind = 0;   // surface samples behind the scanned surface (free-space check)
};

/// Judges predictions in one scene.
class SceneOracle {
 public:
  /// `points` are the scene's points in the aligned frame (kept by reference). With `floor` (its
  /// height), objects reaching under it fail below_floor and a hung one must clear it; with
  /// `surface`, objects out of free space fail behind_surface.
  SceneOracle(const std::vector<Vec3f>& points, const OracleOptions& options, std::optional<double> floor = {},
              const OrientedSurface* surface = nullptr);
  /// The verdict for `object` (the prediction's query) at `pose` (object frame -> scene), for a
  /// prediction of `category` (Place, Fill, Hang, Sit, Ride; any other is judged on penetration only).
  /// With `nearField`, the pair's training relation is checked too (after penetration).
  Verdict judge(const OracleObject& object, const Mat4d& pose, const std::string& category,
                const NearField* nearField = nullptr) const;
  /// The broad tops the scene's ground truth names: a Hang point within boardMargin of one is on a
  /// board, not a bar, whatever the scan kept of the board's top.
  void setKnownTops(std::vector<KnownTop> tops) { tops_ = std::move(tops); }

 private:
  const std::vector<Vec3f>& points_;
  OracleOptions options_;
  PointBoxIndex index_;
  NearestNeighbourIndex nearest_;
  std::optional<double> floor_;
  Aabb extent_;                                     // the scene's points' bounds
  std::unique_ptr<NearestNeighbourIndex> surface_;  // over the oriented surface's points
  std::vector<Vec3f> normals_;
  std::vector<bool> flat_;
  std::unique_ptr<RayCaster> rays_;  // over the scan mesh
  std::vector<Vec3f> faceNormals_;   // its faces' orientation (the caster's normals face the ray)
  std::vector<Vec3f> upward_;        // the oriented surface's points that face up (the tops things rest on)
  std::unique_ptr<PointBoxIndex> upwardIndex_;
  std::vector<KnownTop> tops_;
  /// Whether `p` lies on one of tops_ or its edge (within boardMargin; down to 5 cm under the top: its front face).
  bool onKnownTop(const Vec3f& p) const;
  /// Whether more of six rays (along the axes, 3 m) from `q` meet the scan's faces from behind than
  /// from the front: behind a one-sided scan of a thin top (a desk seen from above), a stool under
  /// it meets the floor and the walls from the front.
  bool enclosedByBacks(const Vec3f& q) const;
  /// Whether the scan's upward faces around `p` (within twice barWidth horizontally, from 2 cm
  /// under it to 10 cm over it) lie in a strip at most barWidth across, some of them within half barWidth of it: a
  /// rail, a hook's peg or a chair's back rail that a hung thing can hook round, not a table's edge or a shelf board,
  /// which go on under it. True where no surface was given; false on a known top (see setKnownTops).
  bool onBar(const Vec3f& p) const;
};

}  // namespace aff
