#include "hump/robot/sphere_cover.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace hump {

namespace {

using Vec3 = Eigen::Vector3d;
using Triangle = std::array<Vec3, 3>;

constexpr double kInf = std::numeric_limits<double>::infinity();
// Most pieces the splitting of large triangles may make (memory and time bound).
constexpr std::size_t kMaxPieces = 400000;

double triangle_area(const Triangle& t) { return 0.5 * (t[1] - t[0]).cross(t[2] - t[0]).norm(); }

// Splits every triangle whose longest edge exceeds max_edge at that edge's midpoint, until
// none does (or the piece budget is spent). The pieces make up exactly the same surface.
std::vector<Triangle> split_triangles(std::vector<Triangle> todo, double max_edge) {
  std::vector<Triangle> done;
  done.reserve(todo.size());
  while (!todo.empty()) {
    Triangle t = todo.back();
    todo.pop_back();
    int longest = 0;
    double len = -1.0;
    for (int e = 0; e < 3; ++e) {
      const double l = (t[(e + 1) % 3] - t[e]).norm();
      if (l > len) len = l, longest = e;
    }
    if (len <= max_edge || done.size() + todo.size() >= kMaxPieces) {
      done.push_back(t);
      continue;
    }
    const Vec3& a = t[longest];
    const Vec3& b = t[(longest + 1) % 3];
    const Vec3& c = t[(longest + 2) % 3];
    const Vec3 m = 0.5 * (a + b);
    todo.push_back({a, m, c});
    todo.push_back({m, b, c});
  }
  return done;
}

// A small ball around points: the better of the bounding box's centre and a Bădoiu–Clarkson
// iteration from it; the radius is the exact largest distance from the chosen centre.
CoverSphere enclose(const std::vector<Vec3>& points) {
  Vec3 lo = Vec3::Constant(kInf), hi = Vec3::Constant(-kInf);
  for (const Vec3& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  auto farthest = [&](const Vec3& c, double& r) {
    std::size_t best = 0;
    r = -1.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double d = (points[i] - c).squaredNorm();
      if (d > r) r = d, best = i;
    }
    r = std::sqrt(r);
    return best;
  };
  CoverSphere out{0.5 * (lo + hi), 0.0};
  farthest(out.center, out.radius);
  Vec3 c = out.center;
  for (int i = 1; i <= 300; ++i) {
    double r = 0.0;
    const std::size_t f = farthest(c, r);
    if (r < out.radius) out = {c, r};
    c += (points[f] - c) / static_cast<double>(i + 1);
  }
  double r = 0.0;
  farthest(c, r);
  if (r < out.radius) out = {c, r};
  return out;
}

// Drops spheres that lie inside another one of the cover.
std::vector<CoverSphere> drop_nested(std::vector<CoverSphere> spheres) {
  std::sort(spheres.begin(), spheres.end(),
            [](const CoverSphere& a, const CoverSphere& b) { return a.radius > b.radius; });
  std::vector<CoverSphere> out;
  for (const CoverSphere& s : spheres) {
    bool inside = false;
    for (const CoverSphere& o : out)
      if ((s.center - o.center).norm() + s.radius <= o.radius) inside = true;
    if (!inside) out.push_back(s);
  }
  return out;
}

}  // namespace

