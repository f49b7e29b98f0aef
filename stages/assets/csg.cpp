#include "stages/assets/csg.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "pipeline/engine/options.h"

namespace aff {
namespace {

using Kind = CsgNode::Kind;

const std::map<std::string, Kind> kKinds = {{"box", Kind::Box},
                                            {"cylinder", Kind::Cylinder},
                                            {"cone", Kind::Cone},
                                            {"sphere", Kind::Sphere},
                                            {"ellipsoid", Kind::Ellipsoid},
                                            {"torus", Kind::Torus},
                                            {"capsule", Kind::Capsule},
                                            {"union", Kind::Union},
                                            {"difference", Kind::Difference},
                                            {"intersection", Kind::Intersection},
                                            {"shell", Kind::Shell}};

class Parser {
 public:
  Parser(const std::string& context, Diagnostics& diag) : context_(context), diag_(diag) {}

  CsgNode node(const ConfigNode& n, const std::string& path) {
    CsgNode out;
    if (!n.isMap() || n.entries.size() != 1) {
      error(n.loc, path, n.describe() + " is not a CSG node (allowed: a map with one key: " + kindList() + ")");
      return out;
    }
    const ConfigEntry& e = n.entries[0];
    auto kind = kKinds.find(e.key);
    if (kind == kKinds.end()) {
      const std::string near = closestMatch(e.key, kindNames());
      error(e.keyLoc, path,
            "'" + e.key + "' is not a CSG node (allowed: " + kindList() + ")" +
                (near.empty() ? "" : "; did you mean '" + near + "'?"));
      return out;
    }
    out.kind = kind->second;
    const std::string here = path + "." + e.key;
    if (out.kind == Kind::Union || out.kind == Kind::Difference || out.kind == Kind::Intersection) {
      if (!e.node.isSequence() || e.node.items.empty()) {
        error(e.node.loc, here, e.node.describe() + " is not allowed (allowed: a non-empty list of CSG nodes)");
        return out;
      }
      for (std::size_t i = 0; i < e.node.items.size(); ++i)
        out.children.push_back(node(e.node.items[i], here + "[" + std::to_string(i) + "]"));
      return out;
    }
    if (!e.node.isMap()) {
      error(e.node.loc, here, e.node.describe() + " is not allowed (allowed: a map of parameters)");
      return out;
    }
    // A primitive's parameters (or a shell's), read by an option table of its own.
    OptionTable t;
    std::vector<double> size, a, b, center = {0, 0, 0}, rotate = {0, 0, 0};
    ConfigNode of;
    auto vector = [&](const char* key, std::vector<double>* v, const char* help) -> OptionSpec& {
      return t.add(key, v, *v, help).sizeBetween(3, 3);
    };
    auto length = [&](const char* key, double* v, const char* help) -> OptionSpec& {
      return t.add(key, v, 0.0, help).required().greaterThan(0);
    };
    switch (out.kind) {
      case Kind::Box:
        vector("size", &size, "Full edge lengths [x, y, z].").required().greaterThan(0);
        t.add("round", &out.radius, 0.0, "Corner rounding radius.").atLeast(0);
        break;
      case Kind::Cylinder:
        length("radius", &out.radius, "Radius.");
        length("height", &out.height, "Height along local +Z, centred.");
        break;
      case Kind::Cone:
        t.add("radius_bottom", &out.radius, 0.0, "Radius at the bottom.").required().atLeast(0);
        t.add("radius_top", &out.radius2, 0.0, "Radius at the top.").required().atLeast(0);
        length("height", &out.height, "Height along local +Z, centred.");
        break;
      case Kind::Sphere:
        length("radius", &out.radius, "Radius.");
        break;
      case Kind::Ellipsoid:
        vector("radii", &size, "Radii [x, y, z].").required().greaterThan(0);
        break;
      case Kind::Torus:
        length("major", &out.major, "Major radius, in the local XY plane.");
        length("minor", &out.radius2, "Minor radius.");
        break;
      case Kind::Capsule:
        vector("a", &a, "One end point [x, y, z].").required();
        vector("b", &b, "The other end point [x, y, z].").required();
        length("radius", &out.radius, "Radius.");
        break;
      case Kind::Shell:
        length("thickness", &out.thickness, "Wall thickness inside the child's surface.");
        t.add("of", &of, "The solid hollowed out.").required().describedAs("a CSG node");
        break;
      default:
        break;
    }
    if (out.kind != Kind::Shell) {
      vector("center", &center, "Where the primitive's centre is in its parent's frame.");
      vector("rotate", &rotate, "Rotation about X, then Y, then Z, degrees.");
    }
    t.apply(e.node, e.node.loc, context_, diag_, here, "key");
    auto xyz = [](const std::vector<double>& v) { return v.size() == 3 ? Vec3d(v[0], v[1], v[2]) : Vec3d::Zero(); };
    out.size = xyz(size);
    out.a = xyz(a);
    out.b = xyz(b);
    out.center = xyz(center);
    out.rotation = rotationFromDegrees(xyz(rotate));
    if (out.kind == Kind::Box && t.given("round") && out.size.minCoeff() > 0 && out.radius * 2 > out.size.minCoeff())
      error(t.locationOf("round"), here + ".round", "rounding is larger than half the smallest side");
    if (out.kind == Kind::Shell && t.given("of")) out.children.push_back(node(of, here + ".of"));
    return out;
  }

