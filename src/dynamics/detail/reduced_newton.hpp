// vbeltcore — the Newton system of the belt chain reduced to its velocities
// (private).
//
// CVODE's Newton iteration solves M x = b with M = I − γ J. For the chain,
// the states split into
//   P  positions (node coordinates, tensioner angle): ẏ_P = y_U(P), the
//      partner velocity, so J_P has a single 1 at (p, partner(p));
//   U  velocities (node velocities, pulley speeds, arm rate): J_U = [K C]
//      with K = ∂f_U/∂y_P, C = ∂f_U/∂y_U;
//   Q  energy integrals (appended as states): J_Q = 0 (modified Newton; the
//      integrals do not feed back).
// Eliminating x_P = b_P + γ x_U(P) leaves, on the velocities only,
//   S x_U = b_U + γ K b_P,   S = I − γ C − γ² K E,
// E the map of each position column to its partner velocity, and x_Q = b_Q.
// S has the pattern of the velocity block (the ±2-node band plus the pulley
// and arm couplings) and half the dimension of M: its sparse LU costs less,
// and the solve needs one pass over K for the right-hand side.
// Exact: the reduction is an algebraic identity, not an approximation.
#pragma once

#include <vector>

namespace vbelt::dynamics::detail {

class ChainModel;

class ReducedNewton {
 public:
  /// Index maps and the CSC pattern of S from the model's Jacobian pattern.
  /// Throws std::logic_error if the pattern does not have the structure
  /// above (a position row with other entries, a quadrature feeding back).
  explicit ReducedNewton(const ChainModel& m);

  int size() const { return static_cast<int>(col_ptr.size()) - 1; }  ///< dim S = |U|
  /// Values of S = I − γ C − γ² K E from the Jacobian values (model pattern).
  void assemble(double gamma, const double* jac, double* s_values);
  /// Right-hand side of the reduced system: r = b_U + γ K b_P (γ and K of
  /// the last assemble()).
  void reduce(const double* b, double* r) const;
  /// Full solution from the reduced one: x_U = xr, x_P = b_P + γ x_U(P), x_Q = b_Q.
  void expand(const double* b, const double* xr, double* x) const;

  std::vector<long long> col_ptr, row_idx;  ///< CSC pattern of S

 private:
  struct Entry {
    long long jac_slot;  ///< position in the model's Jacobian values
    long long s_slot;    ///< position in S
  };
  std::vector<Entry> c_entries_;  ///< C: −γ J
  std::vector<Entry> k_entries_;  ///< K E: −γ² J
  struct KEntry {
    long long jac_slot;
    int row;   ///< reduced row
    int col;   ///< full position column
  };
  std::vector<KEntry> k_rhs_;           ///< K for the right-hand side
  std::vector<double> k_values_;        ///< γ K, gathered by assemble() in k_rhs_ order
  std::vector<long long> diag_;         ///< diagonal slots of S
  std::vector<int> u_full_;             ///< full index of reduced index
  std::vector<int> p_full_, p_partner_; ///< positions and their velocity (full indices)
  std::vector<int> q_full_;             ///< quadrature states
  double gamma_ = 0.0;                  ///< γ of the last assemble()
};

}  // namespace vbelt::dynamics::detail
