// vbeltcore — resource limits: inputs whose cost is out of all proportion
// are refused up front, with the estimate in the message, instead of running
// for hours or exhausting memory.
#pragma once

namespace vbelt::limits {

/// Most time steps of one thermal transient (duration / time_step, or
/// max_duration / time_step for a settling run). At about 1 ms a step on the
/// default section mesh, 1e7 steps are some three hours.
constexpr double max_thermal_steps = 1e7;

/// Most triangles of a section mesh. Memory grows with the triangles (mesh,
/// FEM matrices, factorization): 0.01 mm on the 17 x 13 mm section gives
/// 4.4e6 triangles and over 3.5 GB; 2e6 stays below about 2 GB.
constexpr double max_section_triangles = 2e6;

/// Fewest grid cells across the section's height and across its widest row:
/// coarser than that the mesh (a handful of triangles) resolves no
/// temperature field.
constexpr int min_section_cells = 2;

/// Highest belt speed the convection polynomial h_b(V) (eq. 4) is used at
/// [m/s]. The paper fits it on its rig, at most 10.4 m/s (1480 rpm on the
/// 133.5 mm driving pulley); 40 m/s is about the highest speed V-belts are
/// rated for. Beyond it the polynomial grows like V^3 (h_b(70 m/s) is
/// 2300 W/(m^2 K), an order of magnitude beyond forced convection in air)
/// before it turns negative at 134 m/s.
constexpr double max_convection_speed = 40.0;

}  // namespace vbelt::limits
