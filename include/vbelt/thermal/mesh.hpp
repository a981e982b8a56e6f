// vbeltcore — 2D triangle mesh of a belt cross-section (plain data).
//
// Coordinates in the section plane [m]: x across the belt width (centred on
// the belt's symmetry line), y upwards from the bottom face, so the top face
// (the belt's back, seen by the rig's infrared sensor) is the largest y.
//
// Elements: P1 (3-node) or P2 (6-node) triangles. Node order of a triangle:
// the three vertices counter-clockwise, then (P2 only) the mid-edge nodes of
// edges (0,1), (1,2), (2,0) — the order used by Gmsh and VTK alike.
// Boundary edges carry a tag (index into `tag_names`: "flanks", "top",
// "bottom" for the built-in sections, the physical-group names for Gmsh
// meshes); a P2 boundary edge also stores its mid-edge node.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "vbelt/core/types.hpp"

namespace vbelt::thermal {

/// Thermal properties of one region of the section.
struct Material {
  std::string name;            ///< e.g. "rubber", "tensile_cords"
  double conductivity = 0.0;   ///< λ [W/(m K)]
  double density = 0.0;        ///< ρ [kg/m^3]
  double specific_heat = 0.0;  ///< c [J/(kg K)]
};

/// One boundary edge: nodes {a, b, mid} (mid = -1 for P1) and its tag.
struct BoundaryEdge {
  std::array<int, 3> nodes{-1, -1, -1};
  int tag = 0;  ///< index into Mesh::tag_names
};

struct Mesh {
  int order = 1;                                   ///< 1 (P1) or 2 (P2)
  std::vector<Vec2> nodes;                         ///< node coordinates [m]
  std::vector<std::array<int, 6>> triangles;       ///< 3 (P1) or 6 (P2) node indices; unused = -1
  std::vector<int> triangle_material;              ///< index into `materials`, per triangle
  std::vector<Material> materials;                 ///< region materials
  std::vector<BoundaryEdge> boundary_edges;        ///< tagged boundary edges
  std::vector<std::string> tag_names;              ///< name of each boundary tag

  std::size_t num_nodes() const { return nodes.size(); }
  std::size_t num_triangles() const { return triangles.size(); }
  int nodes_per_triangle() const { return order == 1 ? 3 : 6; }

  /// Index of the boundary tag called `name`, or -1 if absent.
  int find_tag(const std::string& name) const;
  /// Index of the boundary tag called `name`; throws InvalidInput listing the known tags.
  int tag_id(const std::string& name) const;
  /// Total area of the mesh [m^2].
  double area() const;
  /// Total length of the boundary edges with tag `tag` [m].
  double boundary_length(int tag) const;
  /// Total length of all tagged boundary edges [m].
  double boundary_length() const;
  /// Axis-aligned bounding box: {x_min, y_min, x_max, y_max} [m].
  std::array<double, 4> bounding_box() const;

  /// Check indices, finite coordinates, orientation (positive area), no
  /// degenerate triangle (area below 1e-12 of the bounding box), conformity
  /// (no edge run along twice in one direction: overlapping or duplicated
  /// triangles), material properties (> 0) and tags; throws InvalidInput
  /// naming the first problem.
  void validate() const;
  /// Only the node indices of triangles and boundary edges (cheap; area(),
  /// boundary_length(), make_quadratic() and locate() call it; evaluate() checks the located triangle).
  void check_indices() const;
};

/// P2 mesh from a P1 mesh: adds one node at the middle of every edge (shared
/// between neighbouring triangles) and on boundary edges. Straight edges only.
Mesh make_quadratic(const Mesh& linear);

/// Where a point lies in the mesh: triangle index and barycentric coordinates.
struct PointLocation {
  int triangle = -1;                 ///< -1 if outside
  std::array<double, 3> barycentric{0, 0, 0};
};

/// Locate `p` [m] in the mesh (points within `tolerance` [m] of the boundary
/// count as inside). Linear search: meant for a few sensor points.
PointLocation locate(const Mesh& mesh, Vec2 p, double tolerance = 1e-9);

/// Shape-function weights of the nodes of triangle `loc.triangle` at the
/// located point (3 for P1, 6 for P2), in the triangle's node order.
std::array<double, 6> shape_weights(const Mesh& mesh, const PointLocation& loc);

/// Value of a nodal field at a located point (P1 or P2 interpolation).
double evaluate(const Mesh& mesh, const std::vector<double>& field, const PointLocation& loc);

}  // namespace vbelt::thermal
