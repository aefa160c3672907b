// Conservative sphere covers of collision shapes (boxes, cylinders, spheres, triangle meshes):
// every point of the shape lies inside some sphere of its cover. The planner checks spheres;
// the cover makes that check never miss a contact of the true shape.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hump/robot/robot_model.hpp"

namespace hump {

/// A sphere of a cover (m), in the frame of the shape it covers.
struct CoverSphere {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

/// At most `budget` spheres whose union holds every point of every triangle (a mesh's
/// surface). Triangles larger than a fraction of the mesh are first split (exactly: halves of a
/// triangle make it up); the pieces are grouped by k-means on their centroids (area-weighted,
/// farthest-point start, deterministic); each group gets a sphere around its pieces, its radius
/// the largest distance from its centre to those pieces — the largest distance from a point to
/// a triangle is reached at a corner, so this is exact over whole triangles, not sampled.
/// Throws std::invalid_argument for budget < 1; no triangles → no spheres.
std::vector<CoverSphere> cover_triangles(const std::vector<Eigen::Vector3d>& vertices,
                                         const std::vector<Eigen::Vector3i>& triangles,
                                         int budget);

/// A solid box centred at the origin, `size` its full side lengths (m): the grid of at most
/// `budget` equal cells with the smallest cells, one sphere through each cell's corners.
std::vector<CoverSphere> cover_box(const Eigen::Vector3d& size, int budget);

/// A solid cylinder centred at the origin, axis z, `length` along z (m): slabs along z, each
/// slab's disc covered whole (one sphere) or by the squares of a grid that meet the disc.
std::vector<CoverSphere> cover_cylinder(double radius, double length, int budget);

/// One shape's cover in its link frame F (X_FG applied to every kind; a mesh from the URDF
/// reader has its vertices in F already and X_FG the identity). A sphere is its own cover.
std::vector<CoverSphere> cover_geometry(const LinkGeometry& shape, int budget);

/// Relative size of a shape for sharing a link's budget: its surface area (m²).
double shape_area(const LinkGeometry& shape);

/// Covers of all the shapes of one link, at most `budget` spheres in all: each shape gets one,
/// a sphere primitive exactly one, the rest are shared by surface area (largest remainders).
/// Throws std::invalid_argument when the link has more shapes than `budget`.
std::vector<CoverSphere> cover_shapes(const std::vector<const LinkGeometry*>& shapes, int budget);

/// How far one link's spheres grew in grow_spheres_to_cover.
struct SphereGrowth {
  std::string link;
  int spheres = 0;       ///< the link's spheres after growing
  double largest = 0.0;  ///< largest growth of one of them (m)
  bool covered = false;  ///< the link had shapes and no spheres: it got a cover of its own
};

/// Makes approximate spheres (a spherized URDF's, which leave parts of a link outside)
/// conservative: they grow just enough that every point of each link's collision shapes lies
/// in a sphere fixed relative to the link — one of its own or of a link rigidly attached to it,
/// or a neighbour's sphere centred on the axis of the revolute joint between them (a rotation
/// moves no point of its axis; that is how a spherized URDF covers a joint's housing). The
/// shapes' surfaces are cut into triangles no longer than `piece_edge` (a box's faces exactly,
/// a cylinder's circumscribed 32-gon prism, a sphere primitive as itself); the neediest pieces
/// grow their nearest spheres first, a piece a grown sphere holds costs nothing, and each
/// sphere is then trimmed to what the pieces only it holds need. A triangle lies in a ball
/// exactly when its corners do, so the result is exact for the pieces, not sampled. A link
/// with shapes and no spheres first gets a cover of at most `budget` spheres. `links`: only
/// these links' shapes are held (their neighbours' spheres may grow for them); empty: all.
/// Returns one entry per link whose shapes are held.
std::vector<SphereGrowth> grow_spheres_to_cover(RobotModel& robot, double piece_edge = 0.005,
                                                int budget = 8,
                                                const std::vector<std::string>& links = {});

}  // namespace hump
