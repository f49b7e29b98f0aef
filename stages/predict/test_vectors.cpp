#include "stages/predict/test_vectors.h"

#include <nanoflann.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "pipeline/core/error.h"
#include "pipeline/spatial/delaunay_walk.h"
#include "pipeline/spatial/nn_index.h"

namespace aff {

SearchBackend searchBackendFromName(const std::string& name) {
  if (name == "embree") return SearchBackend::Embree;
  if (name == "delaunay") return SearchBackend::Delaunay;
  if (name == "brute_force") return SearchBackend::BruteForce;
  if (name == "kdtree") return SearchBackend::KdTree;
  throw Error("unknown test-vector search backend '" + name + "' (expected embree, delaunay, brute_force or kdtree)");
}

void TestVectorSearch::nearest(const Vec3f& t, std::uint32_t start, float radius, const Vec3f* offsets, std::size_t n,
                               std::uint32_t* out, Vec3f* positions) const {
  struct Arrays final : NearestSink {
    std::uint32_t* out;
    Vec3f* positions;
    Arrays(std::uint32_t* o, Vec3f* p) : out(o), positions(p) {}
    void take(std::size_t i, std::uint32_t index, const Vec3f& position) override {
      out[i] = index;
      positions[i] = position;
    }
  } arrays(out, positions);
  search(t, start, radius, offsets, n, arrays);
}

namespace {

// The points strictly as the ball test is written everywhere: |p - t|^2 <= r^2 in float.
// The search radius for a query warm-started from a point known to be a candidate: its distance,
// widened a little so that Embree's culling can never drop that point itself.
float warmBound(const Vec3f& candidate, const Vec3f& q) { return (candidate - q).norm() * (1.f + 1e-5f) + 1e-7f; }

bool inBall(const Vec3f& p, const Vec3f& t, float r2) { return squaredDistance(p, t) <= r2; }

class EmbreeSearch final : public TestVectorSearch {
 public:
  explicit EmbreeSearch(const std::vector<Vec3f>& points) : index_(points) {}

  void search(const Vec3f& t, std::uint32_t start, float radius, const Vec3f* offsets, std::size_t n,
              NearestSink& sink) const override {
    // Consecutive centroids are neighbours on the agglomeration grid, so the previous answer, which
    // is in the ball, bounds this one's distance tightly: the BVH walk stays local.
    std::uint32_t hint = start;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3f q = t + offsets[i];
      const auto hit = index_.nearestInBall(q, t, radius, warmBound(index_.position(hint), q));
      hint = hit.found ? hit.index : hint;
      sink.take(i, hint, index_.position(hint));
    }
  }
  std::size_t size() const override { return index_.size(); }
  const Vec3f& position(std::size_t i) const override { return index_.position(i); }

 private:
  NearestNeighbourIndex index_;
};

// The walk answers the nearest point of the whole scene; when that lies outside the search region
// (queries far from the test point), Embree's ball-constrained query answers instead. Those queries
// lie about at the ball's surface, and their answers some 40 cm away inside it (bench room), so the
// query sphere holds many leaves outside the ball: leaves of 16 points take a fifth less time than 8.
class DelaunaySearch final : public TestVectorSearch {
 public:
  explicit DelaunaySearch(const std::vector<Vec3f>& points) : walk_(points), ball_(points, 16) {}

  void search(const Vec3f& t, std::uint32_t start, float radius, const Vec3f* offsets, std::size_t n,
              NearestSink& sink) const override {
    const float r2 = radius * radius;
    std::uint32_t hint = start;
    Vec3f hintAt = walk_.position(start);
    DelaunayWalkIndex::Cursor cursor = walk_.cursor(start);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3f q = t + offsets[i];
      Vec3f at;
      std::uint32_t found = walk_.nearest(q, cursor, &at);
      if (!inBall(at, t, r2)) {
        const auto hit = ball_.nearestInBall(q, t, radius, warmBound(hintAt, q));
        found = hit.found ? hit.index : hint;
        at = walk_.position(found);
        cursor = walk_.cursor(found);
      }
      hint = found;
      hintAt = at;
      sink.take(i, found, at);
    }
  }
  std::size_t size() const override { return walk_.size(); }
  const Vec3f& position(std::size_t i) const override { return walk_.position(i); }

 private:
  DelaunayWalkIndex walk_;
  NearestNeighbourIndex ball_;
};

class BruteForceSearch final : public TestVectorSearch {
 public:
  explicit BruteForceSearch(const std::vector<Vec3f>& points) : points_(points) {}

