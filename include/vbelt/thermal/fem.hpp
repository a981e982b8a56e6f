// vbeltcore — finite-element building blocks on a thermal::Mesh that need no
// sparse-matrix types: load vectors from functions, integrals, L2 errors.
//
// Shape functions: P1 (barycentric λ_i) and P2 (λ_i(2λ_i − 1) at vertices,
// 4 λ_i λ_j at edge midpoints). Quadrature: 7-point degree-5 rule on
// triangles (Dunavant), 3-point Gauss on edges (degree 5), so P2 mass
// matrices and loads with smooth data are integrated accurately enough to
// keep the O(h^3) L2 convergence of P2.
#pragma once

#include <functional>
#include <vector>

#include "vbelt/thermal/mesh.hpp"

namespace vbelt::thermal {

using ScalarField = std::function<double(Vec2)>;

/// Nodal load vector b_i = ∫_Ω f φ_i dA. With f in [W/m^3], b is in [W/m]
/// per node (per metre of belt length).
std::vector<double> assemble_source_load(const Mesh& mesh, const ScalarField& f);

/// Nodal load vector b_i = ∫_{Γ_tag} g φ_i ds. With g in [W/m^2], b is in [W/m].
std::vector<double> assemble_boundary_load(const Mesh& mesh, int tag, const ScalarField& g);

/// ∫_Ω u dA of a nodal field [unit of u × m^2].
double integrate(const Mesh& mesh, const std::vector<double>& u);

/// ||u_h − u||_L2(Ω) of a nodal field against a function [unit of u × m].
double l2_error(const Mesh& mesh, const std::vector<double>& u, const ScalarField& exact);

}  // namespace vbelt::thermal
