// Test-vector searches (paper III-C): for a test point t and a batch of offsets c (the descriptor's
// centroids), the scene point nearest to t + c among the scene points inside the search region, a
// ball around t. The test point is itself a scene point inside that ball, so every query has an
// answer. Backends: Embree point queries (the default, exact), a walk on the scene's Delaunay graph
// (exact, faster on prediction's coherent batches), a brute-force scan (the reference the tests
// compare with) and a nanoflann KD-tree (what a peer would pick; for benchmarks).
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "pipeline/core/types.h"

namespace aff {

enum class SearchBackend { Embree, Delaunay, BruteForce, KdTree };

/// "embree", "delaunay", "brute_force" or "kdtree".
SearchBackend searchBackendFromName(const std::string& name);

/// Takes a batch's answers one at a time, as the search finds them: the searches are chains of
/// dependent loads that leave the processor idle, so the caller's work on one answer is best done
/// while the next is being searched for.
class NearestSink {
 public:
  virtual ~NearestSink() = default;
  /// The answer for offsets[i]: the scene point `index`, at `position`. Called for i = 0, 1, ...
  virtual void take(std::size_t i, std::uint32_t index, const Vec3f& position) = 0;
};

class TestVectorSearch {
 public:
  virtual ~TestVectorSearch() = default;

  /// For i < n, in order: sink.take(i, index, position) with the index of the scene point nearest
  /// to t + offsets[i] (summed in float) among the points p with |p - t|^2 <= radius^2, and its
  /// position (the search has just read it; the caller's own lookup would be another cache miss).
  /// `start` is a scene point inside that region where the searches begin: t's own index, or an
  /// answer of an earlier batch near the first offset. Ties go to the lowest index (Embree, brute
  /// force; the KD-tree keeps nanoflann's choice). Thread-safe.
  virtual void search(const Vec3f& t, std::uint32_t start, float radius, const Vec3f* offsets, std::size_t n,
                      NearestSink& sink) const = 0;

  /// The same answers into arrays: out[i] the index, positions[i] the position.
  void nearest(const Vec3f& t, std::uint32_t start, float radius, const Vec3f* offsets, std::size_t n,
               std::uint32_t* out, Vec3f* positions) const;

  virtual std::size_t size() const = 0;
  virtual const Vec3f& position(std::size_t i) const = 0;
};

/// Passes every call on to another search and counts the queries (for benchmarks and tests: how
/// many centroids abandoned slots saved).
class CountingSearch final : public TestVectorSearch {
 public:
  explicit CountingSearch(const TestVectorSearch& inner) : inner_(inner) {}
  void search(const Vec3f& t, std::uint32_t start, float radius, const Vec3f* offsets, std::size_t n,
              NearestSink& sink) const override {
    queries_ += n;
    inner_.search(t, start, radius, offsets, n, sink);
  }
  std::size_t size() const override { return inner_.size(); }
  const Vec3f& position(std::size_t i) const override { return inner_.position(i); }
  /// Queries passed on so far, over all threads.
  std::size_t queries() const { return queries_.load(); }

 private:
  const TestVectorSearch& inner_;
  mutable std::atomic<std::size_t> queries_{0};
};

/// Builds the backend's index over `points` (copied). Throws aff::Error if the index cannot be built.
std::unique_ptr<TestVectorSearch> makeTestVectorSearch(SearchBackend backend, const std::vector<Vec3f>& points);

}  // namespace aff