std::vector<CoverSphere> cover_triangles(const std::vector<Vec3>& vertices,
                                         const std::vector<Eigen::Vector3i>& triangles,
                                         int budget) {
  if (budget < 1) throw std::invalid_argument("cover_triangles: budget must be at least 1");
  if (triangles.empty()) return {};
  std::vector<Triangle> tris;
  tris.reserve(triangles.size());
  Vec3 lo = Vec3::Constant(kInf), hi = Vec3::Constant(-kInf);
  for (const Eigen::Vector3i& t : triangles) {
    Triangle tri;
    for (int k = 0; k < 3; ++k) {
      if (t[k] < 0 || static_cast<std::size_t>(t[k]) >= vertices.size())
        throw std::invalid_argument("cover_triangles: a triangle's vertex index is out of range");
      tri[static_cast<std::size_t>(k)] = vertices[static_cast<std::size_t>(t[k])];
      lo = lo.cwiseMin(tri[static_cast<std::size_t>(k)]);
      hi = hi.cwiseMax(tri[static_cast<std::size_t>(k)]);
    }
    tris.push_back(tri);
  }
  // Pieces small against a cluster (a surface of diameter D in k groups: groups ~ D / √k).
  const double diagonal = (hi - lo).norm();
  if (diagonal == 0.0) return {{lo, 0.0}};
  tris = split_triangles(std::move(tris), diagonal / (6.0 * std::sqrt(static_cast<double>(budget))));

  const std::size_t n = tris.size();
  std::vector<Vec3> centroid(n);
  std::vector<double> weight(n);
  const double min_weight = 1e-12 * diagonal * diagonal;
  for (std::size_t i = 0; i < n; ++i) {
    centroid[i] = (tris[i][0] + tris[i][1] + tris[i][2]) / 3.0;
    weight[i] = triangle_area(tris[i]) + min_weight;
  }
  const std::size_t k = std::min(n, static_cast<std::size_t>(budget));
  // Farthest-point start: the centroid farthest from the weighted mean, then each next the one
  // farthest from those chosen.
  Vec3 mean = Vec3::Zero();
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) mean += weight[i] * centroid[i], total += weight[i];
  mean /= total;
  std::vector<Vec3> centers;
  std::vector<double> nearest(n, kInf);
  std::size_t pick = 0;
  for (std::size_t i = 0; i < n; ++i)
    if ((centroid[i] - mean).squaredNorm() > (centroid[pick] - mean).squaredNorm()) pick = i;
  while (centers.size() < k) {
    centers.push_back(centroid[pick]);
    std::size_t next = 0;
    double far = -1.0;
    for (std::size_t i = 0; i < n; ++i) {
      nearest[i] = std::min(nearest[i], (centroid[i] - centers.back()).squaredNorm());
      if (nearest[i] > far) far = nearest[i], next = i;
    }
    if (far <= 0.0) break;  // fewer distinct centroids than k
    pick = next;
  }
  // Lloyd iterations (area-weighted k-means).
  std::vector<std::size_t> group(n, 0);
  for (int iter = 0; iter < 40; ++iter) {
    bool changed = iter == 0;
    for (std::size_t i = 0; i < n; ++i) {
      std::size_t best = 0;
      double bd = kInf;
      for (std::size_t c = 0; c < centers.size(); ++c) {
        const double d = (centroid[i] - centers[c]).squaredNorm();
        if (d < bd) bd = d, best = c;
      }
      if (best != group[i]) changed = true, group[i] = best;
    }
    if (!changed) break;
    std::vector<Vec3> sum(centers.size(), Vec3::Zero());
    std::vector<double> w(centers.size(), 0.0);
    for (std::size_t i = 0; i < n; ++i) sum[group[i]] += weight[i] * centroid[i], w[group[i]] += weight[i];
    for (std::size_t c = 0; c < centers.size(); ++c)
      if (w[c] > 0.0) centers[c] = sum[c] / w[c];
  }
  // One sphere per group around the corners of its pieces.
  std::vector<std::vector<Vec3>> corners(centers.size());
  for (std::size_t i = 0; i < n; ++i)
    for (const Vec3& p : tris[i]) corners[group[i]].push_back(p);
  std::vector<CoverSphere> out;
  for (const std::vector<Vec3>& pts : corners)
    if (!pts.empty()) out.push_back(enclose(pts));
  return drop_nested(std::move(out));
}

std::vector<CoverSphere> cover_box(const Vec3& size, int budget) {
  if (budget < 1) throw std::invalid_argument("cover_box: budget must be at least 1");
  std::array<int, 3> best{1, 1, 1};
  double best_r = kInf;
  for (int nx = 1; nx <= budget; ++nx)
    for (int ny = 1; nx * ny <= budget; ++ny)
      for (int nz = 1; nx * ny * nz <= budget; ++nz) {
        const double r = 0.5 * Vec3(size.x() / nx, size.y() / ny, size.z() / nz).norm();
        if (r < best_r * (1.0 - 1e-9)) best_r = r, best = {nx, ny, nz};
      }
  std::vector<CoverSphere> out;
  const Vec3 cell(size.x() / best[0], size.y() / best[1], size.z() / best[2]);
  for (int i = 0; i < best[0]; ++i)
    for (int j = 0; j < best[1]; ++j)
      for (int l = 0; l < best[2]; ++l)
        out.push_back({Vec3((i + 0.5) * cell.x(), (j + 0.5) * cell.y(), (l + 0.5) * cell.z()) -
                           0.5 * size,
                       best_r});
  return out;
}

namespace {
// Squares of an m × m grid over [−r, r]² that meet the open disc of radius r (m ≥ 2).
std::vector<Eigen::Vector2d> disc_cells(double r, int m) {
  std::vector<Eigen::Vector2d> cells;
  const double s = 2.0 * r / m;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      const Eigen::Vector2d c(-r + (i + 0.5) * s, -r + (j + 0.5) * s);
      const Eigen::Vector2d nearest(std::clamp(0.0, c.x() - s / 2, c.x() + s / 2),
                                    std::clamp(0.0, c.y() - s / 2, c.y() + s / 2));
      if (nearest.norm() < r) cells.push_back(c);
    }
  return cells;
}
}  // namespace

