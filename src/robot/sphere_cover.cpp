#include "hump/robot/sphere_cover.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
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
constexpr std::size_t kNoSphere = static_cast<std::size_t>(-1);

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

namespace hump {

namespace {

// The surface of one shape in its link frame as triangles (corners), and any sphere pieces
// (centre, radius) that stand for a part of it.
void surface_pieces(const LinkGeometry& g, std::vector<Triangle>& triangles,
                    std::vector<CoverSphere>& balls) {
  const auto add = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
    triangles.push_back({g.X_FG * a, g.X_FG * b, g.X_FG * c});
  };
  switch (g.kind) {
    case LinkGeometry::Kind::kMesh:
      for (const Eigen::Vector3i& t : g.mesh.triangles)
        add(g.mesh.vertices[static_cast<std::size_t>(t[0])],
            g.mesh.vertices[static_cast<std::size_t>(t[1])],
            g.mesh.vertices[static_cast<std::size_t>(t[2])]);
      break;
    case LinkGeometry::Kind::kBox: {
      const Vec3 h = 0.5 * g.size;
      const auto corner = [&](int i) {
        return Vec3((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
      };
      // Each face as two triangles: the corners whose bit `axis` is `side`.
      for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
          std::vector<Vec3> face;
          for (int i = 0; i < 8; ++i)
            if (((i >> axis) & 1) == side) face.push_back(corner(i));
          add(face[0], face[1], face[3]);
          add(face[0], face[3], face[2]);
        }
      break;
    }
    case LinkGeometry::Kind::kCylinder: {
      // The prism circumscribing the cylinder holds it: its polygon's edges touch the circle.
      constexpr int kSides = 32;
      const double r = g.size.x() / std::cos(std::numbers::pi / kSides), z = 0.5 * g.size.y();
      for (int i = 0; i < kSides; ++i) {
        const double a0 = 2.0 * std::numbers::pi * i / kSides, a1 = 2.0 * std::numbers::pi * (i + 1) / kSides;
        const Vec3 p0(r * std::cos(a0), r * std::sin(a0), 0.0), p1(r * std::cos(a1), r * std::sin(a1), 0.0);
        const Vec3 up(0.0, 0.0, z);
        add(p0 - up, p1 - up, p1 + up);
        add(p0 - up, p1 + up, p0 + up);
        add(-up, p1 - up, p0 - up);
        add(up, p0 + up, p1 + up);
      }
      break;
    }
    case LinkGeometry::Kind::kSphere:
      balls.push_back({g.X_FG.translation(), g.size.x()});
      break;
  }
}

}  // namespace

namespace {

// A sphere that stays put relative to a frame, with its centre in that frame's coordinates.
struct FixedSphere {
  std::size_t sphere;
  Vec3 center;
};

// The frames joined to `frame` by fixed joints, each with its transform into `frame`.
std::vector<std::pair<int, Eigen::Isometry3d>> rigid_group(const RobotModel& robot, int frame) {
  std::vector<std::pair<int, Eigen::Isometry3d>> group{{frame, Eigen::Isometry3d::Identity()}};
  for (std::size_t k = 0; k < group.size(); ++k) {
    const auto [f, X_ff] = group[k];
    const auto seen = [&](int g) {
      return std::any_of(group.begin(), group.end(), [&](const auto& e) { return e.first == g; });
    };
    for (std::size_t i = 0; i < robot.chain.size(); ++i) {
      const ChainFrame& c = robot.chain[i];
      if (c.type != JointType::kFixed) continue;
      const int child = static_cast<int>(i) + 1, parent = c.parent + 1;
      if (parent == f && !seen(child)) group.emplace_back(child, X_ff * c.origin);
      if (child == f && !seen(parent)) group.emplace_back(parent, X_ff * c.origin.inverse());
    }
  }
  return group;
}

// Every sphere fixed relative to `frame`: those of its rigid group, and those of a group one
// revolute joint away whose centre lies on that joint's axis (a rotation about an axis moves
// none of its points).
std::vector<FixedSphere> fixed_spheres(const RobotModel& robot, int frame) {
  constexpr double kOnAxis = 1e-9;  // m
  std::vector<FixedSphere> out;
  const auto group = rigid_group(robot, frame);
  const auto add_group = [&](const std::vector<std::pair<int, Eigen::Isometry3d>>& g,
                             const Eigen::Isometry3d& X_to, const auto& keep) {
    for (const auto& [f, X_gf] : g)
      for (std::size_t s = 0; s < robot.shapes.spheres.size(); ++s) {
        const LinkSphere& sp = robot.shapes.spheres[s];
        if (sp.frame != f) continue;
        const Vec3 c = X_gf * sp.center_F;
        if (keep(c)) out.push_back({s, X_to * c});
      }
  };
  add_group(group, Eigen::Isometry3d::Identity(), [](const Vec3&) { return true; });
  for (const auto& [g, X_fg] : group)
    for (std::size_t i = 0; i < robot.chain.size(); ++i) {
      const ChainFrame& c = robot.chain[i];
      if (c.type != JointType::kRevolute) continue;
      const int child = static_cast<int>(i) + 1, parent = c.parent + 1;
      const auto on_axis = [&](const Vec3& p) { return (p - p.dot(c.axis) * c.axis).norm() <= kOnAxis; };
      if (parent == g)  // the child's spheres on the axis, seen from the parent at any angle
        add_group(rigid_group(robot, child), X_fg * c.origin, on_axis);
      if (child == g)  // the parent's spheres whose place in the child's frame is on the axis
        add_group(rigid_group(robot, parent), X_fg * c.origin.inverse(),
                  [&](const Vec3& p) { return on_axis(c.origin.inverse() * p); });
    }
  return out;
}

}  // namespace

std::vector<SphereGrowth> grow_spheres_to_cover(RobotModel& robot, double piece_edge, int budget,
                                                const std::vector<std::string>& only) {
  if (!(piece_edge > 0.0)) throw std::invalid_argument("grow_spheres_to_cover: piece_edge must be > 0");
  LinkShapes& shapes = robot.shapes;
  std::vector<std::string> links;
  for (const LinkGeometry& g : shapes.geometry)
    if (std::find(links.begin(), links.end(), g.link) == links.end() &&
        (only.empty() || std::find(only.begin(), only.end(), g.link) != only.end()))
      links.push_back(g.link);
  std::vector<SphereGrowth> out;
  // A link without spheres of its own gets a cover first: its neighbours' may not hold it.
  for (const std::string& link : links) {
    SphereGrowth growth;
    growth.link = link;
    std::vector<const LinkGeometry*> mine;
    for (const LinkGeometry& g : shapes.geometry)
      if (g.link == link) mine.push_back(&g);
    growth.covered = std::none_of(shapes.spheres.begin(), shapes.spheres.end(),
                                  [&](const LinkSphere& s) { return s.link == link; });
    if (growth.covered)
      for (const CoverSphere& c : cover_shapes(mine, budget))
        shapes.spheres.push_back({link, mine.front()->frame, c.center, c.radius});
    out.push_back(growth);
  }
  // The pieces of every link, each with the spheres that may hold it (centres in its frame).
  struct Link {
    std::vector<Triangle> triangles;
    std::vector<CoverSphere> balls;
    std::vector<FixedSphere> spheres;
  };
  std::vector<Link> parts(links.size());
  for (std::size_t l = 0; l < links.size(); ++l) {
    int frame = -1;
    for (const LinkGeometry& g : shapes.geometry)
      if (g.link == links[l]) {
        surface_pieces(g, parts[l].triangles, parts[l].balls);
        frame = g.frame;
      }
    parts[l].triangles = split_triangles(std::move(parts[l].triangles), piece_edge);
    parts[l].spheres = fixed_spheres(robot, frame);
  }
  const auto need = [&](const Link& link, std::size_t piece, const FixedSphere& f) {
    double reach = 0.0;
    if (piece < link.triangles.size()) {
      for (const Vec3& v : link.triangles[piece]) reach = std::max(reach, (v - f.center).norm());
    } else {
      const CoverSphere& b = link.balls[piece - link.triangles.size()];
      reach = (b.center - f.center).norm() + b.radius;
    }
    return reach - shapes.spheres[f.sphere].radius;
  };
  // Each piece's least growth (at its nearest sphere). The neediest pieces grow their spheres
  // first; a piece a sphere grown so far already holds costs nothing.
  struct Piece {
    double least;
    std::size_t link, piece, owner;
  };
  std::vector<Piece> order;
  for (std::size_t l = 0; l < parts.size(); ++l) {
    const Link& link = parts[l];
    for (std::size_t p = 0; p < link.triangles.size() + link.balls.size(); ++p) {
      Piece best{kInf, l, p, 0};
      for (const FixedSphere& f : link.spheres)
        if (const double n = need(link, p, f); n < best.least) best.least = n, best.owner = f.sphere;
      if (best.least > 0.0) order.push_back(best);
    }
  }
  std::sort(order.begin(), order.end(), [](const Piece& a, const Piece& b) { return a.least > b.least; });
  std::vector<double> settled(shapes.spheres.size(), 0.0);
  const auto held_by = [&](const Piece& p, std::size_t skip) {
    for (const FixedSphere& f : parts[p.link].spheres)
      if (f.sphere != skip && need(parts[p.link], p.piece, f) <= settled[f.sphere]) return true;
    return false;
  };
  for (const Piece& p : order)
    if (!held_by(p, kNoSphere)) settled[p.owner] = std::max(settled[p.owner], p.least);
  // Trim: each sphere in turn shrinks to what the pieces no other sphere holds need of it.
  for (std::size_t s = 0; s < settled.size(); ++s) {
    if (settled[s] <= 0.0) continue;
    double keep = 0.0;
    for (const Piece& p : order)
      for (const FixedSphere& f : parts[p.link].spheres)
        if (f.sphere == s) {
          const double n = need(parts[p.link], p.piece, f);
          if (n <= settled[s] && !held_by(p, s)) keep = std::max(keep, n);
        }
    settled[s] = keep;
  }
  for (std::size_t s = 0; s < settled.size(); ++s) {
    if (settled[s] <= 0.0) continue;
    // Rounding allowance: the needs are differences of rounded norms.
    shapes.spheres[s].radius += settled[s] * (1.0 + 1e-9) + 1e-12;
    for (SphereGrowth& g : out)
      if (g.link == shapes.spheres[s].link) g.largest = std::max(g.largest, settled[s]);
  }
  for (SphereGrowth& g : out)
    g.spheres = static_cast<int>(std::count_if(shapes.spheres.begin(), shapes.spheres.end(),
                                               [&](const LinkSphere& s) { return s.link == g.link; }));
  return out;
}

}  // namespace hump
