#include "pipeline/spatial/delaunay_walk.h"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>

#include "pipeline/core/error.h"
#include "pipeline/spatial/morton.h"

namespace aff {
namespace {
constexpr float kFar = 1e18f;  // padding coordinates: squared distances overflow to +inf, never nearest
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<std::uint32_t, Kernel>;
using Tds = CGAL::Triangulation_data_structure_3<VertexBase>;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel, Tds>;
}  // namespace

DelaunayWalkIndex::DelaunayWalkIndex(std::vector<Vec3f> points) : points_(std::move(points)) {
  const std::size_t n = points_.size();
  if (n > std::numeric_limits<std::uint32_t>::max() - 1) throw Error("too many points for the Delaunay index");
  if (n == 0) return;
  // Walk order: Morton order of the points (ties by position, then index), so that a walk touches
  // memory that is near in space; duplicates become one vertex named by their lowest index.
  const std::vector<std::uint64_t> code = mortonCodes(points_);
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  auto key = [&](std::uint32_t i) {
    return std::make_tuple(code[i], points_[i].x(), points_[i].y(), points_[i].z(), i);
  };
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key(a) < key(b); });
  std::vector<std::uint32_t> vertexOf(n), original;
  std::vector<Vec3f> vertices;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t p = order[i];
    // Equal positions have equal codes, so duplicates are adjacent in this order, lowest index first.
    if (i > 0 && points_[p] == points_[order[i - 1]]) {
      vertexOf[p] = vertexOf[order[i - 1]];
      continue;
    }
    vertexOf[p] = std::uint32_t(vertices.size());
    vertices.push_back(points_[p]);
    original.push_back(p);
  }
  const std::size_t m = vertices.size();
  vertices_ = m;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  {
    std::vector<std::pair<Kernel::Point_3, std::uint32_t>> input;
    input.reserve(m);
    for (std::size_t v = 0; v < m; ++v)
      input.emplace_back(Kernel::Point_3(vertices[v].x(), vertices[v].y(), vertices[v].z()), std::uint32_t(v));
    const Delaunay dt(input.begin(), input.end());
    edges.reserve(dt.number_of_vertices() * 7);
    for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e)
      edges.emplace_back(e->first->vertex(e->second)->info(), e->first->vertex(e->third)->info());
  }
  edges_ = edges.size();
  std::vector<std::uint32_t> degree(m, 0), start(m + 1, 0);
  for (const auto& [a, b] : edges) ++degree[a], ++degree[b];
  std::vector<std::uint32_t> neighbours(2 * edges.size());
  for (std::size_t v = 0; v < m; ++v) start[v + 1] = start[v] + degree[v];
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (const auto& [a, b] : edges) neighbours[fill[a]++] = b, neighbours[fill[b]++] = a;
  edges.clear();
  edges.shrink_to_fit();
  std::vector<std::uint32_t> block(m);
  std::size_t total = 0;
  for (std::size_t v = 0; v < m; ++v) {
    block[v] = std::uint32_t(total);
    total += 1 + (degree[v] + kLanes - 1) / kLanes;
  }
  if (total > std::numeric_limits<std::uint32_t>::max()) throw Error("too many points for the Delaunay index");
  Quad far;
  for (std::uint32_t l = 0; l < kLanes; ++l) far.x[l] = far.y[l] = far.z[l] = kFar, far.link[l] = 0;
  quads_.assign(total, far);
  for (std::size_t v = 0; v < m; ++v) {
    // Sorted lists: the walk visits neighbours in the same order whatever CGAL's order was.
    std::sort(neighbours.begin() + start[v], neighbours.begin() + start[v + 1]);
    Quad* q = &quads_[block[v]];
    const std::uint32_t count = (degree[v] + kLanes - 1) / kLanes;
    q[0].x[0] = vertices[v].x(), q[0].y[0] = vertices[v].y(), q[0].z[0] = vertices[v].z();
    q[0].link[0] = count;
    q[0].link[1] = original[v];
    for (std::uint32_t k = 0; k < count * kLanes; ++k) q[1 + k / kLanes].link[k % kLanes] = block[v];  // padding
    for (std::uint32_t k = 0; k < degree[v]; ++k) {
      const std::uint32_t u = neighbours[start[v] + k];
      Quad& n = q[1 + k / kLanes];
      n.x[k % kLanes] = vertices[u].x(), n.y[k % kLanes] = vertices[u].y(), n.z[k % kLanes] = vertices[u].z();
      n.link[k % kLanes] = block[u];
    }
  }
  blockOf_.resize(n);
  for (std::size_t i = 0; i < n; ++i) blockOf_[i] = block[vertexOf[i]];
}