  void search(const Vec3f& t, std::uint32_t, float radius, const Vec3f* offsets, std::size_t n,
              NearestSink& sink) const override {
    const float r2 = radius * radius;
    std::vector<std::uint32_t> ball;
    for (std::size_t j = 0; j < points_.size(); ++j)
      if (inBall(points_[j], t, r2)) ball.push_back(std::uint32_t(j));
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3f q = t + offsets[i];
      float best = std::numeric_limits<float>::infinity();
      std::uint32_t arg = 0;
      for (const auto j : ball) {
        const float d = squaredDistance(points_[j], q);
        if (d < best) best = d, arg = j;
      }
      sink.take(i, arg, points_[arg]);
    }
  }
  std::size_t size() const override { return points_.size(); }
  const Vec3f& position(std::size_t i) const override { return points_[i]; }

 private:
  std::vector<Vec3f> points_;
};

// nanoflann's dataset concept over a subset of the scene points.
struct Cloud {
  const std::vector<Vec3f>* points;
  const std::vector<std::uint32_t>* subset;  // null: all points
  std::size_t kdtree_get_point_count() const { return subset ? subset->size() : points->size(); }
  float kdtree_get_pt(std::size_t i, std::size_t d) const { return (*points)[subset ? (*subset)[i] : i][int(d)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};
using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Cloud>, Cloud, 3, std::uint32_t>;

// The authors' scheme with a KD-tree library: gather the search region with a radius search on a
// tree over the whole scene, build a tree over that region, then one 1-NN query per centroid.
class KdTreeSearch final : public TestVectorSearch {
 public:
  explicit KdTreeSearch(const std::vector<Vec3f>& points)
      : points_(points),
        cloud_{&points_, nullptr},
        tree_(3, cloud_, nanoflann::KDTreeSingleIndexAdaptorParams(16)),
        id_(++instances_) {}

  void search(const Vec3f& t, std::uint32_t, float radius, const Vec3f* offsets, std::size_t n,
              NearestSink& sink) const override {
    const Region& region = regionOf(t, radius);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3f q = t + offsets[i];
      std::uint32_t index = 0;
      float d2 = 0;
      region.tree->knnSearch(q.data(), 1, &index, &d2);
      sink.take(i, region.ball[index], points_[region.ball[index]]);
    }
  }
  std::size_t size() const override { return points_.size(); }
  const Vec3f& position(std::size_t i) const override { return points_[i]; }

 private:
  struct Region {
    std::uint64_t owner = 0;
    Vec3f t = Vec3f::Zero();
    float radius = -1;
    std::vector<std::uint32_t> ball;
    Cloud cloud{nullptr, nullptr};
    std::unique_ptr<KdTree> tree;
  };

  // Scoring asks for one test point's centroids in several batches, so each thread keeps the last
  // region it built and builds again only for another test point, radius or index.
  const Region& regionOf(const Vec3f& t, float radius) const {
    thread_local Region region;
    if (region.tree && region.owner == id_ && region.t == t && region.radius == radius) return region;
    std::vector<std::pair<std::uint32_t, float>> found;
    nanoflann::SearchParams params;
    params.sorted = false;
    // nanoflann's radius test is strict; widen it and apply the project's inclusive test.
    const float r2 = radius * radius;
    tree_.radiusSearch(t.data(), std::nextafter(r2, std::numeric_limits<float>::infinity()), found, params);
    region.tree.reset();
    region.ball.clear();
    for (const auto& f : found)
      if (inBall(points_[f.first], t, r2)) region.ball.push_back(f.first);
    std::sort(region.ball.begin(), region.ball.end());
    region.cloud = Cloud{&points_, &region.ball};
    region.tree = std::make_unique<KdTree>(3, region.cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
    region.owner = id_, region.t = t, region.radius = radius;
    return region;
  }

  static inline std::atomic<std::uint64_t> instances_{0};
  std::vector<Vec3f> points_;
  Cloud cloud_;
  KdTree tree_;
  std::uint64_t id_;
};

}  // namespace

std::unique_ptr<TestVectorSearch> makeTestVectorSearch(SearchBackend backend, const std::vector<Vec3f>& points) {
  if (points.size() > std::numeric_limits<std::uint32_t>::max()) throw Error("too many scene points for the search");
  switch (backend) {
    case SearchBackend::Embree:
      return std::make_unique<EmbreeSearch>(points);
    case SearchBackend::Delaunay:
      return std::make_unique<DelaunaySearch>(points);
    case SearchBackend::BruteForce:
      return std::make_unique<BruteForceSearch>(points);
    case SearchBackend::KdTree:
      return std::make_unique<KdTreeSearch>(points);
  }
  throw Error("unknown test-vector search backend");
}

}  // namespace aff