 private:
  void error(const SourceLoc& loc, const std::string& path, const std::string& message) {
    diag_.error(loc, context_ + ": " + path + ": " + message);
  }
  static std::vector<std::string> kindNames() {
    std::vector<std::string> names;
    for (const auto& [name, kind] : kKinds) names.push_back(name);
    return names;
  }
  static std::string kindList() { return joinList(kindNames()); }

  const std::string& context_;
  Diagnostics& diag_;
};

double lengthXY(const Vec3d& p) { return std::hypot(p.x(), p.y()); }

// Exact distance to a capped cone (frustum) along Z, centred, bottom radius r1 at -h/2, top r2 at +h/2.
double cappedCone(const Vec3d& p, double h2, double r1, double r2) {
  const Eigen::Vector2d q(lengthXY(p), p.z());
  const Eigen::Vector2d k1(r2, h2), k2(r2 - r1, 2.0 * h2);
  const Eigen::Vector2d ca(q.x() - std::min(q.x(), q.y() < 0 ? r1 : r2), std::abs(q.y()) - h2);
  const double t = std::clamp((k1 - q).dot(k2) / k2.squaredNorm(), 0.0, 1.0);
  const Eigen::Vector2d cb = q - k1 + k2 * t;
  const double s = (cb.x() < 0 && ca.y() < 0) ? -1.0 : 1.0;
  return s * std::sqrt(std::min(ca.squaredNorm(), cb.squaredNorm()));
}

}  // namespace

double CsgNode::distance(const Vec3d& world) const {
  switch (kind) {
    case Kind::Union: {
      double d = std::numeric_limits<double>::infinity();
      for (const auto& c : children) d = std::min(d, c.distance(world));
      return d;
    }
    case Kind::Intersection: {
      double d = -std::numeric_limits<double>::infinity();
      for (const auto& c : children) d = std::max(d, c.distance(world));
      return d;
    }
    case Kind::Difference: {
      double d = children.front().distance(world);
      for (std::size_t i = 1; i < children.size(); ++i) d = std::max(d, -children[i].distance(world));
      return d;
    }
    case Kind::Shell: {
      const double d = children.front().distance(world);
      return std::max(d, -(d + thickness));
    }
    default:
      break;
  }
  const Vec3d p = rotation.transpose() * (world - center);
  switch (kind) {
    case Kind::Box: {
      const Vec3d q = p.cwiseAbs() - (size / 2 - Vec3d::Constant(radius));
      return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0) - radius;
    }
    case Kind::Cylinder: {
      const Eigen::Vector2d d(lengthXY(p) - radius, std::abs(p.z()) - height / 2);
      return std::min(d.maxCoeff(), 0.0) + d.cwiseMax(0.0).norm();
    }
    case Kind::Cone:
      return cappedCone(p, height / 2, radius, radius2);
    case Kind::Sphere:
      return p.norm() - radius;
    case Kind::Ellipsoid: {
      // A bound that is exact on the surface and near it (Quilez); good for level-set narrow bands.
      const double k0 = p.cwiseQuotient(size).norm();
      const double k1 = p.cwiseQuotient(size.cwiseProduct(size)).norm();
      return k1 > 0 ? k0 * (k0 - 1.0) / k1 : -size.minCoeff();
    }
    case Kind::Torus:
      return std::hypot(lengthXY(p) - major, p.z()) - radius2;
    case Kind::Capsule: {
      const Vec3d ab = b - a;
      const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
      return (p - (a + t * ab)).norm() - radius;
    }
    default:
      return 0;
  }
}

Aabb CsgNode::bounds() const {
  Aabb box;
  switch (kind) {
    case Kind::Union:
      for (const auto& c : children) {
        const Aabb b = c.bounds();
        box.extend(b.min);
        box.extend(b.max);
      }
      return box;
    case Kind::Intersection: {
      box = children.front().bounds();
      for (std::size_t i = 1; i < children.size(); ++i) {
        const Aabb b = children[i].bounds();
        box.min = box.min.cwiseMax(b.min);
        box.max = box.max.cwiseMin(b.max);
      }
      return box;
    }
    case Kind::Difference:
    case Kind::Shell:
      return children.front().bounds();
    default:
      break;
  }
  Vec3d half;
  Vec3d offset = Vec3d::Zero();
  switch (kind) {
    case Kind::Box:
      half = size / 2;
      break;
    case Kind::Cylinder:
      half = Vec3d(radius, radius, height / 2);
      break;
    case Kind::Cone: {
      const double r = std::max(radius, radius2);
      half = Vec3d(r, r, height / 2);
      break;
    }
    case Kind::Sphere:
      half = Vec3d::Constant(radius);
      break;
    case Kind::Ellipsoid:
      half = size;
      break;
    case Kind::Torus:
      half = Vec3d(major + radius2, major + radius2, radius2);
      break;
    case Kind::Capsule:
      offset = (a + b) / 2;
      half = (b - a).cwiseAbs() / 2 + Vec3d::Constant(radius);
      break;
    default:
      half = Vec3d::Zero();
  }
  for (int i = 0; i < 8; ++i) {
    const Vec3d corner(i & 1 ? half.x() : -half.x(), i & 2 ? half.y() : -half.y(), i & 4 ? half.z() : -half.z());
    box.extend(center + rotation * (offset + corner));
  }
  return box;
}

CsgNode parseCsg(const ConfigNode& node, const std::string& context, Diagnostics& diag) {
  return Parser(context, diag).node(node, "shape");
}

}  // namespace aff