std::vector<CoverSphere> cover_cylinder(double radius, double length, int budget) {
  if (budget < 1) throw std::invalid_argument("cover_cylinder: budget must be at least 1");
  int best_m = 1, best_slabs = 1;
  double best_r = kInf;
  for (int m = 1; m <= budget; ++m) {
    const int per_slab = m == 1 ? 1 : static_cast<int>(disc_cells(radius, m).size());
    if (per_slab > budget) break;
    for (int slabs = 1; slabs * per_slab <= budget; ++slabs) {
      const double h = length / slabs;
      const double half_width = m == 1 ? radius : std::sqrt(2.0) * radius / m;
      const double r = std::sqrt(half_width * half_width + 0.25 * h * h);
      if (r < best_r * (1.0 - 1e-9)) best_r = r, best_m = m, best_slabs = slabs;
    }
  }
  const std::vector<Eigen::Vector2d> cells =
      best_m == 1 ? std::vector<Eigen::Vector2d>{Eigen::Vector2d::Zero()} : disc_cells(radius, best_m);
  std::vector<CoverSphere> out;
  const double h = length / best_slabs;
  for (int s = 0; s < best_slabs; ++s)
    for (const Eigen::Vector2d& c : cells)
      out.push_back({Vec3(c.x(), c.y(), -0.5 * length + (s + 0.5) * h), best_r});
  return out;
}

std::vector<CoverSphere> cover_geometry(const LinkGeometry& shape, int budget) {
  std::vector<CoverSphere> local;
  switch (shape.kind) {
    case LinkGeometry::Kind::kBox:
      local = cover_box(shape.size, budget);
      break;
    case LinkGeometry::Kind::kCylinder:
      local = cover_cylinder(shape.size.x(), shape.size.y(), budget);
      break;
    case LinkGeometry::Kind::kSphere:
      local = {{Vec3::Zero(), shape.size.x()}};
      break;
    case LinkGeometry::Kind::kMesh:
      local = cover_triangles(shape.mesh.vertices, shape.mesh.triangles, budget);
      break;
  }
  for (CoverSphere& s : local) s.center = shape.X_FG * s.center;
  return local;
}

double shape_area(const LinkGeometry& shape) {
  const Vec3& s = shape.size;
  switch (shape.kind) {
    case LinkGeometry::Kind::kBox:
      return 2.0 * (s.x() * s.y() + s.y() * s.z() + s.z() * s.x());
    case LinkGeometry::Kind::kCylinder:
      return 2.0 * std::numbers::pi * s.x() * (s.x() + s.y());
    case LinkGeometry::Kind::kSphere:
      return 4.0 * std::numbers::pi * s.x() * s.x();
    case LinkGeometry::Kind::kMesh: {
      double a = 0.0;
      for (const Eigen::Vector3i& t : shape.mesh.triangles) {
        const auto& v = shape.mesh.vertices;
        a += triangle_area({v[static_cast<std::size_t>(t[0])], v[static_cast<std::size_t>(t[1])],
                            v[static_cast<std::size_t>(t[2])]});
      }
      return a;
    }
  }
  return 0.0;
}

std::vector<CoverSphere> cover_shapes(const std::vector<const LinkGeometry*>& shapes, int budget) {
  if (shapes.empty()) return {};
  if (static_cast<int>(shapes.size()) > budget)
    throw std::invalid_argument("cover_shapes: " + std::to_string(shapes.size()) +
                                " shapes, more than the budget of " + std::to_string(budget) +
                                " spheres");
  const std::size_t n = shapes.size();
  std::vector<int> share(n, 1);
  std::vector<double> area(n, 0.0);
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    if (shapes[i]->kind != LinkGeometry::Kind::kSphere) total += (area[i] = shape_area(*shapes[i]));
  int left = budget - static_cast<int>(n);
  if (total > 0.0 && left > 0) {
    std::vector<std::pair<double, std::size_t>> remainder;
    int given = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double exact = left * area[i] / total;
      const int whole = static_cast<int>(std::floor(exact));
      share[i] += whole;
      given += whole;
      if (area[i] > 0.0) remainder.emplace_back(exact - whole, i);
    }
    std::sort(remainder.begin(), remainder.end(), std::greater<>());
    for (std::size_t j = 0; j < remainder.size() && given < left; ++j, ++given)
      ++share[remainder[j].second];
  }
  std::vector<CoverSphere> out;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<CoverSphere> c = cover_geometry(*shapes[i], share[i]);
    out.insert(out.end(), c.begin(), c.end());
  }
  return out;
}

}  // namespace hump
