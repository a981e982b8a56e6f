// vbeltcore — import of a 2D section mesh from a Gmsh .msh file (ASCII
// format 2.2 or 4.1).
//
// Read: 3-node (type 2) or 6-node (type 9) triangles, and 2-node (type 1) or
// 3-node (type 8) lines on the boundary. Physical groups: a 1D group is a
// boundary tag (its name from $PhysicalNames, e.g. "flanks", "top",
// "bottom"; "physical_<id>" if unnamed); a 2D group is a material region.
// Coordinates are taken as metres (scale them with `length_scale` if the file
// is in mm); z is ignored. Nodes not used by any triangle are dropped;
// clockwise triangles are reoriented. Bad input throws InvalidInput with
// file:line.
#pragma once

#include <map>
#include <string>

#include "vbelt/thermal/mesh.hpp"

namespace vbelt::thermal {

struct GmshReadOptions {
  /// Factor from file coordinates to metres [m per file unit] (1e-3 for mm).
  double length_scale = 1.0;
  /// Material of regions not listed in `region_materials`.
  Material default_material{"belt", 0.26, 1300.0, 1900.0};
  /// Material per 2D physical-group name.
  std::map<std::string, Material> region_materials;
};

/// Read `path`; throws InvalidInput (file:line) on malformed input, IoError if unreadable.
Mesh read_gmsh(const std::string& path, const GmshReadOptions& options = {});

}  // namespace vbelt::thermal
