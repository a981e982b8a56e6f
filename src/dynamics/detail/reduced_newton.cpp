// vbeltcore — Newton system reduced to the velocities (see reduced_newton.hpp).
#include "reduced_newton.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "chain_model.hpp"

namespace vbelt::dynamics::detail {

ReducedNewton::ReducedNewton(const ChainModel& m) {
  const int n = m.size();
  const int N = m.num_nodes;
  // classify: partner velocity of each position, quadratures, the rest U
  std::vector<int> partner(static_cast<std::size_t>(n), -1);
  std::vector<char> is_q(static_cast<std::size_t>(n), 0);
  for (int k = 0; k < 2 * N; ++k) partner[static_cast<std::size_t>(k)] = 2 * N + k;
  if (m.has_arm) partner[static_cast<std::size_t>(m.itheta())] = m.itheta_dot();
  for (int k = m.iquad(); k < n; ++k) is_q[static_cast<std::size_t>(k)] = 1;
  std::vector<int> ured(static_cast<std::size_t>(n), -1);  // reduced index of a full index (−1: not in U)
  for (int k = 0; k < n; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    if (partner[ku] >= 0) {
      p_full_.push_back(k);
      p_partner_.push_back(partner[ku]);
    } else if (is_q[ku]) {
      q_full_.push_back(k);
    } else {
      ured[ku] = static_cast<int>(u_full_.size());
      u_full_.push_back(k);
    }
  }
  const int nu = static_cast<int>(u_full_.size());

  // entries of S per reduced column, with the Jacobian slots feeding them
  struct Pending {
    int row, col;
    long long jac_slot;
    bool k_part;
  };
  std::vector<Pending> pend;
  for (int c = 0; c < n; ++c) {
    const auto cu = static_cast<std::size_t>(c);
    for (auto s = m.col_ptr[cu]; s < m.col_ptr[cu + 1]; ++s) {
      const int r = static_cast<int>(m.row_idx[static_cast<std::size_t>(s)]);
      const auto ru = static_cast<std::size_t>(r);
      if (ured[ru] < 0) {
        // a position or quadrature row: only its diagonal and (positions) its partner
        if (r != c && partner[ru] != c)
          throw std::logic_error("reduced Newton: position/quadrature row " + std::to_string(r) +
                                 " has an entry in column " + std::to_string(c));
        continue;
      }
      if (is_q[cu])
        throw std::logic_error("reduced Newton: quadrature state " + std::to_string(c) + " feeds back into row " +
                               std::to_string(r));
      if (partner[cu] >= 0) {
        pend.push_back({ured[ru], ured[static_cast<std::size_t>(partner[cu])], s, true});
        k_rhs_.push_back({s, ured[ru], c});
      } else {
        pend.push_back({ured[ru], ured[cu], s, false});
      }
    }
  }
  for (int i = 0; i < nu; ++i) pend.push_back({i, i, -1, false});  // identity
  std::sort(pend.begin(), pend.end(), [](const Pending& a, const Pending& b) {
    return a.col != b.col ? a.col < b.col : a.row < b.row;
  });
  std::vector<long long> count(static_cast<std::size_t>(nu), 0);
  row_idx.clear();
  int last_row = -1, last_col = -1;
  for (const auto& e : pend) {
    if (e.row != last_row || e.col != last_col) {
      row_idx.push_back(e.row);
      ++count[static_cast<std::size_t>(e.col)];
      last_row = e.row;
      last_col = e.col;
    }
    const long long slot = static_cast<long long>(row_idx.size()) - 1;
    if (e.jac_slot < 0)
      diag_.push_back(slot);
    else if (e.k_part)
      k_entries_.push_back({e.jac_slot, slot});
    else
      c_entries_.push_back({e.jac_slot, slot});
  }
  col_ptr.assign(static_cast<std::size_t>(nu) + 1, 0);
  for (std::size_t c = 0; c < count.size(); ++c) col_ptr[c + 1] = col_ptr[c] + count[c];
}

void ReducedNewton::assemble(double gamma, const double* jac, double* s) {
  gamma_ = gamma;
  k_values_.resize(k_rhs_.size());
  for (std::size_t k = 0; k < k_rhs_.size(); ++k) k_values_[k] = gamma * jac[k_rhs_[k].jac_slot];
  std::fill(s, s + row_idx.size(), 0.0);
  for (const auto& e : c_entries_) s[e.s_slot] -= gamma * jac[e.jac_slot];
  const double g2 = gamma * gamma;
  for (const auto& e : k_entries_) s[e.s_slot] -= g2 * jac[e.jac_slot];
  for (long long d : diag_) s[d] += 1.0;
}

void ReducedNewton::reduce(const double* b, double* r) const {
  const auto nu = u_full_.size();
  for (std::size_t i = 0; i < nu; ++i) r[i] = b[u_full_[i]];
  for (std::size_t k = 0; k < k_rhs_.size(); ++k) r[k_rhs_[k].row] += k_values_[k] * b[k_rhs_[k].col];
}

void ReducedNewton::expand(const double* b, const double* xr, double* x) const {
  const auto nu = u_full_.size();
  for (std::size_t i = 0; i < nu; ++i) x[u_full_[i]] = xr[i];
  for (std::size_t k = 0; k < p_full_.size(); ++k) x[p_full_[k]] = b[p_full_[k]] + gamma_ * x[p_partner_[k]];
  for (int k : q_full_) x[k] = b[k];
}

}  // namespace vbelt::dynamics::detail
