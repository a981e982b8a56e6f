// vbeltcore — private: assembly of the section heat-conduction matrices
// (conduction K, mass M consistent or HRZ-lumped, unit-h Robin matrices R per
// tag, boundary and area weights), shared by the fixed-step and the adaptive
// (SUNDIALS) integrators.
#pragma once

#include <Eigen/SparseCore>
#include <vector>

#include "vbelt/thermal/heat_solver.hpp"
#include "vbelt/thermal/mesh.hpp"

namespace vbelt::thermal::detail {

using SpMat = Eigen::SparseMatrix<double>;  // column-major, int indices (CHOLMOD_INT)

/// Sparse list of a tag's boundary weights w_i = ∫_tag φ_i ds [m].
struct TagWeights {
  std::vector<int> node;
  std::vector<double> weight;
  double length = 0.0;
  double dot(const std::vector<double>& T) const {
    double s = 0.0;
    for (std::size_t k = 0; k < node.size(); ++k) s += weight[k] * T[node[k]];
    return s;
  }
};

struct Assembled {
  SpMat K, M, pattern;         // conduction, mass, and the common pattern (all zeros)
  std::vector<SpMat> R;        // unit-h Robin matrix per tag
  std::vector<TagWeights> tag; // per tag
  std::vector<double> area_w;  // ∫ φ_i dA [m^2]
};

Assembled assemble(const Mesh& m, MassType mass);

/// target += c A, where A's pattern is a subset of target's (InvalidInput otherwise).
void axpy_into(SpMat& target, double c, const SpMat& A);

}  // namespace vbelt::thermal::detail
