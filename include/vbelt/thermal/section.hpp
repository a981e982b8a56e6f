// vbeltcore — belt cross-section meshes: V-belt (trapezoid), hexagonal
// (double-V, ISO 5289) and rectangles (test strips), with the layers of the
// paper's Fig. 1 (top fabric, top rubber, buffer with tensile cords, bottom
// rubber) as material regions.
//
// Geometry [m]: x across the width, centred; y from the bottom face (y = 0)
// to the top face (y = height). V-belt: top width w, height H, included
// wedge angle β; bottom width w − 2 H tan(β/2). Hexagonal: widest (w) at
// mid-height, top and bottom faces of width w − H tan(β/2), four flanks.
// Boundary tags: "flanks" (pulley contact faces), "top", "bottom".
//
// The mesher is a structured one written here: a triangulated grid of
// (nx × ny) cells is mapped row by row onto the section (each grid row spans
// the section's width at its height), with every layer interface (and the
// hexagon's mid-height) a grid line, so materials and tags follow the grid
// exactly. It is hand-written because no meshing library is in the required
// dependency set (Gmsh is optional); any other section can be meshed with Gmsh
// and imported (gmsh.hpp).
#pragma once

#include <vector>

#include "vbelt/layout/drive.hpp"
#include "vbelt/thermal/mesh.hpp"

namespace vbelt::thermal {

struct MeshOptions {
  /// Target element edge length [m] (default ≈ 1e4 P1 nodes on a 17 × 13 mm section).
  double element_size = 0.15e-3;
  /// Element order: 1 (P1, linear) or 2 (P2, quadratic).
  int order = 1;
  /// Throws InvalidInput naming the field, its value and the allowed range.
  void validate() const;
};

/// Mesh of a V or hexagonal belt section. Layers (top down) come from
/// `section.layers`; their thicknesses must add up to the height (±0.1 %).
/// With no layers the section is one region with the Belt's uniform λ, ρ, c;
/// a layer property left at 0 also takes the Belt's uniform value.
Mesh make_section_mesh(const BeltSection& section, const Belt& belt, const MeshOptions& options = {});

/// Refuse, before anything is meshed, an element size absurd for the
/// section: more than limits::max_section_triangles triangles (estimated
/// from the top width and the height) or fewer than
/// limits::min_section_cells cells across either; InvalidInput with the
/// size, the estimate and the bound. make_section_mesh checks the same on
/// its exact grid.
void check_mesh_size(const BeltSection& section, const MeshOptions& options);

/// Rectangle [−width/2, width/2] × [0, height] [m] of one material; the
/// vertical sides are tagged "flanks". Used for strips and verification.
Mesh make_rectangle_mesh(double width, double height, const Material& material,
                         const MeshOptions& options = {});

/// The four layers of the paper's Fig. 1 for a section of the given height,
/// top down: top_fabric (6 % of the height), top_rubber (17 %),
/// tensile_cords (12 %), bottom_rubber (65 %), all with the Belt's uniform
/// material (the paper's assumption 1) — edit the properties to differ.
std::vector<BeltLayer> fig1_layers(const Belt& belt);

/// Area [m^2], flank length (all flanks) [m] and perimeter [m] of the section.
struct SectionGeometry {
  double area = 0.0;
  double flank_length = 0.0;
  double top_width = 0.0;
  double bottom_width = 0.0;
  double perimeter = 0.0;
};
SectionGeometry section_geometry(const BeltSection& section);

/// The top-surface midpoint (0, height) [m]: where the rig's infrared sensor looks.
Vec2 top_midpoint(const BeltSection& section);

}  // namespace vbelt::thermal