namespace {
// Four lanes with the compiler's portable vector extension (SSE on x86-64, NEON on ARM).
using Lanes = float __attribute__((vector_size(16)));
Lanes load(const float* p) {
  Lanes v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
}  // namespace

std::uint32_t DelaunayWalkIndex::nearest(const Vec3f& query, Cursor& at, Vec3f* position) const {
  const Quad* quads = quads_.data();
  std::uint32_t best = at.block;
  const float qx = query.x(), qy = query.y(), qz = query.z();
  const Lanes vx = {qx, qx, qx, qx}, vy = {qy, qy, qy, qy}, vz = {qz, qz, qz, qz};
  // The same expression as squaredDistance() (core/types.h), lane by lane, so the distances equal
  // the references'.
  auto distances = [&](const Quad& q) {
    const Lanes dx = load(q.x) - vx, dy = load(q.y) - vy, dz = load(q.z) - vz;
    return dx * dx + dy * dy + dz * dz;
  };
  auto distance = [&](const Quad& q, std::uint32_t lane) {
    const float dx = q.x[lane] - qx, dy = q.y[lane] - qy, dz = q.z[lane] - qz;
    return dx * dx + dy * dy + dz * dz;
  };
  auto answer = [&](std::uint32_t block) {
    if (position) *position = Vec3f(quads[block].x[0], quads[block].y[0], quads[block].z[0]);
    at.block = block;
    return quads[block].link[1];
  };
  float bestDistance = distance(quads[best], 0);
  for (;;) {
    // Steepest descent: each step measures every neighbour, four at a time, and moves to the nearest
    // one if it is nearer than the current vertex.
    float nearest = 0;
    for (;;) {
      const Quad* q = quads + best + 1;
      const std::uint32_t count = quads[best].link[0];
      Lanes low = {INFINITY, INFINITY, INFINITY, INFINITY};
      for (std::uint32_t k = 0; k < count; ++k) {
        const Lanes d = distances(q[k]);
        low = d < low ? d : low;
      }
      nearest = std::min(std::min(low[0], low[1]), std::min(low[2], low[3]));
      if (!(nearest < bestDistance)) break;
      // The first lane at that distance: the lowest vertex, as the lists are sorted.
      std::uint32_t next = best;
      for (std::uint32_t k = 0; k < count && next == best; ++k) {
        const Lanes d = distances(q[k]);
        for (std::uint32_t l = 0; l < kLanes; ++l)
          if (d[l] == nearest) {
            next = q[k].link[l];
            break;
          }
      }
      best = next;
      bestDistance = nearest;
    }
    // Float rounding can make distances tie or even dip out of order among points that are nearly
    // equally near (a plateau); the walk may then stop at a vertex that is not the float minimum or
    // not the lowest index. Explore the plateau connected to it, and go on from its best vertex.
    // A query so far off (or not a number) that its squared distances overflow ties every vertex at
    // infinity: there is no plateau worth exploring (it would be the whole graph), so the walk ends
    // where it stands. Readers keep descriptors and scenes far from that; this keeps it finite.
    if (!std::isfinite(bestDistance)) return answer(best);
    const float limit = bestDistance + bestDistance * 1e-4f;
    if (nearest > limit) return answer(best);
    std::vector<std::uint32_t> stack = {best}, seen = {best};
    std::uint32_t arg = best;
    float argDistance = bestDistance;
    while (!stack.empty()) {
      const std::uint32_t u = stack.back();
      stack.pop_back();
      for (std::uint32_t k = 0; k < quads[u].link[0]; ++k)
        for (std::uint32_t l = 0; l < kLanes; ++l) {
          const Quad& nb = quads[u + 1 + k];
          const std::uint32_t v = nb.link[l];
          const float d = distance(nb, l);
          if (v == u || d > limit || std::find(seen.begin(), seen.end(), v) != seen.end()) continue;
          seen.push_back(v);
          stack.push_back(v);
          if (d < argDistance || (d == argDistance && quads[v].link[1] < quads[arg].link[1])) arg = v, argDistance = d;
        }
    }
    if (argDistance == bestDistance) return answer(arg);
    best = arg;
    bestDistance = argDistance;
  }
}

double DelaunayWalkIndex::meanDegree() const { return vertices_ ? 2.0 * double(edges_) / double(vertices_) : 0.0; }

}  // namespace aff
